//! Rust source for a conservative hull's tables, as committed in
//! `crates/tac-kinematics/src/workspace/table4.rs`.

use super::conservative::{ConservativeHull, ConservativeParams};
use super::polytope::Polytope;
use core::fmt::Write;

/// The module source: f64 and f32 statics of the same tables (unsuffixed literals, rounded by
/// the compiler for f32), the home point and constructors. Deterministic: the same hull gives
/// the same text.
pub fn rust_tables(hull: &ConservativeHull, params: &ConservativeParams, command: &str) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail.
    header(&mut s, hull, params, command);
    constants(&mut s, hull);
    literal_macros(&mut s, &hull.polytope);
    statics(&mut s, &hull.polytope);
    constructors(&mut s);
    s
}

/// The module's documentation: how to regenerate it and what it was built from.
fn header(w: &mut String, hull: &ConservativeHull, params: &ConservativeParams, command: &str) {
    let p = &hull.polytope;
    let _ = writeln!(
        w,
        "//! Conservative workspace hull of the Table 4 TAC: generated, do not edit."
    );
    let _ = writeln!(w, "//!");
    let _ = writeln!(
        w,
        "//! Regenerate with `{command}`; the test `committed_table4_hull_is_current` (tac-workspace)"
    );
    let _ = writeln!(
        w,
        "//! fails when this file is stale. Every point inside is reachable (knee-out IPK inside the"
    );
    let _ = writeln!(
        w,
        "//! joint limits); see `tac_workspace::conservative_hull` for the method."
    );
    let _ = writeln!(w, "//!");
    let _ = writeln!(
        w,
        "//! Built from {} directions ({} carry a face), {} boundary samples, margin {:.6} m (L = {:.6} m/rad),",
        hull.directions,
        p.planes().len(),
        hull.samples,
        hull.margin,
        hull.lipschitz
    );
    let _ = writeln!(
        w,
        "//! bottom cut {}; {} growth sweeps, {} check cuts.",
        params
            .bottom_x
            .map_or("none".to_string(), |x| format!("x_t = {x} m")),
        hull.sweeps,
        hull.check_cuts
    );
    let _ = writeln!(
        w,
        "//! f32 tables round by < 1e-6 m, far inside the margin's safety factor."
    );
    let _ = writeln!(w);
}

/// The imports and the home point, clearance, volume and margin.
fn constants(w: &mut String, hull: &ConservativeHull) {
    let p = &hull.polytope;
    let _ = writeln!(w, "use super::{{ConvexHull, Planes}};");
    let _ = writeln!(w);
    let _ = writeln!(
        w,
        "/// x_d of the TCP home p_d^t = [x_d, 0, 0], m: the x_t-axis point farthest from the workspace"
    );
    let _ = writeln!(w, "/// boundary.");
    let _ = writeln!(w, "pub const X_D: f64 = {:?};", hull.home.x_d);
    let _ = writeln!(
        w,
        "/// Distance from the home to the workspace boundary, m."
    );
    let _ = writeln!(w, "pub const HOME_CLEARANCE: f64 = {:?};", hull.home.margin);
    let _ = writeln!(w, "/// Volume of the hull, m^3.");
    let _ = writeln!(w, "pub const VOLUME: f64 = {:?};", p.volume());
    let _ = writeln!(
        w,
        "/// Clearance every sampled boundary point keeps from the hull, m."
    );
    let _ = writeln!(w, "pub const MARGIN: f64 = {:?};", hull.margin);
    let _ = writeln!(w);
}

/// A macro per plane column and for the vertices holding the literals, so that the f64 and
/// f32 statics are the same literals.
fn literal_macros(w: &mut String, p: &Polytope) {
    let planes = p.planes();
    for (c, name) in ["n_x", "n_y", "n_z", "d"].iter().enumerate() {
        let _ = writeln!(w, "#[rustfmt::skip]\nmacro_rules! {name} {{");
        let _ = writeln!(w, "    () => {{ [");
        for pl in planes {
            let _ = writeln!(w, "        {:?},", pl[c]);
        }
        let _ = writeln!(w, "    ] }};");
        let _ = writeln!(w, "}}");
        let _ = writeln!(w);
    }
    let _ = writeln!(w, "#[rustfmt::skip]\nmacro_rules! vertices {{");
    let _ = writeln!(w, "    () => {{ [");
    for v in p.vertices() {
        let _ = writeln!(w, "        [{:?}, {:?}, {:?}],", v[0], v[1], v[2]);
    }
    let _ = writeln!(w, "    ] }};");
    let _ = writeln!(w, "}}");
    let _ = writeln!(w);
}

/// The f64 and f32 statics of the planes, vertices and face tables.
fn statics(w: &mut String, p: &Polytope) {
    let planes = p.planes();
    let (np, nv) = (planes.len(), p.vertices().len());
    let columns = [
        (
            "N_X",
            "x components of the face planes' unit outward normals: inside is",
        ),
        (
            "N_Y",
            "y components (inside: N_X p_x + N_Y p_y + N_Z p_z <= D, m, {t}).",
        ),
        ("N_Z", "z components."),
        ("D", "Offsets, m."),
    ];
    for (k, (name, doc)) in columns.iter().enumerate() {
        let mac = name.to_lowercase();
        let doc = if k == 0 {
            format!("{doc} N_X p_x + N_Y p_y + N_Z p_z <= D.")
        } else {
            doc.to_string()
        };
        let _ = writeln!(
            w,
            "/// {doc}\n#[rustfmt::skip]\npub static {name}: [f64; {np}] = {mac}!();"
        );
        let _ = writeln!(
            w,
            "/// [`{name}`] in f32 (the same literals, rounded by the compiler).\n#[rustfmt::skip]\n#[allow(clippy::excessive_precision)]\npub static {name}_F32: [f32; {np}] = {mac}!();"
        );
    }
    let _ = writeln!(w, "/// Hull vertices, m.");
    let _ = writeln!(
        w,
        "#[rustfmt::skip]\npub static VERTICES: [[f64; 3]; {nv}] = vertices!();"
    );
    let _ = writeln!(w, "/// [`VERTICES`] in f32.");
    let _ = writeln!(
        w,
        "#[rustfmt::skip]\n#[allow(clippy::excessive_precision)]\npub static VERTICES_F32: [[f32; 3]; {nv}] = vertices!();"
    );
    let list = |xs: &[u16]| xs.iter().map(u16::to_string).collect::<Vec<_>>().join(", ");
    let _ = writeln!(
        w,
        "/// Face k's vertices are `FACE_VERTICES[FACE_START[k]..FACE_START[k + 1]]`."
    );
    let _ = writeln!(
        w,
        "#[rustfmt::skip]\npub static FACE_START: [u16; {}] = [{}];",
        p.face_start().len(),
        list(p.face_start())
    );
    let _ = writeln!(
        w,
        "/// Vertex indices of each face, counter-clockwise about its outward normal."
    );
    let _ = writeln!(
        w,
        "#[rustfmt::skip]\npub static FACE_VERTICES: [u16; {}] = [{}];",
        p.face_vertices().len(),
        list(p.face_vertices())
    );
    let _ = writeln!(
        w,
        "/// The face across each face's edge from its corner j - 1 to its corner j (`FACE_VERTICES`'s layout)."
    );
    let _ = writeln!(
        w,
        "#[rustfmt::skip]\npub static FACE_ACROSS: [u16; {}] = [{}];",
        p.face_across().len(),
        list(p.face_across())
    );
    let _ = writeln!(w);
}

/// `hull()` and `hull_f32()`.
fn constructors(w: &mut String) {
    for (suffix, ty, doc) in [
        ("", "f64", "The hull in f64."),
        ("_F32", "f32", "The hull in f32."),
    ] {
        let fname = if suffix.is_empty() {
            "hull"
        } else {
            "hull_f32"
        };
        let _ = writeln!(w, "/// {doc}");
        let _ = writeln!(w, "#[rustfmt::skip]");
        let _ = writeln!(w, "pub fn {fname}() -> ConvexHull<'static, {ty}> {{");
        let _ = writeln!(
            w,
            "    let planes = Planes {{ n_x: &N_X{suffix}, n_y: &N_Y{suffix}, n_z: &N_Z{suffix}, d: &D{suffix} }};"
        );
        let _ = writeln!(
            w,
            "    ConvexHull::from_tables_unchecked(planes, &VERTICES{suffix}, &FACE_START, &FACE_VERTICES, &FACE_ACROSS)"
        );
        let _ = writeln!(w, "}}");
        if suffix.is_empty() {
            let _ = writeln!(w);
        }
    }
}
