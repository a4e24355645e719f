//! Wrenches: contact models of Table 1, grasp maps (eq. 10–13, 33–36), set-of-cones wrench sets.
