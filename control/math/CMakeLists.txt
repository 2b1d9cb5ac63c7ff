add_library(wbc_control_math INTERFACE)
add_library(wbc::control_math ALIAS wbc_control_math)
target_include_directories(wbc_control_math INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_math INTERFACE wbc::eigen)

wbc_add_gtest(control_math_so3_test SOURCES test/so3_test.cpp LIBS wbc::control_math)
wbc_add_selftest_image(control_math_so3_selftest SOURCES test/so3_selftest.cpp LIBS wbc::control_math)
