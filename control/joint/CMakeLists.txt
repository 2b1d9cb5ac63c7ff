# Joint control laws: impedance (Feng 2014 eq. 1), series-elastic force
# control with PID, unity feed-forward and disturbance observer, and the two
# joint impedance variants of Hopkins 2015 (23) and (24). Pure math, header
# only, float or double.
add_library(wbc_control_joint INTERFACE)
add_library(wbc::control_joint ALIAS wbc_control_joint)
target_include_directories(wbc_control_joint INTERFACE "${PROJECT_SOURCE_DIR}")

wbc_add_gtest(control_joint_laws_test SOURCES test/joint_laws_test.cpp LIBS wbc::control_joint wbc::sim_plant)
wbc_add_selftest_image(control_joint_laws_selftest SOURCES test/joint_laws_selftest.cpp LIBS wbc::control_joint)
