/*
 * Reset and exceptions of a bare Cortex-M4F, without a C library: the vector table, the copy
 * of .data and the zeroing of .bss, the FPU enabled (the library's single-precision code uses
 * it: -mfloat-abi=hard), then main. A fault ends the QEMU run with a failure (semihosting).
 */
#include <stdint.h>

#include "semihosting.h"

extern uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end, _stack_top;
int main(void);
void Reset_Handler(void);
void SysTick_Handler(void);

static void Fault_Handler(void) {
    semihosting_write("firmware: fault exception\n");
    semihosting_exit(0);
}

void Reset_Handler(void) {
    uint32_t *src = &_data_load, *dst = &_data_start;
    while (dst < &_data_end) {
        *dst++ = *src++;
    }
    for (dst = &_bss_start; dst < &_bss_end;) {
        *dst++ = 0;
    }
    /* CPACR: full access to CP10 and CP11 (the FPU). */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    semihosting_exit(main() == 0);
}

/* The Armv7-M vector table: the initial stack pointer, then the 15 system exceptions. */
struct VectorTable {
    uint32_t *stack;
    void (*exceptions[15])(void);
};

__attribute__((section(".vectors"), used)) const struct VectorTable vector_table = {
    &_stack_top,
    {
        Reset_Handler, /* 1 reset */
        Fault_Handler, /* 2 NMI */
        Fault_Handler, /* 3 HardFault */
        Fault_Handler, /* 4 MemManage */
        Fault_Handler, /* 5 BusFault */
        Fault_Handler, /* 6 UsageFault */
        0, 0, 0, 0,    /* 7-10 reserved */
        Fault_Handler, /* 11 SVCall */
        Fault_Handler, /* 12 DebugMonitor */
        0,             /* 13 reserved */
        Fault_Handler, /* 14 PendSV */
        SysTick_Handler, /* 15 SysTick */
    },
};
