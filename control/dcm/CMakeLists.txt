# Time-varying DCM planning and tracking (Hopkins et al. 2015, II and IV-B).
# Central-controller code (double precision): no heap, no exceptions, fixed
# capacities. Not built for the Cortex-M4 joint boards, which never run it.
if(WBC_BAREMETAL)
  return()
endif()
add_library(wbc_control_dcm STATIC time_varying_dcm_planner.cpp dcm_tracker.cpp)
add_library(wbc::control_dcm ALIAS wbc_control_dcm)
target_include_directories(wbc_control_dcm PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_dcm PUBLIC wbc::eigen PRIVATE wbc::warnings)

wbc_add_gtest(dcm_planner_test SOURCES test/dcm_planner_test.cpp LIBS wbc::control_dcm)
wbc_add_gtest(dcm_tracker_test SOURCES test/dcm_tracker_test.cpp LIBS wbc::control_dcm wbc::allocation_counter)
