/*
 * The Cortex-M4F example's work per control tick, in C against tac.h: the MRU's bytes through
 * the motion input (decoder, mounting, predictor), then the controller's step toward a fixed
 * TCP target, in double and in single precision. It does what the Rust firmware's
 * tac_firmware_loop::Loop does, call for call, so that its commands equal the Rust ones bit
 * for bit (examples/c/replay.c on the host, examples/c/firmware under QEMU).
 */
#ifndef TAC_LOOP_H
#define TAC_LOOP_H

#include "recording.h"
#include "tac.h"

typedef struct {
    TacController controller;
    TacMotionInput input;
    TacInputs inputs; /* the fields that do not change from tick to tick are set once */
    double dt;
    uint32_t k;
} TacLoop;

typedef struct {
    TacControllerF32 controller;
    TacMotionInputF32 input;
    TacInputsF32 inputs;
    double dt;
    uint32_t k;
} TacLoopF32;

static inline TacMounting tac_loop_mounting(const RecordingHeader *h) {
    TacMounting m;
    unsigned i;
    tac_mounting_default(&m);
    for (i = 0; i < 3; i++) {
        m.lever_arm_b[i] = h->lever_arm_b[i];
        m.angles_b[i] = h->angles_b[i];
    }
    m.heading_fallback = h->heading;
    return m;
}

/* Sets up the double-precision loop: Table 4's controller at the recording's dt, its MRU's
 * protocol, mounting and latency, the predictor on. The first failing call's status. */
static inline TacStatus tac_loop_init(TacLoop *l, const RecordingHeader *h, TacError *error) {
    TacControllerConfig config;
    TacPredictorConfig predictor;
    TacMounting mounting = tac_loop_mounting(h);
    TacStatus s;
    unsigned i;
    tac_controller_config_table4(h->dt, &config);
    s = tac_controller_init(&l->controller, &config, h->alpha0, error);
    if (s != TAC_STATUS_OK) {
        return s;
    }
    tac_predictor_config_default(h->latency, &predictor);
    s = tac_motion_input_init(&l->input, h->protocol, TAC_ROLL_TAIT_BRYAN, &mounting, &predictor, 1,
                              error);
    if (s != TAC_STATUS_OK) {
        return s;
    }
    l->inputs = (TacInputs){0};
    for (i = 0; i < 3; i++) {
        l->inputs.beta[i] = h->beta[i];
        l->inputs.target_n[i] = h->target_n[i];
    }
    l->inputs.command = TAC_COMMAND_TRACK;
    l->dt = h->dt;
    l->k = 0;
    return TAC_STATUS_OK;
}

/* One tick on a recorded tick's data: the motor commands u (rad). */
static inline TacStatus tac_loop_tick(TacLoop *l, const RecordingTick *r, double u[3]) {
    const double t = l->dt * (double)l->k; /* the clock in double, as tac-io's */
    TacMotion m;
    TacOutputs out;
    TacStatus s;
    unsigned i;
    tac_motion_input_receive(&l->input, t, r->mru, r->mru_len);
    tac_motion_input_tick(&l->input, t, &m);
    for (i = 0; i < 6; i++) {
        l->inputs.eta[i] = m.eta[i];
        l->inputs.nu[i] = m.nu[i];
    }
    l->inputs.mru_sequence = m.sequence;
    for (i = 0; i < 3; i++) {
        l->inputs.alpha[i] = r->alpha[i];
    }
    l->inputs.encoder_sequence = r->sequence;
    s = tac_controller_step(&l->controller, &l->inputs, &out);
    for (i = 0; i < 3; i++) {
        u[i] = out.u_alpha[i];
    }
    l->k++;
    return s;
}

/* tac_loop_init in single precision: the settings' defaults computed in float, as the Rust
 * firmware's; the recording's doubles rounded to float once. */
static inline TacStatus tac_loop_init_f32(TacLoopF32 *l, const RecordingHeader *h,
                                          TacError *error) {
    TacControllerConfigF32 config;
    TacPredictorConfigF32 predictor;
    TacMounting mounting = tac_loop_mounting(h);
    float alpha0[3];
    TacStatus s;
    unsigned i;
    for (i = 0; i < 3; i++) {
        alpha0[i] = (float)h->alpha0[i];
    }
    tac_controller_config_table4_f32((float)h->dt, &config);
    s = tac_controller_init_f32(&l->controller, &config, alpha0, error);
    if (s != TAC_STATUS_OK) {
        return s;
    }
    tac_predictor_config_default_f32((float)h->latency, &predictor);
    s = tac_motion_input_init_f32(&l->input, h->protocol, TAC_ROLL_TAIT_BRYAN, &mounting,
                                  &predictor, 1, error);
    if (s != TAC_STATUS_OK) {
        return s;
    }
    l->inputs = (TacInputsF32){0};
    for (i = 0; i < 3; i++) {
        l->inputs.beta[i] = (float)h->beta[i];
        l->inputs.target_n[i] = (float)h->target_n[i];
    }
    l->inputs.command = TAC_COMMAND_TRACK;
    l->dt = h->dt;
    l->k = 0;
    return TAC_STATUS_OK;
}

/* tac_loop_tick in single precision. */
static inline TacStatus tac_loop_tick_f32(TacLoopF32 *l, const RecordingTick *r, float u[3]) {
    const double t = l->dt * (double)l->k;
    TacMotionF32 m;
    TacOutputsF32 out;
    TacStatus s;
    unsigned i;
    tac_motion_input_receive_f32(&l->input, t, r->mru, r->mru_len);
    tac_motion_input_tick_f32(&l->input, t, &m);
    for (i = 0; i < 6; i++) {
        l->inputs.eta[i] = m.eta[i];
        l->inputs.nu[i] = m.nu[i];
    }
    l->inputs.mru_sequence = m.sequence;
    for (i = 0; i < 3; i++) {
        l->inputs.alpha[i] = (float)r->alpha[i];
    }
    l->inputs.encoder_sequence = r->sequence;
    s = tac_controller_step_f32(&l->controller, &l->inputs, &out);
    for (i = 0; i < 3; i++) {
        u[i] = out.u_alpha[i];
    }
    l->k++;
    return s;
}

#endif /* TAC_LOOP_H */
