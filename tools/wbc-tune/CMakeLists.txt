# wbc-tune: NSGA-II (pagmo2) over headless simulator rollouts of the
# whole-body controller, on one machine (forked workers) or over MPI ranks
# (docs/tuning.md). Host only: needs the simulator with the whole-body
# pipeline, pagmo2 (libpagmo-dev) and, for the MPI batch evaluator, Open MPI.
if(NOT TARGET wbc::sim_whole_body)
  message(STATUS "wbc-tune: not built (the simulator's whole-body pipeline is not built here)")
  return()
endif()
find_package(pagmo QUIET)
if(NOT pagmo_FOUND)
  message(STATUS "wbc-tune: not built (pagmo2 not found: apt-get install libpagmo-dev)")
  return()
endif()
find_package(MPI QUIET COMPONENTS C)

# The tuning file and the controller template: no simulator, quick to build.
add_library(wbc_tune_config STATIC tuning_file.cpp controller_template.cpp)
add_library(wbc::tune_config ALIAS wbc_tune_config)
target_include_directories(wbc_tune_config PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_tune_config PUBLIC yaml-cpp PRIVATE wbc::central_whole_body_yaml wbc::warnings)

# Rollouts (the one TU with the simulator), workers, NSGA-II, outputs, MPI.
add_library(wbc_tune STATIC scenario_run.cpp evaluator.cpp tuner.cpp report.cpp distributed.cpp)
add_library(wbc::tune ALIAS wbc_tune)
target_link_libraries(wbc_tune PUBLIC wbc::tune_config Pagmo::pagmo
                      PRIVATE wbc::sim_whole_body wbc::teleop_files wbc::can_config_yaml wbc::warnings)
if(MPI_C_FOUND)
  target_link_libraries(wbc_tune PRIVATE MPI::MPI_C)
  target_compile_definitions(wbc_tune PRIVATE WBC_TUNE_HAS_MPI)
else()
  message(STATUS "wbc-tune: built without MPI (apt-get install libopenmpi-dev openmpi-bin)")
endif()

add_executable(wbc-tune main.cpp)
target_link_libraries(wbc-tune PRIVATE wbc::tune wbc::warnings)
target_compile_definitions(wbc-tune PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(test)
