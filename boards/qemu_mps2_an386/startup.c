/* Start-up code of the QEMU joint-controller stand-in: vector table, reset
 * handler, fault handlers. No vendor CMSIS; the few registers used are named
 * here with their addresses from the Armv7-M Architecture Reference Manual. */
#include <stdint.h>

#include "wbc/board/board.h"

/* System Control Block registers (ARMv7-M ARM, B3.2.2). */
#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u) /* Coprocessor Access Control */
#define SCB_CFSR (*(volatile uint32_t*)0xE000ED28u)  /* Configurable Fault Status */
#define SCB_HFSR (*(volatile uint32_t*)0xE000ED2Cu)  /* HardFault Status */

extern uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_top;
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void wbc_reset_handler(void);

/* Writes an unsigned value in hex without any library (a fault may have
 * corrupted whatever a library would rely on). */
static void write_hex(const char* label, uint32_t value) {
  char text[32];
  int i = 0;
  while (label[i] != '\0' && i < 20) {
    text[i] = label[i];
    ++i;
  }
  text[i++] = '0';
  text[i++] = 'x';
  for (int shift = 28; shift >= 0; shift -= 4) {
    const uint32_t nibble = (value >> shift) & 0xFu;
    text[i++] = (char)(nibble < 10u ? '0' + nibble : 'a' + nibble - 10u);
  }
  text[i] = '\0';
  wbc_board_console_write(text);
}

/* Every exception other than reset ends the run with a report and exit code
 * 128 + exception number, so a faulting test image can never pass. */
void wbc_fault_report(const uint32_t* frame);
void wbc_fault_report(const uint32_t* frame) {
  uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  const uint32_t number = ipsr & 0x1FFu;
  static const char* const kNames[] = {"?", "Reset", "NMI", "HardFault", "MemManage", "BusFault", "UsageFault"};
  wbc_board_console_write("\n*** FAULT: ");
  wbc_board_console_write(number < 7u ? kNames[number] : "unexpected exception or IRQ");
  write_hex(" exception=", number);
  write_hex(" CFSR=", SCB_CFSR);
  write_hex(" HFSR=", SCB_HFSR);
  /* The hardware-stacked frame is r0-r3, r12, lr, pc, xPSR. */
  write_hex(" PC=", frame[6]);
  wbc_board_console_write("\n");
  wbc_board_exit(WBC_BOARD_EXIT_FAULT_BASE + (int)number);
}

/* Naked so that no prologue moves the stack pointer before we read it: bit 2
 * of EXC_RETURN in lr says which stack the hardware pushed the frame onto. */
__attribute__((naked)) void wbc_exception_entry(void);
void wbc_exception_entry(void) {
  __asm__ volatile(
      "tst lr, #4\n\t"
      "ite eq\n\t"
      "mrseq r0, msp\n\t"
      "mrsne r0, psp\n\t"
      "b wbc_fault_report\n\t");
}

void wbc_reset_handler(void) {
  /* Enable the FPU (CP10 and CP11 full access) before any floating-point
   * instruction: the image is built hard-float, and an FPU access while
   * disabled is a UsageFault (NOCP). */
  SCB_CPACR |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");

  for (uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) {
    *dst++ = *src++;
  }
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) {
    *dst++ = 0u;
  }
  for (void (**ctor)(void) = __preinit_array_start; ctor < __preinit_array_end; ++ctor) {
    (*ctor)();
  }
  for (void (**ctor)(void) = __init_array_start; ctor < __init_array_end; ++ctor) {
    (*ctor)();
  }
  wbc_board_exit(main());
}

/* Entry 0 is the initial stack pointer, not a handler; a union says so
 * without casting a data pointer to a function pointer. */
typedef union {
  void (*handler)(void);
  uint32_t* stack_top;
} VectorEntry;

/* Cortex-M4 core exceptions 1..15 and the first 32 device IRQs of the MPS2
 * FPGA (UARTs, timers, Ethernet...); none is enabled, so any that fires is a
 * bug and reported as such. */
#define X {.handler = wbc_exception_entry}
#define X4 X, X, X, X
#define X16 X4, X4, X4, X4
__attribute__((section(".isr_vector"), used)) const VectorEntry wbc_vector_table[16 + 32] = {
    {.stack_top = &__stack_top},
    {.handler = wbc_reset_handler},
    X, X, X, X, X, X, X, X, X, X, X, X, X, X, /* 2..15: NMI .. SysTick */
    X16, X16,                                 /* 16..47: IRQ0..IRQ31 */
};
#undef X16
#undef X4
#undef X
