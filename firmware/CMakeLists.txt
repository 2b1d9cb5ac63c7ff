# The two applications: firmware/central (aarch64 Linux real-time loop) and
# firmware/joint (Cortex-M4 joint loop). Thin loops wiring control/ to hal/.
# Empty until the HAL/CAN/joint-firmware issue lands.
