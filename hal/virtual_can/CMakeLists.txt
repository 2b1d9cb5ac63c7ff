# The virtual CAN bus: simulated timing, arbitration, faults, captures, and
# its cross-process transport. Host and aarch64 (Linux).
add_library(wbc_virtual_can STATIC frame_timing.cpp virtual_bus.cpp capture.cpp transport.cpp)
add_library(wbc::virtual_can ALIAS wbc_virtual_can)
target_link_libraries(wbc_virtual_can PUBLIC wbc::hal PRIVATE wbc::warnings)

wbc_add_gtest(virtual_can_timing_test SOURCES test/frame_timing_test.cpp LIBS wbc::virtual_can)
wbc_add_gtest(virtual_can_bus_test SOURCES test/virtual_bus_test.cpp LIBS wbc::virtual_can)
wbc_add_gtest(virtual_can_capture_test SOURCES test/capture_test.cpp LIBS wbc::virtual_can)
wbc_add_gtest(virtual_can_transport_test SOURCES test/transport_test.cpp LIBS wbc::virtual_can)
