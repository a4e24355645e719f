"""The spatial patch weights are an accurate quadrature (issue 12, item 5): the consistent
loads ``w_i ∝ ∫ p L_i dA`` against SciPy's quadrature of the pressure on the sphere's cap, and
τ_max at the default sample counts against the converged value, with the convergence."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import softgrasp_rs as sg

R, r, DELTA = 3.0, 1.0, 0.2
D = R + r - DELTA
ALPHA = math.acos((R * R + D * D - r * r) / (2 * R * D))


def cap_pressure(profile: str, a: float) -> float:
    if profile == "uniform":
        return 1.0
    if profile == "hertz":
        return math.sqrt(max(1 - (a / ALPHA) ** 2, 0.0))
    # Winkler: the overlap r − |x − c| of the cap point at polar angle a
    return r - math.sqrt(R * R + D * D - 2 * R * D * math.cos(a))


def cap_mean(profile: str, g) -> float:
    """∫ p g dA / ∫ p dA over the cap (dA ∝ sin a da)."""
    num = quad(lambda a: cap_pressure(profile, a) * g(a) * math.sin(a), 0, ALPHA, limit=200)[0]
    den = quad(lambda a: cap_pressure(profile, a) * math.sin(a), 0, ALPHA, limit=200)[0]
    return num / den


@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
def test_sphere_weights_integrate_the_pressure(profile):
    """The normal resultant's share ``Σ w_i cos a_i`` and the lever ``Σ w_i R sin a_i`` (τ_max
    per μN) at the default 4 × 8, converging as h² with the rings (the pressure itself is
    integrated exactly: the weights sum to ∫ p dA)."""
    share = cap_mean(profile, math.cos)
    lever = cap_mean(profile, lambda a: R * math.sin(a))
    errors = []
    for rings in (2, 4, 8, 16):
        p = sg.thesis.contact_patch_sphere(R, r, 0.0, DELTA, rings, 8, profile)
        u = np.array([1.0, 0.0, 0.0])
        cos_a = p.points @ u / R
        # cos a is quadratic in a: its linear interpolant errs by O(h²), 7e-4 at 2 rings
        assert p.weights @ cos_a == pytest.approx(share, rel=2e-3 / rings)
        errors.append(abs(sg.max_torsion(p, 1.0) / lever - 1))
    assert errors[1] < 5e-4  # the defaults: 0.05 %
    assert errors[3] < errors[2] < errors[1] < errors[0]
    assert errors[2] / errors[1] == pytest.approx(0.25, abs=0.05)  # second order


@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
def test_cylinder_torsion_at_the_defaults_is_within_half_a_per_cent(profile):
    fine = sg.max_torsion(
        sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, 257, 129, profile), 1.0
    )
    for na, nz in ((5, 3), (9, 5), (17, 9)):
        p = sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, na, nz, profile)
        assert sg.max_torsion(p, 1.0) == pytest.approx(fine, rel=5e-4), (na, nz)

    # The resultant's share along the mean normal, Σ w cos ψ, is converged too.
    def share(p):
        return p.weights @ (p.points[:, 0] / R)

    coarse = sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, profile=profile)
    ref = sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, 257, 129, profile)
    assert share(coarse) == pytest.approx(share(ref), rel=5e-4)
