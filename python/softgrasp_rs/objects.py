"""Objects and fingertips for grasps of any shape: parry primitives and triangle meshes.

An :class:`Object` lives in its own frame, the frame of every fingertip pose. Primitives are
centred at the origin; cylinders and capsules have their axis along z. Meshes are arrays
(vertices ``(V, 3)``, faces ``(F, 3)`` of vertex indices), open or closed, convex or not; a
closed, consistently oriented mesh gets its volume and centroid computed (the centre of mass
of a uniform solid), an open one needs ``centre=``. Lengths are in whatever unit the geometry
uses — many mesh files are in millimetres — and every answer scales with it.

A :class:`Fingertip` approaches the object along its own **+z** axis:

- ``Fingertip.ball(r)``: a ball of radius r at its frame's origin;
- ``Fingertip.capsule(r, h)``: the points within r of the segment ``x ∈ [−h, h]`` (a finger
  lying across the approach, touching with its side);
- ``Fingertip.box((a, b, c))``: a parallel-jaw pad, contact face ``z = +c``.

Its pressure profile (``"uniform"``, ``"hertz"`` eq. 14–15, ``"winkler"`` eq. 16) weights its
patches' samples.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core

__all__ = ["MAX_COORDINATE", "MIN_LENGTH", "Fingertip", "Object"]


#: Largest |coordinate| or size accepted anywhere (objects, centres, patch points), in the
#: length unit: the kernel's bound, so that no area, volume or torque derived overflows.
MAX_COORDINATE: float = _core.MAX_COORDINATE

#: Smallest size of an object (radius, half-extent, a hull's or mesh's length): the kernel's.
MIN_LENGTH: float = _core.MIN_LENGTH


def _float_rows(name: str, value: ArrayLike) -> NDArray[np.float64]:
    try:
        a = np.ascontiguousarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name} must be an array of real numbers: {e}") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (n, 3), got {a.shape}")
    return a


def _index_rows(name: str, value: ArrayLike) -> NDArray[np.int64]:
    a = np.asarray(value)
    if a.size and not np.issubdtype(a.dtype, np.integer):
        raise TypeError(f"{name} must be integer vertex indices, got dtype {a.dtype}")
    a = np.ascontiguousarray(a, dtype=np.int64)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name} must have shape (F, 3) (triangles), got {a.shape}")
    return a


def _triple(name: str, value: ArrayLike | None) -> list[float] | None:
    if value is None:
        return None
    a = np.asarray(value, dtype=np.float64)
    if a.shape != (3,):
        raise ValueError(f"{name} must have shape (3,), got {a.shape}")
    return [float(x) for x in a]


class Object:
    """An object to grasp. Build one with :meth:`sphere`, :meth:`cylinder`, :meth:`box`,
    :meth:`capsule`, :meth:`convex_hull`, :meth:`from_mesh` or :meth:`from_trimesh`.

    Sizes (radii, half-extents, a hull's or mesh's length) must lie in
    [:data:`MIN_LENGTH`, :data:`MAX_COORDINATE`] = [1e-50, 1e50] and every coordinate within
    ±:data:`MAX_COORDINATE` (any length unit); outside, a ValueError says so.

    Attributes:
        kind: ``"sphere"``, ``"cylinder"``, ``"box"``, ``"capsule"``, ``"convex_hull"`` or
            ``"mesh"``.
        centre: (3,) the reference point of wrenches (the centre of mass when known).
        volume: the enclosed volume, or None for an open or non-manifold mesh.
        length: the characteristic length (largest distance from the centre to the surface),
            the default torque scale of grasp wrenches; invariant under rigid motions.
        closed: for meshes, closed and consistently oriented (None for primitives).
    """

    __slots__ = ("_core", "_mesh", "_recipe")

    def __init__(
        self,
        core: Any,
        mesh: tuple[NDArray[np.float64], NDArray[np.int64]] | None = None,
        recipe: tuple[str, tuple[Any, ...], dict[str, Any]] | None = None,
    ) -> None:
        if not isinstance(core, _core.Object):
            raise TypeError("use Object.sphere(...), Object.from_mesh(...), ... to build one")
        self._core = core
        self._mesh = mesh
        self._recipe = recipe

    def __reduce__(self) -> tuple[Any, ...]:
        # Rebuilt from its constructor's arguments (for Dask workers and multiprocessing).
        if self._recipe is None:
            raise TypeError("this Object cannot be pickled")
        return (_rebuild_object, self._recipe)

    @classmethod
    def sphere(cls, radius: float) -> Object:
        """A ball of radius ``radius`` > 0 centred at the origin."""
        return cls(_core.Object.sphere(radius), recipe=("sphere", (radius,), {}))

    @classmethod
    def cylinder(cls, radius: float, half_height: float) -> Object:
        """A solid cylinder of radius ``radius``, axis z, ``z ∈ [−half_height, half_height]``."""
        return cls(
            _core.Object.cylinder(radius, half_height),
            recipe=("cylinder", (radius, half_height), {}),
        )

    @classmethod
    def box(cls, half_extents: ArrayLike) -> Object:
        """A box with half-extents ``(a, b, c)``, each > 0, centred at the origin."""
        h = _triple("half_extents", half_extents)
        return cls(_core.Object.box(h), recipe=("box", (h,), {}))

    @classmethod
    def capsule(cls, radius: float, half_height: float) -> Object:
        """The points within ``radius`` of the segment ``z ∈ [−half_height, half_height]``."""
        return cls(
            _core.Object.capsule(radius, half_height), recipe=("capsule", (radius, half_height), {})
        )

    @classmethod
    def convex_hull(cls, points: ArrayLike, *, centre: ArrayLike | None = None) -> Object:
        """The convex hull of ``(n, 3)`` points (n ≥ 4, not coplanar); centre: its centroid
        unless given."""
        return cls(
            _core.Object.convex_hull(_float_rows("points", points), _triple("centre", centre))
        )

    @classmethod
    def from_mesh(
        cls, vertices: ArrayLike, faces: ArrayLike, *, centre: ArrayLike | None = None
    ) -> Object:
        """A triangle mesh (parry ``TriMesh`` with a BVH).

        Args:
            vertices: (V, 3) finite coordinates, in any length unit.
            faces: (F, 3) integer vertex indices in ``[0, V)``. Degenerate faces (repeated
                indices, zero area) are dropped (counted in ``dropped_faces``).
            centre: (3,) reference point of the wrenches. Default: the centroid of the solid
                if the mesh is closed and consistently oriented (vertices at equal positions
                are merged for that test); required for an open mesh.

        Raises:
            ValueError: NaN/inf vertices, indices out of range, a zero-area mesh, an open mesh
                without ``centre``.
            TypeError: non-integer faces.
        """
        v, f = _float_rows("vertices", vertices), _index_rows("faces", faces)
        c = _triple("centre", centre)
        return cls(_core.Object.mesh(v, f, c), (v, f), ("from_mesh", (v, f), {"centre": c}))

    @classmethod
    def from_trimesh(cls, mesh: Any, *, centre: ArrayLike | None = None) -> Object:
        """A mesh object from a ``trimesh.Trimesh`` (the optional ``mesh`` extra loads
        OBJ/STL/PLY files: ``trimesh.load(path, force="mesh")``). Units are the file's."""
        if not (hasattr(mesh, "vertices") and hasattr(mesh, "faces")):
            raise TypeError(f"expected a trimesh.Trimesh, got {type(mesh).__name__}")
        return cls.from_mesh(mesh.vertices, mesh.faces, centre=centre)

    @classmethod
    def from_file(cls, path: str, *, scale: float = 1.0, centre: ArrayLike | None = None) -> Object:
        """Loads a mesh file with trimesh (OBJ, STL, PLY, …; needs the ``mesh`` extra) and
        scales its vertices by ``scale`` (e.g. 0.001 for a file in mm to metres)."""
        try:
            import trimesh
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError(
                "Object.from_file needs trimesh: pip install 'softgrasp_rs[mesh]'"
            ) from e
        mesh: Any = trimesh.load(path, force="mesh")
        return cls.from_mesh(np.asarray(mesh.vertices) * float(scale), mesh.faces, centre=centre)

    @property
    def kind(self) -> str:
        return str(self._core.kind)

    @property
    def centre(self) -> NDArray[np.float64]:
        return np.asarray(self._core.centre)

    @property
    def volume(self) -> float | None:
        v = self._core.volume
        return None if v is None else float(v)

    @property
    def length(self) -> float:
        return float(self._core.length)

    @property
    def closed(self) -> bool | None:
        return self._core.closed

    @property
    def n_faces(self) -> int | None:
        return self._core.n_faces

    @property
    def dropped_faces(self) -> int:
        return int(self._core.dropped_faces)

    @property
    def mesh(self) -> tuple[NDArray[np.float64], NDArray[np.int64]] | None:
        """The (vertices, faces) a mesh object was built from (None for primitives)."""
        return self._mesh

    def __repr__(self) -> str:
        return repr(self._core)


class Fingertip:
    """A fingertip approaching along its +z axis: :meth:`ball`, :meth:`capsule` or
    :meth:`box`, with a pressure profile.

    Attributes:
        kind: ``"ball"``, ``"capsule"`` or ``"box"``.
        profile: ``"uniform"``, ``"hertz"`` or ``"winkler"``.
        thickness: its extent along the approach (an indentation must be smaller).
    """

    __slots__ = ("_core", "_recipe")

    def __init__(self, core: Any, recipe: tuple[str, tuple[Any, ...]] | None = None) -> None:
        if not isinstance(core, _core.Fingertip):
            raise TypeError("use Fingertip.ball(...), .capsule(...) or .box(...) to build one")
        self._core = core
        self._recipe = recipe

    def __reduce__(self) -> tuple[Any, ...]:
        if self._recipe is None:
            raise TypeError("this Fingertip cannot be pickled")
        return (_rebuild_tip, self._recipe)

    @classmethod
    def ball(cls, radius: float, profile: str = "uniform") -> Fingertip:
        """A ball fingertip of radius ``radius`` > 0."""
        return cls(_core.Fingertip.ball(radius, profile), ("ball", (radius, profile)))

    @classmethod
    def capsule(cls, radius: float, half_length: float, profile: str = "uniform") -> Fingertip:
        """A capsule fingertip: radius ``radius`` around the segment ``x ∈ [−h, h]``,
        ``h = half_length`` ≥ 0, touching with its side."""
        return cls(
            _core.Fingertip.capsule(radius, half_length, profile),
            ("capsule", (radius, half_length, profile)),
        )

    @classmethod
    def box(cls, half_extents: Sequence[float] | ArrayLike, profile: str = "uniform") -> Fingertip:
        """A box pad with half-extents ``(a, b, c)``; its contact face is ``z = +c``."""
        h = _triple("half_extents", half_extents)
        return cls(_core.Fingertip.box(h, profile), ("box", (h, profile)))

    @property
    def kind(self) -> str:
        return str(self._core.kind)

    @property
    def profile(self) -> str:
        return str(self._core.profile)

    @property
    def thickness(self) -> float:
        return float(self._core.thickness)

    def __repr__(self) -> str:
        return repr(self._core)


def _rebuild_object(name: str, args: tuple[Any, ...], kwargs: dict[str, Any]) -> Object:
    return getattr(Object, name)(*args, **kwargs)  # type: ignore[no-any-return]


def _rebuild_tip(name: str, args: tuple[Any, ...]) -> Fingertip:
    return getattr(Fingertip, name)(*args)  # type: ignore[no-any-return]
