//! The TAC controller (tac-control), its kinematics (tac-kinematics) and the MRU decoders
//! with the predictor (tac-io) behind a C ABI, for PLC runtimes and C firmware: the header
//! `include/tac.h` is generated from this crate by cbindgen and checked current by the test
//! command (`tests/header.rs`; `TAC_BLESS=1 cargo test -p tac-ffi --test header` rewrites it).
//!
//! - **No allocation.** Every handle (`TacController`, `TacMotionInput`, and their `F32`
//!   twins) is a fixed array of words the caller owns: a static, the stack, a struct member.
//!   A handle's first word is a tag: storage not set up by its `_init` (zeroed, garbage, a
//!   handle of the other precision) is refused with `TAC_STATUS_NOT_INITIALISED`, never read.
//!   A set-up handle can be copied whole (a snapshot); it holds no pointer into itself.
//! - **No panics, every error a code.** Every function returns a `TacStatus` (0 is
//!   `TAC_STATUS_OK`); the calls that take settings or kinematic inputs also fill an optional
//!   `TacError` naming the field (as the header's structs name it), the value and its bounds.
//!   NULL pointers, NaN, out-of-range values and codes outside their documented sets are
//!   refused (tests/garbage.rs calls every function with them). On a bare-metal target the
//!   crate's panic handler calls `tac_ffi_panic_path_linked`, a symbol no one defines: a
//!   staticlib built with the workspace's `firmware` profile (fat LTO) links into a firmware
//!   only if no panic path is left in what it calls (`examples/c/firmware` links every
//!   exported function). Building without LTO, define that symbol yourself (a reset, say).
//! - **Fixed work per tick.** `tac_controller_step` is tac-control's `Prepared::process`: the
//!   same bounded work every call, faults in the data handled by its fault contract (hold,
//!   recover by itself, nothing latches; see tac-control's crate documentation).
//! - **Double or single precision.** `tac_controller_*` computes in double; the `*_f32`
//!   functions in single precision (a Cortex-M4F's FPU has no double), with their own structs
//!   (`TacControllerConfigF32`, ...) so that a firmware does no double arithmetic at all (time
//!   stamps excepted: they are double in both, as in tac-io, so that hours of seconds keep the
//!   millisecond).
//!
//! The controller's geometry, crane and workspace hull are the paper's Table 4 and the
//! committed conservative hull; every other setting is the caller's.
//!
//! Build: `cargo build -p tac-ffi --release` (host: `libtac_ffi.a`, `libtac_ffi.so`);
//! `cargo rustc -p tac-ffi --profile firmware --target thumbv7em-none-eabihf --crate-type
//! staticlib` (Cortex-M4F). `examples/c/` has a host program and a firmware in C.
#![no_std]

#[cfg(not(target_os = "none"))]
extern crate std;

mod controller;
mod error;
mod kinematics;
mod motion;
mod signals;
mod slot;

pub use controller::*;
pub use error::{TAC_FIELD_LEN, TacError, TacStatus, tac_status_name};
pub use kinematics::*;
pub use motion::*;
pub use signals::*;

/// The C ABI's version: changes whenever a struct, a handle's size or a function changes.
pub const TAC_ABI_VERSION: u32 = 1;

/// The library's `TAC_ABI_VERSION`: a program compiled against another header stops here.
#[unsafe(no_mangle)]
pub extern "C" fn tac_abi_version() -> u32 {
    TAC_ABI_VERSION
}

#[cfg(all(target_os = "none", feature = "panic-handler"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    unsafe extern "C" {
        /// Never defined by this library: see the crate documentation.
        fn tac_ffi_panic_path_linked() -> !;
    }
    // SAFETY: a call to a function of the firmware's (or an undefined symbol at link time,
    // which is the point).
    unsafe { tac_ffi_panic_path_linked() }
}
