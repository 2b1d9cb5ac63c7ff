/* Linker script for QEMU's mps2-an386 (Cortex-M4) as a joint-controller board.
 *
 * Memory map (Arm AN386 / QEMU hw/arm/mps2.c):
 *   0x00000000  ZBT SSRAM1, 4 MiB. The M4 fetches its vector table from here
 *               at reset (VTOR resets to 0), so it plays the part of flash.
 *   0x20000000  ZBT SSRAM2/3, 4 MiB. Plays the part of the MCU's SRAM.
 * QEMU loads every ELF segment at its load address, so .data is placed in
 * "flash" and copied to RAM by the reset handler, exactly as on a real MCU.
 * A real joint MCU has far less of both; the budgets of the joint firmware
 * (128 KiB flash, 32 KiB RAM) are checked on the section sizes of its image,
 * not here, so that test images may be larger.
 */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(wbc_reset_handler)

/* The main stack: fixed size, so RAM use = .data + .bss + .stack. */
STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x2000;

SECTIONS
{
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  /* Unwind tables: present even with -fno-exceptions for libgcc's helpers. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* newlib's _sbrk (nosys) grows from `end`; firmware never calls malloc,
   * and the self-test framework avoids printf's float path that would. */
  end = .;

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM
}
