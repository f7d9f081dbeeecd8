/*
 * Linker command file for hal/c2000 on the LAUNCHXL-F28379D (TMS320F28379D, CPU1), boot from
 * flash, TI EABI. Written for this project from the F2837xD memory map (same regions as
 * C2000Ware's 2837xD_FLASH_lnk_cpu1.cmd); not tried with a linker or a board.
 *
 *   codestart at 0x080000 : the flash entry point of the boot ROM; F2837xD_CodeStartBranch.asm
 *                           branches from there to _c_int00 (watchdog left to Device_init()).
 *   code and constants    : flash sectors, 128-bit aligned (ALIGN(8)) as the flash ECC wants.
 *   .TI.ramfunc           : loaded in flash, run from RAMLS0 (Device_init() copies it and sets the
 *                           flash wait states from there).
 *   .stack                : 0x800 words in RAMGS0, below 0x10000 (the C28x SP is 16 bits); the
 *                           size is set by --stack_size in hal/c2000/CMakeLists.txt.
 *   .bss/.data            : the drive state, the HAL and the DLOG ring (4 x 256 floats = 2 K
 *                           words) in RAMLS/RAMGS.
 */
MEMORY
{
PAGE 0 :   /* program */
   BEGIN           : origin = 0x080000, length = 0x000002
   RAMM0           : origin = 0x000123, length = 0x0002DD
   RAMLS0          : origin = 0x008000, length = 0x000800
   RAMLS1          : origin = 0x008800, length = 0x000800
   RESET           : origin = 0x3FFFC0, length = 0x000002
   FLASHA          : origin = 0x080002, length = 0x001FFE
   FLASHB          : origin = 0x082000, length = 0x002000
   FLASHC          : origin = 0x084000, length = 0x002000
   FLASHD          : origin = 0x086000, length = 0x002000
   FLASHE          : origin = 0x088000, length = 0x008000
   FLASHF          : origin = 0x090000, length = 0x008000
   FLASHG          : origin = 0x098000, length = 0x008000
   FLASHH          : origin = 0x0A0000, length = 0x008000
   FLASHI          : origin = 0x0A8000, length = 0x008000

PAGE 1 :   /* data */
   BOOT_RSVD       : origin = 0x000002, length = 0x000121     /* boot ROM stack */
   RAMM1           : origin = 0x000400, length = 0x0003F8
   RAMD0           : origin = 0x00B000, length = 0x000800
   RAMD1           : origin = 0x00B800, length = 0x000800
   RAMLS2          : origin = 0x009000, length = 0x000800
   RAMLS3          : origin = 0x009800, length = 0x000800
   RAMLS4          : origin = 0x00A000, length = 0x000800
   RAMLS5          : origin = 0x00A800, length = 0x000800
   RAMGS0          : origin = 0x00C000, length = 0x001000
   RAMGS1          : origin = 0x00D000, length = 0x001000
   RAMGS2          : origin = 0x00E000, length = 0x001000
   RAMGS3          : origin = 0x00F000, length = 0x001000
}

SECTIONS
{
   codestart       : > BEGIN,                  PAGE = 0, ALIGN(8)
   .text           : >> FLASHB | FLASHC | FLASHE | FLASHF, PAGE = 0, ALIGN(8)
   .cinit          : > FLASHA,                 PAGE = 0, ALIGN(8)
   .switch         : > FLASHA,                 PAGE = 0, ALIGN(8)
   .init_array     : > FLASHA,                 PAGE = 0, ALIGN(8)
   .const          : > FLASHG,                 PAGE = 0, ALIGN(8)
   .reset          : > RESET,                  PAGE = 0, TYPE = DSECT   /* not used */

   .stack          : > RAMGS0,                 PAGE = 1
   .bss            : >> RAMGS1 | RAMGS2 | RAMGS3, PAGE = 1
   .bss:output     : > RAMLS1,                 PAGE = 0
   .data           : >> RAMLS2 | RAMLS3 | RAMLS4, PAGE = 1
   .sysmem         : > RAMLS5,                 PAGE = 1

   .TI.ramfunc     : LOAD = FLASHD,
                     RUN = RAMLS0,
                     LOAD_START(RamfuncsLoadStart),
                     LOAD_SIZE(RamfuncsLoadSize),
                     LOAD_END(RamfuncsLoadEnd),
                     RUN_START(RamfuncsRunStart),
                     RUN_SIZE(RamfuncsRunSize),
                     RUN_END(RamfuncsRunEnd),
                     PAGE = 0, ALIGN(8)
}
