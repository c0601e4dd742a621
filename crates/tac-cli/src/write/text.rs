//! Files of a run: the time series as CSV, the metrics as JSON, a one-screen summary.

use std::fmt::Write as _;
use tac_sim::{Metrics, SERIES, Series, Values};

/// The CSV header: one column per component of each quantity of [`SERIES`], named with its
/// unit (`t_s`, `eta_x_m`, ..., `p_c_n_z_m`, `e_c_m`, `alpha_1_rad`, `mode`).
pub fn series_header() -> String {
    SERIES
        .iter()
        .flat_map(|q| q.columns())
        .collect::<Vec<_>>()
        .join(",")
}

/// Decimals a CSV value of `unit` is written with: 1 us, 0.1 um, 10 nrad (1e-8 rad/s),
/// below the simulation's own error (`--format parquet` or `netcdf` keep every bit).
fn decimals(unit: &str) -> usize {
    match unit {
        "s" => 6,
        "m" => 7,
        _ => 8,
    }
}

/// The series' rows as CSV (one line per sample, no header; modes by name, flags 0/1;
/// numbers at the resolution of [`decimals`]).
pub fn series_rows(s: &Series) -> String {
    let mut out = String::with_capacity(s.len() * 400);
    let columns: Vec<(Values<'_>, &tac_sim::Column)> =
        SERIES.iter().map(|q| ((q.values)(s), q)).collect();
    // Fixed decimals, trailing zeros dropped ("0", "-20.620831", "0.0127"); -0 is written 0.
    let num = |out: &mut String, sep: &str, x: f64, unit: &str| {
        out.push_str(sep);
        let start = out.len();
        let _ = write!(out, "{x:.*}", decimals(unit));
        if out[start..].contains('.') {
            let keep = out.trim_end_matches('0').trim_end_matches('.').len();
            out.truncate(keep);
        }
        if &out[start..] == "-0" {
            out.truncate(start);
            out.push('0');
        }
    };
    for i in 0..s.len() {
        for (j, (v, q)) in columns.iter().enumerate() {
            let sep = if j == 0 { "" } else { "," };
            match v {
                Values::Scalar(x) => num(&mut out, sep, x[i], q.unit(0)),
                Values::Vec3(x) => {
                    for (k, &c) in x[i].iter().enumerate() {
                        num(&mut out, if k == 0 { sep } else { "," }, c, q.unit(k));
                    }
                }
                Values::Vec6(x) => {
                    for (k, &c) in x[i].iter().enumerate() {
                        num(&mut out, if k == 0 { sep } else { "," }, c, q.unit(k));
                    }
                }
                Values::Mode(x) => {
                    let _ = write!(out, "{sep}{}", x[i].as_str());
                }
                Values::Bits(x) => {
                    let _ = write!(out, "{sep}{}", x[i]);
                }
                Values::Flag(x) => {
                    let _ = write!(out, "{sep}{}", u8::from(x[i]));
                }
            }
        }
        out.push('\n');
    }
    out
}

/// The metrics as pretty JSON.
/// The metrics as pretty JSON, with a `units` object beside them: each key (dotted for nested
/// fields, a prefix for a statistic's keys) and its UDUNITS unit, from `tac_sim::METRIC_UNITS`.
/// A reader of the metrics alone ignores it (unknown fields are skipped).
pub fn metrics_json(m: &Metrics) -> String {
    let mut v = serde_json::to_value(m).unwrap_or_default();
    let units: serde_json::Map<String, serde_json::Value> = tac_sim::METRIC_UNITS
        .iter()
        .map(|u| (u.key.to_string(), u.unit.into()))
        .collect();
    if let Some(o) = v.as_object_mut() {
        o.insert("units".into(), units.into());
    }
    serde_json::to_string_pretty(&v).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// A few lines for the terminal.
pub fn summary(m: &Metrics) -> String {
    let mm = |x: f64| x * 1e3;
    format!(
        "{name}: Hs {hs} m, Tp {tp} s, waves at {beta:.0} deg to the vessel, seed {seed}, {ev:.0} s evaluated\n\
         vessel:         heave RMS {heave:.3} m, roll RMS {roll:.2} deg, pitch RMS {pitch:.2} deg\n\
         uncompensated:  e_s RMS {srms:.1} mm, p95 {sp95:.1} mm, max {smax:.1} mm\n\
         compensated:    e_c RMS {crms:.2} mm, p95 {cp95:.2} mm, max {cmax:.2} mm  (RMS reduced {red:.2} %)\n\
         workspace:      min margin {margin:.3} m, saturated {sat:.2} s ({satp:.3} %), commands clipped {clip:.2} s\n\
         sensors:        fault {fault:.2} s, not compensating {nc:.2} s; non-finite commands {nf}, unreachable {un}, claimed but off the reference {ut:.2} s{crane}{load}",
        name = m.name,
        hs = m.hs,
        tp = m.tp,
        beta = m.relative_heading_deg,
        seed = m.seed,
        ev = m.evaluated,
        heave = m.heave_rms,
        roll = m.roll_rms_deg,
        pitch = m.pitch_rms_deg,
        srms = mm(m.e_s.norm.rms),
        sp95 = mm(m.e_s.norm.p95),
        smax = mm(m.e_s.norm.max),
        crms = mm(m.e_c.norm.rms),
        cp95 = mm(m.e_c.norm.p95),
        cmax = mm(m.e_c.norm.max),
        red = m.reduction_percent,
        margin = m.min_margin,
        sat = m.saturated_time,
        satp = 100.0 * m.saturated_fraction,
        clip = m.clipped_time,
        fault = m.fault_time,
        nc = m.not_compensating_time,
        nf = m.non_finite_commands,
        un = m.unreachable_commands,
        ut = m.untracked_time,
        crane = crane_line(m),
        load = load_line(m),
    )
}

/// The load's line of the summary ("" without a load).
fn load_line(m: &Metrics) -> String {
    let l = &m.load;
    if !l.present {
        return String::new();
    }
    format!(
        "\nload:           error RMS {:.2} mm, p95 {:.2} mm, max {:.2} mm; sway RMS {:.3} deg, max {:.3} deg; anti-sway offset RMS {:.1} mm, max {:.1} mm",
        l.error.norm.rms * 1e3,
        l.error.norm.p95 * 1e3,
        l.error.norm.max * 1e3,
        l.sway_deg.rms,
        l.sway_deg.max,
        l.offset.rms * 1e3,
        l.offset.max * 1e3
    )
}

/// The crane-in-the-loop line of the summary ("" when the crane is not in the loop).
fn crane_line(m: &Metrics) -> String {
    let c = &m.crane;
    if !c.in_loop {
        return String::new();
    }
    let pct = |v: [f64; 3]| v.map(|x| format!("{:.0}", 100.0 * x)).join("/");
    format!(
        "\ncrane in loop:  rate use (slew/luff/jib) max {} %, RMS {} %; acceleration use max {} %; limited {:.2} s; over a limit {}",
        pct(c.rate_use),
        pct(c.rate_use_rms),
        pct(c.accel_use),
        c.limited_time,
        c.over_limit
    )
}

/// Two sweeps over the same H_s list side by side (the TAC alone, the crane in the loop):
/// e_c RMS, p95, max, saturated time, and the crane's largest rate use.
pub fn compare_table(
    (alone, onset_alone): &(Vec<Metrics>, Option<(f64, f64)>),
    (crane, onset_crane): &(Vec<Metrics>, Option<(f64, f64)>),
) -> String {
    let mut out = String::from(
        "| Hs (m) | alone: e_c RMS (mm) | p95 (mm) | max (mm) | saturated (s) | crane in loop: e_c RMS (mm) | p95 (mm) | max (mm) | saturated (s) | rate use slew/luff/jib (%) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    let grid = |rows: &[Metrics]| -> Vec<Metrics> {
        // The onset search adds probes between the grid values; the table shows the grid.
        rows.iter()
            .filter(|m| ((m.hs * 2.0).round() - m.hs * 2.0).abs() < 1e-9)
            .cloned()
            .collect()
    };
    let (a, c) = (grid(alone), grid(crane));
    for (x, y) in a.iter().zip(&c) {
        let use_ = y
            .crane
            .rate_use
            .map(|u| format!("{:.0}", 100.0 * u))
            .join("/");
        let _ = writeln!(
            out,
            "| {:.1} | {:.2} | {:.2} | {:.1} | {:.2} | {:.2} | {:.2} | {:.1} | {:.2} | {use_} |",
            x.hs,
            x.e_c.norm.rms * 1e3,
            x.e_c.norm.p95 * 1e3,
            x.e_c.norm.max * 1e3,
            x.saturated_time,
            y.e_c.norm.rms * 1e3,
            y.e_c.norm.p95 * 1e3,
            y.e_c.norm.max * 1e3,
            y.saturated_time,
        );
    }
    let onset = |o: &Option<(f64, f64)>| {
        o.map_or("no saturation".to_string(), |(lo, hi)| {
            format!("between {lo:.2} and {hi:.2} m")
        })
    };
    let _ = write!(
        out,
        "saturation onset: the TAC alone {}, the crane in the loop {}",
        onset(onset_alone),
        onset(onset_crane)
    );
    out
}

/// A sweep's rows as CSV.
pub fn sweep_csv(rows: &[Metrics]) -> String {
    let mut out = String::from(
        "hs_m,tp_s,relative_heading_deg,seed,e_s_rms_m,e_s_max_m,e_c_rms_m,e_c_p95_m,e_c_max_m,reduction_percent,min_margin_m,saturated_s,saturated_fraction,clipped_s,crane_in_loop,crane_rate_use_slew,crane_rate_use_luff,crane_rate_use_jib,crane_limited_s\n",
    );
    for m in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            m.hs,
            m.tp,
            m.relative_heading_deg,
            m.seed,
            m.e_s.norm.rms,
            m.e_s.norm.max,
            m.e_c.norm.rms,
            m.e_c.norm.p95,
            m.e_c.norm.max,
            m.reduction_percent,
            m.min_margin,
            m.saturated_time,
            m.saturated_fraction,
            m.clipped_time,
            m.crane.in_loop,
            m.crane.rate_use[0],
            m.crane.rate_use[1],
            m.crane.rate_use[2],
            m.crane.limited_time
        );
    }
    out
}

/// A sweep as a markdown table for the terminal.
pub fn sweep_table(rows: &[Metrics]) -> String {
    let mut out = String::from(
        "| Hs (m) | Tp (s) | beta (deg) | seed | e_s RMS (mm) | e_c RMS (mm) | e_c max (mm) | min margin (m) | saturated (s) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for m in rows {
        let _ = writeln!(
            out,
            "| {:.2} | {:.1} | {:.0} | {} | {:.1} | {:.2} | {:.2} | {:.3} | {:.2} |",
            m.hs,
            m.tp,
            m.relative_heading_deg,
            m.seed,
            m.e_s.norm.rms * 1e3,
            m.e_c.norm.rms * 1e3,
            m.e_c.norm.max * 1e3,
            m.min_margin,
            m.saturated_time
        );
    }
    out
}
