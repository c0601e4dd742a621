//! The TAC controller on a Cortex-M4F: a 1 kHz SysTick interrupt paces the control loop; each
//! tick feeds the MRU bytes of a recorded run (`TAC_FIRMWARE_INPUT`, written by the recorder)
//! to tac-io's decoder and predictor and steps the f32 controller, then the f64 one (software
//! floating point on this core), and compares both with the host's commands for the same
//! input. Prints, over semihosting, the largest difference and the SysTick counts per tick
//! (under `qemu-system-arm -icount shift=0` one count is 40 instructions: 1 ns per
//! instruction, SysTick at the MPS2's 25 MHz), and exits 0 if both agree within tolerance.
//!
//! Run: see `scripts/cortex-m4f.sh`.
#![no_std]
#![no_main]

use core::sync::atomic::{AtomicBool, Ordering};
use cortex_m::peripheral::SYST;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::{debug, hprintln};
use tac_firmware_loop::{Header, Loop};

static INPUT: &[u8] = include_bytes!(env!("TAC_FIRMWARE_INPUT"));

/// SysTick reload for 1 kHz at the MPS2's 25 MHz system clock.
const RELOAD: u32 = 25_000 - 1;

/// Largest |u - u_host| accepted, rad: f32 and f64 are IEEE on both sides and libm the same
/// code, so the commands agree to rounding.
const TOL_F32: f32 = 1e-5;
const TOL_F64: f64 = 1e-12;

static TICK: AtomicBool = AtomicBool::new(false);

#[exception]
fn SysTick() {
    TICK.store(true, Ordering::Release);
}

/// Ends the run through semihosting (QEMU exits with its status).
fn stop(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panic: {}", info);
    stop(false)
}

/// SysTick counts from `c0` down to now (at most one wrap).
fn counts_since(c0: u32) -> u32 {
    let c1 = SYST::get_current();
    if c0 >= c1 {
        c0 - c1
    } else {
        c0 + RELOAD + 1 - c1
    }
}

#[entry]
fn main() -> ! {
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        hprintln!("peripherals taken");
        stop(false)
    };
    let Some((header, ticks)) = Header::decode(INPUT) else {
        hprintln!("recording not readable");
        stop(false)
    };
    let (Some(mut l32), Some(mut l64)) = (Loop::<f32>::new(&header), Loop::<f64>::new(&header))
    else {
        hprintln!("controller set-up refused");
        stop(false)
    };
    let syst = &mut cp.SYST;
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(RELOAD);
    syst.clear_current();
    syst.enable_counter();
    syst.enable_interrupt();

    let (mut n, mut err32, mut err64) = (0u32, 0f32, 0f64);
    let (mut sum32, mut max32, mut sum64, mut max64) = (0u64, 0u32, 0u64, 0u32);
    for rec in ticks {
        while !TICK.swap(false, Ordering::Acquire) {
            cortex_m::asm::wfi();
        }
        let c0 = SYST::get_current();
        let u32_ = l32.tick(&rec);
        let d32 = counts_since(c0);
        let c0 = SYST::get_current();
        let u64_ = l64.tick(&rec);
        let d64 = counts_since(c0);
        for k in 0..3 {
            err32 = err32.max((u32_[k] - rec.host_f32[k]).abs());
            err64 = err64.max((u64_[k] - rec.host_f64[k]).abs());
        }
        // The first tick sets the filters up; the rest are the steady work.
        if n > 0 {
            sum32 += u64::from(d32);
            max32 = max32.max(d32);
            sum64 += u64::from(d64);
            max64 = max64.max(d64);
        }
        n += 1;
    }
    let m = u64::from(n.max(2) - 1);
    hprintln!("ticks {} of {}", n, header.ticks);
    hprintln!(
        "f32: max |u - host| {:e} rad; SysTick counts per tick mean {} max {} (x40 instructions)",
        err32,
        sum32 / m,
        max32
    );
    hprintln!(
        "f64: max |u - host| {:e} rad; SysTick counts per tick mean {} max {} (x40 instructions)",
        err64,
        sum64 / m,
        max64
    );
    let ok = n == header.ticks && err32 <= TOL_F32 && err64 <= TOL_F64;
    hprintln!(
        "{}",
        if ok {
            "firmware run: outputs match the host"
        } else {
            "firmware run: MISMATCH"
        }
    );
    stop(ok)
}
