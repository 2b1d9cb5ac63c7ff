# URDF + robot configuration -> fixed-size model code (wbc-codegen), and the
# generic runtime-sized model used as its oracle.
#
#   fixed/     header-only algorithms the generated models instantiate: Eigen
#              only, no heap, no exceptions; builds on every target
#   model/     URDF and YAML front end, the kinematic tree (host only)
#   generic/   runtime-sized algorithms: oracle and tools (host only)
#   generator/ the C++ emitter and the wbc-codegen executable (host only)
add_library(wbc_model_fixed INTERFACE)
add_library(wbc::model_fixed ALIAS wbc_model_fixed)
target_include_directories(wbc_model_fixed INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_model_fixed INTERFACE wbc::eigen)

if(NOT WBC_HOST_TOOLS)
  return()
endif()

find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(wbc_codegen_model STATIC
  model/urdf.cpp model/robot_config.cpp model/robot_model.cpp)
add_library(wbc::codegen_model ALIAS wbc_codegen_model)
target_include_directories(wbc_codegen_model PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_codegen_model PUBLIC wbc::eigen PRIVATE tinyxml2::tinyxml2 yaml-cpp wbc::warnings)

add_library(wbc_codegen_generic STATIC
  generic/coordinates.cpp generic/kinematics.cpp generic/jacobian.cpp generic/rnea.cpp
  generic/crba.cpp generic/centroidal.cpp)
add_library(wbc::codegen_generic ALIAS wbc_codegen_generic)
target_link_libraries(wbc_codegen_generic PUBLIC wbc::codegen_model PRIVATE wbc::warnings)

set(WBC_SHARED_ROBOTS_DIR "${PROJECT_SOURCE_DIR}/../shared/robots")

wbc_add_gtest(codegen_model_test SOURCES model/test/urdf_test.cpp model/test/robot_config_test.cpp
              LIBS wbc::codegen_model)
if(TARGET codegen_model_test)
  target_compile_definitions(codegen_model_test PRIVATE
    WBC_SHARED_ROBOTS_DIR="${WBC_SHARED_ROBOTS_DIR}" WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why
  wbc_add_gtest(codegen_generic_test SOURCES generic/test/identities_test.cpp
                LIBS wbc::codegen_generic)
  if(TARGET codegen_generic_test)
    target_compile_definitions(codegen_generic_test PRIVATE
      WBC_SHARED_ROBOTS_DIR="${WBC_SHARED_ROBOTS_DIR}" WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

add_library(wbc_codegen_generator STATIC generator/emit_cpp.cpp generator/probe.cpp)
find_package(nlohmann_json REQUIRED)
target_link_libraries(wbc_codegen_generator PUBLIC wbc::codegen_model PRIVATE nlohmann_json::nlohmann_json wbc::warnings)
target_compile_definitions(wbc_codegen_generator PRIVATE
  WBC_PROBE_CXX="${CMAKE_CXX_COMPILER}" WBC_PROBE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WBC_PROBE_EIGEN_DIR="${WBC_EIGEN3_INCLUDE_DIR}")
add_executable(wbc-codegen generator/main.cpp)
target_link_libraries(wbc-codegen PRIVATE wbc_codegen_generator wbc::warnings)

# Every URDF in ../shared/robots/*/ (globbed at configure time: a robot added
# there is covered on the next configure): generated into the build tree at
# build time by the host-built wbc-codegen, then compiled into a test that
# compares the generated model with the generic one.
file(GLOB WBC_SHARED_URDFS CONFIGURE_DEPENDS "${WBC_SHARED_ROBOTS_DIR}/*/*.urdf")
set(WBC_CODEGEN_GENERATED_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
function(wbc_codegen_model_test robot urdf config)
  set(header "${WBC_CODEGEN_GENERATED_DIR}/${robot}/${robot}_model.hpp")
  set(config_args "")
  set(config_dep "")
  if(config)
    set(config_args --config "${config}")
    set(config_dep "${config}")
  endif()
  add_custom_command(OUTPUT "${header}"
    COMMAND wbc-codegen generate --urdf "${urdf}" ${config_args} --name ${robot}
            --out "${WBC_CODEGEN_GENERATED_DIR}/${robot}"
    DEPENDS wbc-codegen "${urdf}" ${config_dep}
    COMMENT "wbc-codegen: ${robot}")
  wbc_add_gtest(codegen_generated_${robot}_test SOURCES test/generated_vs_generic_test.cpp "${header}"
                LIBS wbc::codegen_generic wbc::model_fixed wbc::allocation_counter)
  if(NOT TARGET codegen_generated_${robot}_test)
    return()
  endif()
  target_include_directories(codegen_generated_${robot}_test PRIVATE "${WBC_CODEGEN_GENERATED_DIR}")
  target_compile_definitions(codegen_generated_${robot}_test PRIVATE
    WBC_ROBOT_HEADER="${robot}/${robot}_model.hpp" WBC_ROBOT_NAMESPACE=${robot}
    WBC_ROBOT_URDF="${urdf}" WBC_ROBOT_CONFIG="${config}")
endfunction()
if(NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why
  foreach(urdf IN LISTS WBC_SHARED_URDFS)
    get_filename_component(robot "${urdf}" NAME_WE)
    string(MAKE_C_IDENTIFIER "${robot}" robot)
    wbc_codegen_model_test(${robot} "${urdf}" "")
  endforeach()
endif()

# The default robot: the generated-vs-generic test on its configuration, the
# proof that the checked-in sources equal fresh output, and the proof that the
# target tests' expected values are current.
set(WBC_DEFAULT_ROBOT_DIR "${PROJECT_SOURCE_DIR}/boards/default_robot")
wbc_codegen_model_test(default_robot "${WBC_DEFAULT_ROBOT_DIR}/default_robot.urdf"
                       "${WBC_DEFAULT_ROBOT_DIR}/robot.yaml")
if(WBC_BUILD_TESTS)
  add_test(NAME codegen_default_robot_checked_in_is_fresh
           COMMAND "${CMAKE_COMMAND}" -DCODEGEN=$<TARGET_FILE:wbc-codegen>
                   -DURDF=${WBC_DEFAULT_ROBOT_DIR}/default_robot.urdf
                   -DCONFIG=${WBC_DEFAULT_ROBOT_DIR}/robot.yaml -DNAME=default_robot
                   -DCHECKED_IN=${WBC_DEFAULT_ROBOT_DIR}/generated/default_robot_model.hpp
                   -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/test/compare_generated.cmake")
  set_tests_properties(codegen_default_robot_checked_in_is_fresh PROPERTIES LABELS "unit" TIMEOUT 60)
endif()
wbc_add_gtest(codegen_default_robot_expected_test SOURCES test/default_robot_expected_test.cpp
              LIBS wbc::codegen_generic)
if(TARGET codegen_default_robot_expected_test)
  target_compile_definitions(codegen_default_robot_expected_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# MuJoCo as an independent oracle (test only; Debian's libmujoco-dev).
find_library(WBC_MUJOCO_LIBRARY mujoco)
find_path(WBC_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(WBC_MUJOCO_LIBRARY AND WBC_MUJOCO_INCLUDE_DIR)
  add_library(wbc_codegen_mujoco STATIC test/mujoco_urdf.cpp)
  target_include_directories(wbc_codegen_mujoco SYSTEM PUBLIC "${WBC_MUJOCO_INCLUDE_DIR}")
  target_link_libraries(wbc_codegen_mujoco PUBLIC ${WBC_MUJOCO_LIBRARY} wbc::codegen_model
                        PRIVATE tinyxml2::tinyxml2 wbc::warnings)
  if(NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why
    wbc_add_gtest(codegen_mujoco_oracle_test SOURCES test/mujoco_oracle_test.cpp
                  LIBS wbc::codegen_generic wbc_codegen_mujoco)
    if(TARGET codegen_mujoco_oracle_test)
      target_compile_definitions(codegen_mujoco_oracle_test PRIVATE
        WBC_SHARED_ROBOTS_DIR="${WBC_SHARED_ROBOTS_DIR}" WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endif()
  endif()
else()
  message(WARNING "libmujoco-dev not found: the MuJoCo oracle test is not built")
endif()

# wbc-codegen probe: its evaluator built at build time against the default
# robot, so that a compile error (under the project's strict warnings) shows
# in the build; and the verb end to end (generates, compiles with the host
# compiler, runs), its JSON checked by test/check_probe.py.
if(NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why
  add_executable(codegen_probe_evaluator_default_robot generator/probe_main.cpp)
  target_link_libraries(codegen_probe_evaluator_default_robot PRIVATE wbc::default_robot_model wbc::warnings)
  target_compile_definitions(codegen_probe_evaluator_default_robot PRIVATE
    WBC_PROBE_HEADER="boards/default_robot/generated/default_robot_model.hpp" WBC_PROBE_NAMESPACE=default_robot)
  set_target_properties(codegen_probe_evaluator_default_robot PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${WBC_TEST_OUTPUT_DIR}")
  if(WBC_BUILD_TESTS)
    find_package(Python3 COMPONENTS Interpreter)
    if(Python3_FOUND)
      add_test(NAME codegen_probe_verb
               COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test/check_probe.py"
                       $<TARGET_FILE:wbc-codegen> probe --urdf "${WBC_DEFAULT_ROBOT_DIR}/default_robot.urdf"
                       --config "${WBC_DEFAULT_ROBOT_DIR}/robot.yaml"
                       --states "${CMAKE_CURRENT_SOURCE_DIR}/test/probe_states.json")
      set_tests_properties(codegen_probe_verb PROPERTIES LABELS "unit" TIMEOUT 300)
    endif()
  endif()
endif()

# Benchmarks (not tests): generated vs generic vs MuJoCo on the default robot
# and on Atlas (when ../shared/robots/atlas is there).
if(WBC_BUILD_BENCHMARKS AND TARGET wbc_codegen_mujoco)
  wbc_add_benchmark(model_benchmark_default_robot SOURCES bench/model_benchmark.cpp
                    LIBS wbc::codegen_generic wbc_codegen_mujoco wbc::default_robot_model)
  target_compile_definitions(model_benchmark_default_robot PRIVATE
    WBC_ROBOT_HEADER="boards/default_robot/generated/default_robot_model.hpp" WBC_ROBOT_NAMESPACE=default_robot
    WBC_ROBOT_URDF="${WBC_DEFAULT_ROBOT_DIR}/default_robot.urdf" WBC_ROBOT_CONFIG="${WBC_DEFAULT_ROBOT_DIR}/robot.yaml")
  set(atlas_urdf "${WBC_SHARED_ROBOTS_DIR}/atlas/atlas.urdf")
  if(EXISTS "${atlas_urdf}" AND NOT WBC_SANITIZED_BUILD)  # the sanitized build generates no shared robot
    wbc_add_benchmark(model_benchmark_atlas SOURCES bench/model_benchmark.cpp
                      "${WBC_CODEGEN_GENERATED_DIR}/atlas/atlas_model.hpp"
                      LIBS wbc::codegen_generic wbc_codegen_mujoco wbc::model_fixed)
    target_include_directories(model_benchmark_atlas PRIVATE "${WBC_CODEGEN_GENERATED_DIR}")
    target_compile_definitions(model_benchmark_atlas PRIVATE
      WBC_ROBOT_HEADER="atlas/atlas_model.hpp" WBC_ROBOT_NAMESPACE=atlas
      WBC_ROBOT_URDF="${atlas_urdf}" WBC_ROBOT_CONFIG="")
  endif()
endif()
