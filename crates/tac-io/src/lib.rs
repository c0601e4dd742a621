//! Live sensor input for the TAC controller: the motion-sensor protocols an offshore crane
//! meets, the conversion of what a motion reference unit (MRU) reports into the vessel's
//! eta/nu (paper eq. 35), the predictor that bridges the MRU's latency and rate to the control
//! tick, and the datagrams of the real-time runner.
//!
//! - Protocols, each a byte-by-byte [`Decoder`] that checks every frame (checksum where the
//!   format has one, else every byte's form and every value's range), counts and skips bad
//!   frames and resynchronises on the next frame start: [`Tss1`] (heave, roll, pitch;
//!   [`tss1`]), [`Nmea`] (`$PASHR`, `$PSXN,23`, `$--HDT`; [`nmea`]), [`Em3000`] (Kongsberg's
//!   binary attitude datagram; [`em3000`]), [`KmBinary`] (Kongsberg's KM Binary, the one with
//!   position, velocities and rates; [`kmbinary`]); [`Protocol`] picks one at run time.
//! - Conventions, explicit in the types: heave positive up in [`MotionSample`] (each decoder
//!   applies its protocol's sign, [`HeaveSign`]); roll either Tait-Bryan or measured from the
//!   horizontal ([`RollConvention`]); degrees on the wire, rad out. [`Mounting`]: the
//!   sensor's lever arm and mounting rotation in {b}, giving the vessel's zyx attitude and the
//!   heave of its origin, z down as {n}.
//! - [`Predictor`]: a Kalman filter per degree of freedom on a wave-frequency oscillator
//!   fitted online; samples in at the sensor's rate with their age, eta and nu out every
//!   tick ([`predict`] for the model and why).
//! - [`MotionInput`]: the three in one, bytes in, the controller's eta, nu and sample counter
//!   out every tick; [`Wire`]: the sending side (what a mounted sensor reports, in a protocol),
//!   for rigs, simulators and tests.
//! - [`datagram`]: the readings and commands datagrams of `tac run` and `tac rig`.
//!
//! `no_std`, no allocation, bounded work per byte and per tick, no panics (the firmware link
//! check links the decoders, the conversion and the predictor with no panic path).
#![cfg_attr(not(test), no_std)]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]

pub mod datagram;
pub mod em3000;
mod input;
pub mod kmbinary;
mod mounting;
pub mod nmea;
mod number;
pub mod predict;
mod sample;
mod setting;
pub mod tss1;
mod wire;

pub use em3000::Em3000;
pub use input::{Motion, MotionInput};
pub use kmbinary::KmBinary;
pub use mounting::{MotionChannels, Mounting, euler_zyx, tait_bryan_roll};
pub use nmea::{Nmea, NmeaSettings};
pub use predict::{PredictedMotion, Predictor, PredictorConfig};
pub use sample::{Counters, Decoder, HeaveSign, MotionSample, Quality, RollConvention, envelope};
pub use setting::SettingError;
pub use tss1::Tss1;
pub use wire::{MAX_FRAME, SensorView, Wire};

/// A decoder chosen at run time.
#[derive(Debug, Clone)]
pub enum Protocol {
    /// TSS1.
    Tss1(Tss1),
    /// NMEA 0183.
    Nmea(Nmea),
    /// Kongsberg EM Attitude 3000.
    Em3000(Em3000),
    /// Kongsberg KM Binary.
    KmBinary(KmBinary),
}

impl Decoder for Protocol {
    fn push(&mut self, byte: u8) -> Option<MotionSample> {
        match self {
            Protocol::Tss1(d) => d.push(byte),
            Protocol::Nmea(d) => d.push(byte),
            Protocol::Em3000(d) => d.push(byte),
            Protocol::KmBinary(d) => d.push(byte),
        }
    }

    fn counters(&self) -> Counters {
        match self {
            Protocol::Tss1(d) => d.counters(),
            Protocol::Nmea(d) => d.counters(),
            Protocol::Em3000(d) => d.counters(),
            Protocol::KmBinary(d) => d.counters(),
        }
    }
}
