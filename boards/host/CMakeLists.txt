# The host as a "board": stdio console, process exit. Lets code written
# against the board interface (self-test framework, firmware apps) run on Linux.
add_library(wbc_board_host STATIC board_host.c)
add_library(wbc::board_host ALIAS wbc_board_host)
target_link_libraries(wbc_board_host PUBLIC wbc::board_interface PRIVATE wbc::warnings)
