wbc_add_gtest(wbc_controller_test SOURCES controller_test.cpp
              LIBS wbc::control_wbc wbc::default_robot_model)
if(TARGET wbc::control_wbc_yaml)
  wbc_add_gtest(wbc_config_yaml_test SOURCES config_yaml_test.cpp
                LIBS wbc::control_wbc_yaml wbc::default_robot_model)
  if(TARGET wbc_config_yaml_test)
    target_compile_definitions(wbc_config_yaml_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
wbc_add_gtest(wbc_hierarchy_test SOURCES hierarchy_test.cpp
              LIBS wbc::control_wbc wbc::default_robot_model)
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(wbc_realtime_test SOURCES allocation_test.cpp
                LIBS wbc::control_wbc wbc::default_robot_model wbc::allocation_counter)
endif()
