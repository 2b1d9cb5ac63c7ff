# Per-board support (start-up code, linker scripts, consoles) and per-robot
# generated models.
add_library(wbc_board_interface INTERFACE)
add_library(wbc::board_interface ALIAS wbc_board_interface)
target_include_directories(wbc_board_interface INTERFACE common/include)

if(WBC_BAREMETAL)
  add_subdirectory(qemu_mps2_an386)
else()
  add_subdirectory(host)
endif()
add_subdirectory(default_robot)  # the default robot's generated model, every target
