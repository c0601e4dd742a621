//! The suspended load's dynamics against independent results: the small-angle period
//! 2 pi sqrt(L/g), the exact large-angle period 4 sqrt(L/g) K(sin(theta_0/2)) (K by the
//! arithmetic-geometric mean), energy conservation, and a load hanging straight down.

use nalgebra::Vector3;
use tac_sim::load::{Drive, Pendulum};

const G: f64 = tac_sea::G;

fn still(p: Vector3<f64>, length: f64) -> Drive {
    Drive {
        p,
        v: Vector3::zeros(),
        a: Vector3::zeros(),
        length: (length, 0.0, 0.0),
        wind: Vector3::zeros(),
    }
}

/// The complete elliptic integral of the first kind K(k) = pi / (2 AGM(1, sqrt(1 - k^2))).
fn ellip_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    for _ in 0..30 {
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        a = an;
        b = bn;
    }
    std::f64::consts::PI / (2.0 * a)
}

/// The mean period from the upward zero crossings of the north displacement.
fn period(theta0: f64, length: f64, swings: usize) -> f64 {
    let p = Vector3::zeros();
    let mut load = Pendulum::hanging(p, length, [theta0, 0.0], 1000.0);
    let (dt, drive) = (0.005, still(p, length));
    let mut crossings = Vec::new();
    let (mut t, mut prev) = (0.0, load.x.x);
    while crossings.len() < swings + 1 {
        load.step(&drive, dt, 5);
        t += dt;
        if prev < 0.0 && load.x.x >= 0.0 {
            crossings.push(t - dt * load.x.x / (load.x.x - prev));
        }
        prev = load.x.x;
    }
    (crossings[swings] - crossings[0]) / swings as f64
}

#[test]
fn small_angle_period() {
    let l = 20.0;
    let t = period(0.5f64.to_radians(), l, 10);
    let t0 = 2.0 * std::f64::consts::PI * (l / G).sqrt();
    println!("period {t} s, 2 pi sqrt(L/g) = {t0} s");
    assert!((t / t0 - 1.0).abs() < 1e-3);
}

#[test]
fn large_angle_period_is_the_elliptic_integral() {
    let (l, theta0) = (20.0, 30f64.to_radians());
    let t = period(theta0, l, 10);
    let exact = 4.0 * (l / G).sqrt() * ellip_k((theta0 / 2.0).sin());
    println!("period at 30 deg {t} s, exact {exact} s");
    assert!((t / exact - 1.0).abs() < 1e-3);
    // And not the small-angle one (1.7 % longer).
    assert!(t > 1.01 * 2.0 * std::f64::consts::PI * (l / G).sqrt());
}

#[test]
fn energy_is_conserved_over_ten_minutes() {
    let (l, theta0, m) = (20.0, 5f64.to_radians(), 5000.0);
    let p = Vector3::zeros();
    let mut load = Pendulum::hanging(p, l, [theta0, 0.02], m);
    let e0 = load.energy();
    let swing = m * G * l * (1.0 - theta0.cos());
    let drive = still(p, l);
    let mut worst = 0.0f64;
    for _ in 0..60_000 {
        load.step(&drive, 0.01, 10);
        worst = worst.max((load.energy() - e0).abs());
    }
    println!("energy drift {:.3e} of the swing energy", worst / swing);
    assert!(worst / swing < 1e-6);
}

#[test]
fn a_still_load_hangs_straight_down() {
    let p = Vector3::new(3.0, -2.0, -30.0);
    let mut load = Pendulum::hanging(p, 15.0, [0.0, 0.0], 2000.0);
    for _ in 0..6_000 {
        load.step(&still(p, 15.0), 0.01, 10);
    }
    assert!((load.x - (p + Vector3::new(0.0, 0.0, 15.0))).norm() < 1e-9);
    assert!(load.sway(&p).abs() < 1e-9);
}

mod in_the_loop {
    use tac_sim::{Load, Metrics, Scenario, simulate};

    fn with_load(hs: f64, sway_deg: f64, anti_sway: bool, duration: f64) -> Scenario {
        let mut s = Scenario::paper();
        s.sea.hs = hs;
        s.duration = duration;
        s.load = Some(Load {
            initial_sway_deg: [sway_deg, 0.0],
            ..Load::default()
        });
        s.control.anti_sway = anti_sway;
        s
    }

    /// The sway (deg) over time, sampled at the series rate.
    fn sway(s: &Scenario) -> (Vec<f64>, Vec<f64>, Metrics) {
        let r = simulate(s, &mut |_| {}).unwrap();
        let sway = r.series.sway.iter().map(|x| x.to_degrees()).collect();
        (r.series.t, sway, r.metrics)
    }

    /// The largest sway from `from` s on.
    fn peak_after(t: &[f64], sway: &[f64], from: f64) -> f64 {
        t.iter()
            .zip(sway)
            .filter(|(t, _)| **t >= from)
            .map(|(_, s)| s.abs())
            .fold(0.0, f64::max)
    }

    /// A 5 deg sway on a 20 m wire (period 8.97 s) decays below 0.5 deg within two periods
    /// with the load-aware mode, in calm water and at Hs 2 m; without it, it does not decay.
    #[test]
    fn initial_sway_decays_within_two_periods() {
        let two_periods = 2.0 * 2.0 * std::f64::consts::PI * (20.0 / tac_sea::G).sqrt();
        for hs in [0.0, 2.0] {
            // The blend in takes ramp_time (2 s): anti-sway acts from then on.
            let (t, s, m) = sway(&with_load(hs, 5.0, true, 60.0));
            let after = peak_after(&t, &s, 2.0 + two_periods);
            println!("Hs {hs}: sway after two periods {after:.3} deg (load-aware)");
            assert!(after < 0.5, "Hs {hs}: {after} deg");
            assert_eq!(m.non_finite_commands + m.unreachable_commands, 0);
            let (t, s, _) = sway(&with_load(hs, 5.0, false, 60.0));
            let after = peak_after(&t, &s, 2.0 + two_periods);
            println!("Hs {hs}: sway after two periods {after:.3} deg (TAC compensating only)");
            assert!(after > 2.0, "without anti-sway the sway stays: {after}");
        }
    }

    /// The paper's scenario with a load on 20 m of wire (pendulum period near the waves'):
    /// compensating the TCP alone leaves the load swinging by decimetres; the load-aware mode
    /// keeps the load's position error below today's TCP e_c of the TAC alone (14.9 mm RMS).
    #[test]
    fn hs_3_near_resonance() {
        let alone = simulate(&Scenario::paper(), &mut |_| {}).unwrap().metrics;
        let (_, _, plain) = sway(&with_load(3.0, 0.0, false, 1200.0));
        let (_, _, aware) = sway(&with_load(3.0, 0.0, true, 1200.0));
        let (ep, ea) = (plain.load.error.norm.rms, aware.load.error.norm.rms);
        println!(
            "Hs 3, 20 m wire: load error RMS {:.1} mm without anti-sway ({:.1}x the TCP's e_c {:.2} mm), {:.2} mm with; anti-sway offset RMS {:.1} mm, max {:.1} mm",
            ep * 1e3,
            ep / plain.e_c.norm.rms,
            plain.e_c.norm.rms * 1e3,
            ea * 1e3,
            aware.load.offset.rms * 1e3,
            aware.load.offset.max * 1e3
        );
        assert!(plain.load.present && aware.load.present && !alone.load.present);
        assert!(ep > 10.0 * plain.e_c.norm.rms);
        assert!(
            ea <= alone.e_c.norm.rms,
            "{ea} against {}",
            alone.e_c.norm.rms
        );
        // With a real wire-angle sensor: 0.05 deg of noise, 5 ms late.
        let mut noisy = with_load(3.0, 0.0, true, 1200.0);
        noisy.sensors.sway_noise_deg = 0.05;
        noisy.sensors.sway_delay = 0.005;
        let (_, _, n) = sway(&noisy);
        println!(
            "with a noisy, late sensor: load error RMS {:.2} mm",
            n.load.error.norm.rms * 1e3
        );
        assert!(n.load.error.norm.rms <= alone.e_c.norm.rms);
    }
}

/// An elastic wire settles stretched by m g L / (E A); a steady wind F turns the wire by
/// atan(F / (m g)); the winch pays out to its target within its rate limit.
#[test]
fn elastic_wire_wind_and_winch() {
    use tac_sim::load::{Elastic, Winch};
    let (m, l, ea) = (5000.0, 20.0, 2.0e7);
    let p = Vector3::zeros();
    let mut load = Pendulum::hanging(p, l, [0.0, 0.0], m);
    load.elastic = Some(Elastic { ea, zeta: 0.5 });
    for _ in 0..20_000 {
        load.step(&still(p, l), 0.001, 4);
    }
    let stretch = load.x.z - l;
    let expect = m * G * l / ea;
    println!("static stretch {stretch:.6e} m, m g L / EA = {expect:.6e} m");
    assert!((stretch / expect - 1.0).abs() < 1e-4);

    let f = 2000.0;
    let mut load = Pendulum::hanging(p, l, [0.0, 0.0], m);
    let mut windy = still(p, l);
    windy.wind = Vector3::new(0.0, f, 0.0);
    for _ in 0..40_000 {
        // Light damping by a drag-like force so that the swing settles.
        windy.wind = Vector3::new(0.0, f, 0.0) - load.v * 2000.0;
        load.step(&windy, 0.01, 5);
    }
    let angle = load.sway(&p);
    println!(
        "wind deflection {:.5} rad, atan(F / mg) = {:.5} rad",
        angle,
        (f / (m * G)).atan()
    );
    assert!((angle - (f / (m * G)).atan()).abs() < 1e-5);

    let mut winch = Winch {
        length: 20.0,
        rate: 0.0,
        rate_max: 0.5,
        accel_max: 0.5,
    };
    let mut t = 0.0f64;
    while (winch.length - 25.0).abs() > 1e-3 || winch.rate.abs() > 1e-3 {
        let (_, _, a) = winch.plan(25.0, 0.01);
        winch.advance(a, 0.01);
        assert!(winch.rate.abs() <= 0.5 + 1e-9 && a.abs() <= 0.5 + 1e-12);
        t += 0.01;
        assert!(t < 30.0, "winch never arrived: {} m", winch.length);
    }
    // 5 m at 0.5 m/s with 1 s to speed up and 1 s to stop: 11 s.
    println!("winch: 5 m paid out in {t:.2} s");
    assert!((t - 11.0).abs() < 0.5);
}
