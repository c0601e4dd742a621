//! The page: the template, the vendored three.js and OrbitControls, the view's script and the
//! scene's data in one file. The frames go in as base64 of little-endian float32 (times and
//! errors as float64), the rest as JSON; `<` is escaped in the JSON so no text of the run's
//! (its name) can close the script element.

use crate::scene::{FRAME, LAYOUT, Scene};
use base64::Engine as _;
use serde_json::{Value, json};
use tac_control::{Faults, Mode};
use tac_sim::Metrics;

const TEMPLATE: &str = include_str!("../assets/view.html");
const SCRIPT: &str = include_str!("../assets/view.js");
const THREE: &str = include_str!("../vendor/three/three.min.js");
const ORBIT: &str = include_str!("../vendor/three/OrbitControls.js");

fn b64(bytes: &[u8]) -> String {
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

fn f32s(v: impl Iterator<Item = f32>) -> String {
    b64(&v.flat_map(f32::to_le_bytes).collect::<Vec<u8>>())
}

fn f64s(v: impl Iterator<Item = f64>) -> String {
    b64(&v.flat_map(f64::to_le_bytes).collect::<Vec<u8>>())
}

/// The run's key figures for the header, as (label, value) pairs.
fn key_figures(m: &Metrics) -> Vec<(String, String)> {
    let mm = |x: f64| format!("{:.2} mm", x * 1e3);
    let mut out = vec![
        ("e_c RMS".to_string(), mm(m.e_c.norm.rms)),
        ("e_c max".to_string(), mm(m.e_c.norm.max)),
        ("e_s RMS".to_string(), mm(m.e_s.norm.rms)),
        (
            "reduction".to_string(),
            format!("{:.2} %", m.reduction_percent),
        ),
        (
            "saturated".to_string(),
            format!("{:.2} s", m.saturated_time),
        ),
        ("fault".to_string(), format!("{:.2} s", m.fault_time)),
        (
            "not compensating".to_string(),
            format!("{:.2} s", m.not_compensating_time),
        ),
    ];
    if m.load.present {
        out.push(("load error RMS".to_string(), mm(m.load.error.norm.rms)));
    }
    out
}

/// The scene's data as the page reads it.
fn data(scene: &Scene, metrics: Option<&Metrics>) -> Value {
    let f = &scene.fixed;
    json!({
        "name": scene.name,
        "duration": scene.duration,
        "settle": scene.settle,
        "stride": scene.stride,
        "count": scene.frames.len(),
        "start": scene.start,
        "notes": scene.notes,
        "frame_len": FRAME,
        "layout": LAYOUT.iter().map(|(k, v)| (k.to_string(), json!(v))).collect::<serde_json::Map<_, _>>(),
        "frames": f32s(scene.frames.iter().flat_map(|fr| fr.iter().copied())),
        "t": f64s(scene.samples.iter().map(|s| s.t)),
        "e_c": f64s(scene.samples.iter().map(|s| s.e_c)),
        "e_s": f64s(scene.samples.iter().map(|s| s.e_s)),
        "peaks": f32s(scene.peaks.iter().flat_map(|p| p.iter().copied())),
        "mode": b64(&scene.samples.iter().map(|s| s.mode.code()).collect::<Vec<u8>>()),
        "faults": b64(&scene.samples.iter().flat_map(|s| s.faults.to_le_bytes()).collect::<Vec<u8>>()),
        "saturated": b64(&scene.samples.iter().map(|s| u8::from(s.saturated)).collect::<Vec<u8>>()),
        "mode_names": Mode::ALL.iter().map(|m| m.as_str()).collect::<Vec<_>>(),
        "fault_names": Faults::all().iter_names().map(|(n, b)| json!([b.bits(), n.to_lowercase()])).collect::<Vec<_>>(),
        "hull": {
            "lpp": f.hull.lpp, "breadth": f.hull.breadth, "draught": f.hull.draught,
            "freeboard": f.hull.freeboard, "source": f.hull.source,
        },
        "tac": {
            "pivots_t": f.pivots_t, "rod_offsets_t": f.rod_offsets_t, "axes_t": f.axes_t,
            "l_a": f.l_a, "l_r": f.l_r,
        },
        "workspace_t": { "vertices": f.workspace_t.0, "triangles": f.workspace_t.1 },
        "load": f.load,
        "sea": f.sea.as_ref().map(|s| json!({
            "components": s.components, "variance_share": s.variance_share, "of": s.of,
        })),
        "figures": metrics.map(key_figures).unwrap_or_default(),
        "version": env!("CARGO_PKG_VERSION"),
    })
}

/// Escapes text for HTML.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The template's markers, in the order they appear in it.
const MARKERS: [&str; 5] = [
    "{{TITLE}}",
    "/*{{THREE}}*/",
    "/*{{ORBIT}}*/",
    "{{DATA}}",
    "/*{{VIEW}}*/",
];

/// The self-contained page of `scene`.
pub fn html(scene: &Scene, metrics: Option<&Metrics>) -> String {
    let json = data(scene, metrics).to_string().replace('<', "\\u003c");
    let values = [
        escape(&scene.name),
        THREE.into(),
        ORBIT.into(),
        json,
        SCRIPT.into(),
    ];
    // Each marker replaced once, in the template only (never inside what went in before it).
    let mut out =
        String::with_capacity(TEMPLATE.len() + values.iter().map(String::len).sum::<usize>());
    let mut rest = TEMPLATE;
    for (marker, value) in MARKERS.iter().zip(&values) {
        if let Some((before, after)) = rest.split_once(marker) {
            out.push_str(before);
            out.push_str(value);
            rest = after;
        }
    }
    out.push_str(rest);
    out
}
