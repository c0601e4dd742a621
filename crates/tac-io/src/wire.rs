//! The sending side, for rigs, simulators and tests: what a sensor mounted on the vessel reports
//! for a given vessel motion, written in one of the protocols.

use crate::kmbinary::{self, KmBinary, KmFields};
use crate::mounting::{Mounting, euler_zyx, metres_per_rad};
use crate::nmea::{self, NmeaSettings};
use crate::sample::{HeaveSign, RollConvention};
use crate::{Em3000, Nmea, Protocol, Tss1, em3000, tss1};
use nalgebra::Vector3;
use tac_kinematics::frames::r_b_n;

/// Longest frame any [`Wire`] writes.
pub const MAX_FRAME: usize = kmbinary::FRAME_LEN;

/// A protocol and the settings of the sensor sending it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wire {
    /// TSS1: heave, roll (from the horizontal), pitch; no heading.
    Tss1,
    /// Kongsberg EM Attitude 3000, roll in the given convention.
    Em3000(RollConvention),
    /// `$PASHR` with time, heading, roll, pitch, heave.
    Pashr(NmeaSettings),
    /// `$PSXN,23`: roll, pitch, heading, heave.
    Psxn23(NmeaSettings),
    /// KM Binary: position, attitude, heave, rates, velocities.
    KmBinary(RollConvention),
}

/// What the sensor measures of its own location and axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorView {
    /// Tait-Bryan roll, pitch and heading of the sensor's axes, rad.
    pub attitude: [f64; 3],
    /// Heave of the sensor's location, m, positive up.
    pub heave_up: f64,
    /// Latitude and longitude of the sensor's location, rad.
    pub lat_lon: [f64; 2],
    /// Velocity of the sensor's location in {n}, m/s.
    pub velocity_ned: [f64; 3],
    /// Angular rates about the sensor's axes, rad/s.
    pub rates: [f64; 3],
}

impl Mounting {
    /// What a sensor placed so reports when the vessel moves with `eta` and `nu` (m, rad,
    /// m/s, rad/s; eqs. 35, 53): the inverse of [`Mounting::vessel_motion`].
    pub fn sensor_view(&self, eta: &[f64; 6], nu: &[f64; 6]) -> SensorView {
        let r_n = r_b_n(eta[3], eta[4], eta[5]);
        let r_s_b = self.r_s_b();
        let r = Vector3::from(self.lever_arm_b);
        let arm_n = r_n * r;
        let (v_b, w_b) = (
            Vector3::new(nu[0], nu[1], nu[2]),
            Vector3::new(nu[3], nu[4], nu[5]),
        );
        let [lat0, lon0] = self.reference_lat_lon;
        let [k_lat, k_lon] = metres_per_rad(lat0);
        SensorView {
            attitude: euler_zyx(&(r_n * r_s_b)),
            // The sensor's depth z_b + (R_b^n r)_z, at rest r_z.
            heave_up: -(eta[2] + arm_n.z - r.z),
            lat_lon: [
                lat0 + (eta[0] + arm_n.x) / k_lat,
                lon0 + (eta[1] + arm_n.y) / k_lon,
            ],
            velocity_ned: (r_n * (v_b + w_b.cross(&r))).into(),
            rates: (r_s_b.transpose() * w_b).into(),
        }
    }
}

/// An NMEA sentence into the longer buffer.
fn nmea_frame(body: core::fmt::Arguments<'_>, out: &mut [u8; MAX_FRAME]) -> Option<usize> {
    let mut line = [0u8; nmea::MAX_LEN];
    let n = nmea::frame(body, &mut line)?;
    out.get_mut(..n)?.copy_from_slice(line.get(..n)?);
    Some(n)
}

fn degrees(x: f64) -> f64 {
    x.to_degrees()
}

/// The heading in [0, 360) deg at the NMEA sentences' resolution of 0.001 deg, rounded before
/// it is wrapped so that 359.9996 deg goes out as `0.000`, not `360.000`.
fn heading_deg(psi: f64) -> f64 {
    crate::number::wrap(libm::round(degrees(psi) * 1000.0) / 1000.0, 360.0)
}

impl Wire {
    /// A decoder for this protocol.
    pub fn decoder(&self) -> Protocol {
        match *self {
            Wire::Tss1 => Protocol::Tss1(Tss1::new()),
            Wire::Em3000(r) => Protocol::Em3000(Em3000::new(r)),
            Wire::Pashr(s) | Wire::Psxn23(s) => Protocol::Nmea(Nmea::new(s)),
            Wire::KmBinary(r) => Protocol::KmBinary(KmBinary::new(r)),
        }
    }

    /// Writes one frame of `view` (at UTC time `time_of_day` s, where the protocol carries it)
    /// into `out`; its length.
    pub fn encode(&self, view: &SensorView, time_of_day: f64, out: &mut [u8; MAX_FRAME]) -> usize {
        let [phi, theta, psi] = view.attitude;
        let horizontal = libm::asin((libm::sin(phi) * libm::cos(theta)).clamp(-1.0, 1.0));
        let roll = |c: RollConvention| match c {
            RollConvention::TaitBryan => phi,
            RollConvention::Horizontal => horizontal,
        };
        let heave = |s: HeaveSign| match s {
            HeaveSign::Up => view.heave_up,
            HeaveSign::Down => -view.heave_up,
        };
        match *self {
            Wire::Tss1 => {
                let f = tss1::encode(view.heave_up, horizontal, theta, 0.0);
                out[..tss1::FRAME_LEN].copy_from_slice(&f);
                tss1::FRAME_LEN
            }
            Wire::Em3000(c) => {
                let f = em3000::encode(roll(c), theta, view.heave_up, psi);
                out[..em3000::FRAME_LEN].copy_from_slice(&f);
                em3000::FRAME_LEN
            }
            Wire::KmBinary(c) => {
                let f = kmbinary::encode(&KmFields {
                    utc_s: time_of_day,
                    lat_lon: view.lat_lon,
                    attitude: [roll(c), theta, psi],
                    heave_up: view.heave_up,
                    rates: view.rates,
                    velocity_ned: view.velocity_ned,
                    status: 0,
                });
                out.copy_from_slice(&f);
                kmbinary::FRAME_LEN
            }
            Wire::Pashr(s) => {
                let t = crate::number::wrap(time_of_day, 86_400.0);
                let (h, m) = (
                    (t / 3600.0) as u32,
                    (crate::number::wrap(t, 3600.0) / 60.0) as u32,
                );
                let sec = crate::number::wrap(t, 60.0);
                nmea_frame(
                    format_args!(
                        "PASHR,{h:02}{m:02}{sec:06.3},{:.3},T,{:+.3},{:+.3},{:+.3},0.010,0.010,0.020,1,1",
                        heading_deg(psi),
                        degrees(roll(s.roll_convention)),
                        degrees(theta),
                        heave(s.pashr_heave)
                    ),
                    out,
                )
                .unwrap_or(0)
            }
            Wire::Psxn23(s) => nmea_frame(
                format_args!(
                    "PSXN,23,{:.3},{:.3},{:.3},{:.3}",
                    degrees(roll(s.roll_convention)),
                    degrees(theta),
                    heading_deg(psi),
                    heave(s.psxn_heave)
                ),
                out,
            )
            .unwrap_or(0),
        }
    }
}
