"""Table 1's soft-finger contact with γ from the patch, beside the set of cones of the patch.

The soft-finger contact's torsional coefficient γ comes from the patch; the set of cones of
the same patches is beside it, so the two models compare grasp by grasp.

The classic soft finger (eq. 6, Table 1) puts one Coulomb cone at the contact with a torsion
``|τ_n| ≤ γ f_n`` about its normal; every tool takes γ as a guess. Here each patch gives its own
contact -- the centre of pressure ``c`` and mean normal ``n̄`` of its
:class:`~softgrasp_rs.soft_contact.PatchFrame` -- and ``γ = τ_max / N`` of
:func:`~softgrasp_rs.soft_contact.torsion` (the torque its set of cones resists at fixed
pressure). The set of cones (section 4) instead lets every patch point carry any normal
force: it also bounds the pressure's *redistribution*, so it resists more (larger ε, and force
closure up to larger contact angles on the thesis's cylinder: see :func:`compare_grasp_models`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs.closure import epsilon_quality, force_closure
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.patch import SpatialPatch, _ball_patch
from softgrasp_rs.soft_contact import torsion
from softgrasp_rs.wrench import contact_wrenches, set_of_cones_wrenches

__all__ = ["GraspComparison", "compare_grasp_models", "soft_finger_wrenches"]


def soft_finger_wrenches(
    patches: SpatialPatch | Sequence[SpatialPatch],
    mu: float,
    *,
    edges: int = 8,
    torque_scale: float | None = None,
) -> tuple[NDArray[np.float64], list[float]]:
    """Primitive wrenches of Table 1's soft-finger contacts, one per patch at its centre of
    pressure along its mean normal, with γ from the patch; and the γ of each patch.

    Returns:
        ``(wrenches (2m·P, 6), [γ_1, …, γ_P])`` (torques about the origin, over ``torque_scale``).
    """
    items = [patches] if isinstance(patches, SpatialPatch) else list(patches)
    if not items:
        raise ArgumentError("patches is empty: need at least one contact patch")
    rows, gammas = [], []
    for p in items:
        t = torsion(p, mu, 1.0)
        gammas.append(t.gamma)
        rows.append(
            contact_wrenches(
                t.frame.centre,
                t.frame.normal,
                mu,
                "soft_finger",
                edges=edges,
                torsion=t.gamma,
                torque_scale=torque_scale,
            )
        )
    return np.concatenate(rows), gammas


@dataclass(frozen=True)
class GraspComparison:
    """The thesis's two-finger grasp at one contact angle under both models.

    Attributes:
        theta: contact angle (radians); gamma: γ of the right finger's patch.
        set_of_cones_closure, soft_finger_closure: force closure of each model.
        set_of_cones_epsilon, soft_finger_epsilon: their Ferrari–Canny ε (torques over R).
    """

    theta: float
    gamma: float
    set_of_cones_closure: bool
    soft_finger_closure: bool
    set_of_cones_epsilon: float
    soft_finger_epsilon: float


def compare_grasp_models(
    theta: float,
    mu: float,
    depth: float,
    radius: float,
    finger_radius: float,
    object_shape: str = "cylinder",
    profile: str = "hertz",
    edges: int = 8,
) -> GraspComparison:
    """Force closure and ε of the symmetric two-finger grasp (fingers at θ and π − θ, pressed
    ``depth`` into a cylinder's side or a sphere) under the set of cones and under Table 1's
    soft finger with γ from the same patches."""
    patch = _ball_patch(object_shape)
    patches = [
        patch(radius, finger_radius, t, depth, profile=profile) for t in (theta, math.pi - theta)
    ]
    soc = set_of_cones_wrenches(patches, mu, torque_scale=radius, edges=edges)
    sf, gammas = soft_finger_wrenches(patches, mu, edges=edges, torque_scale=radius)
    return GraspComparison(
        float(theta),
        gammas[0],
        force_closure(soc),
        force_closure(sf),
        epsilon_quality(soc),
        epsilon_quality(sf),
    )
