# wbc-teleop-send: streams a motion file as authenticated UDP datagrams at
# its recorded rate (the live input of the teleoperation channel).
add_executable(wbc-teleop-send main.cpp)
target_link_libraries(wbc-teleop-send PRIVATE wbc::teleop_files wbc::udp wbc::warnings)
