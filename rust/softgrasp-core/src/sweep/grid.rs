//! The sweep grid: axes θ × μ × s at one object radius R, their validation, and the
//! up-front size check that refuses grids whose output would not fit.

use std::f64::consts::{FRAC_PI_2, PI};

pub use crate::error::py_float;
use crate::error::{Error, Result};

/// Default ceiling on the bytes a sweep or map may allocate for its output (4 GiB).
pub const DEFAULT_MAX_BYTES: u64 = 4 << 30;

/// The axes of a dense force-closure sweep of the symmetric two-finger grasp.
///
/// The output of a sweep is a C-contiguous array of shape `(len θ, len μ, len s)`: the cell
/// `(i, j, k)` is at flat index `(i * len μ + j) * len s + k` and holds the verdict for
/// `θ = theta[i]`, `μ = mu[j]`, `s = arc_length[k]`, all at the one radius `radius`.
/// (A sweep over several radii is several sweeps; the Python layer stacks them.)
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Contact angles θ (radians), strictly increasing, within `[0, π/2]`.
    pub theta: Vec<f64>,
    /// Coefficients of static friction μ ≥ 0, any order.
    pub mu: Vec<f64>,
    /// Contact arc lengths s, `0 ≤ s ≤ 2πR`, any order, same length unit as `radius`.
    pub arc_length: Vec<f64>,
    /// Object radius R > 0.
    pub radius: f64,
}

impl Grid {
    /// Validates the axes and builds the grid.
    ///
    /// # Arguments
    /// * `theta` – contact angles in radians; non-empty, finite, strictly increasing, in
    ///   `[0, π/2]` (the thesis's fingers above the centre line).
    /// * `mu` – friction coefficients; non-empty, finite, ≥ 0.
    /// * `arc_length` – arc lengths; non-empty, finite, `0 ≤ s ≤ 2πR`.
    /// * `radius` – object radius R, finite and > 0.
    ///
    /// # Returns
    /// The grid, or [`Error::InvalidInput`] naming the first offending axis.
    ///
    /// # Example
    /// ```
    /// use softgrasp_core::sweep::Grid;
    /// let g = Grid::new(vec![0.0, 0.5], vec![0.8], vec![0.0, 0.4], 3.0).unwrap();
    /// assert_eq!(g.shape(), [2, 1, 2]);
    /// assert!(Grid::new(vec![0.5, 0.0], vec![0.8], vec![0.0], 3.0).is_err()); // unsorted θ
    /// ```
    pub fn new(theta: Vec<f64>, mu: Vec<f64>, arc_length: Vec<f64>, radius: f64) -> Result<Self> {
        check_theta_axis(&theta)?;
        check_non_empty("mu", &mu)?;
        check_non_empty("arc_length", &arc_length)?;
        check_radius(radius)?;
        check_mu_axis(&mu)?;
        check_arc_axis(&arc_length, radius)?;
        Ok(Self {
            theta,
            mu,
            arc_length,
            radius,
        })
    }

    /// `[len θ, len μ, len s]`.
    pub fn shape(&self) -> [usize; 3] {
        [self.theta.len(), self.mu.len(), self.arc_length.len()]
    }

    /// Number of cells `len θ · len μ · len s` (the grid fits in memory, so no overflow).
    pub fn n_cells(&self) -> usize {
        self.theta.len() * self.mu.len() * self.arc_length.len()
    }
}

/// `min` and `max` of a non-empty finite axis.
fn range(axis: &[f64]) -> (f64, f64) {
    axis.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        })
}

/// A non-empty axis of finite values.
pub fn check_non_empty(name: &'static str, axis: &[f64]) -> Result<()> {
    if axis.is_empty() {
        return Err(Error::argument(
            name,
            format!("{name} axis must not be empty"),
        ));
    }
    if axis.iter().any(|x| !x.is_finite()) {
        return Err(Error::argument(
            name,
            format!("{name} axis values must be finite (got NaN or inf)"),
        ));
    }
    Ok(())
}

/// The object radius R of a sweep or map: finite and > 0.
pub fn check_radius(radius: f64) -> Result<()> {
    if !radius.is_finite() || radius <= 0.0 {
        return Err(Error::argument(
            "radius",
            format!("radius must be finite and > 0, got {}", py_float(radius)),
        ));
    }
    Ok(())
}

/// θ axis: non-empty, finite, strictly increasing, within `[0, π/2]`.
pub fn check_theta_axis(theta: &[f64]) -> Result<()> {
    check_non_empty("theta", theta)?;
    if let Some(i) = theta.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::argument(
            "theta",
            format!(
                "theta axis must be strictly increasing, got {} then {} at index {i}",
                py_float(theta[i]),
                py_float(theta[i + 1])
            ),
        ));
    }
    let (lo, hi) = (theta[0], theta[theta.len() - 1]);
    if lo < 0.0 || hi > FRAC_PI_2 {
        return Err(Error::argument(
            "theta",
            format!(
                "theta must lie in [0, pi/2] radians (fingers above the centre line), got \
                 range [{}, {}]",
                py_float(lo),
                py_float(hi)
            ),
        ));
    }
    Ok(())
}

/// μ axis: non-empty, finite, ≥ 0.
pub fn check_mu_axis(mu: &[f64]) -> Result<()> {
    check_non_empty("mu", mu)?;
    let (lo, _) = range(mu);
    if lo < 0.0 {
        return Err(Error::argument(
            "mu",
            format!("mu must be >= 0, got min {}", py_float(lo)),
        ));
    }
    Ok(())
}

/// s axis: non-empty, finite, `0 ≤ s ≤ 2πR` (R already checked).
pub fn check_arc_axis(arc_length: &[f64], radius: f64) -> Result<()> {
    check_non_empty("arc_length", arc_length)?;
    let circumference = 2.0 * PI * radius;
    let (lo, hi) = range(arc_length);
    if lo < 0.0 || hi > circumference {
        return Err(Error::argument(
            "arc_length",
            format!(
                "arc_length must lie in [0, 2*pi*R] = [0, {}] (same unit as radius), got \
                 range [{}, {}]",
                fmt_g6(circumference),
                py_float(lo),
                py_float(hi)
            ),
        ));
    }
    Ok(())
}

/// `x` with 6 significant digits, trailing zeros dropped (Python's `:.6g` for moderate values).
fn fmt_g6(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || !(1e-4..1e6).contains(&x.abs()) {
        return format!("{x:.5e}");
    }
    let digits = 5 - x.abs().log10().floor() as i32;
    let s = format!("{x:.*}", digits.max(0) as usize);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Refuses, before anything is allocated, an output of `dims` cells of `bytes_per_cell`
/// bytes each that would exceed `max_bytes`.
///
/// # Returns
/// The number of cells, or [`Error::TooLarge`] with the size the output would have had.
pub fn check_output_size(dims: &[usize], bytes_per_cell: u64, max_bytes: u64) -> Result<usize> {
    let cells = dims
        .iter()
        .fold(1u128, |acc, &d| acc.saturating_mul(d as u128));
    let bytes = cells.saturating_mul(bytes_per_cell as u128);
    if bytes > max_bytes as u128 || usize::try_from(cells).is_err() {
        return Err(Error::TooLarge(format!(
            "an output of shape {dims:?} needs {} ({bytes} bytes), above the limit of {} \
             (max_bytes); use coarser axes, split the grid or raise max_bytes",
            human_bytes(bytes),
            human_bytes(max_bytes as u128)
        )));
    }
    Ok(cells as usize)
}

/// `1.5 GiB`-style rendering of a byte count.
pub fn human_bytes(bytes: u128) -> String {
    let units = ["B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < units.len() {
        value /= 1024.0;
        unit += 1;
    }
    format!("{value:.1} {}", units[unit])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_axes() {
        let ok = || (vec![0.0, 1.0], vec![0.5], vec![0.1]);
        let (t, m, s) = ok();
        assert!(Grid::new(t, m, s, 3.0).is_ok());
        assert!(Grid::new(vec![], vec![0.5], vec![0.1], 3.0).is_err());
        assert!(Grid::new(vec![f64::NAN], vec![0.5], vec![0.1], 3.0).is_err());
        assert!(Grid::new(vec![0.0, 0.0], vec![0.5], vec![0.1], 3.0).is_err());
        assert!(Grid::new(vec![2.0], vec![0.5], vec![0.1], 3.0).is_err());
        assert!(Grid::new(vec![0.1], vec![-0.5], vec![0.1], 3.0).is_err());
        assert!(Grid::new(vec![0.1], vec![0.5], vec![19.0], 3.0).is_err());
        assert!(Grid::new(vec![0.1], vec![0.5], vec![0.1], 0.0).is_err());
        assert!(Grid::new(vec![0.1], vec![], vec![0.1], 3.0).is_err());
    }

    #[test]
    fn messages_read_as_the_python_layer_wrote_them() {
        let msg = |e: Error| e.to_string();
        assert_eq!(
            msg(Grid::new(vec![0.3, 0.1], vec![0.5], vec![0.1], 3.0).unwrap_err()),
            "theta axis must be strictly increasing, got 0.3 then 0.1 at index 0"
        );
        assert_eq!(
            msg(Grid::new(vec![0.1], vec![0.5], vec![-0.1, 19.0], 3.0).unwrap_err()),
            "arc_length must lie in [0, 2*pi*R] = [0, 18.8496] (same unit as radius), got \
             range [-0.1, 19.0]"
        );
        assert_eq!(
            msg(Grid::new(vec![], vec![0.5], vec![0.1], 3.0).unwrap_err()),
            "theta axis must not be empty"
        );
        assert_eq!(py_float(1e20), "1e+20");
        assert_eq!(py_float(2.5e-7), "2.5e-07");
        assert_eq!(py_float(3.0), "3.0");
        assert_eq!(fmt_g6(2.0 * PI * 3.0), "18.8496");
    }

    #[test]
    fn size_check_says_how_large() {
        let e = check_output_size(&[100_000, 100_000, 100_000], 1, DEFAULT_MAX_BYTES).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("[100000, 100000, 100000]"), "{msg}");
        assert!(msg.contains("909.5 TiB"), "{msg}");
        assert_eq!(
            check_output_size(&[10, 20, 30], 8, DEFAULT_MAX_BYTES).unwrap(),
            6000
        );
        assert!(check_output_size(&[usize::MAX, usize::MAX], 1, u64::MAX).is_err());
    }
}
