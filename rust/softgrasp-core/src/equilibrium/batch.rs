//! Many grasps at once: [`min_normal_force`] and [`slip_angle`] over arrays, in parallel.
//!
//! Each cell is a pure function of its inputs, so the output is the same bit for bit
//! whatever the number of threads (rayon's global pool).

use rayon::prelude::*;

use super::cylinder::{CylinderGrasp, ForceModel, min_normal_force, slip_angle};
use crate::error::{Error, Result};

/// Refuses `values` values of the argument `name` (`what` they are, plural) for `grasps`
/// grasps unless there is one per grasp.
fn check_one_per_grasp(name: &'static str, what: &str, values: usize, grasps: usize) -> Result<()> {
    if values != grasps {
        return Err(Error::invalid(
            name,
            format!("{values} {what} for {grasps} grasps"),
        ));
    }
    Ok(())
}

/// [`min_normal_force`] for each `(grasps[i], thetas[i])` (equal lengths), newtons.
pub fn min_normal_force_batch(
    model: ForceModel,
    grasps: &[CylinderGrasp],
    thetas: &[f64],
) -> Result<Vec<f64>> {
    check_one_per_grasp("theta", "angles", thetas.len(), grasps.len())?;
    grasps
        .par_iter()
        .zip(thetas.par_iter())
        .map(|(g, &t)| min_normal_force(model, g, t))
        .collect()
}

/// [`slip_angle`] for each `(grasps[i], normal_forces[i])`, radians; `None` where the squeeze
/// cannot hold the object at any admissible angle. Invalid inputs are errors.
pub fn slip_angle_batch(
    model: ForceModel,
    grasps: &[CylinderGrasp],
    normal_forces: &[f64],
) -> Result<Vec<Option<f64>>> {
    check_one_per_grasp("normal_force", "forces", normal_forces.len(), grasps.len())?;
    grasps
        .par_iter()
        .zip(normal_forces.par_iter())
        .map(|(g, &n)| match slip_angle(model, g, n) {
            Ok(t) => Ok(Some(t)),
            Err(Error::Geometry(_)) => {
                g.check()?;
                Ok(None)
            }
            Err(e) => Err(e),
        })
        .collect()
}
