//! Reading a wrench set into the depth workspace: the direction-normalised wrenches (force
//! closure, closure margin), the wrenches scaled to unit size, and one read-only pass that
//! finds the norms' range and the extreme points of the raw wrenches (ε, fast decisions).

use nalgebra::SVector;

use super::depth::{Extremes, Workspace};

/// Loads the direction-normalised non-zero wrenches. `None` if any entry is not finite.
pub(super) fn load_directions<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
) -> Option<()> {
    ws.pts.clear();
    for x in w {
        let n2 = x.norm_squared();
        if n2.is_finite() && n2 > 1e-280 {
            ws.pts.push(x / n2.sqrt());
        } else {
            // Zero, tiny or huge (or not finite): rescale by the largest entry first.
            if x.iter().any(|v| !v.is_finite()) {
                return None;
            }
            let a = x.amax();
            if a == 0.0 {
                continue;
            }
            let y = x / a;
            ws.pts.push(y / y.norm());
        }
    }
    ws.ext = Extremes::of(&ws.pts);
    Some(())
}

/// Loads the wrenches scaled by `1/max‖w_i‖`; returns that scale (0 if all zero).
pub(super) fn load_scaled<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
) -> Option<f64> {
    let mut a = 0.0_f64;
    for x in w {
        if x.iter().any(|v| !v.is_finite()) {
            return None;
        }
        a = a.max(x.amax());
    }
    if a == 0.0 {
        return Some(0.0);
    }
    ws.pts.clear();
    ws.pts.extend(w.iter().map(|x| x / a));
    let s = ws.pts.iter().map(|p| p.norm()).fold(0.0_f64, f64::max);
    for p in &mut ws.pts {
        *p /= s;
    }
    ws.ext = Extremes::of(&ws.pts);
    Some(a * s)
}

/// What [`load_raw`] found: bounds on the non-zero norms (in the units of the points used),
/// the length scale of those points, the factor back to the caller's units, the extreme
/// points, and whether the points used are a rescaled copy in the workspace.
#[derive(Debug, Clone, Copy)]
pub(super) struct Loaded<const D: usize> {
    pub(super) r_min: f64,
    pub(super) r_max: f64,
    pub(super) unit: f64,
    pub(super) to_caller: f64,
    pub(super) ext: Extremes<D>,
    pub(super) copied: bool,
}

/// One read-only pass over the wrenches (NaN/inf check, largest entry `a`, extreme points).
/// They are used in place, unless `a` is far from 1 (dot products could overflow or
/// underflow): then a copy scaled by `1/a` goes to the workspace.
///
/// `None` if some entry is not finite, every wrench is zero, or the wrench sizes span more than
/// 250 decades (precision could be lost).
pub(super) fn load_raw<const D: usize>(
    ws: &mut Workspace<D>,
    w: &[SVector<f64, D>],
) -> Option<Loaded<D>> {
    // A 1-cycle `or` per value for the NaN/inf check (not a chain of dependent additions).
    // Values first, then the first index of each extreme value: the same extremes as folding
    // `Extremes::update` over the rows in order. The value pass is branch-free and runs on
    // pairs of rows (two independent accumulators per coordinate, so it vectorises and no
    // dependency chain runs over every row).
    let (mut bad, mut row_min) = (false, f64::INFINITY);
    let (mut amax, mut vmax, mut vmin) = ([0.0_f64; D], [f64::NEG_INFINITY; D], [f64::INFINITY; D]);
    let (mut amax2, mut vmax2, mut vmin2) = (amax, vmax, vmin);
    let row_norm = |c: &[f64; D]| {
        let mut m = 0.0_f64;
        for v in c {
            let av = v.abs();
            m = if av > m { av } else { m };
        }
        m
    };
    let pairs = w.chunks_exact(2);
    let rest = pairs.remainder();
    for pair in pairs {
        let (c, d): ([f64; D], [f64; D]) = (pair[0].data.0[0], pair[1].data.0[0]);
        for j in 0..D {
            let (u, v) = (c[j], d[j]);
            bad |= !u.is_finite() | !v.is_finite();
            let (au, av) = (u.abs(), v.abs());
            amax[j] = if au > amax[j] { au } else { amax[j] };
            amax2[j] = if av > amax2[j] { av } else { amax2[j] };
            vmax[j] = if u > vmax[j] { u } else { vmax[j] };
            vmax2[j] = if v > vmax2[j] { v } else { vmax2[j] };
            vmin[j] = if u < vmin[j] { u } else { vmin[j] };
            vmin2[j] = if v < vmin2[j] { v } else { vmin2[j] };
        }
        let (mc, md) = (row_norm(&c), row_norm(&d));
        let mc = if mc > 0.0 { mc } else { f64::INFINITY };
        let md = if md > 0.0 { md } else { f64::INFINITY };
        let m = if md < mc { md } else { mc };
        row_min = if m < row_min { m } else { row_min };
    }
    for x in rest {
        let c: [f64; D] = x.data.0[0];
        for j in 0..D {
            let u = c[j];
            bad |= !u.is_finite();
            amax[j] = amax[j].max(u.abs());
            vmax[j] = vmax[j].max(u);
            vmin[j] = vmin[j].min(u);
        }
        let m = row_norm(&c);
        if m > 0.0 && m < row_min {
            row_min = m;
        }
    }
    let mut a = 0.0_f64;
    for j in 0..D {
        a = a.max(amax[j]).max(amax2[j]);
        vmax[j] = vmax[j].max(vmax2[j]);
        vmin[j] = vmin[j].min(vmin2[j]);
    }
    if bad || a == 0.0 || a > row_min * 1e250 {
        return None;
    }
    let mut ext = Extremes::<D>::default();
    for j in 0..D {
        ext.vmax[j] = vmax[j];
        ext.vmin[j] = vmin[j];
        ext.imax[j] = w.iter().position(|x| x[j] == vmax[j]).unwrap_or(0) as u32;
        ext.imin[j] = w.iter().position(|x| x[j] == vmin[j]).unwrap_or(0) as u32;
    }
    // Every non-zero row has ‖·‖_∞ ≥ row_min, so its norm is in [row_min, √D·a].
    let sqrt_d = (D as f64).sqrt();
    if (1e-100..=1e100).contains(&a) {
        return Some(Loaded {
            r_min: row_min,
            r_max: sqrt_d * a,
            unit: a,
            to_caller: 1.0,
            ext,
            copied: false,
        });
    }
    let inv = 1.0 / a;
    if !inv.is_finite() {
        return None;
    }
    ws.pts.clear();
    ws.pts.extend(w.iter().map(|x| x * inv));
    ext.vmax *= inv;
    ext.vmin *= inv;
    Some(Loaded {
        r_min: row_min * inv,
        r_max: sqrt_d,
        unit: 1.0,
        to_caller: a,
        ext,
        copied: true,
    })
}
