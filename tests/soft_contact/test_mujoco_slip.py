"""The exported MuJoCo coefficients checked in MuJoCo itself: a thesis fingertip (a 1 cm ball)
pressed with N into the side of the 3 cm cylinder through a ``<pair condim="4">`` written by
:func:`softgrasp_rs.soft_contact.mujoco_attributes`, a torque about the contact normal ramped
until the fingertip spins; the slip torque against the patch's τ_max.

MuJoCo's elliptic cone for condim 4 is ``f_n ≥ √((f_1² + f_2²)/μ² + τ²/μ_t²)``: the limit
surface ellipsoid with semi-axes μN and γN, so with ``μ_t = γ = τ_max/N`` a pure twist slips at
τ_max. Its friction is a *soft* constraint: without the noslip solver (or a large
``impratio``) the fingertip creeps at any torque, and "slip" by a velocity threshold comes far
too early (the creep users report for held objects). Under combined loads MuJoCo follows its
ellipsoid, which overstates the set of cones' capacity near pure sliding. Lengths in metres
(the kernel is scale-invariant), forces in newtons.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import patch_law, thesis
from softgrasp_rs import soft_contact as sc

mujoco = pytest.importorskip("mujoco")

R, r = 0.03, 0.01  # the thesis's cylinder and fingertip, metres


def pressed(pair: str, normal_force: float, **option: str):
    """The fingertip on the cylinder's side through ``pair``, pressed with ``normal_force``
    along −x and settled for 0.2 s: MuJoCo's (model, data)."""
    opts = " ".join(f'{k}="{v}"' for k, v in {"cone": "elliptic", **option}.items())
    xml = f"""
<mujoco>
  <option timestep="5e-4" gravity="0 0 0" {opts}/>
  <worldbody>
    <geom name="object" type="cylinder" size="{R} 0.05" contype="0" conaffinity="0"/>
    <body name="tip" pos="{R + r - 1e-4} 0 0">
      <freejoint/>
      <geom name="tip" type="sphere" size="{r}" mass="0.02" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <contact>{pair}</contact>
</mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    d.xfrc_applied[1, 0] = -normal_force  # press along −x, into the cylinder's side
    for _ in range(400):
        mujoco.mj_step(m, d)
    return m, d


def slip_ratio(pair: str, tau_max: float, normal_force: float, **option: str) -> float:
    """τ at which the fingertip's spin about the normal exceeds 1e-3 rad/s, over ``tau_max``,
    with the torque ramped from 0 to 2 τ_max in 2 s after 0.2 s of settling under N."""
    m, d = pressed(pair, normal_force, **option)
    steps = 4000
    force = np.zeros(6)
    for k in range(steps):
        d.xfrc_applied[1, 3] = 2.0 * tau_max * k / steps  # torque about the normal (x)
        mujoco.mj_step(m, d)
        if abs(d.qvel[3]) > 1e-3:
            mujoco.mj_contactForce(m, d, 0, force)
            assert force[0] == pytest.approx(normal_force, rel=1e-3)
            return d.xfrc_applied[1, 3] / tau_max
    return math.inf


@pytest.fixture(scope="module")
def thesis_contact():
    """The 30A fingertip at N = 0.3 N (the scale tests' range): δ from the fitted patch law."""
    fit = patch_law.thesis_fits()["30A"]["power"]
    mu = thesis.fingertip("30A").mu
    n = 0.3
    s_cm = fit.k * n**fit.p
    depth = float(sc.depth_from_arc_length(s_cm / 100.0, R, r))
    patch = sg.thesis.contact_patch_cylinder(R, r, 0.0, depth, profile="hertz")
    return patch, mu, n


def test_elliptic_cone_slips_at_tau_max(thesis_contact):
    patch, mu, n = thesis_contact
    tau = sg.max_torsion(patch, mu, n)
    pair = sc.mujoco_attributes(patch, mu, condim=4, element="pair", geoms=("object", "tip"))
    ratio = slip_ratio(pair, tau, n, noslip_iterations="10")
    assert ratio == pytest.approx(1.0, abs=0.01)


def test_soft_friction_creeps_without_noslip(thesis_contact):
    patch, mu, n = thesis_contact
    tau = sg.max_torsion(patch, mu, n)
    pair = sc.mujoco_attributes(patch, mu, condim=4, element="pair", geoms=("object", "tip"))
    assert slip_ratio(pair, tau, n) < 0.5
    # A larger impratio (harder friction than normal) still creeps.
    assert slip_ratio(pair, tau, n, impratio="10") < 0.5


def test_condim_6_adds_nothing_to_pure_torsion(thesis_contact):
    patch, mu, n = thesis_contact
    tau = sg.max_torsion(patch, mu, n)
    pair = sc.mujoco_attributes(patch, mu, condim=6, element="pair", geoms=("object", "tip"))
    assert slip_ratio(pair, tau, n, noslip_iterations="10") == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("condim", [4, 6])
def test_pyramidal_cone_splits_the_normal_force_among_its_edge_pairs(thesis_contact, condim):
    """MuJoCo's pyramidal cone has ``condim − 1`` pairs of edges ``n ± μ_i t_i`` whose forces
    sum to the normal force; with no tangential load the solver shares N evenly among the
    pairs, so a pure twist slips at ``μ_t N / (condim − 1)``: τ_max/3 for condim 4, τ_max/5
    for condim 6 (measured with MuJoCo 4.0). Export torsion for the elliptic cone."""
    patch, mu, n = thesis_contact
    tau = sg.max_torsion(patch, mu, n)
    pair = sc.mujoco_attributes(patch, mu, condim=condim, element="pair", geoms=("object", "tip"))
    ratio = slip_ratio(pair, tau, n, cone="pyramidal", noslip_iterations="10")
    assert ratio == pytest.approx(1.0 / (condim - 1), abs=0.01)


def combined_slip_ratio(pair: str, tau_max: float, normal_force: float, f_axial: float) -> float:
    """As :func:`slip_ratio` with a tangential force ``f_axial`` along the cylinder's axis held
    first (ramped in over 0.2 s, with the torque that keeps the contact free of rolling moment
    about MuJoCo's contact point)."""
    m, d = pressed(pair, normal_force, noslip_iterations="10")
    press = np.array([-normal_force, 0.0, 0.0])
    f = np.array([0.0, 0.0, f_axial])

    def load(force: np.ndarray, twist: float) -> None:
        lever = d.xpos[1] - d.contact[0].pos
        d.xfrc_applied[1, :3] = press + force
        d.xfrc_applied[1, 3:] = -np.cross(lever, force) + np.array([twist, 0.0, 0.0])

    for k in range(800):
        load(f * min(1.0, k / 400), 0.0)
        mujoco.mj_step(m, d)
    for k in range(4000):
        load(f, 2.0 * tau_max * k / 4000)
        mujoco.mj_step(m, d)
        if np.linalg.norm(d.qvel) > 1e-3:
            return d.xfrc_applied[1, 3] / tau_max
    return math.inf


def exact_twist_with_force(patch, mu: float, n: float, force: np.ndarray) -> float:
    """The set of cones' largest twist with tangential force ``force``:
    ``min_λ h(λ_1, λ_2, 1) − λ · f`` (convex), from the reference support function."""
    from scipy.optimize import minimize

    from softgrasp_rs.reference import limit_surface as ref

    fr = sc.torsion(patch, mu, n).frame
    fe = np.array([force @ fr.e1, force @ fr.e2])

    def dual(lam: np.ndarray) -> float:
        d = [lam[0], lam[1], 1.0]
        h = ref.patch_support(patch.points, patch.normals, patch.weights, mu, n, fr.e1, fr.e2, d)
        return h - lam @ fe

    res = minimize(dual, [0.0, 0.0], method="Nelder-Mead", options={"xatol": 1e-12, "fatol": 1e-15})
    return float(res.fun)


@pytest.mark.parametrize("share", [0.3, 0.6, 0.9])
def test_combined_loads_follow_mujocos_ellipsoid_not_the_set_of_cones(thesis_contact, share):
    """With a tangential force f = share·μN along the axis, MuJoCo's elliptic cone slips at
    τ = γN √(1 − share²) (to 1 %): the exported ellipsoid. The set of cones carries less away
    from the axes (the exact surface is squarer near pure torque and rounder near pure force:
    at 0.9 μN it holds 0.374 τ_max against the ellipsoid's 0.436)."""
    patch, mu, n = thesis_contact
    tau = sg.max_torsion(patch, mu, n)
    pair = sc.mujoco_attributes(patch, mu, condim=4, element="pair", geoms=("object", "tip"))
    ellipse = math.sqrt(1 - share**2)
    assert combined_slip_ratio(pair, tau, n, share * mu * n) == pytest.approx(ellipse, abs=0.01)
    exact = exact_twist_with_force(patch, mu, n, np.array([0.0, 0.0, share * mu * n])) / tau
    assert exact == pytest.approx(ellipse, abs=0.07)
    if share > 0.5:
        assert exact < ellipse
