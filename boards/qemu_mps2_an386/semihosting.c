/* Arm semihosting: a BKPT 0xAB with the operation in r0 and its argument in
 * r1 traps to the debugger, which performs the operation on the host.
 * Only two operations are needed: print a string and exit with a code. */
#include "wbc/board/board.h"

enum {
  kSysWrite0 = 0x04,        /* print a NUL-terminated string */
  kSysExitExtended = 0x20,  /* exit with reason and subcode (semihosting v2) */
  kAdpStoppedApplicationExit = 0x20026,
};

static int semihosting_call(int operation, const void* argument) {
  register int r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void wbc_board_console_write(const char* text) {
  (void)semihosting_call(kSysWrite0, text);
}

void wbc_board_exit(int code) {
  /* Plain SYS_EXIT on 32-bit Arm cannot carry a code; SYS_EXIT_EXTENDED takes
   * a block {reason, subcode} and QEMU exits with the subcode. */
  const uint32_t block[2] = {kAdpStoppedApplicationExit, (uint32_t)code};
  (void)semihosting_call(kSysExitExtended, block);
  for (;;) {
    /* Unreachable under QEMU; without a debugger, stop here. */
  }
}
