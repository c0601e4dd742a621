/*
 * The Cortex-M4F example's recorded run (examples/cortex-m4f/firmware-loop: the format is
 * documented there), read in C99 without the C library: the header, then one tick at a time.
 * Little endian, decoded byte by byte, so the host's and the target's byte order do not matter.
 */
#ifndef TAC_RECORDING_H
#define TAC_RECORDING_H

#include <stddef.h>
#include <stdint.h>

/* What the whole run shares. */
typedef struct {
    uint16_t protocol; /* a TAC_PROTOCOL_* code: 0 TSS1, 1 EM3000, 2 KM Binary */
    uint32_t ticks;
    double dt, latency, heading;  /* s, s, rad */
    double lever_arm_b[3];        /* m */
    double angles_b[3];           /* rad */
    double beta[3];               /* crane angles, rad */
    double target_n[3];           /* TCP target p_d^n, m */
    double alpha0[3];             /* joint angles at the start, rad */
} RecordingHeader;

/* One control tick. */
typedef struct {
    const uint8_t *mru; /* MRU bytes received in this tick */
    uint8_t mru_len;
    uint32_t sequence;  /* encoder sequence */
    double alpha[3];    /* joint angles read, rad */
    float host_f32[3];  /* the Rust controller's commands on the host, f32 and f64, rad */
    double host_f64[3];
} RecordingTick;

#define RECORDING_HEADER_LEN (12u + 18u * 8u)
#define RECORDING_TICK_TAIL (4u + 24u + 12u + 24u)

static inline uint64_t recording_u64(const uint8_t *b, unsigned n) {
    uint64_t v = 0;
    unsigned i;
    for (i = 0; i < n; i++) {
        v |= (uint64_t)b[i] << (8u * i);
    }
    return v;
}

static inline double recording_f64(const uint8_t *b) {
    union { uint64_t u; double d; } v;
    v.u = recording_u64(b, 8);
    return v.d;
}

static inline float recording_f32(const uint8_t *b) {
    union { uint32_t u; float f; } v;
    v.u = (uint32_t)recording_u64(b, 4);
    return v.f;
}

/* Reads the header; 0 if `len` bytes are not a recording (version 1). */
static inline int recording_header(const uint8_t *b, size_t len, RecordingHeader *h) {
    double f[18];
    unsigned i;
    if (len < RECORDING_HEADER_LEN || b[0] != 'T' || b[1] != 'A' || b[2] != 'C' || b[3] != 'R' ||
        recording_u64(b + 4, 2) != 1) {
        return 0;
    }
    h->protocol = (uint16_t)recording_u64(b + 6, 2);
    h->ticks = (uint32_t)recording_u64(b + 8, 4);
    for (i = 0; i < 18; i++) {
        f[i] = recording_f64(b + 12 + 8 * i);
    }
    h->dt = f[0];
    h->latency = f[1];
    h->heading = f[2];
    for (i = 0; i < 3; i++) {
        h->lever_arm_b[i] = f[3 + i];
        h->angles_b[i] = f[6 + i];
        h->beta[i] = f[9 + i];
        h->target_n[i] = f[12 + i];
        h->alpha0[i] = f[15 + i];
    }
    return 1;
}

/* Reads the tick at `*at` and moves `*at` past it; 0 at the end (or a truncated tick). */
static inline int recording_tick(const uint8_t *b, size_t len, size_t *at, RecordingTick *t) {
    size_t p = *at, n;
    const uint8_t *tail;
    unsigned i;
    if (p >= len) {
        return 0;
    }
    n = b[p];
    if (len - p - 1 < n + RECORDING_TICK_TAIL) {
        return 0;
    }
    t->mru = b + p + 1;
    t->mru_len = (uint8_t)n;
    tail = b + p + 1 + n;
    t->sequence = (uint32_t)recording_u64(tail, 4);
    for (i = 0; i < 3; i++) {
        t->alpha[i] = recording_f64(tail + 4 + 8 * i);
        t->host_f32[i] = recording_f32(tail + 28 + 4 * i);
        t->host_f64[i] = recording_f64(tail + 40 + 8 * i);
    }
    *at = p + 1 + n + RECORDING_TICK_TAIL;
    return 1;
}

#endif /* TAC_RECORDING_H */
