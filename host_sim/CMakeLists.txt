# ODE simulation of the robot and its joint boards, co-simulated with the real
# firmware over the virtual CAN bus on a simulated clock (wbc-sim). Host only.
# Empty until the host-simulator issue lands.
add_subdirectory(plant)
