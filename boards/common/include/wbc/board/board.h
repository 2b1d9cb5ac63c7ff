/* The few services every board provides to test images and applications,
 * callable from C and C++. Each board directory implements them: the QEMU
 * stand-in through semihosting, the host through stdio. */
#ifndef WBC_BOARD_BOARD_H_
#define WBC_BOARD_BOARD_H_

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes a NUL-terminated string to the host console. */
void wbc_board_console_write(const char* text);

/* Ends the program; QEMU exits with `code` as its own exit status. */
__attribute__((noreturn)) void wbc_board_exit(int code);

/* Exit codes the board itself produces (the application uses 0 and small
 * positive codes): 128 + exception number for a fault, as a shell would
 * report a signal. */
enum { WBC_BOARD_EXIT_FAULT_BASE = 128 };

#ifdef __cplusplus
}
#endif

#endif /* WBC_BOARD_BOARD_H_ */
