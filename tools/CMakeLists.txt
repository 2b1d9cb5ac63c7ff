# Host-only user tools that are neither the generator nor the simulator
# (wbc-qp, later wbc-tune). They may use the OS, files and exceptions;
# the libraries they drive may not.
add_subdirectory(wbc-qp)
add_subdirectory(wbc-teleop-motion)
add_subdirectory(wbc-teleop-send)
add_subdirectory(wbc-tune)
