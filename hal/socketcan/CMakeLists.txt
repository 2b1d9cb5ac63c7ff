# SocketCAN driver (Linux). Its system calls go through a seam (SocketCanOs)
# so the logic is tested without CAN sockets in the kernel.
add_library(wbc_socketcan STATIC socketcan_bus.cpp)
add_library(wbc::socketcan ALIAS wbc_socketcan)
target_link_libraries(wbc_socketcan PUBLIC wbc::hal PRIVATE wbc::warnings)

wbc_add_gtest(socketcan_bus_test SOURCES test/socketcan_bus_test.cpp LIBS wbc::socketcan)
