//! Firmware link check: IPK, FPK and both Jacobians in f64 and f32, the crane's FK, Jacobian and
//! inverse kinematics, the vessel-to-TAC motion and the runtime workspace hull (membership and
//! projection, f64 and f32), the controller's step and tac-io (the four MRU decoders, the
//! mounting, the predictor, f64 and f32), on the host, with no std, no allocator and our own panic handler.
//! Exits 0 when the round trips are right.
#![no_std]
#![no_main]

use core::panic::PanicInfo;
use nalgebra::{Vector3, Vector6};
use tac_kinematics::crane::{Elbow, ElbowCrane};
use tac_kinematics::vessel::tac_base_motion;
use tac_control::{
    Command, Controller, ControllerConfig, CraneLoop, Inputs, LoadInput, SwayDamping,
};
use tac_io::{
    Em3000, KmBinary, MotionInput, Mounting, Nmea, NmeaSettings, PredictorConfig, Protocol,
    RollConvention, Tss1,
};
use tac_kinematics::workspace::table4;
use tac_kinematics::{Real, TacGeometry};

unsafe extern "C" {
    /// libc's exit; the only thing taken from the C runtime.
    fn exit(code: i32) -> !;
    /// Never defined: with `panic-never`, a panic path left in the binary fails the link.
    #[cfg(feature = "panic-never")]
    fn tac_firmware_link_found_a_panic_path() -> !;
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    #[cfg(feature = "panic-never")]
    unsafe {
        tac_firmware_link_found_a_panic_path()
    }
    #[cfg(not(feature = "panic-never"))]
    unsafe {
        exit(101)
    }
}

/// One full pass: FPK, IPK, J, J^-1; returns the round-trip error in rad and J J^-1 - I.
#[inline(never)]
fn pass<T: Real>(alpha: Vector3<T>) -> Option<(T, T)> {
    let g = TacGeometry::<T>::table4();
    let p = g.fpk(&alpha).ok()?;
    let back = g.ipk(&p).ok()?;
    let j = g.jacobian(&p, &back).ok()?;
    let j_inv = g.inverse_jacobian(&p, &back).ok()?;
    let identity_err = (j * j_inv - nalgebra::Matrix3::identity()).amax();
    Some(((back - alpha).amax(), identity_err))
}

/// Crane FK, Jacobian and IK round trip, and the TAC base motion; returns the IK error in m and
/// a checksum of the motion that must be finite.
#[inline(never)]
fn crane_pass<T: Real>(beta: Vector3<T>, nu: Vector6<T>) -> Option<(T, T)> {
    let crane = ElbowCrane::<T>::table4();
    let t = crane.forward(&beta).ok()?;
    let twist = crane.jacobian(&beta).ok()? * Vector3::repeat(T::one());
    let back = crane.inverse(&t.o, Elbow::Down).ok()?;
    let tip = crane.forward(&back).ok()?.o;
    let m = tac_base_motion(
        &nu,
        &nu,
        &t,
        &twist.fixed_rows::<3>(0).into_owned(),
        &twist.fixed_rows::<3>(3).into_owned(),
    );
    Some(((tip - t.o).amax(), m.v_t_n.amax() + m.w_t_n.amax() + m.o_t_n.amax()))
}

/// The committed hull: a point 30 m out projects onto the hull, the home is inside.
#[inline(never)]
fn hull_pass(far: Vector3<f64>, home: Vector3<f64>) -> bool {
    let (h, h32) = (table4::hull(), table4::hull_f32());
    let q = h.project(&far);
    let q32 = h32.project(&far.map(|x| x as f32));
    h.contains(&home)
        && h32.contains(&home.map(|x| x as f32))
        && h.plane_distance(&q.point) < 1e-9
        && q.distance > 20.0
        && h32.plane_distance(&q32.point) < 1e-4
}

/// 100 control steps with the vessel rolling, cycling through the commands, with or without
/// the crane in the loop; the outputs must be finite. Half the ticks go through `Controller::step`, half through the split API
/// (`Prepared::process` on a `State` of its own), so both link.
#[inline(never)]
fn control_pass(roll: f64, crane_in_loop: bool) -> bool {
    let mut cfg = ControllerConfig::table4(0.001, table4::hull());
    // The crane in the loop (its allocation, damped inverse and limiter) as well as the TAC
    // alone, chosen at run time so that both paths link.
    cfg.crane_loop = crane_in_loop.then(|| CraneLoop::defaults(table4::X_D));
    // The load-aware mode with the crane: its observer and offset link too.
    cfg.sway = crane_in_loop.then(SwayDamping::default);
    let home = Vector3::new(table4::X_D, 0.0, 0.0);
    let Ok(alpha) = cfg.geometry.ipk(&home) else { return false };
    let Ok(mut ctl) = Controller::new(cfg, alpha.into()) else { return false };
    let Ok(prepared) = cfg.prepare() else { return false };
    let Ok(mut state) = prepared.state_at(alpha.into()) else { return false };
    let beta = ElbowCrane::<f64>::eq60_pose();
    let mut ok = true;
    for i in 0..100u32 {
        let inp = Inputs {
            eta: [0.0, 0.0, 0.0, roll * f64::from(i) * 1e-3, 0.0, 0.0],
            nu: [0.0, 0.0, 0.0, roll, 0.0, 0.0],
            mru_sequence: i,
            beta: beta.into(),
            beta_dot: [0.0; 3],
            alpha: alpha.into(),
            encoder_sequence: i,
            // Every command kind, chosen through an opaque value so that none is folded away
            // and the link proves all their paths panic-free.
            command: match (opaque(f64::from(i)) as u32) % 4 {
                0 => Command::HoldHere,
                1 => Command::Track([-20.0, 13.0, -36.0]),
                2 => Command::Follow {
                    p_d_n: [-20.0, 13.0, -36.0],
                    v_d_n: [0.1, 0.0, 0.0],
                },
                _ => Command::Off,
            },
            load: Some(LoadInput {
                angles: [opaque(0.01), 0.0],
                length: opaque(20.0),
            }),
        };
        let out = if i % 2 == 0 { ctl.step(&inp) } else { prepared.process(&mut state, &inp) };
        ok &= out
            .u_alpha
            .iter()
            .chain(&out.p_ref_t)
            .chain(&out.beta_dot_cmd)
            .all(|x| x.is_finite());
    }
    ok
}

/// The MRU's bytes through tac-io (each protocol's decoder, the mounting, the predictor) into
/// eta and nu, in f64 and f32: 50 ticks of frames, one byte of every fifth frame damaged.
#[inline(never)]
fn io_pass<T: Real>(which: u32) -> bool {
    let decoder = match which % 4 {
        0 => Protocol::Tss1(Tss1::new()),
        1 => Protocol::Em3000(Em3000::new(RollConvention::TaitBryan)),
        2 => Protocol::KmBinary(KmBinary::new(RollConvention::Horizontal)),
        _ => Protocol::Nmea(Nmea::new(NmeaSettings::default())),
    };
    let mounting = Mounting { lever_arm_b: [opaque(5.0), 1.0, -8.0], ..Mounting::default() };
    let cfg = PredictorConfig::new(nalgebra::convert::<f64, T>(opaque(0.01)));
    let mut input = MotionInput::new(decoder, mounting, cfg, true);
    let km = tac_io::kmbinary::encode(&tac_io::kmbinary::KmFields {
        utc_s: opaque(1.7e9),
        lat_lon: [1.07, 0.08],
        attitude: [0.01, -0.02, 1.0],
        heave_up: 0.3,
        rates: [0.001; 3],
        velocity_ned: [0.1; 3],
        status: 0,
    });
    let em = tac_io::em3000::encode(opaque(0.01), -0.02, 0.3, 1.0);
    let frames: [&[u8]; 4] = [
        b":00FFCA -0003F-0325  0319\r\n",
        &em,
        &km,
        b"$PSXN,23,0.05,0.05,89.40,0.00*0D\r\n",
    ];
    let frame = frames[(which % 4) as usize];
    let mut buf = [0u8; 160];
    let n = frame.len().min(buf.len());
    buf[..n].copy_from_slice(&frame[..n]);
    let mut ok = true;
    for k in 0..50u32 {
        if k % 5 == 4 {
            buf[(opaque(f64::from(k)) as usize) % n.max(1)] ^= 0x20;
        }
        let t = f64::from(k) * 0.01;
        input.receive(t, &buf[..n]);
        let m = input.tick(t + 0.005);
        ok &= m.eta.iter().chain(&m.nu).all(|x| x.is_finite());
        buf[..n].copy_from_slice(&frame[..n]);
    }
    ok && input.counters().frames > 0
}

/// Reads the inputs through a volatile load so the optimiser cannot fold the whole check.
fn opaque(x: f64) -> f64 {
    let cell = x;
    unsafe { core::ptr::read_volatile(&cell) }
}

#[unsafe(no_mangle)]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    let a = Vector3::new(opaque(0.2), opaque(-0.1), opaque(0.5));
    let ok64 = matches!(pass(a), Some((e, i)) if e < 1e-12 && i < 1e-12);
    let ok32 = matches!(pass(a.map(|x| x as f32)), Some((e, i)) if e < 1e-4 && i < 1e-4);
    let beta = ElbowCrane::<f64>::eq60_pose().map(opaque);
    let nu = Vector6::repeat(opaque(0.01));
    let ok_crane = matches!(crane_pass(beta, nu), Some((e, m)) if e < 1e-9 && m.is_finite());
    let ok_hull = hull_pass(Vector3::new(opaque(30.0), 0.0, 0.0), Vector3::new(opaque(table4::X_D), 0.0, 0.0));
    let ok_control = control_pass(opaque(0.01), opaque(0.0) == 0.0)
        && control_pass(opaque(0.01), opaque(1.0) == 0.0);
    let ok_io = (0..4).all(|w| io_pass::<f64>(opaque(f64::from(w)) as u32) && io_pass::<f32>(opaque(f64::from(w)) as u32));
    let code = if ok64 && ok32 && ok_crane && ok_hull && ok_control && ok_io { 0 } else { 1 };
    unsafe { exit(code) }
}
