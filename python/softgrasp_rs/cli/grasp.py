"""``softgrasp grasp MESH``: label a grasp dataset on a mesh with the set-of-cones model.

Grasps come from ``--grasps FILE.npz`` (an array ``poses`` of shape (B, F, 4, 4), or
graspnetAPI rows ``grasps`` of shape (B, 17), which become two pads each) or from
``--sample N`` antipodal candidates. For each grasp: validity, force closure and ε at each
``--mu`` (the same labels as :func:`softgrasp_rs.evaluate_grasps` with the same arguments:
the defaults are the API's), and with ``--min-mu`` the least friction coefficient for force
closure and graspnetAPI's binned label. Writes ``--out labels.npz`` (refusing to overwrite
it without ``--force``) and prints a JSON summary.

Example::

    softgrasp grasp duck.obj --sample 2000 --fingertip ball:0.1 --depth 0.03 --mu 0.5 \\
        --min-mu --out labels.npz
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from softgrasp_rs._tipspec import DEFAULT_SPEC, FORMS, parse_fingertip
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.grasp import DEFAULT_MAX_POINTS, GRASP_CONTACT_MODELS

#: bytes per requested candidate while ``--sample`` draws them (``sample_antipodal`` casts 4
#: rays per candidate per try; about ten (4, 3) float64 scratch rows, the pose list and the
#: (2, 4, 4) result): the memory check before sampling
SAMPLE_BYTES_PER_GRASP = 2048
#: bytes per grasp of the labels held at once (poses of F fingers, 128 B each, checked from
#: the file's header before it is loaded; per μ a bool and an ε; least μ and its bin)
LABEL_BYTES_PER_FINGER = 128
LABEL_BYTES_PER_MU = 9
#: candidates drawn per call of ``sample_antipodal`` between progress reports; the first
#: chunk uses ``--seed`` itself, so up to this many are exactly
#: ``sample_antipodal(obj, n, mu=max(mu), seed=seed)``
SAMPLE_CHUNK = 10_000


def _fingertip(spec: str, profile: str) -> Any:
    """Kept for callers of the old private helper: :func:`softgrasp_rs._tipspec.parse_fingertip`."""
    return parse_fingertip(spec, profile)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp grasp`` (every default is the Python API's)."""
    from softgrasp_rs.cli._common import add_max_gib

    parser.add_argument("mesh", type=Path, help="a mesh file (OBJ, STL, PLY, …; needs trimesh)")
    parser.add_argument("--scale", type=float, default=1.0, help="multiply the mesh's vertices")
    parser.add_argument(
        "--centre", type=float, nargs=3, default=None, help="centre of an open mesh"
    )
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument(
        "--grasps", type=Path, help="npz with 'poses' (B,F,4,4) or graspnetAPI 'grasps' (B,17)"
    )
    src.add_argument("--sample", type=int, help="sample N antipodal two-finger candidates")
    parser.add_argument("--seed", type=int, default=0, help="seed of --sample")
    parser.add_argument("--fingertip", default=DEFAULT_SPEC, help=f"{FORMS}, in the mesh's units")
    parser.add_argument("--profile", default="hertz", help="uniform | hertz | winkler")
    parser.add_argument(
        "--depth",
        type=float,
        required=True,
        help="indentation past first touch, mesh units (less than the fingertip's size)",
    )
    parser.add_argument("--mu", type=float, nargs="+", default=[0.5], help="friction coefficients")
    parser.add_argument(
        "--model",
        default="set_of_cones",
        help=f"one of {' | '.join(GRASP_CONTACT_MODELS)} (default: set_of_cones)",
    )
    parser.add_argument(
        "--max-points",
        type=int,
        default=DEFAULT_MAX_POINTS,
        help="samples per patch (evaluate_grasps' max_points)",
    )
    parser.add_argument("--edges", type=int, default=8, help="cone edges")
    parser.add_argument("--min-mu", action="store_true", help="least μ for force closure too")
    parser.add_argument("--mu-max", type=float, default=2.0, help="upper end of the μ search")
    parser.add_argument("--threads", type=int, default=None, help="threads (None: all cores)")
    parser.add_argument("--out", type=Path, default=Path("labels.npz"), help="output .npz")
    parser.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    add_max_gib(parser, "refuse batches whose arrays would exceed this many GiB")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def _load_mesh(args: argparse.Namespace) -> Any:
    """The object of ``args.mesh``, or a one-line ``ValueError`` saying why it is not one."""
    import softgrasp_rs as sg

    path: Path = args.mesh
    if not path.is_file():
        raise ArgumentError(f"no such mesh file: {path}")
    try:
        import trimesh
    except ModuleNotFoundError:
        raise ArgumentError(
            "softgrasp grasp needs trimesh: pip install 'softgrasp_rs[mesh]'"
        ) from None
    formats = {f.lower() for f in trimesh.available_formats()}
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in formats:
        shown = ", ".join(f for f in ("obj", "stl", "ply", "off", "glb", "gltf") if f in formats)
        raise ArgumentError(f"{path}: not a mesh file trimesh reads (.{suffix}); use {shown}, …")
    try:
        return sg.Object.from_file(str(path), scale=args.scale, centre=args.centre)
    except (ValueError, TypeError):
        raise
    except Exception as exc:  # trimesh's own errors, one line
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ArgumentError(f"{path}: cannot load as a mesh: {first}") from None


def _load_grasps(path: Path, max_bytes: int, n_mu: int) -> Any:
    """Poses (B, F, 4, 4) from a ``--grasps`` file, its size checked before it is loaded."""
    import softgrasp_rs as sg
    from softgrasp_rs.cli._common import npz_members
    from softgrasp_rs.sweep import check_size

    members = npz_members(path, "grasp file")
    if "poses" in members:
        shape = members["poses"][0]
        if len(shape) != 4 or shape[2:] != (4, 4):
            raise ArgumentError(f"{path}: 'poses' must have shape (B, F, 4, 4), got {shape}")
        per = shape[1] * LABEL_BYTES_PER_FINGER + n_mu * LABEL_BYTES_PER_MU + 24
    elif "grasps" in members:
        shape = members["grasps"][0]
        if len(shape) != 2 or shape[1] != 17:
            raise ArgumentError(
                f"{path}: graspnetAPI 'grasps' must have shape (B, 17), got {shape}"
            )
        per = 17 * 8 + 2 * LABEL_BYTES_PER_FINGER + n_mu * LABEL_BYTES_PER_MU + 24
    else:
        raise ArgumentError(
            f"{path}: expected an array 'poses' (B, F, 4, 4) or 'grasps' (B, 17), found "
            f"{', '.join(sorted(members)) or 'none'}"
        )
    _check(lambda: check_size((int(shape[0]),), per, max_bytes), f"--grasps {path}")
    with np.load(path, allow_pickle=False) as f:
        if "poses" in members:
            return np.asarray(f["poses"], dtype=np.float64)
        return sg.poses_from_graspnet(f["grasps"])


def _check(check: Any, what: str) -> None:
    """Run a size check, its ``TooLargeError`` prefixed with the option it is about."""
    from softgrasp_rs.errors import TooLargeError

    try:
        check()
    except TooLargeError as exc:
        raise TooLargeError(f"{what}: {exc}; --max-gib raises the limit") from None


def _sample(obj: Any, args: argparse.Namespace, max_bytes: int) -> Any:
    """``--sample N`` candidates, the memory checked first, in chunks with a progress bar."""
    import softgrasp_rs as sg
    from softgrasp_rs.cli._common import Progress
    from softgrasp_rs.sweep import check_size

    n = args.sample
    if n < 1:
        raise ArgumentError(f"--sample must be >= 1, got {n}")
    labels = 2 * LABEL_BYTES_PER_FINGER + len(args.mu) * LABEL_BYTES_PER_MU + 24
    _check(lambda: check_size((n,), labels, max_bytes), f"--sample {n}")
    chunk = min(n, SAMPLE_CHUNK)
    _check(lambda: check_size((chunk,), SAMPLE_BYTES_PER_GRASP, max_bytes), f"--sample {n}")
    bar = Progress("sampling antipodal candidates", n, enabled=not args.quiet, unit="grasp")
    seeds = np.random.SeedSequence(args.seed).spawn((n - 1) // SAMPLE_CHUNK)
    parts, done = [], 0
    try:
        for k in range(0, n, SAMPLE_CHUNK):
            m = min(SAMPLE_CHUNK, n - k)
            seed: Any = args.seed if k == 0 else seeds[k // SAMPLE_CHUNK - 1]
            part = sg.sample_antipodal(obj, m, mu=max(args.mu), seed=seed)
            parts.append(part)
            done += m
            bar(done, n)
    finally:
        bar.close()
    return np.concatenate(parts) if len(parts) > 1 else parts[0]


def run(args: argparse.Namespace) -> int:
    """Label the grasps; exit status 0."""
    import softgrasp_rs as sg
    from softgrasp_rs.cli._common import Progress, refuse_overwrite

    refuse_overwrite(args.out, args.force)
    if not args.max_gib > 0:
        raise ArgumentError(f"--max-gib must be > 0, got {args.max_gib}")
    max_bytes = int(args.max_gib * 2**30)
    tip = parse_fingertip(args.fingertip, args.profile)
    obj = _load_mesh(args)
    if args.grasps is not None:
        poses = _load_grasps(args.grasps, max_bytes, len(args.mu))
    else:
        poses = _sample(obj, args, max_bytes)
    t0 = time.perf_counter()
    common = dict(
        model=args.model, edges=args.edges, max_points=args.max_points, n_threads=args.threads
    )
    out: dict[str, Any] = {"poses": poses, "mu": np.asarray(args.mu, dtype=np.float64)}
    fc, eps = [], []
    reasons: dict[str, int] = {}
    for k, mu in enumerate(args.mu):
        bar = Progress(f"labelling at mu={mu:g}", poses.shape[0], enabled=not args.quiet)
        try:
            lab = sg.evaluate_grasps(
                obj, tip, poses, args.depth, mu, epsilon=True, progress=bar, **common
            )
        except ValueError as exc:
            if "depth" in str(exc) and args.fingertip == DEFAULT_SPEC:
                raise ArgumentError(
                    f"{exc} (the fingertip is the default --fingertip {DEFAULT_SPEC}: give one "
                    "sized for the mesh's units)"
                ) from None
            raise
        finally:
            bar.close()
        fc.append(lab.force_closure)
        eps.append(lab.epsilon)
        if k == 0:
            out["valid"], out["epsilon"] = lab.valid, lab.epsilon
            out["reason"] = np.asarray(lab.reason).astype(str)
            reasons = lab.reason_counts()
    out["force_closure"] = np.stack(fc)
    out["epsilon_by_mu"] = np.stack(eps)
    summary: dict[str, Any] = {
        "mesh": str(args.mesh),
        "faces": obj.n_faces,
        "grasps": int(poses.shape[0]),
        "fingers": int(poses.shape[1]),
        "model": args.model,
        "max_points": args.max_points,
        "edges": args.edges,
        "valid": int(out["valid"].sum()),
        "reasons": reasons,
        "force_closure": {f"{mu:g}": int(c.sum()) for mu, c in zip(args.mu, fc, strict=True)},
        "epsilon_median": {
            f"{mu:g}": (float(np.median(e[c])) if c.any() else None)
            for mu, e, c in zip(args.mu, eps, fc, strict=True)
        },
    }
    if args.min_mu:
        bar = Progress("least mu", poses.shape[0], enabled=not args.quiet)
        try:
            m = sg.min_friction(
                obj, tip, poses, args.depth, mu_max=args.mu_max, progress=bar, **common
            )
        finally:
            bar.close()
        out["min_friction"], out["graspnet_label"] = m, sg.graspnet_labels(m)
        out["mu_max"] = np.float64(args.mu_max)
        finite = m[np.isfinite(m)]
        summary["min_friction"] = {
            "closing": int(finite.size),
            "median": float(np.median(finite)) if finite.size else None,
        }
    out["mesh_path"] = np.array(str(args.mesh))
    out["scale"] = np.float64(args.scale)
    out["depth"] = np.float64(args.depth)
    out["fingertip"] = np.array(args.fingertip)
    out["profile"] = np.array(args.profile)
    out["model"] = np.array(args.model)
    out["max_points"] = np.int64(args.max_points)
    out["edges"] = np.int64(args.edges)
    np.savez_compressed(args.out, **out)
    summary["seconds"] = round(time.perf_counter() - t0, 3)
    summary["out"] = str(args.out)
    print(json.dumps(summary, indent=2))
    return 0
