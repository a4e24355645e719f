//! Grasp-force analysis: equilibrium, slip angle and least squeeze force (eq. 28–30).
