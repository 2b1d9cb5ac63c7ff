# The joint protocol: one table (joint_protocol_table.hpp), generic encode and
# decode over it, MIT-mode compatibility. Builds for every target.
add_library(wbc_protocol STATIC bit_field.cpp joint_codec.cpp mit_codec.cpp)
add_library(wbc::protocol ALIAS wbc_protocol)
target_include_directories(wbc_protocol PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_protocol PUBLIC wbc::hal PRIVATE wbc::warnings wbc::firmware_flags)

wbc_add_gtest(protocol_joint_codec_test SOURCES test/joint_codec_test.cpp LIBS wbc::protocol)
wbc_add_gtest(protocol_mit_codec_test SOURCES test/mit_codec_test.cpp LIBS wbc::protocol)
wbc_add_selftest_image(protocol_codec_selftest SOURCES test/codec_selftest.cpp LIBS wbc::protocol)
