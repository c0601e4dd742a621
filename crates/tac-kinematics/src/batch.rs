//! Batch IPK and FPK in `f64` (feature `batch`): the same equations as [`TacGeometry::ipk`]
//! and [`TacGeometry::fpk`], four points per step in SIMD lanes (branch-free: every decision of
//! the scalar code becomes a lane mask). The IPK kernel is written once over [`Lanes`] and runs
//! in one AVX register on CPUs with AVX2 and FMA (found at run time, with the `std` feature),
//! else in `wide::f64x4`'s two SSE2 registers, with the same results (`lanes.rs`).
//!
//! For analysis over many points (workspace scans, Python batches); the controller uses the
//! scalar functions. Rows that the scalar function would reject come out as NaN with `false`
//! in `ok`; accepted rows agree with the scalar results to rounding (the lanes use `wide`'s
//! sin/cos, within 1 ulp of libm, and a lane atan2 of Cephes' atan; test
//! `batch_matches_scalar`).

use crate::geometry::TacGeometry;
use crate::lanes::{Lanes, Lanes4, Tri};
use wide::f64x4;

type V = f64x4;

fn splat(x: f64) -> V {
    V::splat(x)
}

/// Loads four rows (padding with the last) as three coordinate lanes.
#[inline(always)]
fn load<L: Lanes4>(ctx: L::Ctx, rows: &[[f64; 3]]) -> [L; 3] {
    let row = |i: usize| rows.get(i).or(rows.last()).copied().unwrap_or([0.0; 3]);
    let (a, b, c, d) = (row(0), row(1), row(2), row(3));
    [
        L::from_array(ctx, [a[0], b[0], c[0], d[0]]),
        L::from_array(ctx, [a[1], b[1], c[1], d[1]]),
        L::from_array(ctx, [a[2], b[2], c[2], d[2]]),
    ]
}

/// Stores lanes into up to four rows, NaN where `keep` is false.
#[inline(always)]
fn store<L: Lanes4>(ctx: L::Ctx, out: &mut [[f64; 3]], ok: &mut [bool], v: [L; 3], keep: L) {
    let nan = L::splat(ctx, f64::NAN);
    let [c0, c1, c2] = v;
    let cols = [
        keep.blend(c0, nan).to_array(),
        keep.blend(c1, nan).to_array(),
        keep.blend(c2, nan).to_array(),
    ];
    let keep = keep.move_mask();
    for (i, (row, flag)) in out.iter_mut().zip(ok.iter_mut()).enumerate() {
        *row = [cols[0][i], cols[1][i], cols[2][i]];
        *flag = keep & (1 << i) != 0;
    }
}

/// Lanewise atan2(y, x) in [-pi, pi]: the octant's atan of min(|x|, |y|) / max(|x|, |y|)
/// in [0, 1], then reflected. Branch-free, so every lane takes the same instructions.
#[inline(always)]
fn atan2<L: Lanes>(ctx: L::Ctx, y: L, x: L) -> L {
    let splat = |c: f64| L::splat(ctx, c);
    let zero = splat(0.0);
    let (ay, ax) = (y.abs(), x.abs());
    let a = atan_ratio(ctx, ay.min(ax), ay.max(ax));
    let a = ay
        .cmp_gt(ax)
        .blend(splat(core::f64::consts::FRAC_PI_2) - a, a);
    let a = x.cmp_lt(zero).blend(splat(core::f64::consts::PI) - a, a);
    y.cmp_lt(zero).blend(-a, a)
}

/// Lanewise atan(lo / hi) for 0 <= lo <= hi (0 where both are 0): Cephes' `atan` (S. L.
/// Moshier, Cephes Math Library, atan.c: rational P/Q of degree 4/5 in x^2), with ratios
/// above 0.66 reduced through atan(r) = pi/4 + atan((r - 1) / (r + 1)), here
/// (lo - hi) / (lo + hi), one division for both cases (and lo - hi exact there, by
/// Sterbenz's lemma). Both cases are computed and one kept per lane. Within 2 ulp of pi of
/// libm's atan2 (test `lane_atan2_matches_libm`).
#[inline(always)]
fn atan_ratio<L: Lanes>(ctx: L::Ctx, lo: L, hi: L) -> L {
    let splat = |c: f64| L::splat(ctx, c);
    const P: [f64; 5] = [
        -8.750_608_600_031_904e-1,
        -1.615_753_718_733_365e1,
        -7.500_855_792_314_705e1,
        -1.228_866_684_490_136_2e2,
        -6.485_021_904_942_025e1,
    ];
    const Q: [f64; 5] = [
        2.485_846_490_142_306_4e1,
        1.650_270_098_316_988_6e2,
        4.328_810_604_912_902e2,
        4.853_903_996_359_137e2,
        1.945_506_571_482_614e2,
    ];
    // pi/4's part beyond the double nearest it, for the reduced case.
    const MOREBITS: f64 = 6.123_233_995_736_766e-17;
    let big = lo.cmp_gt(splat(0.66) * hi);
    let den = big.blend(lo + hi, hi);
    let x = big.blend(lo - hi, lo) / den.cmp_gt(splat(0.0)).blend(den, splat(1.0));
    let z = x * x;
    // Horner's scheme written out: as a fold over the coefficients its closure was not
    // inlined into the AVX region.
    let p =
        (((splat(P[0]) * z + splat(P[1])) * z + splat(P[2])) * z + splat(P[3])) * z + splat(P[4]);
    let q = (((z + splat(Q[0])) * z + splat(Q[1])) * z + splat(Q[2])) * z + splat(Q[3]);
    let q = q * z + splat(Q[4]);
    let t = x * (z * p / q) + x;
    let base = big.blend(splat(core::f64::consts::FRAC_PI_4), splat(0.0));
    base + (t + big.blend(splat(0.5 * MOREBITS), splat(0.0)))
}

/// X_i - W_i p, lanewise.
#[inline(always)]
fn relative<L: Lanes>(c: [L; 3], w: L, [x, y, z]: [L; 3]) -> [L; 3] {
    [c[0] - x * w, c[1] - y * w, c[2] - z * w]
}

/// Lanewise a.b.c triple product det[a b c].
#[inline(always)]
fn det<L: Lanes>(a: [L; 3], b: [L; 3], c: [L; 3]) -> L {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// `ipk_many`'s work for pulp's AVX2 region: a job whose `call` is inlined into the function
/// compiled with AVX2 (a closure's body would not be, and each lane operation would become a
/// call).
#[cfg(target_arch = "x86_64")]
struct AvxIpk<'a> {
    g: &'a TacGeometry<f64>,
    simd: pulp::x86::V3,
    points: &'a [[f64; 3]],
    alpha: &'a mut [[f64; 3]],
    ok: &'a mut [bool],
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for AvxIpk<'_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        let AvxIpk {
            g,
            simd,
            points,
            alpha,
            ok,
        } = self;
        g.ipk_lanes::<crate::lanes::Avx>(simd, points, alpha, ok);
    }
}

impl TacGeometry<f64> {
    /// IPK (knees out, joint limits, assembly mode) of every row of `points` (m, {t}) into
    /// `alpha` (rad); `ok[i]` says whether row i is reachable (else its angles are NaN). The
    /// three slices must have the same length; extra rows of a longer output are left alone.
    ///
    /// On x86-64 CPUs with AVX2 and FMA (detected once, at the first call) four lanes go in
    /// one AVX register, else two in each of two SSE2 registers; the results are the same.
    pub fn ipk_many(&self, points: &[[f64; 3]], alpha: &mut [[f64; 3]], ok: &mut [bool]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = pulp::x86::V3::try_new() {
            return simd.vectorize(AvxIpk {
                g: self,
                simd,
                points,
                alpha,
                ok,
            });
        }
        self.ipk_many_sse2(points, alpha, ok);
    }

    /// [`Self::ipk_many`] on the SSE2 lanes whatever the CPU (to test the paths' agreement).
    #[doc(hidden)]
    pub fn ipk_many_sse2(&self, points: &[[f64; 3]], alpha: &mut [[f64; 3]], ok: &mut [bool]) {
        self.ipk_lanes::<V>((), points, alpha, ok);
    }

    #[inline(always)]
    fn ipk_lanes<L: Lanes4>(
        &self,
        ctx: L::Ctx,
        points: &[[f64; 3]],
        alpha: &mut [[f64; 3]],
        ok: &mut [bool],
    ) {
        // Two blocks of four per step: their long dependency chains (the arctangent's
        // polynomial, the divisions) interleave.
        for ((p, a), k) in points
            .chunks(8)
            .zip(alpha.chunks_mut(8))
            .zip(ok.chunks_mut(8))
        {
            let (p1, p2) = p.split_at(p.len().min(4));
            let (a1, a2) = a.split_at_mut(a.len().min(4));
            let (k1, k2) = k.split_at_mut(k.len().min(4));
            let (v1, keep1) = self.ipk4(ctx, load::<L>(ctx, p1));
            let (v2, keep2) = self.ipk4(ctx, load::<L>(ctx, p2));
            store(ctx, a1, k1, v1, keep1);
            store(ctx, a2, k2, v2, keep2);
        }
    }

    /// FPK of every row of `alpha` (rad) into `points` (m, {t}), as [`Self::ipk_many`].
    pub fn fpk_many(&self, alpha: &[[f64; 3]], points: &mut [[f64; 3]], ok: &mut [bool]) {
        for ((a, p), k) in alpha
            .chunks(4)
            .zip(points.chunks_mut(4))
            .zip(ok.chunks_mut(4))
        {
            let (v, keep) = self.fpk4(load((), a));
            store((), p, k, v, keep);
        }
    }

    /// Four IPKs: eqs. (11)-(16) per arm as in `half_angle_quotient`, the three arms side by
    /// side in [`Tri`], then the limits and the assembly-mode determinants as in `ipk_with`.
    #[inline(always)]
    fn ipk4<L: Lanes4>(&self, ctx: L::Ctx, [x, y, z]: [L; 3]) -> ([L; 3], L) {
        let zero = L::splat(ctx, 0.0);
        let finite = x.is_finite() & y.is_finite() & z.is_finite();
        let cs = [self.arm_cs(0), self.arm_cs(1), self.arm_cs(2)];
        let co = Tri::splat3(ctx, cs.map(|(c, _)| c));
        let si = Tri::splat3(ctx, cs.map(|(_, s)| s));
        let p = [Tri::all(x), Tri::all(y), Tri::all(z)];
        let ((num, den), alpha, arm_ok) = self.arms(ctx, co, si, p);
        // Arm i's knee in homogeneous coordinates, W c_i and W = num^2 + den^2 (see
        // `ipk_with`), the three at once.
        let (la, a) = (self.l_a(), self.a());
        let splat = |c: f64| Tri::<L>::splat(ctx, c);
        let w = num * num + den * den;
        let rho = splat(a) * w - splat(la) * (den * den - num * num);
        let (kx, ky, kz) = (splat(2.0 * la) * num * den, co * rho, si * rho);
        let knee = |i: usize| ([kx.0[i], ky.0[i], kz.0[i]], w.0[i]);
        let ((x1, w1), (x2, w2), (x3, w3)) = (knee(0), knee(1), knee(2));
        // Assembly mode (see `ipk_with`).
        let d = det(
            relative(x1, w1, [x, y, z]),
            relative(x2, w2, [x, y, z]),
            relative(x3, w3, [x, y, z]),
        );
        let e = det([x1[1], x1[2], w1], [x2[1], x2[2], w2], [x3[1], x3[2], w3]);
        let [k1, k2, k3] = arm_ok.0;
        let keep = finite & k1 & k2 & k3 & (d * e).cmp_le(zero);
        (alpha.0, keep)
    }

    /// The arms of [`Self::ipk4`] (each lane vector of `L` one arm, with its frame's cosine
    /// `co` and sine `si`): the half-angle quotient (num, den), the angle and whether it is
    /// real and within the joint limits.
    #[inline(always)]
    fn arms<L: Lanes>(&self, ctx: L::Ctx, co: L, si: L, [x, y, z]: [L; 3]) -> ((L, L), L, L) {
        let splat = |c: f64| L::splat(ctx, c);
        let zero = splat(0.0);
        let (la, lr, a) = (self.l_a(), self.l_r(), self.a());
        let scale = la * lr;
        let tol = f64::EPSILON * 16.0 * core::f64::consts::PI;
        let y_i = co * y + si * z;
        let z_i = -si * y + co * z;
        let dy = y_i - splat(a);
        let e = splat(2.0 * la) * dy;
        let f = -splat(2.0 * la) * x;
        let g = x * x + dy * dy + z_i * z_i + splat(la * la - lr * lr);
        let r2 = e * e + f * f;
        let disc = r2 - g * g;
        let real = r2.cmp_gt(splat(f64::EPSILON * scale * scale)) & disc.cmp_ge(zero);
        // Knee out: sigma = -sqrt(D); the two equal quotients, the one without cancellation
        // first, the other where it is (0, 0).
        let sigma = -disc.max(zero).sqrt();
        let (n1, d1) = (-f + sigma, g - e);
        let (n2, d2) = (g + e, -f - sigma);
        let first = !((-f).cmp_ge(zero) ^ sigma.cmp_ge(zero));
        let (na, da) = (first.blend(n1, n2), first.blend(d1, d2));
        let (nb, db) = (first.blend(n2, n1), first.blend(d2, d1));
        let long = (na.abs() + da.abs()).cmp_gt(splat(f64::EPSILON * scale));
        let (num, den) = (long.blend(na, nb), long.blend(da, db));
        // alpha = 2 atan2(num, den) in (-pi, pi], as `half_angle_to_alpha` (where den > 0 and
        // |num| <= den, all of a Table 4 workspace, it is 2 atan(num / den)).
        let pi = splat(core::f64::consts::PI);
        let w = splat(2.0) * atan2(ctx, num, den);
        let t = w.cmp_gt(pi).blend(w - splat(2.0) * pi, w);
        let within =
            t.cmp_ge(splat(self.alpha_min() - tol)) & t.cmp_le(splat(self.alpha_max() + tol));
        ((num, den), t, real & within)
    }

    /// Four FPKs: the circumcentre method of `fpk`.
    fn fpk4(&self, alpha: [V; 3]) -> ([V; 3], V) {
        let zero = splat(0.0);
        let (la, lk, lr, a) = (self.l_a(), self.l_k(), self.l_r(), self.a());
        let finite = alpha[0].is_finite() & alpha[1].is_finite() & alpha[2].is_finite();
        let c: [[V; 3]; 3] = core::array::from_fn(|i| {
            let (co, si) = self.arm_cs(i);
            let (s, cs) = alpha[i].sin_cos();
            let rho = splat(a) - splat(la) * cs;
            [splat(la) * s, splat(co) * rho, splat(si) * rho]
        });
        let sub = |p: [V; 3], q: [V; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        let cross = |p: [V; 3], q: [V; 3]| {
            [
                p[1] * q[2] - p[2] * q[1],
                p[2] * q[0] - p[0] * q[2],
                p[0] * q[1] - p[1] * q[0],
            ]
        };
        let dot = |p: [V; 3], q: [V; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
        let u = sub(c[0], c[2]);
        let v = sub(c[1], c[2]);
        let w = cross(u, v);
        let w2 = dot(w, w);
        let scale2 = la * la + lk * lk;
        let (uu, vv) = (dot(u, u), dot(v, v));
        let q = [
            v[0] * uu - u[0] * vv,
            v[1] * uu - u[1] * vv,
            v[2] * uu - u[2] * vv,
        ];
        let inv = splat(1.0) / (w2 + w2);
        let m = cross(q, w).map(|x| x * inv);
        let h2 = splat(lr * lr) - dot(m, m);
        let keep = finite & w2.cmp_gt(splat(f64::EPSILON * scale2 * scale2)) & h2.cmp_ge(zero);
        let root = h2.max(zero).sqrt();
        let h = w[0].cmp_ge(zero).blend(root, -root) / w2.sqrt();
        let p = core::array::from_fn(|k| c[2][k] + m[k] + w[k] * h);
        (p, keep)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{ComplexField, RealField};

    /// The lane atan2 against libm's (nalgebra's, `libm-force`) in every quadrant, on the axes
    /// and at the octant boundaries, to 2 ulp of pi.
    #[test]
    fn lane_atan2_matches_libm() {
        let mut worst: f64 = 0.0;
        let n = 4000;
        for i in 0..n {
            let th = -core::f64::consts::PI + 2.0 * core::f64::consts::PI * i as f64 / n as f64;
            for r in [1e-3, 1.0, 7.5] {
                let (y, x) = (r * ComplexField::sin(th), r * ComplexField::cos(th));
                let got = atan2::<V>((), splat(y), splat(x)).to_array()[0];
                worst = worst.max((got - RealField::atan2(y, x)).abs());
            }
        }
        for (y, x) in [
            (0.0, 1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (0.66, 1.0),
        ] {
            let got = atan2::<V>((), splat(y), splat(x)).to_array()[0];
            worst = worst.max((got - RealField::atan2(y, x)).abs());
        }
        assert!(
            worst <= 2.0 * f64::EPSILON * core::f64::consts::PI,
            "{worst:e}"
        );
    }
}
