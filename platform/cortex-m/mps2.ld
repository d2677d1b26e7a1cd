/* QEMU's MPS2 boards AN385 (Cortex-M3) and AN386 (Cortex-M4): both map 4 MiB of
   ZBT SSRAM1 at 0 (code) and 4 MiB of SSRAM2/3 at 0x20000000 (data), so one
   script serves both. The regions are the boards'; the footprint a real ECU
   allows is reported apart (scripts/lib/footprint.py, docs/performance.md).

   RAM holds, from its bottom: the stack (grows down towards the bottom of RAM,
   so an overflow runs off the RAM instead of into the data), .data, .bss. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* The main stack; startup.cpp paints it at reset, stack_paint.hpp measures it. */
__stack_size = DEFINED(__stack_size) ? __stack_size : 4K;

ENTRY(reset_handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : { *(.text*) *(.rodata*) . = ALIGN(4); } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .stack (NOLOAD) : ALIGN(8) {
    _sstack = .;
    . = . + __stack_size;
    . = ALIGN(8);
    _estack = .;
  } > RAM
  _sidata = LOADADDR(.data);
  .data : { _sdata = .; *(.data*) . = ALIGN(4); _edata = .; } > RAM AT > FLASH
  .bss (NOLOAD) : { _sbss = .; *(.bss*) *(COMMON) . = ALIGN(4); _ebss = .; } > RAM
}
