"""Type stubs of the compiled kernel ``softgrasp_rs._core``."""

import os
from collections.abc import Callable
from typing import Any, final

import numpy as np
from numpy.typing import ArrayLike, NDArray

# float64 arrays (axes, points, wrenches, ...) and the progress callback ``(done, total)``
_F64 = NDArray[np.float64]
_Progress = Callable[[int, int], object]

__version__: str
FC_TOL: float
MAX_CONE_EDGES: int
MAX_WRENCHES: int
MAX_COORDINATE: float
MIN_LENGTH: float
MIN_FRICTION_REL_TOL: float
MAX_FRICTION: float
MAX_PATCH_SAMPLES: int
PATCH_PROFILES: tuple[str, ...]
CONTACT_MODELS: tuple[str, ...]
GRASP_MODELS: tuple[str, ...]
CLOSED_FORM_MODELS: tuple[str, ...]
FORCE_MODELS: tuple[str, ...]
SWEEP_MODELS: tuple[str, ...]
SWEEP_THESIS_MODELS: tuple[str, ...]
FORCE_DEFAULT_N_POINTS: int
DEFAULT_MAX_POINTS: int
FORCE_MODEL_ALIASES: dict[str, str]
SWEEP_DEFAULT_N_POINTS: int
SWEEP_MIN_N_POINTS: int
SWEEP_MAX_N_POINTS: int
SWEEP_DEFAULT_TOL: float
SWEEP_DEFAULT_MAX_BYTES: int
SET_OF_CONES_MU_MAX: float

def theta_max_closed_form(
    mu: _F64, arc_length: _F64, radius: float, model: str, asymmetric: bool = False
) -> _F64: ...
def sweep(
    out: NDArray[np.bool_] | None,
    theta: _F64,
    mu: _F64,
    arc_length: _F64,
    radius: float,
    model: str,
    n_points: int,
    n_threads: int | None = None,
    progress: _Progress | None = None,
    max_bytes: int | None = None,
    check_only: bool = False,
) -> None: ...
def theta_max_map(
    out: _F64 | None,
    mu: _F64,
    arc_length: _F64,
    radius: float,
    model: str,
    tol: float,
    n_points: int,
    n_threads: int | None = None,
    progress: _Progress | None = None,
    max_bytes: int | None = None,
    check_only: bool = False,
) -> None: ...
def check_output_size(shape: list[int], bytes_per_cell: int, max_bytes: int) -> int: ...
def min_normal_force_array(
    weight: _F64,
    mu: _F64,
    theta: _F64,
    arc_length: _F64,
    radius: float,
    model: str,
    load_angle: float,
    n_points: int,
) -> _F64: ...
def effective_half_angle_array(mu: _F64, arc_length: _F64, radius: float, model: str) -> _F64: ...
def slip_angle_array(
    weight: _F64,
    mu: _F64,
    normal_force: _F64,
    arc_length: _F64,
    radius: float,
    model: str,
    load_angle: float,
    n_points: int,
) -> _F64: ...
def contact_forces(
    weight: float,
    mu: float,
    theta: float,
    arc_length: float,
    radius: float,
    model: str,
    load_angle: float,
    n_points: int,
) -> dict[str, Any] | None: ...

# closure (rigorous force closure, Ferrari–Canny ε, Nguyen)
def force_closure(wrenches: _F64) -> bool: ...
def epsilon_quality(wrenches: _F64) -> float: ...
def closure_margin(wrenches: _F64) -> float: ...
def force_closure_batch(wrenches: _F64) -> NDArray[np.bool_]: ...
def epsilon_quality_batch(wrenches: _F64) -> _F64: ...
def closure_margin_batch(wrenches: _F64) -> _F64: ...
def closure_tolerance() -> float: ...

# a planar contact: ((x, y) point, (x, y) inward normal)
_Contact2 = tuple[tuple[float, float], tuple[float, float]]

def nguyen_two_contacts(contacts: tuple[_Contact2, _Contact2], mu: float) -> bool: ...

# patch (contact patches with parry): (points, normals, weights, arc length or area)
_PatchArrays = tuple[_F64, _F64, _F64, float]

def contact_patch_2d(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    n_points: int,
    profile: str = "uniform",
) -> _PatchArrays: ...
def contact_patch_arc(
    object_radius: float, theta: float, arc_length: float, n_points: int, profile: str = "uniform"
) -> _PatchArrays: ...
def contact_patch_sphere(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    rings: int,
    sectors: int,
    profile: str = "uniform",
) -> _PatchArrays: ...
def contact_patch_cylinder(
    object_radius: float,
    half_height: float,
    finger_radius: float,
    theta: float,
    depth: float,
    n_angle: int,
    n_axial: int,
    profile: str = "uniform",
) -> _PatchArrays: ...
def cylinder_patch_extent(
    object_radius: float, finger_radius: float, depth: float
) -> tuple[float, float]: ...

# wrench (cone edges, Table 1 contact models, set-of-cones wrench sets)
def contact_wrenches_2d(
    contacts: tuple[_F64, _F64],
    mu: float,
    model: str,
    centre: tuple[float, float],
    torque_scale: float | None = None,
    torsion: float = 0.0,
) -> _F64: ...
def contact_wrenches_3d(
    contacts: tuple[_F64, _F64],
    mu: float,
    model: str,
    torsion: float,
    edges: int,
    centre: tuple[float, float, float],
    torque_scale: float | None = None,
) -> _F64: ...
def symmetric_grasp_2d(
    object_radius: float,
    theta: float,
    arc_length: float,
    n_points: int,
    mu: float,
    torque_scale: float,
) -> _F64: ...
def grasp_wrenches_2d(
    model: str,
    object_radius: float,
    theta: float,
    arc_length: float,
    n_points: int,
    mu: float,
    torque_scale: float | None = None,
) -> _F64: ...
def cone_edges_2d(normal: tuple[float, float], mu: float) -> _F64: ...
def cone_edges_3d(normal: tuple[float, float, float], mu: float, edges: int) -> _F64: ...
def tangent_basis(
    normal: tuple[float, float, float],
) -> tuple[tuple[float, float, float], tuple[float, float, float]]: ...

# objects, fingertips, patches and grasps on any shape (grasp.rs)
GRASP_CONTACT_MODELS: tuple[str, ...]
OBJECT_KINDS: list[str]
REASON_CODES: tuple[str, ...]

@final
class Object:
    def __new__(cls, *_args: object, **_kwargs: object) -> Object: ...
    @staticmethod
    def sphere(radius: float) -> Object: ...
    @staticmethod
    def cylinder(radius: float, half_height: float) -> Object: ...
    @staticmethod
    def box(half_extents: ArrayLike) -> Object: ...
    @staticmethod
    def capsule(radius: float, half_height: float) -> Object: ...
    @staticmethod
    def convex_hull(points: ArrayLike, centre: ArrayLike | None = None) -> Object: ...
    @staticmethod
    def from_mesh(
        vertices: ArrayLike, faces: ArrayLike, centre: ArrayLike | None = None
    ) -> Object: ...
    @staticmethod
    def from_trimesh(mesh: Any, *, centre: ArrayLike | None = None) -> Object: ...
    @staticmethod
    def from_file(
        path: str | os.PathLike[str], *, scale: float | None = None, centre: ArrayLike | None = None
    ) -> Object: ...
    def __reduce__(self) -> tuple[Callable[..., Object], tuple[Any, ...]]: ...
    @property
    def mesh(self) -> tuple[_F64, NDArray[np.int64]] | None: ...
    @property
    def _core(self) -> Object: ...
    @property
    def kind(self) -> str: ...
    @property
    def centre(self) -> _F64: ...
    @property
    def volume(self) -> float | None: ...
    @property
    def length(self) -> float: ...
    @property
    def closed(self) -> bool | None: ...
    @property
    def n_faces(self) -> int | None: ...
    @property
    def dropped_faces(self) -> int: ...

@final
class Fingertip:
    def __new__(cls, *_args: object, **_kwargs: object) -> Fingertip: ...
    @staticmethod
    def ball(radius: float, profile: str | None = None) -> Fingertip: ...
    @staticmethod
    def capsule(radius: float, half_length: float, profile: str | None = None) -> Fingertip: ...
    @staticmethod
    def box(half_extents: ArrayLike, profile: str | None = None) -> Fingertip: ...
    def __reduce__(self) -> tuple[Callable[..., Fingertip], tuple[Any, ...]]: ...
    @property
    def _core(self) -> Fingertip: ...
    @property
    def kind(self) -> str: ...
    @property
    def profile(self) -> str: ...
    @property
    def thickness(self) -> float: ...

def contact_patch(
    obj: Object, tip: Fingertip, pose: ArrayLike, depth: float, rings: int, sectors: int
) -> tuple[_F64, _F64, _F64, float, _F64, _F64, _F64]: ...

# the grasp bindings' argument group: (obj, tip, depth, model, edges, rings, sectors)
_Grasp = tuple["Object", "Fingertip", float, str, int, int, int]

def grasp_wrenches(
    grasp: _Grasp, poses: ArrayLike, mu: float, torque_scale: float | None = None
) -> _F64: ...
def grasp_squeeze(
    grasp: _Grasp, poses: ArrayLike, mu: float, load: list[float]
) -> tuple[float, _F64] | None: ...
def patch_layout(max_points: int) -> tuple[int, int]: ...
def pose_array(poses: ArrayLike, name: str = "poses", batched: bool = False) -> _F64: ...
def cast_rays(
    obj: Object, origins: ArrayLike, directions: ArrayLike
) -> tuple[_F64, _F64, NDArray[np.bool_]]: ...

# grasp batches (batch.rs)
def evaluate_grasps_into(
    valid: NDArray[np.bool_],
    force_closure: NDArray[np.bool_],
    epsilon: _F64,
    grasp: _Grasp,
    poses: _F64,
    mu: float,
    with_epsilon: bool,
    n_threads: int | None = None,
    progress: _Progress | None = None,
    reason: NDArray[np.uint8] | None = None,
) -> None: ...
def min_friction_into(
    out: _F64,
    grasp: _Grasp,
    poses: _F64,
    mu_max: float,
    tol: float,
    n_threads: int | None = None,
    progress: _Progress | None = None,
) -> None: ...

# contact_model: torsion, limit surfaces and MuJoCo coefficients of a spatial patch.
_Vec3 = tuple[float, float, float]
_Frame = tuple[_Vec3, _Vec3, _Vec3, _Vec3]

# a patch's (points, normals, weights)
_PatchRows = tuple[_F64, _F64, _F64]

def max_torsion(
    patch: _PatchRows, mu: float, normal_force: float
) -> tuple[float, float, _Vec3, _Frame]: ...
def limit_surface(
    patch: _PatchRows, mu: float, normal_force: float, n_directions: int
) -> tuple[_F64, float, float, float, float, _Frame]: ...
def limit_curve(
    patch: _PatchRows, mu: float, normal_force: float, n_directions: int
) -> tuple[_F64, float, float, float, float, tuple[float, float], tuple[float, float]]: ...
def mujoco_friction(patch: _PatchRows, mu: float) -> tuple[float, float, float]: ...
