# The joint protocol: one table (joint_protocol_table.hpp), generic encode and
# decode over it, MIT-mode compatibility. Builds for every target.
add_library(wbc_protocol STATIC joint_codec.cpp mit_codec.cpp sensor_codec.cpp sensor_receiver.cpp)
add_library(wbc::protocol ALIAS wbc_protocol)
target_include_directories(wbc_protocol PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_protocol PUBLIC wbc::hal PRIVATE wbc::warnings wbc::firmware_flags)

wbc_add_gtest(protocol_joint_codec_test SOURCES test/joint_codec_test.cpp LIBS wbc::protocol)
wbc_add_gtest(protocol_mit_codec_test SOURCES test/mit_codec_test.cpp LIBS wbc::protocol)
wbc_add_gtest(protocol_sensor_codec_test SOURCES test/sensor_codec_test.cpp LIBS wbc::protocol wbc::allocation_counter)
wbc_add_selftest_image(protocol_codec_selftest SOURCES test/codec_selftest.cpp LIBS wbc::protocol)

# Linux side: the CAN configuration, its YAML reader (host tools only: no
# yaml-cpp for the cross targets), and the bus-schedule check.
if(NOT WBC_BAREMETAL)
  add_library(wbc_can_config STATIC can_config.cpp bus_schedule.cpp)
  add_library(wbc::can_config ALIAS wbc_can_config)
  target_link_libraries(wbc_can_config PUBLIC wbc::protocol wbc::virtual_can PRIVATE wbc::warnings)
endif()
if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_can_config_yaml STATIC can_config_yaml.cpp)
  add_library(wbc::can_config_yaml ALIAS wbc_can_config_yaml)
  target_link_libraries(wbc_can_config_yaml PUBLIC wbc::can_config PRIVATE yaml-cpp wbc::warnings)
  wbc_add_gtest(protocol_can_config_test SOURCES test/can_config_test.cpp LIBS wbc::can_config_yaml)
  if(TARGET protocol_can_config_test)
    target_compile_definitions(protocol_can_config_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

# Fuzzing the decoders with libFuzzer: it needs clang (-fsanitize=fuzzer) and
# the presets use gcc, so the fuzzer is built by a custom command calling
# clang++ on the decoder sources (host only), and a bounded run is a test.
if(WBC_HOST_TOOLS AND WBC_BUILD_TESTS)
  find_program(WBC_CLANGXX NAMES clang++-14 clang++)
  if(WBC_CLANGXX)
    set(fuzzer "${WBC_TEST_OUTPUT_DIR}/protocol_decode_fuzzer")
    set(fuzz_sources "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/decode_fuzzer.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/joint_codec.cpp"
                     "${CMAKE_CURRENT_SOURCE_DIR}/mit_codec.cpp"
                     "${CMAKE_CURRENT_SOURCE_DIR}/sensor_codec.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/sensor_receiver.cpp")
    file(GLOB fuzz_headers "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp" "${PROJECT_SOURCE_DIR}/hal/*.hpp")
    add_custom_command(OUTPUT "${fuzzer}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${WBC_TEST_OUTPUT_DIR}"
      COMMAND "${WBC_CLANGXX}" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
              -I "${PROJECT_SOURCE_DIR}" ${fuzz_sources} -o "${fuzzer}"
      DEPENDS ${fuzz_sources} ${fuzz_headers}
      COMMENT "Building the protocol decoder fuzzer with clang (libFuzzer)")
    add_custom_target(protocol_decode_fuzzer ALL DEPENDS "${fuzzer}")
    # Bounded: a fixed seed and number of inputs, a few seconds.
    add_test(NAME protocol_decode_fuzz COMMAND "${fuzzer}" -seed=1 -runs=100000 -max_len=80)
    set_tests_properties(protocol_decode_fuzz PROPERTIES LABELS "fuzz" TIMEOUT 300)
  else()
    message(STATUS "clang++ not found: the protocol fuzzer is not built (install clang for it)")
  endif()
endif()
