# Benchmarks of the whole-body controller tick (not tests): Google Benchmark
# timings and shares, and a callgrind driver for the instruction count.
wbc_add_benchmark(wbc_tick_benchmark SOURCES tick_benchmark.cpp
                  LIBS wbc::control_wbc_default_robot)
find_path(WBC_CALLGRIND_INCLUDE valgrind/callgrind.h)
if(WBC_CALLGRIND_INCLUDE)
  add_executable(wbc_tick_callgrind tick_callgrind.cpp)
  target_link_libraries(wbc_tick_callgrind PRIVATE wbc::control_wbc_default_robot wbc::warnings)
  target_include_directories(wbc_tick_callgrind SYSTEM PRIVATE "${WBC_CALLGRIND_INCLUDE}")
  set_target_properties(wbc_tick_callgrind PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endif()
