/*
 * Arm semihosting (QEMU's -semihosting-config enable=on): text to QEMU's stdout and the run's
 * end with a status, as the Rust firmware's cortex-m-semihosting does.
 */
#ifndef TAC_SEMIHOSTING_H
#define TAC_SEMIHOSTING_H

#include <stdint.h>

static inline uint32_t semihosting_call(uint32_t op, uint32_t arg) {
    register uint32_t r0 __asm__("r0") = op;
    register uint32_t r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

/* SYS_WRITE0: a NUL-terminated string. */
static inline void semihosting_write(const char *s) {
    semihosting_call(0x04u, (uint32_t)(uintptr_t)s);
}

/* An unsigned number in decimal. */
static inline void semihosting_write_u32(uint32_t v) {
    char b[11];
    int i = 10;
    b[10] = 0;
    do {
        b[--i] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u && i > 0);
    semihosting_write(b + i);
}

/* SYS_EXIT: ADP_Stopped_ApplicationExit (QEMU exits 0) or ADP_Stopped_RunTimeErrorUnknown
 * (QEMU exits 1). */
static inline void semihosting_exit(int ok) {
    semihosting_call(0x18u, ok ? 0x20026u : 0x20023u);
    for (;;) {
        __asm__ volatile("wfi");
    }
}

#endif /* TAC_SEMIHOSTING_H */
