# wbc-teleop-motion: writes a synthetic human motion file (control/teleop
# SyntheticMotion: wave, squat, arms_up, steps, reach_forward).
add_executable(wbc-teleop-motion main.cpp)
target_link_libraries(wbc-teleop-motion PRIVATE wbc::teleop_files wbc::warnings)
