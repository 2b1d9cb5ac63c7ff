# Hardware abstraction: the interfaces the firmware sees (CAN, clocks, joint
# sensing and actuation, IMU, F/T sensors, watchdog, parameters) and the
# drivers behind them (SocketCAN, virtual CAN). Depends on no control code.
add_library(wbc_hal STATIC parameters.cpp)
add_library(wbc::hal ALIAS wbc_hal)
target_include_directories(wbc_hal PUBLIC "${PROJECT_SOURCE_DIR}")
# Not wbc::firmware_flags: the interfaces are polymorphic, and host tests under
# UBSan need their typeinfo; the Cortex-M4 toolchain builds everything
# without RTTI and exceptions anyway.
target_link_libraries(wbc_hal PRIVATE wbc::warnings)

wbc_add_gtest(hal_interfaces_test SOURCES test/interfaces_test.cpp LIBS wbc::hal)

# Drivers that need an OS (Linux sockets, threads, files).
if(NOT WBC_BAREMETAL)
  add_subdirectory(virtual_can)
  add_subdirectory(socketcan)
  add_subdirectory(udp)
endif()
