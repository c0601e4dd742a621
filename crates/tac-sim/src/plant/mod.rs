//! The plant the controller acts on and the sensors it reads: the vessel's motion source, the
//! joint motors of eq. (58), the crane's hydraulic servos, the suspended load, and the MRU,
//! encoder and wire-angle sensors with their faults, the MRU's wire and predictor between.

mod crane;
pub mod load;
mod motors;
mod mru_link;
mod sensors;
mod vessel;

pub use crane::{CranePath, CraneServo};
pub use motors::Motors;
pub(crate) use mru_link::{MruLink, wire_setup};
pub(crate) use sensors::SwaySensor;
pub use sensors::{Encoders, Mru, Reading};
pub use vessel::{MotionSource, Pose};
