wbc_add_gtest(wbc_controller_test SOURCES controller_test.cpp controller_contact_limits_test.cpp joint_limits_test.cpp contact_model_test.cpp
              pivot_line_test.cpp cost_terms_test.cpp
              LIBS wbc::control_wbc_default_robot)
if(TARGET wbc::control_wbc_yaml)
  wbc_add_gtest(wbc_config_yaml_test SOURCES config_yaml_test.cpp
                LIBS wbc::control_wbc_yaml wbc::control_wbc_default_robot)
  if(TARGET wbc_config_yaml_test)
    target_compile_definitions(wbc_config_yaml_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
wbc_add_gtest(wbc_hierarchy_test SOURCES hierarchy_test.cpp
              LIBS wbc::control_wbc_default_robot)
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(wbc_realtime_test SOURCES allocation_test.cpp
                LIBS wbc::control_wbc_default_robot wbc::allocation_counter)
endif()

# Robots of ../shared/robots: models generated at build time by wbc-codegen
# (as codegen/CMakeLists.txt does), with the sole frames of data/<robot>.yaml.
if(WBC_HOST_TOOLS AND NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why; wbc-codegen is defined later (codegen/), resolved at generate time
  set(wbc_robots_dir "${PROJECT_SOURCE_DIR}/../shared/robots")
  foreach(robot unitree_h1 jvrc1)
    set(urdf "${wbc_robots_dir}/${robot}/${robot}.urdf")
    if(NOT EXISTS "${urdf}")
      continue()
    endif()
    set(config "${CMAKE_CURRENT_SOURCE_DIR}/data/${robot}.yaml")
    set(out "${CMAKE_CURRENT_BINARY_DIR}/generated/${robot}")
    add_custom_command(OUTPUT "${out}/${robot}_model.hpp"
      COMMAND $<TARGET_FILE:wbc-codegen> generate --urdf "${urdf}" --config "${config}" --name ${robot} --out "${out}"
      DEPENDS wbc-codegen "${urdf}" "${config}"
      COMMENT "wbc-codegen: ${robot} (whole-body controller test)")
    wbc_add_gtest(wbc_robot_${robot}_test SOURCES robots_test.cpp "${out}/${robot}_model.hpp"
                  LIBS wbc::control_wbc wbc::model_fixed)
    if(TARGET wbc_robot_${robot}_test)
      target_include_directories(wbc_robot_${robot}_test PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
      target_compile_definitions(wbc_robot_${robot}_test PRIVATE
        WBC_ROBOT_HEADER="${robot}/${robot}_model.hpp" WBC_ROBOT_NAMESPACE=${robot} WBC_ROBOT_SUITE=wbc_robot_${robot})
    endif()
  endforeach()
endif()
