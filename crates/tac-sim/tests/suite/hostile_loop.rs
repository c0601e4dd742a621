//! The whole loop under hostile sensor data (issue 31): the plant, the MRU's bytes on the wire
//! through tac-io's decoder, mounting and predictor, the encoders, and the controller. For 1 s
//! the MRU's frames are cut, bit-flipped, replaced by garbage or dropped and the encoders
//! read NaN, jump, freeze or slip; then the data are consistent again. A twin loop that saw
//! only clean data is the reference: after the fault contract's way back and the loop's
//! settling, the joints track their reference again and the TCP is where the twin's is.

use proptest::prelude::*;
use tac_control::{Inputs, Mode};
use tac_io::{MAX_FRAME, MotionInput};
use tac_sim::{MruProtocol, Scenario, Sensed, Simulation};

/// What becomes of one MRU frame.
#[derive(Debug, Clone, Copy)]
enum FrameHit {
    Keep,
    Flip(usize, u8),
    /// Only its first bytes are sent.
    Cut(usize),
    /// Random bytes instead (a seed).
    Garbage(u64, usize),
    Drop,
}

/// What becomes of one tick's encoder readings.
#[derive(Debug, Clone, Copy)]
enum EncoderHit {
    Keep,
    Nan(usize),
    Jump(usize, f64),
    /// The counter and reading frozen.
    Freeze,
}

fn frame_hit() -> impl Strategy<Value = FrameHit> {
    prop_oneof![
        2 => Just(FrameHit::Keep),
        2 => (0..MAX_FRAME, 0u8..8).prop_map(|(i, b)| FrameHit::Flip(i, b)),
        1 => (0..MAX_FRAME).prop_map(FrameHit::Cut),
        1 => (any::<u64>(), 1..200usize).prop_map(|(s, n)| FrameHit::Garbage(s, n)),
        1 => Just(FrameHit::Drop),
    ]
}

fn encoder_hit() -> impl Strategy<Value = EncoderHit> {
    prop_oneof![
        4 => Just(EncoderHit::Keep),
        1 => (0..3usize).prop_map(EncoderHit::Nan),
        1 => (0..3usize, -0.5..0.5f64).prop_map(|(j, d)| EncoderHit::Jump(j, d)),
        1 => Just(EncoderHit::Freeze),
    ]
}

/// One loop: a plant, its MRU's bytes into a `MotionInput`, and the controller.
struct Loop {
    sim: Simulation,
    input: MotionInput<f64>,
    wire: tac_io::Wire,
    mounting: tac_io::Mounting,
    prepared: tac_control::Prepared<'static, f64>,
    state: tac_control::State<f64>,
    sensed: Sensed,
    last_mru: u32,
    /// The encoder reading and counter the controller was last given.
    readings: ([f64; 3], u32),
}

impl Loop {
    fn new(sc: &Scenario) -> Self {
        // The plant's MRU model gives the samples; the loop writes them in the protocol.
        let mut plant = sc.clone();
        plant.sensors.protocol = MruProtocol::Ideal;
        plant.sensors.predictor = false;
        let mut sim = plant.resolve().unwrap();
        let (wire, mounting, pcfg) = sc.mru_wire().unwrap();
        let input = MotionInput::new(wire.decoder(), mounting, pcfg, sc.sensors.predictor);
        let prepared = sc.controller().unwrap();
        let sensed = sim.sense().unwrap().unwrap();
        let state = prepared.state_at(sensed.inputs.alpha).unwrap();
        let readings = (sensed.inputs.alpha, sensed.inputs.encoder_sequence);
        Self {
            sim,
            input,
            wire,
            mounting,
            prepared,
            state,
            sensed,
            last_mru: u32::MAX,
            readings,
        }
    }

    /// One tick with the frame (if one is due) and the readings hit as given.
    fn tick(&mut self, frame: FrameHit, enc: EncoderHit) -> (Mode, [f64; 3]) {
        let s = &self.sensed;
        let t = s.t;
        if s.inputs.mru_sequence != self.last_mru {
            self.last_mru = s.inputs.mru_sequence;
            let mut buf = [0u8; MAX_FRAME];
            let view = self.mounting.sensor_view(&s.inputs.eta, &s.inputs.nu);
            let n = self.wire.encode(&view, t, &mut buf);
            let mut bytes = buf[..n].to_vec();
            match frame {
                FrameHit::Keep => {}
                FrameHit::Flip(i, b) => {
                    let i = i % n;
                    bytes[i] ^= 1 << b;
                }
                FrameHit::Cut(k) => bytes.truncate(k % n),
                FrameHit::Garbage(seed, len) => {
                    let mut x = seed | 1;
                    bytes = (0..len)
                        .map(|_| {
                            x ^= x << 13;
                            x ^= x >> 7;
                            x ^= x << 17;
                            x as u8
                        })
                        .collect();
                }
                FrameHit::Drop => bytes.clear(),
            }
            self.input.receive(t, &bytes);
        }
        let motion = self.input.tick(t);
        let (mut alpha, mut seq) = (s.inputs.alpha, s.inputs.encoder_sequence);
        match enc {
            EncoderHit::Keep => {}
            EncoderHit::Nan(j) => alpha[j] = f64::NAN,
            EncoderHit::Jump(j, d) => alpha[j] += d,
            EncoderHit::Freeze => (alpha, seq) = self.readings,
        }
        self.readings = (alpha, seq);
        let inputs = Inputs {
            eta: motion.eta,
            nu: motion.nu,
            mru_sequence: motion.sequence,
            alpha,
            encoder_sequence: seq,
            ..s.inputs
        };
        let out = self.prepared.process(&mut self.state, &inputs);
        let alpha_true = s.alpha;
        let off = core::array::from_fn(|j| (out.alpha_ref[j] - alpha_true[j]).abs());
        self.sim.actuate(&out.u_alpha, &out.beta_dot_cmd);
        self.sensed = self.sim.sense().unwrap().unwrap();
        (out.status.mode, off)
    }
}

/// e_c RMS (m) from `from_s` on, of a loop on `sc` whose MRU frame k is hit by `hit(k)`.
fn e_c_rms(sc: &Scenario, from_s: f64, hit: impl Fn(usize) -> FrameHit) -> f64 {
    let mut l = Loop::new(sc);
    let dt = 1.0 / sc.control.rate_hz;
    let (mut sum, mut n) = (0.0, 0u32);
    for k in 0..(sc.duration / dt) as usize - 2 {
        let fh = if k % 10 == 0 {
            hit(k / 10)
        } else {
            FrameHit::Keep
        };
        l.tick(fh, EncoderHit::Keep);
        if l.sensed.t >= from_s {
            sum += l.sensed.e_c_n().norm_squared();
            n += 1;
        }
    }
    (sum / f64::from(n)).sqrt()
}

/// 10^4 flipped bits on the live link (issue 31): over 600 s of the paper's sea at H_s 2 m,
/// one of every six MRU frames at 100 Hz has one bit flipped (its byte and bit drawn afresh);
/// e_c RMS stays within 1.2x of the clean link's. Before the envelope and the
/// predictor's gate one flipped digit moved the vessel estimate by 88 m.
#[test]
fn ten_thousand_flipped_bits_leave_compensation_as_it_was() {
    for protocol in ["tss1", "kmbinary"] {
        let text = format!(
            "name = \"flips\"\nduration = 600.0\nsettle = 0.0\n[sea]\nhs = 2.0\n[sensors]\nmru_rate_hz = 100.0\ndelay = 0.01\npredictor = true\nprotocol = \"{protocol}\"\n"
        );
        let sc = Scenario::from_toml("flips.toml", &text).unwrap();
        let clean = e_c_rms(&sc, 10.0, |_| FrameHit::Keep);
        let flipped = e_c_rms(&sc, 10.0, |k| {
            if k % 6 != 0 {
                return FrameHit::Keep;
            }
            // A fixed hash of the frame number: the byte and the bit.
            let h = (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 32;
            FrameHit::Flip((h % 997) as usize, (h / 997 % 8) as u8)
        });
        println!(
            "{protocol}: e_c RMS {:.2} mm with 10^4 flipped bits, {:.2} mm clean ({:.3}x)",
            flipped * 1e3,
            clean * 1e3,
            flipped / clean
        );
        assert!(
            flipped <= 1.2 * clean,
            "{protocol}: {flipped} against {clean}"
        );
    }
}

/// The paper's sea at H_s 2 m, a KM Binary MRU at 100 Hz 10 ms late with the predictor, the
/// setup's options.
fn scenario(setup: &Setup) -> Scenario {
    let text = format!(
        "name = \"hostile\"\nduration = {}\nsettle = 0.0\n[sea]\nhs = 2.0\n[sensors]\nmru_rate_hz = 100.0\ndelay = 0.01\npredictor = true\nprotocol = \"kmbinary\"\n{}",
        HOSTILE_FROM as f64 * 1e-3 + 10.0 + setup.settle,
        setup.toml
    );
    Scenario::from_toml("hostile.toml", &text).unwrap()
}

const HOSTILE_FROM: usize = 15_000;

/// Runs the hostile loop and its twin; returns the largest joint-to-reference error (rad) and
/// TCP distance to the twin's (m) after the way back and 5 s of settling.
fn hostile_then_consistent(
    setup: &Setup,
    frames: &[FrameHit],
    encoders: &[EncoderHit],
) -> (f64, f64) {
    let sc = scenario(setup);
    let (mut hit, mut twin) = (Loop::new(&sc), Loop::new(&sc));
    let f = &sc.control.faults;
    let dt = 1.0 / sc.control.rate_hz;
    let predictor_way_back = 1.0 + 0.05; // reacquire_time and a sample
    let way_back = predictor_way_back
        + f64::from(f.reacquire_ticks + f.recover_ticks + 5) * dt
        + 2.0 * sc.control.ramp_time;
    let judged_from = HOSTILE_FROM + encoders.len() + ((way_back + setup.settle) / dt) as usize;
    let (mut worst_off, mut worst_tcp) = (0.0f64, 0.0f64);
    let mut held = 0u32;
    let ticks = (sc.duration / dt) as usize - 2;
    for k in 0..ticks {
        let i = k.wrapping_sub(HOSTILE_FROM);
        let (fh, eh) = match (frames.get(i / 10), encoders.get(i)) {
            (Some(fh), Some(eh)) if k >= HOSTILE_FROM => (*fh, *eh),
            _ => (FrameHit::Keep, EncoderHit::Keep),
        };
        // A frame hit applies to the frame of its 10 ms.
        let fh = if i % 10 == 0 { fh } else { FrameHit::Keep };
        let (mode, off) = hit.tick(fh, eh);
        twin.tick(FrameHit::Keep, EncoderHit::Keep);
        held += u32::from(k >= HOSTILE_FROM && k < judged_from && mode != Mode::Compensating);
        if k >= judged_from {
            assert_eq!(mode, Mode::Compensating, "{}: at tick {k}", setup.name);
            worst_off = worst_off.max(off.into_iter().fold(0.0, f64::max));
            let d = (nalgebra::Vector3::from(hit.sensed.p_c_n)
                - nalgebra::Vector3::from(twin.sensed.p_c_n))
            .norm();
            worst_tcp = worst_tcp.max(d);
        }
    }
    // The hostile second must have been seen: the controller held at least once.
    assert!(
        held > 0,
        "{}: the hostile data never stopped compensation",
        setup.name
    );
    (worst_off, worst_tcp)
}

/// A controller setup and the loop's settling time after the way back, s.
struct Setup {
    name: &'static str,
    toml: &'static str,
    settle: f64,
}

const SETUPS: [Setup; 4] = [
    Setup {
        name: "PID",
        toml: "",
        settle: 5.0,
    },
    Setup {
        name: "feed-forward",
        toml: "[control]\nfeedforward = true\n",
        settle: 5.0,
    },
    Setup {
        name: "crane in the loop",
        toml: "[crane]\nin_loop = true\n",
        settle: 5.0,
    },
    // A 5 t load on 20 m of wire: the hostile second sets it swinging, and the load-aware
    // mode moves the TCP to damp it; two pendulum periods (9 s) later the load and so the TCP
    // are where the twin's are.
    Setup {
        name: "anti-sway",
        toml: "[control]\nanti_sway = true\n[load]\nmass_kg = 5000.0\nlength_m = 20.0\n",
        settle: 18.0,
    },
];

fn check(setup: &Setup, frames: &[FrameHit], encoders: &[EncoderHit]) -> Result<(), TestCaseError> {
    let (off, tcp) = hostile_then_consistent(setup, frames, encoders);
    if std::env::var_os("TAC_TWIN_LOG").is_some() {
        eprintln!("loop {} off {off:.3e} rad, tcp {tcp:.3e} m", setup.name);
    }
    prop_assert!(
        off < 0.02,
        "{}: a joint {off} rad from its reference",
        setup.name
    );
    prop_assert!(
        tcp < 5e-3,
        "{}: the TCP {tcp} m from the twin's",
        setup.name
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(8))]

    /// 8 runs x 1 s of hostile bytes and readings per setup (PID, feed-forward, crane in the
    /// loop, anti-sway with a hanging load), then consistent data.
    #[test]
    fn the_whole_loop_comes_back(
        frames in proptest::collection::vec(frame_hit(), 100),
        encoders in proptest::collection::vec(encoder_hit(), 1000),
    ) {
        for setup in &SETUPS {
            check(setup, &frames, &encoders)?;
        }
    }
}
