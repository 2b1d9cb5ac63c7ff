# Which kind of build this is, and where the third-party pieces come from.
#
# Cross builds cannot use find_package for host packages (the toolchain files
# restrict the search root), so header-only Eigen is taken from Debian's
# arch-independent /usr/include/eigen3 explicitly, and GoogleTest is built from
# Debian's source package (/usr/src/googletest) for the target.

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(WBC_BAREMETAL ON)
else()
  set(WBC_BAREMETAL OFF)
endif()

# Host tools (code generator, simulator, QP tool, tuner) and their oracles
# (MuJoCo, KDL) only make sense where we are not cross-compiling.
if(NOT CMAKE_CROSSCOMPILING)
  set(WBC_HOST_TOOLS ON)
else()
  set(WBC_HOST_TOOLS OFF)
endif()

option(WBC_BUILD_TESTS "Build tests" ON)
option(WBC_BUILD_BENCHMARKS "Build benchmarks (host only)" ${WBC_HOST_TOOLS})
# The sanitizer build (preset host-asan) looks for memory and UB errors in
# the project's code paths. The tests that repeat one code path on each robot
# of ../shared/robots (generated model vs generic, the controller on each
# robot) then run on the default robot only: the same templates, compiled
# again per robot at ~3x the normal compile time, find nothing new. The host
# preset runs them on every robot. Also host-only: the oracle and random
# property tests (generic model identities, MuJoCo, solver properties), the
# probe's compile check and the executables' end-to-end CLI runs (wbc-sim,
# teleop, wbc-tune), whose code paths the sanitized unit and simulation
# tests already cover; they cost minutes under the sanitizers.
# The preset turns UBSan's vptr check off: it needs the type_info of every
# polymorphic class, and firmware libraries (wbc::firmware_flags) are built
# without RTTI, so a host TU calling into one (e.g. protocol::BusImu from the
# central cycle) would not link.
option(WBC_SANITIZED_BUILD "Sanitizer build: per-robot test copies on the default robot only" OFF)

find_path(WBC_EIGEN3_INCLUDE_DIR Eigen/Core
  PATHS /usr/include/eigen3
  NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH REQUIRED)
add_library(wbc_eigen INTERFACE)
add_library(wbc::eigen ALIAS wbc_eigen)
target_include_directories(wbc_eigen SYSTEM INTERFACE "${WBC_EIGEN3_INCLUDE_DIR}")
# On a board Eigen's asserts would call abort() and its IO pulls in iostreams.
if(WBC_BAREMETAL)
  target_compile_definitions(wbc_eigen INTERFACE EIGEN_NO_DEBUG EIGEN_NO_IO)
endif()

if(WBC_BUILD_TESTS AND NOT WBC_BAREMETAL)
  if(CMAKE_CROSSCOMPILING)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK ON CACHE BOOL "" FORCE)
    add_subdirectory(/usr/src/googletest "${CMAKE_BINARY_DIR}/third_party/googletest" EXCLUDE_FROM_ALL SYSTEM)
  else()
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
endif()

if(WBC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# ccache with the source tree as base directory: paths inside it are hashed
# relative, so a fresh clone in another folder (CI) reuses the cache.
find_program(WBC_CCACHE ccache)
if(WBC_CCACHE)
  set(WBC_CCACHE_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" "${WBC_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER ${WBC_CCACHE_LAUNCHER})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${WBC_CCACHE_LAUNCHER})
endif()
