# Control code: pure computation on fixed-size types. No HAL, no OS calls,
# no heap; every header here builds for the Cortex-M4 as well as the host.
add_subdirectory(math)
add_subdirectory(qp)
add_subdirectory(wbc)
add_subdirectory(joint)
add_subdirectory(ik)
add_subdirectory(dcm)
add_subdirectory(behaviour)
add_subdirectory(estimation)
add_subdirectory(output)
add_subdirectory(teleop)
