//! Time-series figures of a simulation, as in the paper's Figs. 8-12 (and 13-14 for the crane
//! and the load), and the sweep figure. Titles name the run (sea state, heading, seed,
//! duration); saturation and time outside compensation are shaded in every time panel.

use super::PlotError;
use super::stacked::{BLUE, GREEN, GREY, Line, ORANGE, PURPLE, Panel, RED, Shade, line, stacked};
use plotters::prelude::RGBColor;
use std::path::Path;
use tac_control::Mode;
use tac_sim::{Metrics, Series, column};

/// The paper's symbol of a series column as `$symbol$` (from the one series description,
/// `tac_sim::SERIES`).
fn sym(name: &'static str) -> String {
    format!("${}$", column(name).map_or(name, |q| q.symbol))
}

/// `$symbol$: description` of a series column, the symbols in the description (words with
/// `_` or `^`, as `|p_d^n - p_c^n|`) marked too.
fn legend(name: &'static str) -> String {
    let mark = |d: &str| {
        d.split(' ')
            .map(|w| {
                let core = w.trim_matches(|c: char| !c.is_alphanumeric() && c != '_' && c != '^');
                if core.contains(['_', '^']) {
                    w.replacen(core, &format!("${core}$"), 1)
                } else {
                    w.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    column(name).map_or_else(
        || name.to_string(),
        |q| format!("${}$: {}", q.symbol, mark(q.description)),
    )
}

/// The title line naming a run: its sea, heading, seed and length, and the span of it shown.
pub fn run_title(m: &Metrics, duration: f64, shown: (f64, f64)) -> String {
    format!(
        "{}: $H_s$ {} m, $T_p$ {} s, waves at {:.0} deg to the vessel, seed {}, {:.0} s run, \
         t = {:.0}-{:.0} s shown",
        m.name, m.hs, m.tp, m.relative_heading_deg, m.seed, duration, shown.0, shown.1
    )
}

/// The window's intervals where `on(i)` holds, as shades.
fn spans(
    s: &Series,
    idx: &[usize],
    on: impl Fn(usize) -> bool,
    color: RGBColor,
    label: &'static str,
) -> Vec<Shade> {
    let mut out = Vec::new();
    let mut start: Option<f64> = None;
    for (n, &i) in idx.iter().enumerate() {
        match (on(i), start) {
            (true, None) => start = Some(s.t[i]),
            (false, Some(a)) => {
                out.push(Shade {
                    from: a,
                    to: s.t[idx[n - 1]],
                    color,
                    label,
                });
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(a), Some(&last)) = (start, idx.last()) {
        out.push(Shade {
            from: a,
            to: s.t[last],
            color,
            label,
        });
    }
    out
}

/// Saturation, faults and time outside compensation in the window, shaded.
fn run_shades(s: &Series, idx: &[usize]) -> Vec<Shade> {
    let mut v = spans(s, idx, |i| s.saturated[i], RED, "reference saturated");
    v.extend(spans(s, idx, |i| s.faults[i] != 0, PURPLE, "sensor fault"));
    v.extend(spans(
        s,
        idx,
        |i| !matches!(s.mode[i], Mode::Compensating),
        GREY,
        "not compensating",
    ));
    v
}

/// Sample indices inside the window [t0, t1].
fn window(s: &Series, t0: f64, t1: f64) -> Vec<usize> {
    (0..s.t.len())
        .filter(|&i| s.t[i] >= t0 && s.t[i] <= t1)
        .collect()
}

fn pick(s: &Series, idx: &[usize], f: impl Fn(usize) -> f64) -> Vec<(f64, f64)> {
    idx.iter().map(|&i| (s.t[i], f(i))).collect()
}

/// One curve of a figure with a panel per component: its label and value for component k.
struct Curve<'a> {
    label: &'a dyn Fn(usize) -> String,
    color: RGBColor,
    dashed: bool,
    /// Value of sample i, component k.
    value: &'a dyn Fn(usize, usize) -> f64,
}

/// A panel per component k in 0..n, each with every curve at k, over the samples `idx`.
fn per_component(
    s: &Series,
    idx: &[usize],
    n: usize,
    y_label: impl Fn(usize) -> String,
    curves: &[Curve<'_>],
) -> Vec<Panel> {
    (0..n)
        .map(|k| {
            Panel::new(
                y_label(k),
                curves
                    .iter()
                    .map(|c| {
                        line(
                            &(c.label)(k),
                            c.color,
                            c.dashed,
                            pick(s, idx, |i| (c.value)(i, k)),
                        )
                    })
                    .collect(),
            )
        })
        .collect()
}

/// Writes the five figures of a run into `dir` (fig08_vessel.png .. fig12_joints.png) for the
/// time window [t0, t1] s, each titled with `run` (`run_title`), and the crane's and the
/// load's when they moved; returns the paths.
pub fn series_figures(
    dir: &Path,
    s: &Series,
    t0: f64,
    t1: f64,
    run: &str,
) -> Result<Vec<std::path::PathBuf>, PlotError> {
    let idx = window(s, t0, t1);
    let shades = run_shades(s, &idx);
    let mut written = Vec::new();
    // Every time panel gets the run's shaded intervals.
    let mut out = |file: &str, what: &str, panels: Vec<Panel>| -> Result<(), PlotError> {
        let path = dir.join(file);
        let panels: Vec<Panel> = panels
            .into_iter()
            .map(|p| Panel {
                shades: shades.clone(),
                ..p
            })
            .collect();
        stacked(&path, &format!("{what}\n{run}"), "t (s)", &panels)?;
        written.push(path);
        Ok(())
    };
    out(
        "fig08_vessel.png",
        "Fig. 8: vessel position and orientation $eta$ in {n}",
        fig08_vessel(s, &idx),
    )?;
    out(
        "fig09_tcp_t.png",
        "Fig. 9: TCP $p_c^t$ and its reference $p_ref^t$ in {t}",
        fig09_tcp_t(s, &idx),
    )?;
    out(
        "fig10_tcp_n.png",
        "Fig. 10: TCP in {n}, compensated $p_c^n$ against uncompensated $p_s^n$",
        fig10_tcp_n(s, &idx),
    )?;
    out(
        "fig11_error.png",
        "Fig. 11: compensated $e_c$ against uncompensated $e_s$ (eq. 61)",
        fig11_error(s, &idx),
    )?;
    out(
        "fig12_joints.png",
        "Fig. 12: joint angles $alpha$ and motor commands $u_alpha$",
        fig12_joints(s, &idx),
    )?;
    // The crane's joints, when they moved (in the loop, or on a path).
    if s.beta_dot.iter().any(|b| b.iter().any(|v| *v != 0.0)) {
        out(
            "fig13_crane.png",
            "crane joint rates, their commands, and the joint angles",
            fig13_crane(s, &idx),
        )?;
    }
    // The load's path around where it should hang, from above and from the side.
    if s.load_n.iter().any(|x| x.iter().any(|v| *v != 0.0)) {
        let path = dir.join("fig14_load.png");
        stacked(
            &path,
            &format!(
                "the load around where it should hang (below the target), and the TCP   |   {run}"
            ),
            "east (top) / north (bottom), mm",
            &fig14_load(s, &idx),
        )?;
        written.push(path);
    }
    Ok(written)
}

/// The axis names of a vector in {n} or {t}.
const AXES: [&str; 3] = ["x", "y", "z"];

/// "x (m)" for axis k.
fn metres(k: usize) -> String {
    format!("{} (m)", AXES[k])
}

/// Fig. 8: eta, a panel per component (angles in degrees).
fn fig08_vessel(s: &Series, idx: &[usize]) -> Vec<Panel> {
    let names = ["x (m)", "y (m)", "z (m)", "φ (deg)", "θ (deg)", "ψ (deg)"];
    let comps = ["x", "y", "z", "phi", "theta", "psi"];
    (0..6)
        .map(|k| {
            Panel::new(
                names[k],
                vec![line(
                    &format!("$eta_{}$", comps[k]),
                    BLUE,
                    false,
                    pick(s, idx, |i| {
                        if k >= 3 {
                            s.eta[i][k].to_degrees()
                        } else {
                            s.eta[i][k]
                        }
                    }),
                )],
            )
        })
        .collect()
}

/// Fig. 9: p_c^t and p_ref^t.
fn fig09_tcp_t(s: &Series, idx: &[usize]) -> Vec<Panel> {
    per_component(
        s,
        idx,
        3,
        metres,
        &[
            Curve {
                label: &|k| format!("{} {}", sym("p_c_t"), AXES[k]),
                color: BLUE,
                dashed: false,
                value: &|i, k| s.p_c_t[i][k],
            },
            Curve {
                label: &|k| format!("{} {}", sym("p_ref_t"), AXES[k]),
                color: ORANGE,
                dashed: true,
                value: &|i, k| s.p_ref_t[i][k],
            },
        ],
    )
}

/// Fig. 10: p_c^n and p_s^n, and the target p_d^n.
fn fig10_tcp_n(s: &Series, idx: &[usize]) -> Vec<Panel> {
    per_component(
        s,
        idx,
        3,
        metres,
        &[
            Curve {
                label: &|k| format!("{} {} (uncompensated)", sym("p_s_n"), AXES[k]),
                color: ORANGE,
                dashed: false,
                value: &|i, k| s.p_s_n[i][k],
            },
            Curve {
                label: &|k| format!("{} {} (compensated)", sym("p_c_n"), AXES[k]),
                color: BLUE,
                dashed: false,
                value: &|i, k| s.p_c_n[i][k],
            },
            Curve {
                label: &|k| format!("{} {}", sym("p_d_n"), AXES[k]),
                color: GREY,
                dashed: true,
                value: &|i, k| s.p_d_n[i][k],
            },
        ],
    )
}

/// Fig. 11: e_c and e_s, on a log scale (they differ a hundredfold), then e_c alone.
fn fig11_error(s: &Series, idx: &[usize]) -> Vec<Panel> {
    vec![
        Panel {
            log_y: true,
            ..Panel::new(
                "error (mm, log scale)",
                vec![
                    line(
                        &legend("e_s"),
                        ORANGE,
                        false,
                        pick(s, idx, |i| s.e_s[i] * 1e3),
                    ),
                    line(
                        &legend("e_c"),
                        BLUE,
                        false,
                        pick(s, idx, |i| s.e_c[i] * 1e3),
                    ),
                ],
            )
        },
        Panel::new(
            "compensated error (mm)",
            vec![line(
                "$e_c$ (compensated)",
                BLUE,
                false,
                pick(s, idx, |i| s.e_c[i] * 1e3),
            )],
        ),
    ]
}

/// Fig. 12: alpha and u.
fn fig12_joints(s: &Series, idx: &[usize]) -> Vec<Panel> {
    per_component(
        s,
        idx,
        3,
        |k| format!("joint {} (deg)", k + 1),
        &[
            Curve {
                label: &|k| format!("$alpha_{}$", k + 1),
                color: BLUE,
                dashed: false,
                value: &|i, k| s.alpha[i][k].to_degrees(),
            },
            Curve {
                label: &|k| format!("$u_alpha{}$", k + 1),
                color: ORANGE,
                dashed: true,
                value: &|i, k| s.u[i][k].to_degrees(),
            },
        ],
    )
}

/// The crane's joint rates, their commands, and the joint angles' change.
fn fig13_crane(s: &Series, idx: &[usize]) -> Vec<Panel> {
    let names = ["slew $beta_0$", "luff $beta_1$", "jib $beta_2$"];
    let mut panels = per_component(
        s,
        idx,
        3,
        |k| format!("{} (deg/s)", names[k]),
        &[
            Curve {
                label: &|k| format!("{} rate", names[k]),
                color: BLUE,
                dashed: false,
                value: &|i, k| s.beta_dot[i][k].to_degrees(),
            },
            Curve {
                label: &|k| format!("{} rate command", names[k]),
                color: ORANGE,
                dashed: true,
                value: &|i, k| s.beta_dot_cmd[i][k].to_degrees(),
            },
        ],
    );
    panels.push(Panel::new(
        "angle change (deg)",
        (0..3)
            .map(|k| {
                let b0 = idx.first().map_or(0.0, |&i| s.beta[i][k]);
                line(
                    names[k],
                    [BLUE, ORANGE, GREEN][k],
                    false,
                    pick(s, idx, |i| (s.beta[i][k] - b0).to_degrees()),
                )
            })
            .collect(),
    ));
    panels
}

/// The load's path around where it should hang (from above, from the side), and the TCP's.
fn fig14_load(s: &Series, idx: &[usize]) -> Vec<Panel> {
    let mm = |i: usize, k: usize| s.load_error_n[i][k] * 1e3;
    let tcp = |i: usize, k: usize| (s.p_c_n[i][k] - s.p_d_n[i][k]) * 1e3;
    // A view: the load's and the TCP's (horizontal axis, vertical axis) components.
    let view = |y_label: &str, label: &str, (h, v): (usize, usize)| {
        Panel::new(
            y_label,
            vec![
                Line {
                    label: label.into(),
                    color: BLUE,
                    dashed: false,
                    points: idx.iter().map(|&i| (mm(i, h), mm(i, v))).collect(),
                },
                Line {
                    label: "TCP".into(),
                    color: ORANGE,
                    dashed: true,
                    points: idx.iter().map(|&i| (tcp(i, h), tcp(i, v))).collect(),
                },
            ],
        )
    };
    vec![
        view("north (mm)", "load, from above (x: east, mm)", (1, 0)),
        view("down (mm)", "load, from the side (x: north, mm)", (0, 2)),
    ]
}
