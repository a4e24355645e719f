//! Dense parallel sweeps over (theta, mu, s, R) grids and theta_max maps.
