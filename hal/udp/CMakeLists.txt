# UDP datagram endpoint (Linux sockets) behind hal::DatagramEndpoint: the
# teleoperation stream's transport. Loopback-tested.
add_library(wbc_udp STATIC udp_endpoint.cpp)
add_library(wbc::udp ALIAS wbc_udp)
target_link_libraries(wbc_udp PUBLIC wbc::hal PRIVATE wbc::warnings)

wbc_add_gtest(udp_endpoint_test SOURCES test/udp_endpoint_test.cpp LIBS wbc::udp wbc::allocation_counter)
