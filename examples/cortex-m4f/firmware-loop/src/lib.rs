//! The firmware's work per control tick, shared by the Cortex-M4F firmware and the host that
//! records its input: the MRU's bytes through `tac_io::MotionInput` (decoder, mounting,
//! predictor), the controller's step (`tac_control::Prepared::process`) toward a fixed TCP
//! target, in f32 or f64; and the format of a recorded run.
//!
//! Recording (little endian): header `TACR`, u16 version 1, u16 protocol (0 TSS1, 1 EM3000,
//! 2 KM Binary), u32 ticks, then f64 dt, latency, heading fallback (s, s, rad), the MRU's lever
//! arm (3, m) and mounting angles (3, rad), crane angles beta (3, rad), target p_d^n (3, m),
//! initial joint angles (3, rad). Then per tick: u8 n, n MRU bytes received this tick, u32
//! encoder sequence, alpha 3 x f64 (rad), the host's f32 commands 3 x f32 and f64 commands
//! 3 x f64 (rad).
#![no_std]

use tac_control::{Command, ControllerConfig, Inputs, Prepared, State};
use tac_io::{MotionInput, Mounting, PredictorConfig, RollConvention, Wire};
use tac_kinematics::Real;
use tac_kinematics::workspace::{ConvexHull, table4};

/// The committed Table 4 hull in the scalar type.
pub trait Scalar: Real {
    /// The hull's tables in this type.
    fn hull() -> ConvexHull<'static, Self>;
}

impl Scalar for f64 {
    fn hull() -> ConvexHull<'static, f64> {
        table4::hull()
    }
}

impl Scalar for f32 {
    fn hull() -> ConvexHull<'static, f32> {
        table4::hull_f32()
    }
}

/// What the whole run shares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Header {
    /// 0 TSS1, 1 EM3000, 2 KM Binary.
    pub protocol: u16,
    /// Ticks recorded.
    pub ticks: u32,
    /// Control period, s.
    pub dt: f64,
    /// The MRU's latency, s.
    pub latency: f64,
    /// Heading when the protocol has none, rad.
    pub heading: f64,
    /// The MRU's lever arm in {b}, m.
    pub lever_arm_b: [f64; 3],
    /// The MRU's mounting angles in {b}, rad.
    pub angles_b: [f64; 3],
    /// Crane angles, rad.
    pub beta: [f64; 3],
    /// TCP target p_d^n, m.
    pub target_n: [f64; 3],
    /// Joint angles at the start, rad.
    pub alpha0: [f64; 3],
}

/// Length of the header.
pub const HEADER_LEN: usize = 12 + 18 * 8;

impl Header {
    /// The protocol's wire.
    pub fn wire(&self) -> Option<Wire> {
        match self.protocol {
            0 => Some(Wire::Tss1),
            1 => Some(Wire::Em3000(RollConvention::TaitBryan)),
            2 => Some(Wire::KmBinary(RollConvention::TaitBryan)),
            _ => None,
        }
    }

    /// Writes the header.
    pub fn encode(&self) -> [u8; HEADER_LEN] {
        let mut out = [0u8; HEADER_LEN];
        out[..4].copy_from_slice(b"TACR");
        out[4..6].copy_from_slice(&1u16.to_le_bytes());
        out[6..8].copy_from_slice(&self.protocol.to_le_bytes());
        out[8..12].copy_from_slice(&self.ticks.to_le_bytes());
        let f = self.floats();
        for (chunk, x) in out[12..].chunks_exact_mut(8).zip(f) {
            chunk.copy_from_slice(&x.to_le_bytes());
        }
        out
    }

    fn floats(&self) -> [f64; 18] {
        let mut f = [0.0; 18];
        f[0] = self.dt;
        f[1] = self.latency;
        f[2] = self.heading;
        for (i, v) in [
            self.lever_arm_b,
            self.angles_b,
            self.beta,
            self.target_n,
            self.alpha0,
        ]
        .iter()
        .enumerate()
        {
            f[3 + 3 * i..6 + 3 * i].copy_from_slice(v);
        }
        f
    }

    /// Reads a header and returns the ticks that follow it.
    pub fn decode(b: &[u8]) -> Option<(Self, Ticks<'_>)> {
        let (head, rest) = b.split_at_checked(HEADER_LEN)?;
        if head[..4] != *b"TACR" || u16::from_le_bytes([head[4], head[5]]) != 1 {
            return None;
        }
        let mut f = [0.0; 18];
        for (x, chunk) in f.iter_mut().zip(head[12..].chunks_exact(8)) {
            *x = f64::from_le_bytes(chunk.try_into().ok()?);
        }
        let three = |i: usize| [f[i], f[i + 1], f[i + 2]];
        let h = Header {
            protocol: u16::from_le_bytes([head[6], head[7]]),
            ticks: u32::from_le_bytes(head[8..12].try_into().ok()?),
            dt: f[0],
            latency: f[1],
            heading: f[2],
            lever_arm_b: three(3),
            angles_b: three(6),
            beta: three(9),
            target_n: three(12),
            alpha0: three(15),
        };
        Some((h, Ticks { rest }))
    }
}

/// One recorded tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TickRecord<'a> {
    /// MRU bytes received in this tick.
    pub mru: &'a [u8],
    /// Encoder sequence.
    pub sequence: u32,
    /// Joint angles read, rad.
    pub alpha: [f64; 3],
    /// The host's f32 commands, rad.
    pub host_f32: [f32; 3],
    /// The host's f64 commands, rad.
    pub host_f64: [f64; 3],
}

/// Bytes of a tick after its MRU bytes.
const TICK_TAIL: usize = 4 + 24 + 12 + 24;

/// Appends a tick to `out` (no_std: the caller's buffer); its length, or `None` if it does not
/// fit or has over 255 MRU bytes.
pub fn encode_tick(t: &TickRecord<'_>, out: &mut [u8]) -> Option<usize> {
    let n = t.mru.len();
    let len = 1 + n + TICK_TAIL;
    let o = out.get_mut(..len)?;
    o[0] = u8::try_from(n).ok()?;
    o[1..1 + n].copy_from_slice(t.mru);
    let mut at = 1 + n;
    o[at..at + 4].copy_from_slice(&t.sequence.to_le_bytes());
    at += 4;
    for x in t.alpha {
        o[at..at + 8].copy_from_slice(&x.to_le_bytes());
        at += 8;
    }
    for x in t.host_f32 {
        o[at..at + 4].copy_from_slice(&x.to_le_bytes());
        at += 4;
    }
    for x in t.host_f64 {
        o[at..at + 8].copy_from_slice(&x.to_le_bytes());
        at += 8;
    }
    Some(len)
}

/// The recorded ticks, in order.
#[derive(Debug, Clone)]
pub struct Ticks<'a> {
    rest: &'a [u8],
}

impl<'a> Iterator for Ticks<'a> {
    type Item = TickRecord<'a>;

    fn next(&mut self) -> Option<TickRecord<'a>> {
        let (&n, rest) = self.rest.split_first()?;
        let (mru, rest) = rest.split_at_checked(usize::from(n))?;
        let (tail, rest) = rest.split_at_checked(TICK_TAIL)?;
        self.rest = rest;
        let f64_at = |at: usize| {
            tail.get(at..at + 8)
                .and_then(|b| b.try_into().ok())
                .map_or(f64::NAN, f64::from_le_bytes)
        };
        let f32_at = |at: usize| {
            tail.get(at..at + 4)
                .and_then(|b| b.try_into().ok())
                .map_or(f32::NAN, f32::from_le_bytes)
        };
        Some(TickRecord {
            mru,
            sequence: tail
                .get(..4)
                .and_then(|b| b.try_into().ok())
                .map_or(0, u32::from_le_bytes),
            alpha: [f64_at(4), f64_at(12), f64_at(20)],
            host_f32: [f32_at(28), f32_at(32), f32_at(36)],
            host_f64: [f64_at(40), f64_at(48), f64_at(56)],
        })
    }
}

/// The firmware's state: controller, motion input, target.
pub struct Loop<T: Scalar> {
    prepared: Prepared<'static, T>,
    state: State<T>,
    input: MotionInput<T>,
    target: [T; 3],
    beta: [T; 3],
    dt: f64,
    k: u32,
}

fn c<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

impl<T: Scalar> Loop<T> {
    /// Set up from a recording's header: the Table 4 controller at its dt, the MRU's protocol,
    /// mounting and latency, the predictor on.
    pub fn new(h: &Header) -> Option<Self> {
        let prepared = ControllerConfig::table4(c(h.dt), T::hull())
            .prepare()
            .ok()?;
        let state = prepared.state_at(h.alpha0.map(c)).ok()?;
        let mounting = Mounting {
            lever_arm_b: h.lever_arm_b,
            angles_b: h.angles_b,
            heading_fallback: h.heading,
            ..Mounting::default()
        };
        let wire = h.wire()?;
        Some(Self {
            prepared,
            state,
            input: MotionInput::new(
                wire.decoder(),
                mounting,
                PredictorConfig::new(c(h.latency)),
                true,
            ),
            target: h.target_n.map(c),
            beta: h.beta.map(c),
            dt: h.dt,
            k: 0,
        })
    }

    /// One control tick on a recorded tick's data: the motor commands, rad.
    pub fn tick(&mut self, r: &TickRecord<'_>) -> [T; 3] {
        // The clock in f64 (tac-io's times are): f32 seconds would lose the millisecond after
        // a few hours.
        let t = self.dt * f64::from(self.k);
        self.input.receive(t, r.mru);
        let m = self.input.tick(t);
        let out = self.prepared.process(
            &mut self.state,
            &Inputs {
                eta: m.eta,
                nu: m.nu,
                mru_sequence: m.sequence,
                beta: self.beta,
                beta_dot: [T::zero(); 3],
                alpha: r.alpha.map(c),
                encoder_sequence: r.sequence,
                command: Command::Track(self.target),
                load: None,
            },
        );
        self.k = self.k.wrapping_add(1);
        out.u_alpha
    }
}
