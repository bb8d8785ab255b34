/* SPDX-License-Identifier: MIT
 * Memory of QEMU's mps2-an386 and mps2-an500 (both: 4 MiB SSRAM1 at 0, 4 MiB SSRAM2/3 at
 * 0x20000000). SSRAM1 stands for the flash: code, constants and the .data image live there;
 * RAM holds .data, .bss and the stack, so the ELF's RAM sections are the program's RAM figure. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(sams_reset)
/* Stack size: the measured worst case is a few KiB (target/README.md); 64 KiB leaves room for a
 * regression to be measured rather than to corrupt .bss. */
STACK_SIZE = 0x10000;

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  . = ALIGN(4);
  __data_load = .;
  .data : AT(__data_load) {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM
  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM
  .stack (NOLOAD) : {
    . = ALIGN(8);
    __stack_limit = .;
    . = . + STACK_SIZE;
    __stack_top = .;
  } > RAM
}
