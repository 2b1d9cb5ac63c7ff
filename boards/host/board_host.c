#include <stdio.h>
#include <stdlib.h>

#include "wbc/board/board.h"

void wbc_board_console_write(const char* text) {
  fputs(text, stdout);
}

void wbc_board_exit(int code) {
  fflush(stdout);
  exit(code);
}
