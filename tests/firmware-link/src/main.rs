//! Firmware link check: IPK, FPK and both Jacobians in f64 and f32, on the host, with no std,
//! no allocator and our own panic handler. Exits 0 when the round trip is right.
#![no_std]
#![no_main]

use core::panic::PanicInfo;
use nalgebra::Vector3;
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
    let code = if ok64 && ok32 { 0 } else { 1 };
    unsafe { exit(code) }
}
