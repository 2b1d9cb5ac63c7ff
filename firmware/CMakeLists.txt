# The two applications: firmware/central (aarch64 Linux real-time loop) and
# firmware/joint (Cortex-M4 joint loop), thin loops wiring control/ to hal/,
# and the joint protocol both speak (firmware/protocol).
add_subdirectory(protocol)
add_subdirectory(joint)
if(NOT WBC_BAREMETAL)
  add_subdirectory(central)
endif()
