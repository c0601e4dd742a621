//! Records the firmware's input on the host: the paper's scenario (H_s 3 m) closed-loop in the
//! simulator with an MRU at 100 Hz, 10 ms late, sending TSS1; per control tick the MRU bytes
//! sent and the encoders' readings, with the commands `tac_firmware_loop::Loop` computes from
//! them on the host in f32 and in f64 (the firmware must reproduce both).
//!
//! Usage: `tac-firmware-recorder OUT [TICKS]` (default 2000 ticks, 2 s).

use std::io::Write;
use tac_firmware_loop::{Header, Loop, TickRecord, encode_tick};
use tac_io::MAX_FRAME;
use tac_sim::{MruProtocol, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args
        .next()
        .ok_or("usage: tac-firmware-recorder OUT [TICKS]")?;
    let ticks: u32 = args.next().map_or(Ok(2000), |s| s.parse())?;
    let mut sc = Scenario::paper();
    sc.sensors.mru_rate_hz = Some(100.0);
    sc.sensors.delay = 0.01;
    sc.sensors.protocol = MruProtocol::Tss1;
    sc.sensors.mru_lever_arm_m = [6.0, 2.0, -9.0];
    sc.sensors.predictor = true;
    let (wire, mounting, _) = sc.mru_wire().ok_or("no wire")?;
    let mut plant = sc.clone();
    plant.sensors.protocol = MruProtocol::Ideal;
    plant.sensors.predictor = false;
    plant.duration = f64::from(ticks) / plant.control.rate_hz;
    plant.settle = 0.0;
    let mut sim = plant.resolve()?;
    let prepared = plant.controller()?;
    let first = sim.sense()?.ok_or("empty run")?;
    let mut state = prepared.state_at(first.alpha)?;
    let header = Header {
        protocol: 0,
        ticks,
        dt: sim.dt(),
        latency: sc.sensors.delay,
        heading: mounting.heading_fallback,
        lever_arm_b: mounting.lever_arm_b,
        angles_b: mounting.angles_b,
        beta: first.inputs.beta,
        target_n: sim.target_n(),
        alpha0: first.alpha,
    };
    let mut l32 = Loop::<f32>::new(&header).ok_or("f32 loop")?;
    let mut l64 = Loop::<f64>::new(&header).ok_or("f64 loop")?;
    let mut file = std::io::BufWriter::new(std::fs::File::create(&out)?);
    file.write_all(&header.encode())?;
    let (mut sensed, mut last_mru) = (Some(first), u32::MAX);
    let mut written = 0;
    while let Some(s) = sensed {
        let mut frame = [0u8; MAX_FRAME];
        let n = if s.inputs.mru_sequence != last_mru {
            wire.encode(
                &mounting.sensor_view(&s.inputs.eta, &s.inputs.nu),
                s.t,
                &mut frame,
            )
        } else {
            0
        };
        last_mru = s.inputs.mru_sequence;
        let mut rec = TickRecord {
            mru: &frame[..n],
            sequence: s.inputs.encoder_sequence,
            alpha: s.inputs.alpha,
            host_f32: [0.0; 3],
            host_f64: [0.0; 3],
        };
        rec.host_f32 = l32.tick(&rec);
        rec.host_f64 = l64.tick(&rec);
        let mut buf = [0u8; 1 + MAX_FRAME + 64];
        let len = encode_tick(&rec, &mut buf).ok_or("tick too long")?;
        file.write_all(&buf[..len])?;
        written += 1;
        // The plant closed by the scenario's own (f64) controller.
        let out = prepared.process(&mut state, &s.inputs);
        sim.actuate(&out.u_alpha, &out.beta_dot_cmd);
        sensed = sim.sense()?;
    }
    file.flush()?;
    println!("recorded {written} ticks (TSS1 MRU at 100 Hz) to {out}");
    Ok(())
}
