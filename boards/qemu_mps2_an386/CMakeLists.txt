# QEMU's mps2-an386 (Arm MPS2 FPGA board, AN386 = Cortex-M4 image): the
# stand-in for a joint-controller board in CI.
add_library(wbc_board_qemu_mps2_an386 STATIC startup.c semihosting.c)
add_library(wbc::board_qemu_mps2_an386 ALIAS wbc_board_qemu_mps2_an386)
target_link_libraries(wbc_board_qemu_mps2_an386 PUBLIC wbc::board_interface PRIVATE wbc::warnings)
set(WBC_M4_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld")
# Nothing references the vector table by name; --undefined keeps the linker
# from dropping it (it is also KEEP in the script).
target_link_options(wbc_board_qemu_mps2_an386 INTERFACE
  "-T${WBC_M4_LINKER_SCRIPT}" "-Wl,--undefined=wbc_vector_table")
set_target_properties(wbc_board_qemu_mps2_an386 PROPERTIES INTERFACE_LINK_DEPENDS "${WBC_M4_LINKER_SCRIPT}")
