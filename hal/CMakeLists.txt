# Hardware abstraction: the interfaces the firmware sees (CAN, clocks, joint
# sensing and actuation, IMU, F/T sensors, watchdog, parameters) and the
# drivers behind them (SocketCAN, virtual CAN). Depends on no control code.
# Empty until the HAL/CAN issue lands.
