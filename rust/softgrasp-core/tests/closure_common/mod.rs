//! Shared helpers of the closure integration tests (included with `#[path]`, not a test file).
#![allow(dead_code)]

use nalgebra::SVector;

/// Brute-force hull oracle for tiny sets: every `D`-subset spans a candidate hyperplane; the
/// supporting ones are the facets. Returns `min offset` over facets (the depth of the origin
/// when it is inside, negative when outside, `≤ 0` for flat sets), or `None` if no facet exists.
pub fn brute_depth<const D: usize>(pts: &[SVector<f64, D>]) -> Option<f64> {
    let k = pts.len();
    let mut idx: Vec<usize> = (0..D).collect();
    let mut best: Option<f64> = None;
    let scale = pts.iter().map(|p| p.norm()).fold(0.0, f64::max).max(1e-300);
    loop {
        if let Some(n) = normal(pts, &idx) {
            let off = n.dot(&pts[idx[0]]);
            let (mut above, mut below) = (false, false);
            for p in pts {
                let s = n.dot(p) - off;
                above |= s > 1e-12 * scale;
                below |= s < -1e-12 * scale;
            }
            // A supporting hyperplane: record the side holding the set.
            let cand = match (above, below) {
                (false, false) => Some(-off.abs()), // flat set: origin is not interior
                (true, false) => Some(-off),
                (false, true) => Some(off),
                (true, true) => None,
            };
            if let Some(c) = cand {
                best = Some(best.map_or(c, |b: f64| b.min(c)));
            }
        }
        // Next D-combination of 0..k.
        let mut i = D;
        loop {
            if i == 0 {
                return best;
            }
            i -= 1;
            if idx[i] < k - D + i {
                idx[i] += 1;
                for j in i + 1..D {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
        }
    }
}

fn normal<const D: usize>(pts: &[SVector<f64, D>], idx: &[usize]) -> Option<SVector<f64, D>> {
    // Null vector of the (D-1)×D edge matrix via SVD.
    let o = pts[idx[0]];
    let mut m = nalgebra::DMatrix::<f64>::zeros(D, D);
    for (r, &i) in idx.iter().enumerate().skip(1) {
        for c in 0..D {
            m[(r - 1, c)] = pts[i][c] - o[c];
        }
    }
    let svd = m.clone().svd(false, true);
    let vt = svd.v_t.unwrap();
    let (mut jmin, mut smin) = (0, f64::INFINITY);
    let mut smax: f64 = 0.0;
    for j in 0..D {
        smax = smax.max(svd.singular_values[j]);
        if svd.singular_values[j] < smin {
            smin = svd.singular_values[j];
            jmin = j;
        }
    }
    // The (D-1) edges must be independent: the second-smallest singular value must be large.
    let mut sv: Vec<f64> = svd.singular_values.iter().copied().collect();
    sv.sort_by(f64::total_cmp);
    if sv[1] <= 1e-9 * smax.max(1e-300) {
        return None;
    }
    let mut n = SVector::<f64, D>::zeros();
    for c in 0..D {
        n[c] = vt[(jmin, c)];
    }
    Some(n / n.norm())
}

/// Unit-scaled non-zero rows, as the force-closure test sees them.
pub fn directions<const D: usize>(pts: &[SVector<f64, D>]) -> Vec<SVector<f64, D>> {
    pts.iter()
        .filter(|p| p.norm() > 0.0)
        .map(|p| p / p.norm())
        .collect()
}

/// Random orthogonal matrix from a vector of seeds (QR of a square matrix).
pub fn orthogonal<const D: usize>(seed: &[f64]) -> nalgebra::SMatrix<f64, D, D> {
    let m = nalgebra::DMatrix::<f64>::from_iterator(D, D, seed.iter().copied().cycle().take(D * D));
    let m = m + nalgebra::DMatrix::<f64>::identity(D, D) * 0.5;
    let q = m.qr().q();
    nalgebra::SMatrix::<f64, D, D>::from_fn(|i, j| q[(i, j)])
}
