/*
 * The C library on a Cortex-M4F (QEMU's mps2-an386), as the Rust firmware in
 * examples/cortex-m4f/firmware: a 1 kHz SysTick paces the loop; each tick feeds the recorded
 * MRU bytes to the motion input and steps the single-precision controller, then the
 * double-precision one (software floating point on this core), through tac.h (tac_loop.h),
 * and compares both with the Rust controller's commands on the host for the same input. Prints
 * over semihosting how many ticks equal the Rust commands bit for bit and the SysTick counts
 * per tick (under -icount shift=0 one count is 40 instructions), and exits 0 if every command
 * is equal. Run: scripts/c-library.sh.
 *
 * Built with arm-none-eabi-gcc, no C library (-nostdlib: memcpy and the like come from the
 * Rust library's compiler-builtins), against libtac_ffi.a built with the `firmware` profile:
 * the library's panic handler calls a symbol no one defines, so this links only if no panic
 * path is left in any exported function (every one of them is kept, below).
 */
#include <stdint.h>

#include "semihosting.h"
#include "tac_loop.h"

/* The recording, built in (TAC_RECORDING: its path, a string). */
__asm__(".section .rodata.recording,\"a\",%progbits\n"
        ".balign 8\n"
        ".global recording\n"
        "recording:\n"
        ".incbin \"" TAC_RECORDING "\"\n"
        ".global recording_end\n"
        "recording_end:\n"
        ".previous\n");
extern const uint8_t recording[], recording_end[];

/* Every function of tac.h, kept in the image (scripts/c-library.sh checks the list is whole):
 * the link proves none of them has a panic path. */
typedef void (*AnyFunction)(void);
static const AnyFunction every_export[] = {
    (AnyFunction)tac_abi_version,
    (AnyFunction)tac_status_name,
    (AnyFunction)tac_controller_config_table4,
    (AnyFunction)tac_controller_config_table4_f32,
    (AnyFunction)tac_controller_init,
    (AnyFunction)tac_controller_init_f32,
    (AnyFunction)tac_controller_step,
    (AnyFunction)tac_controller_step_f32,
    (AnyFunction)tac_geometry_table4,
    (AnyFunction)tac_geometry_table4_f32,
    (AnyFunction)tac_ipk,
    (AnyFunction)tac_ipk_f32,
    (AnyFunction)tac_fpk,
    (AnyFunction)tac_fpk_f32,
    (AnyFunction)tac_jacobian,
    (AnyFunction)tac_jacobian_f32,
    (AnyFunction)tac_inverse_jacobian,
    (AnyFunction)tac_inverse_jacobian_f32,
    (AnyFunction)tac_mounting_default,
    (AnyFunction)tac_predictor_config_default,
    (AnyFunction)tac_predictor_config_default_f32,
    (AnyFunction)tac_motion_input_init,
    (AnyFunction)tac_motion_input_init_f32,
    (AnyFunction)tac_motion_input_receive,
    (AnyFunction)tac_motion_input_receive_f32,
    (AnyFunction)tac_motion_input_tick,
    (AnyFunction)tac_motion_input_tick_f32,
    (AnyFunction)tac_motion_input_counters,
    (AnyFunction)tac_motion_input_counters_f32,
};
const AnyFunction *volatile kept_exports;

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
/* SysTick reload for 1 kHz at the MPS2's 25 MHz system clock. */
#define RELOAD (25000u - 1u)

static volatile uint32_t ticked;

void SysTick_Handler(void) {
    ticked = 1;
}

/* SysTick counts from c0 down to now (at most one wrap). */
static uint32_t counts_since(uint32_t c0) {
    uint32_t c1 = SYST_CVR;
    return c0 >= c1 ? c0 - c1 : c0 + RELOAD + 1u - c1;
}

static int same_f32(const float a[3], const float b[3]) {
    unsigned i;
    for (i = 0; i < 3; i++) {
        union { float f; uint32_t u; } x, y;
        x.f = a[i];
        y.f = b[i];
        if (x.u != y.u) {
            return 0;
        }
    }
    return 1;
}

static int same_f64(const double a[3], const double b[3]) {
    unsigned i;
    for (i = 0; i < 3; i++) {
        union { double d; uint64_t u; } x, y;
        x.d = a[i];
        y.d = b[i];
        if (x.u != y.u) {
            return 0;
        }
    }
    return 1;
}

static void report(const char *what, uint32_t same, uint32_t n, uint64_t sum, uint32_t max) {
    uint32_t m = n > 1u ? n - 1u : 1u;
    semihosting_write(what);
    semihosting_write(": ");
    semihosting_write_u32(same);
    semihosting_write(" of ");
    semihosting_write_u32(n);
    semihosting_write(" ticks equal to the Rust controller's bit for bit; SysTick counts per tick mean ");
    semihosting_write_u32((uint32_t)(sum / m));
    semihosting_write(" max ");
    semihosting_write_u32(max);
    semihosting_write(" (x40 instructions)\n");
}

static TacLoop l64;
static TacLoopF32 l32;

int main(void) {
    const size_t len = (size_t)(recording_end - recording);
    RecordingHeader h;
    RecordingTick r;
    TacError error;
    size_t at = RECORDING_HEADER_LEN;
    uint32_t n = 0, same32 = 0, same64 = 0, max32 = 0, max64 = 0;
    uint64_t sum32 = 0, sum64 = 0;

    kept_exports = every_export;
    if (tac_abi_version() != TAC_ABI_VERSION || !recording_header(recording, len, &h)) {
        semihosting_write("C firmware: library ABI or recording not readable\n");
        return 1;
    }
    if (tac_loop_init_f32(&l32, &h, &error) != TAC_STATUS_OK ||
        tac_loop_init(&l64, &h, &error) != TAC_STATUS_OK) {
        semihosting_write("C firmware: set-up refused: ");
        semihosting_write(tac_status_name(error.status));
        semihosting_write(" ");
        semihosting_write(error.field);
        semihosting_write("\n");
        return 1;
    }
    SYST_RVR = RELOAD;
    SYST_CVR = 0;
    SYST_CSR = 7u; /* processor clock, interrupt, enabled */

    while (recording_tick(recording, len, &at, &r)) {
        float u32[3];
        double u64[3];
        uint32_t c0, d32, d64;
        while (!ticked) {
            __asm__ volatile("wfi");
        }
        ticked = 0;
        c0 = SYST_CVR;
        tac_loop_tick_f32(&l32, &r, u32);
        d32 = counts_since(c0);
        c0 = SYST_CVR;
        tac_loop_tick(&l64, &r, u64);
        d64 = counts_since(c0);
        same32 += (uint32_t)same_f32(u32, r.host_f32);
        same64 += (uint32_t)same_f64(u64, r.host_f64);
        /* The first tick sets the filters up; the rest are the steady work. */
        if (n > 0) {
            sum32 += d32;
            max32 = d32 > max32 ? d32 : max32;
            sum64 += d64;
            max64 = d64 > max64 ? d64 : max64;
        }
        n++;
    }
    semihosting_write("C firmware (arm-none-eabi-gcc, libtac_ffi.a): ticks ");
    semihosting_write_u32(n);
    semihosting_write(" of ");
    semihosting_write_u32(h.ticks);
    semihosting_write("\n");
    report("f32", same32, n, sum32, max32);
    report("f64", same64, n, sum64, max64);
    if (n == h.ticks && same32 == n && same64 == n) {
        semihosting_write("C firmware run: outputs match the host bit for bit\n");
        return 0;
    }
    semihosting_write("C firmware run: MISMATCH\n");
    return 1;
}
