// Start-up for the Cortex-M4F of QEMU's mps2-an386 board: vector table, .data copy, .bss zero,
// FPU enable, static constructors, main, semihosting exit. Faults end the run with exit code 90+.
#include <stdint.h>

#include "hal_cortex_m/semihosting.h"

extern "C" {
extern uint32_t __data_load__[], __data_start__[], __data_end__[], __bss_start__[], __bss_end__[];
extern uint32_t __stack_top__[];
typedef void (*InitFunction)();
extern InitFunction __init_array_start[], __init_array_end[];
int main();
void reset_handler();
void hard_fault_handler() { afo::semihosting::exit(91); }
void mem_manage_handler() { afo::semihosting::exit(92); }
void bus_fault_handler() { afo::semihosting::exit(93); }
void usage_fault_handler() { afo::semihosting::exit(94); }
void default_handler() { afo::semihosting::exit(95); }
}

namespace {
typedef void (*Vector)();
}

// Initial stack pointer, then the system exceptions; no peripheral interrupts are used (the
// replay calls the ISR body from the main loop, one recorded frame at a time).
extern "C" __attribute__((section(".vectors"), used)) const Vector vector_table[16] = {
    reinterpret_cast<Vector>(__stack_top__), reset_handler, default_handler, hard_fault_handler,
    mem_manage_handler, bus_fault_handler, usage_fault_handler, 0, 0, 0, 0, default_handler,
    default_handler, 0, default_handler, default_handler};

extern "C" void reset_handler() {
  // CP10 and CP11 full access (the FPU) before any floating-point instruction.
  volatile uint32_t* const cpacr = reinterpret_cast<volatile uint32_t*>(0xE000ED88u);
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n isb" ::: "memory");
  for (uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0u;
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  afo::semihosting::exit(main());
}
