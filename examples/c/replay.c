/*
 * Replays the Cortex-M4F example's recorded run through the C library on the host, in double
 * and in single precision, and checks every command against the Rust controller's on the same
 * input (recorded beside it by tac-firmware-recorder): equal bit for bit, or exit 1.
 *
 *     cargo build -p tac-ffi --release
 *     cc -std=c99 -Wall -Wextra -Werror -O2 -Icrates/tac-ffi/include examples/c/replay.c \
 *         target/release/libtac_ffi.a -lpthread -ldl -lm -o target/tac-replay
 *     target/tac-replay target/cortex-m4f-recording.bin
 *
 * (scripts/c-library.sh does this and more.)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tac_loop.h"

static uint8_t *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    uint8_t *b = NULL;
    long n;
    if (f == NULL) {
        return NULL;
    }
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) > 0 && fseek(f, 0, SEEK_SET) == 0) {
        b = malloc((size_t)n);
        if (b != NULL && fread(b, 1, (size_t)n, f) != (size_t)n) {
            free(b);
            b = NULL;
        }
        *len = (size_t)n;
    }
    fclose(f);
    return b;
}

static void say_error(const char *what, TacStatus s, const TacError *e) {
    fprintf(stderr, "%s: %s (field '%s', value %g, bounds [%g, %g])\n", what,
            tac_status_name(s), e->field, e->value, e->min, e->max);
}

int main(int argc, char **argv) {
    static TacLoop l64;
    static TacLoopF32 l32;
    RecordingHeader h;
    RecordingTick r;
    TacError error;
    TacStatus s;
    size_t len = 0, at = RECORDING_HEADER_LEN;
    uint8_t *b;
    uint32_t n = 0, same64 = 0, same32 = 0;
    double worst64 = 0.0, worst32 = 0.0;

    if (argc != 2) {
        fprintf(stderr, "usage: %s RECORDING\n", argv[0]);
        return 2;
    }
    if (tac_abi_version() != TAC_ABI_VERSION) {
        fprintf(stderr, "library ABI %u, header ABI %u\n", tac_abi_version(), TAC_ABI_VERSION);
        return 2;
    }
    b = read_file(argv[1], &len);
    if (b == NULL || !recording_header(b, len, &h)) {
        fprintf(stderr, "%s: not a readable recording\n", argv[1]);
        return 2;
    }
    if ((s = tac_loop_init(&l64, &h, &error)) != TAC_STATUS_OK) {
        say_error("double-precision set-up", s, &error);
        return 1;
    }
    if ((s = tac_loop_init_f32(&l32, &h, &error)) != TAC_STATUS_OK) {
        say_error("single-precision set-up", s, &error);
        return 1;
    }
    while (recording_tick(b, len, &at, &r)) {
        double u64[3];
        float u32[3];
        unsigned i;
        if (tac_loop_tick(&l64, &r, u64) != TAC_STATUS_OK ||
            tac_loop_tick_f32(&l32, &r, u32) != TAC_STATUS_OK) {
            fprintf(stderr, "tick %u: the step was refused\n", n);
            return 1;
        }
        same64 += memcmp(u64, r.host_f64, sizeof u64) == 0;
        same32 += memcmp(u32, r.host_f32, sizeof u32) == 0;
        for (i = 0; i < 3; i++) {
            worst64 = fmax(worst64, fabs(u64[i] - r.host_f64[i]));
            worst32 = fmax(worst32, fabs((double)u32[i] - (double)r.host_f32[i]));
        }
        n++;
    }
    free(b);
    printf("C library on the host: %u of %u ticks\n", n, h.ticks);
    printf("f64 commands equal to the Rust controller's bit for bit: %u of %u ticks "
           "(largest difference %g rad)\n", same64, n, worst64);
    printf("f32 commands equal to the Rust controller's bit for bit: %u of %u ticks "
           "(largest difference %g rad)\n", same32, n, worst32);
    return n == h.ticks && same64 == n && same32 == n ? 0 : 1;
}
