//! The runner's two UDP datagrams (`tac run` and `tac rig`, or a firmware and its I/O board):
//! joint and crane readings in, motor and crane commands out. Little endian, fixed length,
//! a CRC-16 over everything before it.
//!
//! Readings, `TACS`, 94 bytes: magic `TACS` (0-3), version 1 (4), 3 reserved zero bytes,
//! sequence u32 (8), time f64 s (12), TAC joint angles alpha 3 x f64 rad (20), crane angles
//! beta 3 x f64 rad (44), crane rates beta_dot 3 x f64 rad/s (68), CRC (92).
//!
//! Commands, `TACC`, 74 bytes: magic `TACC`, version 1, 3 reserved, sequence u32 (8), time
//! f64 s (12), motor commands u_alpha 3 x f64 rad (20), crane rate commands beta_dot_cmd
//! 3 x f64 rad/s (44), the controller's mode code u8 (68; `tac_control::Mode::ALL` order),
//! a reserved byte, the fault bits u16 (70; `tac_control::Faults`), CRC (72).
//!
//! The CRC is CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF, no reflection, no final
//! XOR; check value 0x29B1 for "123456789"), stored little endian.

/// Why a datagram was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DatagramError {
    /// Not the datagram's length.
    Length {
        /// Bytes received.
        got: usize,
        /// Bytes expected.
        expected: usize,
    },
    /// Not the datagram's magic or version.
    Header,
    /// The CRC does not match.
    Checksum,
}

impl core::fmt::Display for DatagramError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            DatagramError::Length { got, expected } => {
                write!(f, "datagram of {got} bytes, expected {expected}")
            }
            DatagramError::Header => write!(f, "datagram magic or version not recognised"),
            DatagramError::Checksum => write!(f, "datagram CRC does not match"),
        }
    }
}

/// CRC-16/CCITT-FALSE.
pub fn crc16(bytes: &[u8]) -> u16 {
    let mut crc: u16 = 0xffff;
    for &b in bytes {
        crc ^= u16::from(b) << 8;
        for _ in 0..8 {
            crc = if crc & 0x8000 != 0 {
                (crc << 1) ^ 0x1021
            } else {
                crc << 1
            };
        }
    }
    crc
}

const VERSION: u8 = 1;

fn header(out: &mut [u8], magic: &[u8; 4], sequence: u32, t: f64) {
    out[..4].copy_from_slice(magic);
    out[4] = VERSION;
    out[8..12].copy_from_slice(&sequence.to_le_bytes());
    out[12..20].copy_from_slice(&t.to_le_bytes());
}

fn put3(out: &mut [u8], v: &[f64; 3]) {
    for (chunk, x) in out.chunks_exact_mut(8).zip(v) {
        chunk.copy_from_slice(&x.to_le_bytes());
    }
}

fn get3(b: &[u8]) -> [f64; 3] {
    let mut v = [0.0; 3];
    for (x, chunk) in v.iter_mut().zip(b.chunks_exact(8)) {
        let mut a = [0u8; 8];
        a.copy_from_slice(chunk);
        *x = f64::from_le_bytes(a);
    }
    v
}

fn seal(out: &mut [u8]) {
    let n = out.len() - 2;
    let crc = crc16(&out[..n]);
    out[n..].copy_from_slice(&crc.to_le_bytes());
}

/// Checks length, magic, version and CRC.
fn check<const N: usize>(b: &[u8], magic: &[u8; 4]) -> Result<[u8; N], DatagramError> {
    let a: [u8; N] = b.try_into().map_err(|_| DatagramError::Length {
        got: b.len(),
        expected: N,
    })?;
    if N < 22 || a[..4] != *magic || a[4] != VERSION {
        return Err(DatagramError::Header);
    }
    let crc = u16::from_le_bytes([a[N - 2], a[N - 1]]);
    if crc16(&a[..N - 2]) != crc {
        return Err(DatagramError::Checksum);
    }
    Ok(a)
}

fn sequence_and_time(a: &[u8]) -> (u32, f64) {
    let mut s = [0u8; 4];
    s.copy_from_slice(&a[8..12]);
    let mut t = [0u8; 8];
    t.copy_from_slice(&a[12..20]);
    (u32::from_le_bytes(s), f64::from_le_bytes(t))
}

/// Joint and crane readings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Readings {
    /// Increments with every new reading (the controller's `encoder_sequence`).
    pub sequence: u32,
    /// The sender's time, s.
    pub t: f64,
    /// TAC joint angles alpha, rad.
    pub alpha: [f64; 3],
    /// Crane joint angles beta, rad.
    pub beta: [f64; 3],
    /// Crane joint rates beta_dot, rad/s.
    pub beta_dot: [f64; 3],
}

impl Readings {
    /// Length on the wire.
    pub const LEN: usize = 94;

    /// The datagram.
    pub fn encode(&self) -> [u8; Self::LEN] {
        let mut out = [0u8; Self::LEN];
        header(&mut out, b"TACS", self.sequence, self.t);
        put3(&mut out[20..44], &self.alpha);
        put3(&mut out[44..68], &self.beta);
        put3(&mut out[68..92], &self.beta_dot);
        seal(&mut out);
        out
    }

    /// Reads a datagram.
    pub fn decode(b: &[u8]) -> Result<Self, DatagramError> {
        let a = check::<{ Self::LEN }>(b, b"TACS")?;
        let (sequence, t) = sequence_and_time(&a);
        Ok(Self {
            sequence,
            t,
            alpha: get3(&a[20..44]),
            beta: get3(&a[44..68]),
            beta_dot: get3(&a[68..92]),
        })
    }
}

/// Motor and crane commands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Commands {
    /// The controller's tick counter.
    pub sequence: u32,
    /// The sender's time, s.
    pub t: f64,
    /// Motor commands u_alpha, rad.
    pub u_alpha: [f64; 3],
    /// Crane joint-rate commands, rad/s.
    pub beta_dot_cmd: [f64; 3],
    /// Mode code (index into `tac_control::Mode::ALL`).
    pub mode: u8,
    /// `tac_control::Faults` bits.
    pub faults: u16,
}

impl Commands {
    /// Length on the wire.
    pub const LEN: usize = 74;

    /// The datagram.
    pub fn encode(&self) -> [u8; Self::LEN] {
        let mut out = [0u8; Self::LEN];
        header(&mut out, b"TACC", self.sequence, self.t);
        put3(&mut out[20..44], &self.u_alpha);
        put3(&mut out[44..68], &self.beta_dot_cmd);
        out[68] = self.mode;
        out[70..72].copy_from_slice(&self.faults.to_le_bytes());
        seal(&mut out);
        out
    }

    /// Reads a datagram.
    pub fn decode(b: &[u8]) -> Result<Self, DatagramError> {
        let a = check::<{ Self::LEN }>(b, b"TACC")?;
        let (sequence, t) = sequence_and_time(&a);
        Ok(Self {
            sequence,
            t,
            u_alpha: get3(&a[20..44]),
            beta_dot_cmd: get3(&a[44..68]),
            mode: a[68],
            faults: u16::from_le_bytes([a[70], a[71]]),
        })
    }
}
