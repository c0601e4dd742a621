//! The TAC simulator (std): offline analysis of the crane head now, the closed-loop simulation
//! of paper sections 9-10 as it is built.
pub mod plot;
pub mod report;
pub mod sea;
pub mod sim;
pub mod workspace;
