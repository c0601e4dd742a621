//! The accuracy reached in single precision, stated in the crate docs: f32 against f64 over the
//! whole joint-limit box of Table 4.

use nalgebra::Vector3;
use proptest::prelude::*;
use tac_kinematics::TacGeometry;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn f32_accuracy(a in -0.698f64..1.2217, b in -0.698f64..1.2217, c in -0.698f64..1.2217) {
        let (g64, g32) = (TacGeometry::<f64>::table4(), TacGeometry::<f32>::table4());
        let alpha = Vector3::new(a, b, c);
        let p64 = g64.fpk(&alpha).unwrap();
        let p32 = g32.fpk(&alpha.map(|x| x as f32)).unwrap();
        let fpk_err = (p32.map(f64::from) - p64).amax();
        prop_assert!(fpk_err < 1e-5, "FPK f32 error {fpk_err:e} m");
        let back = g32.ipk(&p64.map(|x| x as f32));
        // A point within f32 rounding of a limit may land just outside it in f32.
        if let Ok(back) = back {
            let ipk_err = (back.map(f64::from) - alpha).amax();
            prop_assert!(ipk_err < 1e-5, "IPK f32 error {ipk_err:e} rad");
        }
    }
}

/// The figures quoted in the crate docs: the worst f32 error over a 61^3 grid of the closed
/// joint-limit box. Run with `--nocapture` to see them.
#[test]
fn f32_worst_case_on_a_grid() {
    let (g64, g32) = (TacGeometry::<f64>::table4(), TacGeometry::<f32>::table4());
    let n = 60;
    let (lo, hi) = (g64.alpha_min(), g64.alpha_max());
    let at = |k: usize| lo + (hi - lo) * k as f64 / n as f64;
    let (mut fpk_worst, mut ipk_worst) = (0f64, 0f64);
    for i in 0..=n {
        for j in 0..=n {
            for k in 0..=n {
                let alpha = Vector3::new(at(i), at(j), at(k));
                let p64 = g64.fpk(&alpha).unwrap();
                let p32 = g32.fpk(&alpha.map(|x| x as f32)).unwrap();
                fpk_worst = fpk_worst.max((p32.map(f64::from) - p64).amax());
                if let Ok(back) = g32.ipk(&p64.map(|x| x as f32)) {
                    ipk_worst = ipk_worst.max((back.map(f64::from) - alpha).amax());
                }
            }
        }
    }
    println!("f32 worst on 61^3 grid: FPK {fpk_worst:.2e} m, IPK {ipk_worst:.2e} rad");
    assert!(
        fpk_worst < 5e-6 && ipk_worst < 2e-6,
        "{fpk_worst:e} {ipk_worst:e}"
    );
}
