"""Grasps simulated in Drake: the kernel's objects and fingertips under real contact mechanics.

The optional ``sim`` extra (``pip install "softgrasp_rs[sim]"``) installs Drake; this module
imports it only when a simulation is asked for and raises :class:`SimUnavailableError` (an
``ImportError`` and a :class:`~softgrasp_rs.errors.SoftgraspError`) naming the extra when it
is missing.

**Units: SI throughout** — metres, kilograms, newtons, seconds, pascals (Drake's units). The
kernel's objects accept any length unit; the ones passed here must be in metres.

The scene (:func:`simulate_grasp`):

- the :class:`~softgrasp_rs.Object` is one free rigid body, its frame the world frame at
  ``t = 0``; its mass is ``mass`` or, by default, its volume times ``density``, its inertia
  that of a uniform solid of its shape (Drake's ``CalcSpatialInertia``). Primitives map to
  Drake's primitives, a convex hull to ``Convex``, a mesh to ``Mesh`` (rigid hydroelastic
  contact uses the mesh's own surface, non-convex included; Drake's *point* contact uses the
  mesh's convex hull);
- each :class:`~softgrasp_rs.Fingertip` is a light body (``finger_mass``) on a prismatic joint
  fixed to the world along its pose's approach axis (+z), pushed along it by a constant force
  so that it presses the object with ``normal_force`` (the actuator also cancels the
  fingertip's own weight along the axis). Its first-touch point is the kernel's
  (:func:`softgrasp_rs.contact_patch`), so a pose that misses is the kernel's error. With
  ``contact="hydroelastic"`` the fingertip is compliant-hydroelastic (pressure field
  ``p = E·e``, E the *hydroelastic modulus*) and the object rigid-hydroelastic; with
  ``contact="point"`` both use Drake's point contact (the control: one penalty point per
  contact, no patch);
- the fingertips collide with the object only, not with each other;
- friction: Coulomb with ``mu`` (static = dynamic) on both; Drake's SAP solver, fixed
  ``time_step``;
- the fingertips start pressed to the depth where the hydroelastic (or point) force equals
  ``normal_force`` (a static query), the object at rest; gravity acts from ``t = 0``.

**Held or slipped** (:class:`SimResult`): over the verdict window, the second half of the run
(the first half is the settling time), the object is *held* if its centre moved less than
:data:`HOLD_DRIFT` and its speed stayed below :data:`HOLD_SPEED`; it *slipped* if its centre
moved more than :data:`SLIP_DRIFT` from the start at any time or its speed in the window
exceeded :data:`SLIP_SPEED`. Anything in between has not settled: ``verdict ==
"unsettled"``, and :attr:`SimResult.held` raises :class:`SimulationNotSettledError` instead of
guessing (run longer).

**Calibrating the modulus** (:func:`calibrate_modulus`): Drake's rigid–compliant contact
surface is the object's surface inside the fingertip, so its shape depends only on the
fingertip's penetration δ, and the pressure on it is linear in E. The calibration finds (by
bisection, a static query) the δ at which the surface's arc length (a cylinder: R times the
surface's angular span about the axis, in the plane through the first-touch point) or area
equals the target, then sets E so that the contact force at that δ is ``normal_force``. The
remaining error is the mesh's: the calibrated patch is measured again at the force and the
relative error reported (:class:`Calibration`), and :func:`simulate_grasp` reports the patch
of its own last step.

The thesis's symmetric two-finger cylinder test is :func:`slip_angle` (bisection on θ) and
:func:`squeeze_test` (no gravity: does the object stay between the fingers?); both also pose
section 8's asymmetric grasp (``layout="asymmetric"``: one finger fixed on the horizontal, the
other at θ), and ``slip_angle(..., g=0)`` bisects the squeeze test's limit θ_max.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import real
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError, SoftgraspError
from softgrasp_rs.objects import Fingertip, Object

__all__ = [
    "CONTACT_MODELS",
    "DEFAULT_MODULUS",
    "HOLD_DRIFT",
    "HOLD_SPEED",
    "LAYOUTS",
    "SLIP_DRIFT",
    "SLIP_SPEED",
    "Calibration",
    "SimResult",
    "SimUnavailableError",
    "SimulationNotSettledError",
    "calibrate_modulus",
    "classify",
    "cylinder_poses",
    "drake_version",
    "holding_force",
    "simulate_grasp",
    "slip_angle",
    "squeeze_test",
]

#: Drake's contact models accepted by ``contact=``.
CONTACT_MODELS: tuple[str, ...] = ("hydroelastic", "point")
#: Hydroelastic modulus used when neither ``modulus`` nor a calibration target is given, Pa
#: (a soft silicone's order of magnitude).
DEFAULT_MODULUS: float = 3.0e5
#: Held: the object's centre moves less than this over the verdict window, m.
HOLD_DRIFT: float = 2.0e-4
#: Held: the object's speed stays below this over the verdict window, m/s.
HOLD_SPEED: float = 2.0e-3
#: Slipped: the object's centre is this far from where it started, m (the run stops there).
SLIP_DRIFT: float = 5.0e-3
#: Slipped: the object's speed in the verdict window exceeds this, m/s.
SLIP_SPEED: float = 1.0e-2
#: Default point-contact stiffness of the control, N/m.
POINT_STIFFNESS: float = 1.0e4
_CHUNK = 0.02  # s of simulated time between checks (drift, Ctrl-C)


class SimUnavailableError(SoftgraspError, ImportError):
    """Drake (the ``sim`` extra) is not installed."""

    __module__ = "softgrasp_rs.sim"


class SimulationNotSettledError(SoftgraspError, RuntimeError):
    """A simulation neither held nor clearly slipped within its duration."""

    __module__ = "softgrasp_rs.sim"


def _drake() -> Any:
    try:
        import pydrake  # noqa: F401
        import pydrake.geometry as geometry
        import pydrake.math as dmath
        import pydrake.multibody.plant as plant
        import pydrake.multibody.tree as tree
        import pydrake.systems.analysis as analysis
        import pydrake.systems.framework as framework
    except ImportError as exc:
        raise SimUnavailableError(
            "softgrasp_rs.sim needs Drake, which is not installed: "
            'pip install "softgrasp_rs[sim]" (Drake >= 1.51 for Python 3.11, >= 1.58 for '
            f"3.12 and later); import failed with: {exc}"
        ) from None

    from types import SimpleNamespace

    return SimpleNamespace(
        geometry=geometry, math=dmath, plant=plant, tree=tree, analysis=analysis,
        framework=framework,
    )  # fmt: skip


def drake_version() -> str:
    """The installed Drake's version (raises :class:`SimUnavailableError` without it)."""
    _drake()
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("drake")
    except PackageNotFoundError:  # a source build
        return "unknown"


# ---------------------------------------------------------------------------------- checks


def _positive(name: str, value: object) -> float:
    v = real(name, value)
    if not (math.isfinite(v) and v > 0):
        raise ArgumentError(f"{name} must be a finite number > 0, got {value!r}")
    return v


def _opt_positive(name: str, value: object) -> float | None:
    return None if value is None else _positive(name, value)


def _forces(value: object, n: int) -> NDArray[np.float64]:
    """``normal_force`` as (n,) finite positive newtons (a scalar is every fingertip's)."""
    if isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, bool):
        return np.full(n, _positive("normal_force", value))
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ArgumentTypeError(
            f"normal_force must be a number or one per fingertip, got {type(value).__name__}"
        ) from None
    if arr.shape != (n,):
        raise ArgumentError(
            f"normal_force must be a number or ({n},), one per fingertip; got shape {arr.shape}"
        )
    if not np.all(np.isfinite(arr) & (arr > 0)):
        raise ArgumentError(f"normal_force must be finite and > 0, got {arr.tolist()}")
    return arr


def _check_common(obj: object, tip: object, normal_force: object, mu: object, contact: object):
    if not isinstance(obj, Object):
        raise ArgumentTypeError(f"obj must be a softgrasp_rs.Object, got {type(obj).__name__}")
    if not isinstance(tip, Fingertip):
        raise ArgumentTypeError(f"tip must be a softgrasp_rs.Fingertip, got {type(tip).__name__}")
    if contact not in CONTACT_MODELS:
        raise ArgumentError(f"contact must be one of {CONTACT_MODELS}, got {contact!r}")
    f = _positive("normal_force", normal_force)
    m = _positive("mu", mu)
    return f, m


def _vector3(name: str, value: ArrayLike) -> NDArray[np.float64]:
    v = np.asarray(value, dtype=np.float64)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ArgumentError(f"{name} must be a finite (3,) vector, got {value!r}")
    return v


# ---------------------------------------------------------------------------------- shapes


def _write_obj(path: str, vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> None:
    with open(path, "w", encoding="ascii") as fh:
        for v in vertices:
            fh.write(f"v {v[0]:.17g} {v[1]:.17g} {v[2]:.17g}\n")
        for f in faces:
            fh.write(f"f {f[0] + 1} {f[1] + 1} {f[2] + 1}\n")


def _object_shape(d: Any, obj: Object, tmpdir: str) -> Any:
    _, args = obj.__reduce__()[:2]
    kind = obj.kind
    g = d.geometry
    if kind == "sphere":
        return g.Sphere(float(args[0]))
    if kind == "cylinder":
        return g.Cylinder(float(args[0]), 2.0 * float(args[1]))
    if kind == "capsule":
        return g.Capsule(float(args[0]), 2.0 * float(args[1]))
    if kind == "box":
        a, b, c = (float(x) for x in np.asarray(args[0], dtype=float))
        return g.Box(2 * a, 2 * b, 2 * c)
    path = os.path.join(tmpdir, "object.obj")
    if kind == "convex_hull":
        from scipy.spatial import ConvexHull

        pts = np.asarray(args[0], dtype=np.float64)
        _write_obj(path, pts, ConvexHull(pts).simplices)
        return g.Convex(path)
    if obj.mesh is None:  # pragma: no cover - every kind is handled above
        raise ArgumentError(f"cannot simulate an object of kind {kind!r}")
    vertices, faces = obj.mesh
    _write_obj(path, np.asarray(vertices), np.asarray(faces))
    return g.Mesh(path)


def _tip_shape(d: Any, tip: Fingertip) -> tuple[Any, Any, float]:
    """(Drake shape, its pose in the fingertip's frame, a length scale for its mesh)."""
    _, args = tip.__reduce__()[:2]
    g, rm = d.geometry, d.math
    if tip.kind == "ball":
        r = float(args[0])
        return g.Sphere(r), rm.RigidTransform(), r
    if tip.kind == "capsule":
        r, h = float(args[0]), float(args[1])
        # the kernel's capsule lies along x; Drake's along z
        return (
            g.Capsule(r, 2 * h),
            rm.RigidTransform(rm.RotationMatrix.MakeYRotation(0.5 * math.pi), [0, 0, 0]),
            r,
        )
    a, b, c = (float(x) for x in np.asarray(args[0], dtype=float))
    return g.Box(2 * a, 2 * b, 2 * c), rm.RigidTransform(), min(a, b, c)


# ----------------------------------------------------------------------------------- scene


@dataclass
class _Scene:
    diagram: Any
    plant: Any
    context: Any
    plant_context: Any
    body: Any
    joints: list[Any]
    tip_geometries: list[Any]
    axes: NDArray[np.float64]  # (F, 3) approach axes in the world
    touch: NDArray[np.float64]  # (F, 3) first-touch points in the world
    mass: float
    finger_mass: float


def _touch_poses(obj: Object, tip: Fingertip, poses: ArrayLike):
    """The fingertips' poses at first touch (kernel shape cast) and the touch points."""
    from softgrasp_rs.grasp import _poses, contact_patch

    p = _poses(poses)
    out, points = [], []
    eps = 1e-4 * tip.thickness
    for i, pose in enumerate(p):
        try:
            patch = contact_patch(obj, tip, pose, eps, max_points=1)
        except ValueError as exc:
            raise ArgumentError(f"fingertip pose {i}: {exc}") from None
        touch = np.array(patch.pose, dtype=np.float64)
        touch[:3, 3] -= eps * touch[:3, 2]
        out.append(touch)
        points.append(np.asarray(patch.contact_point))
    return np.array(out), np.array(points)


def _build(
    d: Any,
    obj: Object,
    tip: Fingertip,
    touch_poses: NDArray[np.float64],
    touch_points: NDArray[np.float64],
    *,
    mu: float,
    contact: str,
    modulus: float,
    time_step: float,
    gravity: NDArray[np.float64],
    mass: float | None,
    density: float,
    finger_mass: float,
    finger_damping: float,
    resolution: float | None,
    tmpdir: str,
    jaw: tuple[float, float] | None = None,
) -> _Scene:
    g, pl, tr, rm = d.geometry, d.plant, d.tree, d.math
    builder = d.framework.DiagramBuilder()
    config = pl.MultibodyPlantConfig(
        time_step=time_step,
        contact_model="hydroelastic" if contact == "hydroelastic" else "point",
        discrete_contact_approximation="sap" if time_step > 0 else "",
    )
    plant, scene_graph = pl.AddMultibodyPlant(config, builder)
    plant.mutable_gravity_field().set_gravity_vector(gravity)
    shape = _object_shape(d, obj, tmpdir)
    unit = tr.CalcSpatialInertia(shape, 1.0)  # density 1: mass = volume
    volume = unit.get_mass()
    if not volume > 0:
        raise ArgumentError("the object has no volume to give it a mass (pass mass=)")
    m = mass if mass is not None else density * volume
    inertia = tr.CalcSpatialInertia(shape, m / volume)
    body = plant.AddRigidBody("object", inertia)
    friction = pl.CoulombFriction(mu, mu)
    obj_props = g.ProximityProperties()
    res_obj = resolution if resolution is not None else obj.length / 40.0
    if contact == "hydroelastic":
        g.AddRigidHydroelasticProperties(res_obj, obj_props)
        g.AddContactMaterial(friction=friction, properties=obj_props)
    else:
        g.AddContactMaterial(
            dissipation=0.0, point_stiffness=POINT_STIFFNESS, friction=friction,
            properties=obj_props,
        )  # fmt: skip
    plant.RegisterCollisionGeometry(body, rm.RigidTransform(), shape, "object", obj_props)
    tshape, X_TG, tscale = _tip_shape(d, tip)
    joints, geoms, axes = [], [], []
    for i, pose in enumerate(touch_poses):
        tb = plant.AddRigidBody(
            f"tip{i}", tr.SpatialInertia.SolidSphereWithMass(finger_mass, tscale)
        )
        props = g.ProximityProperties()
        if contact == "hydroelastic":
            g.AddCompliantHydroelasticProperties(tscale / 6.0, modulus, props)
            g.AddContactMaterial(dissipation=0.0, friction=friction, properties=props)
            props.AddProperty("material", "relaxation_time", 0.01)
        else:
            g.AddContactMaterial(
                dissipation=0.0, point_stiffness=POINT_STIFFNESS, friction=friction,
                properties=props,
            )  # fmt: skip
            props.AddProperty("material", "relaxation_time", 0.01)
        geoms.append(plant.RegisterCollisionGeometry(tb, X_TG, tshape, f"tip{i}", props))
        X_WF = rm.RigidTransform(rm.RotationMatrix(pose[:3, :3]), pose[:3, 3])
        frame = plant.AddFrame(tr.FixedOffsetFrame(f"rail{i}", plant.world_frame(), X_WF))
        joint = plant.AddJoint(
            tr.PrismaticJoint(
                f"press{i}", frame, tb.body_frame(), [0.0, 0.0, 1.0], damping=finger_damping
            )
        )
        plant.AddJointActuator(f"push{i}", joint)
        if i == 0 and jaw is not None:  # a gripper's fixed jaw: a stiff spring at its depth
            plant.AddForceElement(tr.PrismaticSpring(joint, jaw[0], jaw[1]))
        joints.append(joint)
        axes.append(pose[:3, 2])
    plant.Finalize()
    # the fingertips touch the object only, never each other
    scene_graph.collision_filter_manager().Apply(
        g.CollisionFilterDeclaration().ExcludeWithin(g.GeometrySet(geoms))
    )
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    pc = plant.GetMyMutableContextFromRoot(context)
    return _Scene(
        diagram, plant, context, pc, body, joints, geoms, np.array(axes), touch_points, m,
        finger_mass,
    )  # fmt: skip


def _contacts(scene: _Scene, n_tips: int):
    """Per fingertip: (force on the object along the approach axis, patch area, surface
    vertices in the world or None)."""
    plant, pc = scene.plant, scene.plant_context
    results = plant.get_contact_results_output_port().Eval(pc)
    force = np.zeros(n_tips)
    area = np.zeros(n_tips)
    verts: list[Any] = [None] * n_tips
    ids = {gid: i for i, gid in enumerate(scene.tip_geometries)}
    for k in range(results.num_hydroelastic_contacts()):
        info = results.hydroelastic_contact_info(k)
        surf = info.contact_surface()
        i = ids.get(surf.id_M(), ids.get(surf.id_N()))
        if i is None:
            continue
        f = np.asarray(info.F_Ac_W().translational())
        force[i] += abs(float(f @ scene.axes[i]))
        area[i] += surf.total_area()
        mesh = surf.poly_mesh_W() if not surf.is_triangle() else surf.tri_mesh_W()
        verts[i] = np.array([mesh.vertex(j) for j in range(mesh.num_vertices())])
    for k in range(results.num_point_pair_contacts()):
        info = results.point_pair_contact_info(k)
        pair = info.point_pair()
        i = ids.get(pair.id_A, ids.get(pair.id_B))
        if i is None:
            continue
        force[i] += abs(float(np.asarray(info.contact_force()) @ scene.axes[i]))
    return force, area, verts


def _arc(verts: NDArray[np.float64] | None, touch: NDArray[np.float64]) -> float:
    """Arc length of a contact surface on a cylinder of axis z through the origin: R times the
    angular span of its vertices about the axis."""
    if verts is None or len(verts) == 0:
        return 0.0
    phi0 = math.atan2(touch[1], touch[0])
    phi = np.arctan2(verts[:, 1], verts[:, 0]) - phi0
    phi = (phi + math.pi) % (2 * math.pi) - math.pi
    return float(np.hypot(touch[0], touch[1]) * (phi.max() - phi.min()))


def _set_depths(scene: _Scene, depths: NDArray[np.float64]) -> None:
    for j, q in zip(scene.joints, depths, strict=True):
        j.set_translation(scene.plant_context, float(q))


# --------------------------------------------------------------------------- calibration


@dataclass(frozen=True)
class Calibration:
    """A calibrated hydroelastic modulus.

    Attributes:
        modulus: E, Pa.
        depth: the fingertip's penetration at ``normal_force``, m.
        target: the target arc length (m) or area (m²); ``metric`` says which.
        metric: ``"arc_length"`` or ``"area"``.
        achieved: the same metric of Drake's contact surface at ``normal_force`` with E.
        error: ``achieved / target − 1``.
    """

    modulus: float
    depth: float
    target: float
    metric: str
    achieved: float
    error: float


def _static_scene(d, obj, tip, touch_poses, touch_points, mu, modulus, resolution, tmpdir):
    return _build(
        d, obj, tip, touch_poses, touch_points, mu=mu, contact="hydroelastic", modulus=modulus,
        time_step=0.0, gravity=np.zeros(3), mass=1.0, density=1.0, finger_mass=1e-3,
        finger_damping=0.0, resolution=resolution, tmpdir=tmpdir,
    )  # fmt: skip


def _measure(scene: _Scene, depth: float, n: int, metric: str):
    _set_depths(scene, np.full(n, depth))
    force, area, verts = _contacts(scene, n)
    if metric == "arc_length":
        value = _arc(verts[0], scene.touch[0])
    else:
        value = float(area[0])
    return float(force[0]), value


def _depth_for(fn, target: float, hi: float, what: str) -> float:
    """The least depth in (0, hi] at which the increasing ``fn`` reaches ``target``
    (bracket grown from hi/1024 by doubling, then bisection to 1 nm)."""
    lo, top = 0.0, hi
    hi = top / 1024.0
    while fn(hi) < target:
        if hi >= top:
            raise ArgumentError(
                f"the fingertip cannot reach a {what} of {target:g} before it is pressed "
                f"{top:g} m in; ask for less"
            )
        lo, hi = hi, min(top, 2.0 * hi)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if fn(mid) < target:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-9:
            break
    return 0.5 * (lo + hi)


def calibrate_modulus(
    obj: Object,
    tip: Fingertip,
    pose: ArrayLike,
    normal_force: float,
    *,
    arc_length: float | None = None,
    area: float | None = None,
    mu: float = 1.0,
    resolution: float | None = None,
) -> Calibration:
    """The hydroelastic modulus E (Pa) at which ``tip`` at ``pose``, pressed on ``obj`` with
    ``normal_force`` (N), makes a contact surface of the target ``arc_length`` (m; ``obj``
    must be a cylinder, axis z) or ``area`` (m², e.g. the kernel's ``contact_patch(...).area``
    at the depth the force gives). See the module docstring for the method."""
    d = _drake()
    f, _ = _check_common(obj, tip, normal_force, mu, "hydroelastic")
    if (arc_length is None) == (area is None):
        raise ArgumentError("give exactly one calibration target: arc_length= or area=")
    metric = "arc_length" if arc_length is not None else "area"
    target = _positive(metric, arc_length if arc_length is not None else area)
    if metric == "arc_length" and obj.kind != "cylinder":
        raise ArgumentError(
            f"an arc_length target needs a cylinder object (axis z), got a {obj.kind}; "
            "use area= for other objects"
        )
    touch_poses, touch_points = _touch_poses(
        obj, tip, np.asarray(pose)[None] if np.ndim(pose) == 2 else pose
    )
    touch_poses, touch_points = touch_poses[:1], touch_points[:1]
    with tempfile.TemporaryDirectory() as tmp:
        e0 = 1.0e5
        scene = _static_scene(d, obj, tip, touch_poses, touch_points, mu, e0, resolution, tmp)
        hi = 0.5 * tip.thickness
        depth = _depth_for(lambda q: _measure(scene, q, 1, metric)[1], target, hi, metric)
        f0, _ = _measure(scene, depth, 1, metric)
        if not f0 > 0:
            raise SimulationNotSettledError("no contact force at the calibrated depth")
        modulus = e0 * f / f0
        scene = _static_scene(d, obj, tip, touch_poses, touch_points, mu, modulus, resolution, tmp)
        depth_f = _depth_for(lambda q: _measure(scene, q, 1, metric)[0], f, hi, "force")
        achieved = _measure(scene, depth_f, 1, metric)[1]
    return Calibration(modulus, depth_f, target, metric, achieved, achieved / target - 1.0)


# ---------------------------------------------------------------------------- simulation


def classify(drift: float, window_drift: float, max_speed: float) -> str:
    """The verdict from the object's motion (SI): ``"slipped"`` if ``drift`` (from the start)
    > :data:`SLIP_DRIFT` or ``max_speed`` (in the verdict window) > :data:`SLIP_SPEED`;
    ``"held"`` if ``window_drift`` < :data:`HOLD_DRIFT` and ``max_speed`` < :data:`HOLD_SPEED`;
    otherwise ``"unsettled"`` (NaN counts as unsettled)."""
    if drift > SLIP_DRIFT or max_speed > SLIP_SPEED:
        return "slipped"
    if window_drift < HOLD_DRIFT and max_speed < HOLD_SPEED:
        return "held"
    return "unsettled"


@dataclass(frozen=True)
class SimResult:
    """One simulated grasp (SI units).

    Attributes:
        verdict: ``"held"``, ``"slipped"`` or ``"unsettled"`` (module docstring).
        drift: the object centre's displacement from its start at the end, m.
        window_drift: its displacement over the verdict window (second half), m.
        max_speed: its largest speed in the verdict window, m/s.
        rotation: its rotation from the start at the end, radians.
        patch_area: (F,) each fingertip's contact-surface area at the end, m² (Drake's
            hydroelastic surface; zeros under point contact or once contact is lost).
        arc_length: (F,) each surface's arc (cylinders only; NaN otherwise), m.
        contact_force: (F,) each fingertip's contact force along its axis at the end, N.
        modulus: the hydroelastic modulus used, Pa (None under point contact).
        calibration: the :class:`Calibration` when a target was given.
        mass: the object's mass, kg. duration, time_step: s. wall_time: s taken.
    """

    verdict: str
    drift: float
    window_drift: float
    max_speed: float
    rotation: float
    patch_area: NDArray[np.float64]
    arc_length: NDArray[np.float64]
    contact_force: NDArray[np.float64]
    modulus: float | None
    mass: float
    duration: float
    time_step: float
    wall_time: float
    calibration: Calibration | None = None
    trajectory: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 4)), repr=False)

    @property
    def held(self) -> bool:
        """True if held, False if slipped; :class:`SimulationNotSettledError` if neither."""
        if self.verdict == "unsettled":
            raise SimulationNotSettledError(
                f"the simulation did not settle in {self.duration:g} s (drift over the verdict "
                f"window {self.window_drift:.3g} m, speed up to {self.max_speed:.3g} m/s; held "
                f"needs < {HOLD_DRIFT:g} m and < {HOLD_SPEED:g} m/s, slipped > {SLIP_DRIFT:g} m "
                f"or > {SLIP_SPEED:g} m/s): run it longer"
            )
        return self.verdict == "held"


def simulate_grasp(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    normal_force: float,
    mu: float,
    *,
    gravity: ArrayLike = (0.0, 0.0, -9.81),
    mass: float | None = None,
    duration: float = 1.0,
    time_step: float = 1e-3,
    contact: str = "hydroelastic",
    modulus: float | None = None,
    arc_length: float | None = None,
    patch_area: float | None = None,
    density: float = 1000.0,
    finger_mass: float = 0.01,
    finger_damping: float = 2.0,
    resolution: float | None = None,
    jaw_stiffness: float | None = None,
) -> SimResult:
    """Simulate ``obj`` held by fingertips ``tip`` at ``poses``, each pressed with
    ``normal_force``, in Drake (SI units: m, kg, N, s).

    Args:
        obj: the object, in metres; tip: the fingertip (every finger), in metres.
        poses: (F, 4, 4) fingertip poses in the object's frame (approach along +z), as for
            :func:`softgrasp_rs.grasp_wrenches`; a pose that misses raises ArgumentError.
        normal_force: each fingertip's push along its axis, N > 0: a number (every
            fingertip's) or (F,), one per fingertip.
        mu: Coulomb friction coefficient > 0 (static = dynamic).
        gravity: m/s² in the object's (= world) frame; ``(0, 0, 0)`` for none.
        mass: the object's mass, kg > 0; default its volume × ``density`` (kg/m³).
        duration: simulated time, s (the first half settles, the second is judged).
        time_step: Drake's discrete step, s.
        contact: ``"hydroelastic"`` (compliant fingertips) or ``"point"`` (the control).
        modulus: hydroelastic modulus E, Pa > 0; default: calibrated to ``arc_length`` (m)
            or ``patch_area`` (m²) if one is given (:func:`calibrate_modulus`), else
            :data:`DEFAULT_MODULUS`.
        finger_mass: each fingertip body's mass, kg; finger_damping: its joint's viscous
            damping, N·s/m; resolution: the rigid object's hydroelastic mesh size, m
            (default ``obj.length / 40``).
        jaw_stiffness: N/m; if given, fingertip 0 is a gripper's fixed jaw: a spring of this
            stiffness holds it at its pressed depth (where it still pushes its force), so the
            grasp cannot drift along a line of collinear fingertips (an antipodal grasp on
            free force-controlled rails has no stiffness along its axis); default None:
            every fingertip only force-controlled.

    Returns:
        :class:`SimResult` (``.held``, ``.drift``, ``.patch_area``, ``.modulus``, ...).
    """
    d = _drake()
    f0 = normal_force if np.ndim(normal_force) == 0 else 1.0  # type: ignore[arg-type]
    _, m = _check_common(obj, tip, f0, mu, contact)
    mass = _opt_positive("mass", mass)
    jaw = _opt_positive("jaw_stiffness", jaw_stiffness)
    duration = _positive("duration", duration)
    time_step = _positive("time_step", time_step)
    density = _positive("density", density)
    finger_mass = _positive("finger_mass", finger_mass)
    g = _vector3("gravity", gravity)
    if time_step > 0.1 * duration:
        raise ArgumentError(f"time_step {time_step:g} s is too long for duration {duration:g} s")
    n_steps = duration / time_step
    if n_steps > 1e7:
        raise ArgumentError(f"{n_steps:.3g} steps requested: at most 1e7 (duration / time_step)")
    touch_poses, touch_points = _touch_poses(obj, tip, poses)
    n = len(touch_poses)
    fs = _forces(normal_force, n)
    f = float(fs[0])
    calibration = None
    if contact == "point":
        if modulus is not None or arc_length is not None or patch_area is not None:
            raise ArgumentError(
                "modulus, arc_length and patch_area are hydroelastic parameters; pass them "
                "with contact='hydroelastic'"
            )
        used = None
    elif modulus is not None:
        if arc_length is not None or patch_area is not None:
            raise ArgumentError("give modulus= or a calibration target, not both")
        used = _positive("modulus", modulus)
    elif arc_length is not None or patch_area is not None:
        first = np.asarray(poses, dtype=np.float64).reshape(-1, 4, 4)[0]
        calibration = calibrate_modulus(
            obj, tip, first, f, arc_length=arc_length, area=patch_area, mu=m, resolution=resolution
        )
        used = calibration.modulus
    else:
        used = DEFAULT_MODULUS
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        # 1. the pressed depth: a static query per fingertip
        if contact == "hydroelastic":
            assert used is not None
            st = _static_scene(d, obj, tip, touch_poses, touch_points, m, used, resolution, tmp)
            depths = np.zeros(n)
            for i in range(n):

                def force_at(q: float, i: int = i) -> float:
                    dd = np.zeros(n)
                    dd[i] = q
                    _set_depths(st, dd)
                    return float(_contacts(st, n)[0][i])

                depths[i] = _depth_for(force_at, fs[i], 0.5 * tip.thickness, "force")
        else:
            depths = fs / POINT_STIFFNESS
        # 2. the dynamics
        scene = _build(
            d, obj, tip, touch_poses, touch_points, mu=m, contact=contact,
            modulus=used if used is not None else DEFAULT_MODULUS, time_step=time_step,
            gravity=g, mass=mass, density=density, finger_mass=finger_mass,
            finger_damping=finger_damping, resolution=resolution, tmpdir=tmp,
            jaw=None if jaw is None else (float(depths[0]), jaw),
        )  # fmt: skip
        plant, pc = scene.plant, scene.plant_context
        _set_depths(scene, depths)
        push = np.array(
            [fi - finger_mass * float(g @ a) for fi, a in zip(fs, scene.axes, strict=True)]
        )
        plant.get_actuation_input_port().FixValue(pc, push)
        sim = d.analysis.Simulator(scene.diagram, scene.context)
        sim.Initialize()
        X0 = plant.EvalBodyPoseInWorld(pc, scene.body)
        c_body = np.asarray(obj.centre, dtype=np.float64)
        p0 = np.asarray(X0 @ c_body)
        traj = [(0.0, 0.0, 0.0, 0.0)]
        t, verdict = 0.0, ""
        window_start = 0.5 * duration
        p_window = None
        max_speed = 0.0
        while t < duration - 1e-12:
            t = min(duration, t + _CHUNK)
            sim.AdvanceTo(t)
            X = plant.EvalBodyPoseInWorld(pc, scene.body)
            p = np.asarray(X @ c_body)
            v = np.asarray(
                plant.EvalBodySpatialVelocityInWorld(pc, scene.body)
                .Shift(np.asarray(X.rotation() @ c_body))
                .translational()
            )
            drift = float(np.linalg.norm(p - p0))
            speed = float(np.linalg.norm(v))
            traj.append((t, drift, speed, 0.0))
            if t >= window_start - 1e-12:
                if p_window is None:
                    p_window = p
                max_speed = max(max_speed, speed)
            if drift > SLIP_DRIFT or not np.all(np.isfinite(p)):
                verdict = "slipped"
                break
        X = plant.EvalBodyPoseInWorld(pc, scene.body)
        p = np.asarray(X @ c_body)
        rot = X0.rotation().inverse() @ X.rotation()
        angle = float(rot.ToAngleAxis().angle())
        wdrift = float(np.linalg.norm(p - p_window)) if p_window is not None else float("nan")
        if not verdict:
            verdict = classify(float(np.linalg.norm(p - p0)), wdrift, max_speed)
        force, area, verts = _contacts(scene, n)
        arcs = np.array(
            [
                _arc(verts[i], touch_points[i]) if obj.kind == "cylinder" else math.nan
                for i in range(n)
            ]
        )
    return SimResult(
        verdict=verdict, drift=float(np.linalg.norm(p - p0)), window_drift=wdrift,
        max_speed=max_speed, rotation=angle, patch_area=area, arc_length=arcs,
        contact_force=force, modulus=used, mass=scene.mass, duration=duration,
        time_step=time_step, wall_time=time.perf_counter() - start, calibration=calibration,
        trajectory=np.array(traj),
    )  # fmt: skip


# ------------------------------------------------------------ the thesis's cylinder test


#: the thesis's two-finger layouts on the cylinder (``layout=`` of :func:`slip_angle`,
#: :func:`squeeze_test`, :func:`cylinder_poses`): ``"symmetric"`` (sections 6–7: the fingers
#: at ±θ above the horizontal) and ``"asymmetric"`` (section 8: finger 0 fixed on the right
#: horizontal, finger 1 at θ above the left horizontal; θ > π/2 puts it right of the top)
LAYOUTS: tuple[str, ...] = ("symmetric", "asymmetric")


def _layout(layout: object) -> str:
    if layout not in LAYOUTS:
        raise ArgumentError(f"layout must be one of {LAYOUTS}, got {layout!r}")
    return str(layout)


def _arc_centres(theta: float, layout: str) -> tuple[float, float]:
    """The polar angles of the two arc centres (finger 0 on the right, finger 1 on the left)."""
    return (theta if layout == "symmetric" else 0.0, math.pi - theta)


def cylinder_poses(
    theta: float,
    radius: float,
    finger_radius: float,
    *,
    gap: float | None = None,
    layout: str = "symmetric",
) -> NDArray[np.float64]:
    """The two fingertip poses of the thesis's grasp on a cylinder of ``radius`` (axis z):
    ``layout="symmetric"`` (sections 6–7) puts the arc centres at R(±cos θ, sin θ, 0);
    ``"asymmetric"`` (section 8, figure 41) puts finger 0 at R(1, 0, 0) and finger 1 at
    R(−cos θ, sin θ, 0). Each approaches towards the axis, its ball's centre ``gap`` (default
    r/2) farther out than touching. Lengths in metres, θ in radians."""
    r = float(finger_radius)
    gap = 0.5 * r if gap is None else gap
    out = np.zeros((2, 4, 4))
    for k, phi in enumerate(_arc_centres(float(theta), _layout(layout))):
        n = np.array([math.cos(phi), math.sin(phi), 0.0])
        z = -n
        x = np.array([0.0, 0.0, 1.0])
        y = np.cross(z, x)
        out[k, :3, 0], out[k, :3, 1], out[k, :3, 2] = x, y, z
        out[k, :3, 3] = (radius + r + gap) * n
        out[k, 3, 3] = 1.0
    return out


def _cylinder(radius: float, half_height: float | None) -> Object:
    return Object.cylinder(radius, half_height if half_height is not None else radius)


def slip_angle(
    mu: float,
    normal_force: float,
    radius: float,
    finger_radius: float,
    *,
    arc_length: float | None = None,
    mass: float = 0.0255,
    contact: str = "hydroelastic",
    tol: float = math.radians(0.1),
    bracket: tuple[float, float] | None = None,
    modulus: float | None = None,
    duration: float = 0.6,
    time_step: float = 1e-3,
    half_height: float | None = None,
    g: float = 9.81,
    verbose: bool = False,
    layout: str = "symmetric",
) -> float:
    """The simulated slip angle (radians) of the thesis's symmetric two-finger cylinder test:
    two ball fingertips (``finger_radius``, m) at ±θ above the horizontal press a free
    cylinder (``radius``, m; axis horizontal; ``mass`` kg, default the thesis's 25.5 g) with
    ``normal_force`` N each under gravity ``g``; the largest θ at which it is held, by
    bisection to ``tol`` radians. With ``g=0`` it is the largest θ at which Nguyen's squeeze
    test (:func:`squeeze_test`) holds: the simulated θ_max.

    Args:
        arc_length: the patch's arc length at that force, m: the hydroelastic modulus is
            calibrated to it once (:func:`calibrate_modulus`); or give ``modulus`` (Pa).
        bracket: (θ_lo, θ_hi), radians: held at θ_lo and slipped at θ_hi (both checked);
            default (0, k (atan μ + s/R) + 0.1), k = 1 symmetric, 2 asymmetric; θ_hi is
            capped 0.05 k rad short of where the arcs would meet (k (π/2 − s/2R)).
        duration, time_step: of each simulation (s).
        layout: ``"symmetric"`` or ``"asymmetric"`` (section 8: finger 0 fixed on the right
            horizontal, θ the left finger's angle; :func:`cylinder_poses`).

    Raises:
        SimulationNotSettledError: a simulation in the bisection did not settle even when
            run twice as long.
        ArgumentError: bad input, or the grasp is not held at θ_lo / held at θ_hi.
    """
    _drake()
    mu_ = _positive("mu", mu)
    f = _positive("normal_force", normal_force)
    R = _positive("radius", radius)
    r = _positive("finger_radius", finger_radius)
    _positive("mass", mass)
    tol = _positive("tol", tol)
    k = 1.0 if _layout(layout) == "symmetric" else 2.0
    obj = _cylinder(R, half_height)
    tip = Fingertip.ball(r)
    if contact == "hydroelastic" and modulus is None:
        if arc_length is None:
            modulus = DEFAULT_MODULUS
        else:
            modulus = calibrate_modulus(
                obj, tip, cylinder_poses(0.0, R, r)[0], f, arc_length=arc_length, mu=mu_
            ).modulus
    s = arc_length or 0.0
    lo, hi = bracket if bracket is not None else (0.0, k * (math.atan(mu_) + s / R) + 0.1)
    hi = min(hi, k * (0.5 * math.pi - s / (2 * R) - 0.05))

    scene = _CylinderScene(
        obj, tip, R, r, mu_, g, mass, duration, time_step, contact, modulus, layout
    )

    def held(theta: float) -> bool:
        return scene.held(theta, f, f"theta={math.degrees(theta):.3f} deg", verbose)

    if not held(lo):
        raise ArgumentError(f"the grasp slips already at the bracket's low end θ={lo:g} rad")
    if held(hi):
        raise ArgumentError(f"the grasp holds still at the bracket's high end θ={hi:g} rad")
    return _bisect(held, lo, hi, tol, held_low=True)


@dataclass(frozen=True)
class _CylinderScene:
    """The thesis's grasp of a cylinder (``layout``: symmetric at ±θ, or section 8's
    asymmetric one) under gravity ``g`` (−y), for the bisections: whether it holds at θ with
    a squeeze per finger."""

    obj: Object
    tip: Fingertip
    radius: float
    finger_radius: float
    mu: float
    g: float
    mass: float
    duration: float
    time_step: float
    contact: str
    modulus: float | None
    layout: str = "symmetric"

    def held(self, theta: float, force: float, label: str, verbose: bool) -> bool:
        poses = cylinder_poses(theta, self.radius, self.finger_radius, layout=self.layout)
        return _settled_held(
            lambda k: simulate_grasp(
                self.obj, self.tip, poses, force, self.mu, gravity=(0.0, -self.g, 0.0),
                mass=self.mass, duration=k * self.duration, time_step=self.time_step,
                contact=self.contact,
                modulus=self.modulus if self.contact == "hydroelastic" else None,
            ),
            label, verbose,
        )  # fmt: skip


def _settled_held(run: Callable[[int], SimResult], label: str, verbose: bool) -> bool:
    """Whether ``run(k)`` (a simulation of k × the duration) holds; an unsettled run is rerun
    once at twice the duration, and one still unsettled raises
    :class:`SimulationNotSettledError`."""
    res = None
    for k in (1, 2):
        res = run(k)
        if verbose:
            print(f"  {label}: {res.verdict} (drift {res.drift:.2e} m, {res.wall_time:.1f} s)",
                  flush=True)  # fmt: skip
        if res.verdict != "unsettled":
            return res.verdict == "held"
    assert res is not None
    return res.held  # raises SimulationNotSettledError


def _bisect(
    held: Callable[[float], bool], lo: float, hi: float, tol: float, held_low: bool
) -> float:
    """The held/slipped boundary in [lo, hi] to ``tol`` (at most 64 halvings); ``held_low``:
    the grasp holds at ``lo`` (and slips at ``hi``), else the reverse."""
    for _ in range(64):
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        if held(mid) == held_low:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def squeeze_test(
    mu: float,
    normal_force: float,
    radius: float,
    finger_radius: float,
    theta: float,
    *,
    arc_length: float | None = None,
    modulus: float | None = None,
    mass: float = 0.0255,
    contact: str = "hydroelastic",
    duration: float = 0.6,
    time_step: float = 1e-3,
    half_height: float | None = None,
    layout: str = "symmetric",
) -> SimResult:
    """Nguyen's squeeze test of the thesis's grasp (section 7.3), no gravity: two ball
    fingertips at ±``theta`` (radians) squeeze the cylinder with ``normal_force`` N each; the
    result says whether it stays (held) or squirts out (slipped). SI units; the modulus is
    calibrated to ``arc_length`` (m) if given. ``layout="asymmetric"``: section 8's grasp,
    finger 0 fixed on the right horizontal and finger 1 at ``theta`` above the left one
    (:func:`cylinder_poses`)."""
    _drake()
    R = _positive("radius", radius)
    r = _positive("finger_radius", finger_radius)
    return simulate_grasp(
        _cylinder(R, half_height), Fingertip.ball(r),
        cylinder_poses(theta, R, r, layout=layout),
        normal_force, mu, gravity=(0.0, 0.0, 0.0), mass=mass, duration=duration,
        time_step=time_step, contact=contact, modulus=modulus,
        arc_length=arc_length if modulus is None and contact == "hydroelastic" else None,
    )  # fmt: skip


def holding_force(
    mu: float,
    theta: float,
    radius: float,
    finger_radius: float,
    *,
    modulus: float | None = None,
    arc_length: float | None = None,
    calibration_force: float | None = None,
    mass: float = 0.0255,
    contact: str = "hydroelastic",
    tol: float = 2e-3,
    bracket: tuple[float, float] = (0.05, 2.0),
    duration: float = 0.6,
    time_step: float = 1e-3,
    half_height: float | None = None,
    g: float = 9.81,
    verbose: bool = False,
) -> float:
    """The least squeeze force (N per finger) at which the thesis's symmetric grasp at ±θ
    (radians) holds the cylinder under gravity ``g``, by bisection on the force to ``tol`` N
    within ``bracket`` (held at its top, slipped at its bottom: both checked). SI units.

    The fingertips' modulus is ``modulus`` (Pa) or calibrated once so that the patch's arc
    is ``arc_length`` (m) at ``calibration_force`` (N); it stays fixed while the force varies,
    so the patch grows with the force as the material's would.
    """
    _drake()
    mu_ = _positive("mu", mu)
    R = _positive("radius", radius)
    r = _positive("finger_radius", finger_radius)
    _positive("mass", mass)
    tol = _positive("tol", tol)
    obj = _cylinder(R, half_height)
    tip = Fingertip.ball(r)
    if contact == "hydroelastic" and modulus is None:
        if arc_length is None or calibration_force is None:
            raise ArgumentError("give modulus=, or arc_length= with calibration_force=")
        modulus = calibrate_modulus(
            obj, tip, cylinder_poses(0.0, R, r)[0], calibration_force, arc_length=arc_length,
            mu=mu_,
        ).modulus  # fmt: skip
    lo, hi = (_positive("bracket[0]", bracket[0]), _positive("bracket[1]", bracket[1]))

    scene = _CylinderScene(obj, tip, R, r, mu_, g, mass, duration, time_step, contact, modulus)

    def held(force: float) -> bool:
        return scene.held(theta, force, f"N={force:.4f} N", verbose)

    if held(lo):
        raise ArgumentError(f"the grasp holds already at the bracket's low force {lo:g} N")
    if not held(hi):
        raise ArgumentError(f"the grasp slips still at the bracket's high force {hi:g} N")
    return _bisect(held, lo, hi, tol, held_low=False)
