//! Friction cones: Coulomb (eq. 4–5) and soft-finger (eq. 6) cones, their linearised edges.
