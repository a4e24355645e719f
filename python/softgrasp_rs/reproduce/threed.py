"""The 3-D experiment against the 2-D model: ball fingertips pressed into a cylinder's side.

The thesis models each contact as an arc of length s (2-D). The experiment pressed 20 mm
ball fingertips (r = 1 cm) into the side of the R = 3 cm cylinder: a 3-D patch. With the
patch's planar half-angle ψ_max = s/(2R) (the arc seen in the side photographs), the
fingertip's indentation is ``δ = R + r − (R cos ψ + √(r² − R² sin² ψ))``; the kernel builds
the patch (:func:`softgrasp_rs.contact_patch_cylinder`) and its set-of-cones wrenches
(:func:`softgrasp_rs.grasp_wrenches_3d`).

- **θ_max** of the 3-D grasp: bisection on :func:`softgrasp_rs.force_closure` of the 3-D
  wrenches, against eq. 19 (centre point) and eq. 22 (lowest arc point).
- **Squeeze force** of the 3-D patch at the measured slip angle under a vertical weight:
  for a prescribed pressure shape w_i over the patch points (uniform or Hertz), the least
  total pressure P holds W/2 per finger with every point's friction at its cone limit,
  P = (W/2)/Σ w_i (n_iy + μ|τ_iy|); the squeeze is the finger's total force along its axis.
  Free pressures: the best single point (a linear-fractional minimum is at a vertex). The
  same formula on the 2-D arc reproduces the kernel's ``min_normal_force`` (checked in
  the tests), so the 2-D and 3-D numbers are computed the same way.
- **Cross-check by the kernel's general 3-D LP** (:func:`softgrasp_rs.squeeze_forces` on
  ``Object.cylinder`` of the thesis's 2.5 cm width with ``Fingertip.ball`` patches): its least
  normal force per finger with free pressures against the same construction on the same
  patch samples (:func:`kernel_lp`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import patch_law
from softgrasp_rs.reproduce.claims import KERNEL_ADDS, Claim, new_claim, tiny
from softgrasp_rs.reproduce.derive import SOFT, Derived, theta_max_symmetric
from softgrasp_rs.thesis_data import ThesisData

THREE_D = "3-D vs 2-D"
#: the fingertip radius (20 mm diameter, line 733), cm
FINGER_RADIUS = 1.0
#: bisection steps for θ_max (π/2 / 2^40 ≈ 1.4e-12 rad)
STEPS = 40
#: half the cylinder's width (2.5 cm, line 717), cm: the axial extent of the kernel's object
HALF_WIDTH = 1.25
#: patch samples of the kernel's general-object patches (the LP cross-check)
LP_POINTS = 200


def indentation(arc_length: float, radius: float, finger_radius: float = FINGER_RADIUS) -> float:
    """The indentation δ of a ball fingertip whose planar contact arc is ``arc_length``."""
    psi = arc_length / (2 * radius)
    d = radius * math.cos(psi) + math.sqrt(finger_radius**2 - (radius * math.sin(psi)) ** 2)
    return radius + finger_radius - d


def theta_max_3d(mu: float, depth: float, radius: float, edges: int = 8) -> float:
    """Largest θ (rad) at which the 3-D two-patch grasp is in force closure (bisection)."""

    def closed(theta: float) -> bool:
        w = sg.grasp_wrenches_3d(theta, mu, depth, radius, FINGER_RADIUS, edges=edges)
        return bool(sg.force_closure(w))

    lo, hi = 0.0, 0.5 * math.pi - 1e-9
    if not closed(lo):
        return math.nan
    if closed(hi):
        return hi
    for _ in range(STEPS):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if closed(mid) else (lo, mid)
    return lo


def squeeze(
    angles: np.ndarray, weights: np.ndarray, weight: float, mu: float, theta: float
) -> float:
    """Least squeeze per finger (N) of a symmetric grasp whose right patch has points at polar
    angles θ + ``angles`` with pressure shape ``weights`` (see the module docstring)."""
    f = finger_force(angles, weights, weight, mu, theta)
    axis = -np.array([math.cos(theta), math.sin(theta)])
    return float(f @ axis) if np.all(np.isfinite(f)) else math.inf


def finger_force(
    angles: np.ndarray, weights: np.ndarray, weight: float, mu: float, theta: float
) -> np.ndarray:
    """The right finger's total contact force (x, y), N, in that least-squeeze equilibrium
    (its norm is eq. 28's resultant force R); NaN where the patch cannot hold W/2."""
    w = np.asarray(weights, dtype=float) / np.sum(weights)
    a = theta + np.asarray(angles, dtype=float)
    n = -np.stack([np.cos(a), np.sin(a)], axis=1)  # inward normals
    tau = np.stack([-n[:, 1], n[:, 0]], axis=1)
    support = float(np.sum(w * (n[:, 1] + mu * np.abs(tau[:, 1]))))
    if support <= 0:
        return np.full(2, math.nan)
    p = 0.5 * weight / support
    t = mu * p * w * np.sign(tau[:, 1])
    f = (p * w)[:, None] * n + t[:, None] * tau
    return f.sum(axis=0)


def free_squeeze(angles: np.ndarray, weight: float, mu: float, theta: float) -> float:
    """Least squeeze with free pressures: the best single patch point."""
    return min(squeeze(np.array([a]), np.ones(1), weight, mu, theta) for a in np.unique(angles))


def worst_squeeze(angles: np.ndarray, weight: float, mu: float, theta: float) -> float:
    """The largest least squeeze over pressure distributions of the patch: all the pressure
    on its most limiting point (the squeeze is linear-fractional in the pressures, so its
    extremes over distributions are single points)."""
    return max(squeeze(np.array([a]), np.ones(1), weight, mu, theta) for a in np.unique(angles))


def _pose(phi: float, radius: float) -> np.ndarray:
    """A ball fingertip's pose approaching the cylinder (axis z) radially at polar angle φ."""
    z = -np.array([math.cos(phi), math.sin(phi), 0.0])
    x = np.array([0.0, 0.0, 1.0])
    t = np.eye(4)
    t[:3, 0], t[:3, 1], t[:3, 2] = x, np.cross(z, x), z
    t[:3, 3] = -(radius + FINGER_RADIUS + 0.5) * z
    return t


def kernel_lp(
    mu: float, theta: float, depth: float, radius: float, weight: float
) -> tuple[float, float]:
    """The kernel's 3-D least-squeeze LP (:func:`softgrasp_rs.squeeze_forces`, free pressures
    on every patch sample) for the symmetric grasp of a cylinder of the thesis's width by two
    ball fingertips, and the same from this module's construction on the same patch samples:
    (LP normal force per finger, construction's total normal force per finger), newtons."""
    obj = sg.Object.cylinder(radius, HALF_WIDTH)
    tip = sg.Fingertip.ball(FINGER_RADIUS)
    poses = np.stack([_pose(theta, radius), _pose(math.pi - theta, radius)])
    lp = sg.squeeze_forces(
        obj,
        tip,
        poses,
        depth,
        mu,
        weight=weight,
        gravity=(0.0, -1.0, 0.0),
        model="set_of_cones",
        max_points=LP_POINTS,
    )
    patch = sg.contact_patch(obj, tip, poses[0], depth, max_points=LP_POINTS)
    a = theta + float(np.min(np.arctan2(patch.points[:, 1], patch.points[:, 0]) - theta))
    n = -np.array([math.cos(a), math.sin(a)])
    total = 0.5 * weight / (n[1] + mu * abs(n[0]))
    return (math.nan if lp is None else float(np.mean(lp.per_finger))), float(total)


@dataclass(frozen=True)
class Geometry:
    """One soft fingertip's 3-D patch at the slip experiment's mean arc and angle."""

    tip: str
    arc: float
    depth: float
    axial_half_width: float
    area: float
    theta_exp: float
    theta_max_3d: float
    theta_max_eq22: float
    theta_max_eq19: float
    squeeze_3d: dict[str, float]
    squeeze_2d: dict[str, float]
    eq29: float
    eq30: float
    implied_force: float
    slip_angle_at_implied: dict[str, float]
    lp_normal: float  # the kernel's 3-D LP, normal force per finger (free pressures)
    construction_normal: float  # the same from the lowest-point construction
    resultant_3d: float  # |contact force| of a finger, uniform pressure (eq. 28's R)
    eq28: float


def geometry(d: Derived, data: ThesisData) -> list[Geometry]:
    """The 3-D computations for both soft fingertips."""
    out = []
    fits = patch_law.thesis_fits(data)
    r, w = d.radius, d.weight
    for tip in SOFT:
        mu, th, s = d.mu[tip], d.theta_exp[tip], d.arc_exp[tip]
        depth = indentation(s, r)
        sq3, sq2 = {}, {}
        for profile in ("uniform", "hertz"):
            p = sg.contact_patch_cylinder(
                r, FINGER_RADIUS, th, depth, n_angle=41, n_axial=21, profile=profile
            )
            pts = np.asarray(p.points)
            ang = np.arctan2(pts[:, 1], pts[:, 0]) - th
            sq3[profile] = squeeze(ang, np.asarray(p.weights), w, mu, th)
            if profile == "uniform":
                resultant = float(
                    np.linalg.norm(finger_force(ang, np.asarray(p.weights), w, mu, th))
                )
                sq3["free"] = free_squeeze(ang, w, mu, th)
                sq3["edge"] = worst_squeeze(ang, w, mu, th)
                area = float(p.area)
                half_width = float(np.max(pts[:, 2]))
        for name, model in (
            ("uniform", "set_of_cones"),
            ("hertz", "set_of_cones_hertz"),
            ("free", "set_of_cones_free"),
        ):
            sq2[name] = float(sg.min_normal_force(w, mu, th, s, r, model))
        implied = float(patch_law.force_from_arc_length(fits[tip]["power"], s))
        slip = {
            m: float(sg.slip_angle(w, mu, implied, s, r, m, on_fail="nan"))
            for m in ("set_of_cones", "set_of_cones_free", "resultant")
        }
        out.append(
            Geometry(
                tip,
                s,
                depth,
                half_width,
                area,
                th,
                theta_max_3d(mu, depth, r),
                theta_max_symmetric(d, tip, "bottom"),
                theta_max_symmetric(d, tip, "centre"),
                sq3,
                sq2,
                d.normal_resultant[tip],
                d.normal_centre[tip],
                implied,
                slip,
                *kernel_lp(mu, th, depth, r, w),
                resultant,
                d.resultant[tip],
            )
        )
    return out


def claims(d: Derived, data: ThesisData) -> list[Claim]:
    """The 2-D simplification as claims: the patch's shape, θ_max (eq. 22), eq. 29 as a
    per-point-friction squeeze; and eq. 30 = symmetric pressure (the kernel's own result)."""
    geo = geometry(d, data)
    deg = math.degrees

    def tipline(g: Geometry) -> str:
        return (
            f"{g.tip}: s = {g.arc:.4f} cm ⇒ indentation δ = {g.depth * 10:.3f} mm, patch "
            f"{2 * g.axial_half_width:.3f} cm along the axis × {g.arc:.3f} cm around, area "
            f"{g.area:.4f} cm²"
        )

    aspect = [2 * g.axial_half_width / g.arc for g in geo]
    out = [
        new_claim(
            "the flattened 3-D patch is a circle",
            "the contact area would be in the shape of a circle when flattened",
            577,
            all(abs(a - 1) <= 0.05 for a in aspect),
            "aspect ratio (along the axis / around): "
            + ", ".join(f"{g.tip} {a:.3f}" for g, a in zip(geo, aspect, strict=True)),
            table=THREE_D,
            value=max(aspect),
            test="the ball fingertip's patch on the cylinder (kernel contact_patch_cylinder at "
            "the indentation that gives the measured arc): its extent along the axis within 5 % "
            "of its extent around it",
            evidence="; ".join(
                f"{tipline(g)}: aspect ratio {a:.3f}" for g, a in zip(geo, aspect, strict=True)
            ),
            contact_model="rigid ball fingertip indenting the cylinder (geometric patch)",
        )
    ]
    gap = max(abs(g.theta_max_3d - g.theta_max_eq22) for g in geo)
    out.append(
        new_claim(
            "the 2-D arc model gives the 3-D grasp's θ_max (eq. 22)",
            "modelled in two dimensions (2D)",
            577,
            deg(gap) < 0.01,
            "3-D θ_max − eq. 22: "
            + ", ".join(
                f"{g.tip} {tiny(deg(g.theta_max_3d - g.theta_max_eq22), 1e-5)}°" for g in geo
            ),
            table=THREE_D,
            value=deg(gap),
            unit="°",
            test="the 3-D patch grasp's force-closure limit (bisection on force_closure("
            "grasp_wrenches_3d)) within 0.01° of eq. 22",
            evidence="; ".join(
                f"{tipline(g)}; 3-D θ_max {deg(g.theta_max_3d):.4f}° vs eq. 22 "
                f"{deg(g.theta_max_eq22):.4f}°, eq. 19 {deg(g.theta_max_eq19):.4f}°, measured "
                f"slip {deg(g.theta_exp):.2f}°"
                for g in geo
            ),
            contact_model="per-point cones over the 3-D patch, free pressures",
        )
    )
    edge_gap = max(abs(g.eq29 - g.squeeze_3d["edge"]) for g in geo)
    parts = []
    for g in geo:
        parts.append(
            f"{g.tip} at θ = {deg(g.theta_exp):.2f}°: least squeeze of the patch's per-point "
            f"cones: free pressures {g.squeeze_3d['free']:.4f}, uniform "
            f"{g.squeeze_3d['uniform']:.4f}, Hertz {g.squeeze_3d['hertz']:.4f}, all the "
            f"pressure on the limiting edge {g.squeeze_3d['edge']:.4f} N (2-D arc: "
            f"{g.squeeze_2d['free']:.4f}, {g.squeeze_2d['uniform']:.4f}, "
            f"{g.squeeze_2d['hertz']:.4f} N); eq. 29 {g.eq29:.4f} N, eq. 30 {g.eq30:.4f} N; the "
            f"kernel's 3-D LP (squeeze_forces, {LP_POINTS}-sample patches, free pressures) "
            f"{g.lp_normal:.5f} N per finger, the lowest-point construction on the same samples "
            f"{g.construction_normal:.5f} N; resultant |F| of a finger {g.resultant_3d:.4f} N "
            f"(uniform) vs eq. 28 {g.eq28:.4f} N; the slip arc implies {g.implied_force:.4f} N "
            f"(fitted law), at which the patch slips at "
            f"{deg(g.slip_angle_at_implied['set_of_cones']):.2f}° (prescribed pressure), "
            f"{deg(g.slip_angle_at_implied['set_of_cones_free']):.2f}° (free), the resultant "
            f"cone at {deg(g.slip_angle_at_implied['resultant']):.2f}° (measured "
            f"{deg(g.theta_exp):.2f}°)"
        )
    out.append(
        new_claim(
            "eq. 29 is a squeeze force per-point friction over the arc can need",
            "N = R \\cos(\\alpha - \\omega)",
            886,
            "supported" if edge_gap < 1e-9 else "refuted",
            "; ".join(
                f"{g.tip}: eq. 29 {g.eq29:.4f} N = edge {g.squeeze_3d['edge']:.4f}; uniform "
                f"{g.squeeze_3d['uniform']:.4f}, free {g.squeeze_3d['free']:.4f} N"
                for g in geo
            ),
            table=THREE_D,
            value=edge_gap,
            unit="N",
            test="eq. 29 within the range of least squeeze forces of per-point cones over all "
            "pressure distributions of the patch (extremes: single points); |eq. 29 − the "
            "limiting edge's| < 1e-9 N",
            evidence="; ".join(parts),
            caveat="the worst case only: symmetric pressure needs eq. 30, free pressure less; "
            "nothing here is 3-D (the 2-D arc gives the same forces)",
            contact_model="per-point cones, all the pressure on the arc's limiting edge",
        )
    )
    eq30_gap = max(abs(g.eq30 - g.squeeze_3d[p]) for g in geo for p in ("uniform", "hertz"))
    out.append(
        new_claim(
            "eq. 30 (two fingers) is the squeeze of per-point cones under symmetric pressure",
            "W + N\\sin\\theta_{max} = \\mu N\\cos\\theta_{max}",
            900,
            eq30_gap < 1e-9,
            "largest |eq. 30 − patch squeeze| over uniform and Hertz pressure: "
            f"{tiny(eq30_gap, 1e-12)} N",
            table=KERNEL_ADDS,
            value=eq30_gap,
            unit="N",
            test="the package's own result, not a claim of the thesis: |eq. 30 − least squeeze "
            "of the patch's per-point cones| < 1e-9 N for uniform and Hertz pressure",
            evidence="; ".join(
                f"{g.tip}: eq. 30 {g.eq30:.6f} N, 3-D uniform "
                f"{g.squeeze_3d['uniform']:.6f} N, Hertz {g.squeeze_3d['hertz']:.6f} N"
                for g in geo
            ),
            contact_model="per-point cones, symmetric pressure (uniform or Hertz)",
        )
    )
    return out
