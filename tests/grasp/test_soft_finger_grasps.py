"""Table 1's soft finger with γ from the patch against the set of cones, grasp by grasp."""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import soft_contact as sc
from softgrasp_rs import thesis
from softgrasp_rs.soft_finger import compare_grasp_models, soft_finger_wrenches

MU = thesis.fingertip("30A").mu
THESIS = (thesis.RADIUS, thesis.FINGER_RADIUS)


def test_gamma_comes_from_the_patch():
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.2, 0.05, profile="hertz")
    w, gammas = soft_finger_wrenches(p, MU, edges=8, torque_scale=3.0)
    assert w.shape == (16, 6)
    assert gammas[0] == pytest.approx(sg.max_torsion(p, MU, 1.0))
    # Every wrench's torque about the contact normal is ±γ per unit normal force.
    t = sc.torsion(p, MU)
    c, n = t.frame.centre, t.frame.normal
    f, tau = w[:, :3], w[:, 3:] * 3.0
    twist = (tau - np.cross(c, f)) @ n
    np.testing.assert_allclose(np.abs(twist), gammas[0] * (f @ n), rtol=1e-9)


def test_point_contacts_alone_never_close_a_two_finger_grasp():
    p = [sg.thesis.contact_patch_cylinder(3.0, 1.0, t, 0.05) for t in (0.2, math.pi - 0.2)]
    pts = [sc.torsion(q, MU).frame for q in p]
    hard = np.concatenate(
        [sg.contact_wrenches(f.centre, f.normal, MU, torque_scale=3.0) for f in pts]
    )
    assert not sg.force_closure(hard)


def test_the_models_agree_at_small_angles_and_part_near_nguyens_limit():
    """Both close the grasp up to about atan μ (Nguyen's limit for the soft finger, 39.7°);
    the set of cones, whose points can share the load unevenly, closes it further and always
    has the larger ε."""
    limit = math.atan(MU)
    for deg in (0, 15, 30):
        c = compare_grasp_models(math.radians(deg), MU, 0.05, *THESIS)
        assert c.set_of_cones_closure and c.soft_finger_closure
        assert c.set_of_cones_epsilon > c.soft_finger_epsilon > 0
    past = compare_grasp_models(limit + math.radians(1.0), MU, 0.05, *THESIS)
    assert past.set_of_cones_closure and not past.soft_finger_closure
    beyond = compare_grasp_models(limit + math.radians(10.0), MU, 0.05, *THESIS)
    assert not beyond.set_of_cones_closure and not beyond.soft_finger_closure
