# Dense convex QP solver (dual active set, Goldfarb-Idnani): header-only,
# Eigen only, no heap in the fixed-capacity path; builds for every target.
add_library(wbc_control_qp INTERFACE)
add_library(wbc::control_qp ALIAS wbc_control_qp)
target_include_directories(wbc_control_qp INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_qp INTERFACE wbc::eigen)

# Shared instantiations for the host tools and tests (solver_instances.hpp).
if(NOT WBC_BAREMETAL)
  add_library(wbc_control_qp_instances STATIC solver_instances.cpp)
  add_library(wbc::control_qp_instances ALIAS wbc_control_qp_instances)
  target_link_libraries(wbc_control_qp_instances PUBLIC wbc::control_qp PRIVATE wbc::warnings)
endif()

add_subdirectory(test)
if(WBC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
