//! Every exported function called with garbage: NULL pointers, handles never set up (zeroed,
//! random words, the other precision's), NaN, infinities and out-of-range settings, codes
//! outside their sets, random bytes. Each call returns its documented status, names the field
//! where it takes a `TacError`, and writes nothing on a refusal; no call panics (a panic in an
//! `extern "C"` function aborts this test binary, so a pass is the proof).

mod calls;
mod inputs;
mod settings;

use proptest::prelude::*;
use std::ffi::CStr;
use std::mem::MaybeUninit;
use std::ptr::{null, null_mut};
use tac_ffi::*;

const HEADER: &str = include_str!("../../include/tac.h");

fn no_error() -> TacError {
    TacError {
        status: TacStatus::Ok,
        field: [0; TAC_FIELD_LEN],
        value: 0.0,
        min: 0.0,
        max: 0.0,
        arm: 0,
    }
}

fn field(e: &TacError) -> String {
    let bytes: Vec<u8> = e.field.iter().map(|&c| c as u8).collect();
    CStr::from_bytes_until_nul(&bytes)
        .expect("field is NUL-terminated")
        .to_str()
        .expect("ASCII")
        .to_owned()
}

fn config() -> TacControllerConfig {
    let mut c = MaybeUninit::uninit();
    // SAFETY: a writable config.
    let s = unsafe { tac_controller_config_table4(1e-3, c.as_mut_ptr()) };
    assert_eq!(s, TacStatus::Ok);
    // SAFETY: written by the call.
    unsafe { c.assume_init() }
}

fn config_f32() -> TacControllerConfigF32 {
    let mut c = MaybeUninit::uninit();
    // SAFETY: a writable config.
    let s = unsafe { tac_controller_config_table4_f32(1e-3, c.as_mut_ptr()) };
    assert_eq!(s, TacStatus::Ok);
    // SAFETY: written by the call.
    unsafe { c.assume_init() }
}

fn zeroed() -> Box<TacController> {
    Box::new(TacController {
        opaque: [0; TAC_CONTROLLER_WORDS],
    })
}

fn zeroed_f32() -> Box<TacControllerF32> {
    Box::new(TacControllerF32 {
        opaque: [0; TAC_CONTROLLER_F32_WORDS],
    })
}

const ALPHA0: [f64; 3] = [0.3, 0.3, 0.3];

fn controller(cfg: &TacControllerConfig) -> Box<TacController> {
    let mut c = zeroed();
    let mut e = no_error();
    // SAFETY: valid pointers.
    let s = unsafe { tac_controller_init(&mut *c, cfg, ALPHA0.as_ptr(), &mut e) };
    assert_eq!(s, TacStatus::Ok, "{}", field(&e));
    c
}

fn inputs() -> TacInputs {
    TacInputs {
        eta: [0.0; 6],
        nu: [0.0; 6],
        mru_sequence: 0,
        beta: [0.0, -0.4, -1.2],
        beta_dot: [0.0; 3],
        alpha: ALPHA0,
        encoder_sequence: 0,
        command: TAC_COMMAND_HOLD_HERE,
        target_n: [0.0; 3],
        target_velocity_n: [0.0; 3],
        load_present: 0,
        load_angles: [0.0; 2],
        load_length: 20.0,
    }
}

/// Outputs filled with a sentinel, to see that a refused step writes nothing.
fn sentinel() -> TacOutputs {
    let x = -12345.0;
    TacOutputs {
        u_alpha: [x; 3],
        alpha_ref: [x; 3],
        alpha_dot_ref: [x; 3],
        p_ref_t: [x; 3],
        beta_dot_cmd: [x; 3],
        mode: 99,
        crane_active: 99,
        crane_limited: 99,
        faults: 0xffff,
        workspace_distance: x,
        saturated_by: x,
        command_clipped: [x; 3],
        pid_p: [x; 3],
        pid_i: [x; 3],
        pid_d: [x; 3],
        pid_ff: [x; 3],
        sway_offset_n: [x; 3],
    }
}

fn all_finite(o: &TacOutputs) -> bool {
    let arrays = [
        o.u_alpha,
        o.alpha_ref,
        o.alpha_dot_ref,
        o.p_ref_t,
        o.beta_dot_cmd,
        o.command_clipped,
        o.pid_p,
        o.pid_i,
        o.pid_d,
        o.pid_ff,
        o.sway_offset_n,
    ];
    arrays.iter().flatten().all(|x| x.is_finite())
        && o.workspace_distance.is_finite()
        && o.saturated_by.is_finite()
}

/// A call with its error out-parameter, and the field its refusal must name.
type Call<'a> = (&'a str, &'a dyn Fn(&mut TacError) -> TacStatus);

/// Any f64, NaN and the infinities often.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => any::<u64>().prop_map(f64::from_bits),
    ]
}
