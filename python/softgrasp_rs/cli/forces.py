"""``softgrasp forces``: each contact model's squeeze force and slip angle for one grasp.

For the thesis's symmetric two-finger grasp of a cylinder (weight W, friction μ, arc length s,
radius R), prints per model the least squeeze force per finger at contact angle θ and the slip
angle at a squeeze N. Degrees here, radians in the Python API.

Example (the thesis's 30A fingertip, section 7.1)::

    softgrasp forces --weight 0.2502 --mu 0.831 --arc-length 0.399 --radius 3 --theta 17.2
"""

from __future__ import annotations

import argparse
import json
import math

from softgrasp_rs import forces
from softgrasp_rs.cli._common import add_n_points
from softgrasp_rs.errors import ArgumentError

_HELP_MODELS = ", ".join(forces.FORCE_MODELS)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp forces``."""
    parser.add_argument("--weight", type=float, required=True, help="object weight W, newtons")
    parser.add_argument("--mu", type=float, required=True, help="coefficient of static friction")
    parser.add_argument(
        "--arc-length", type=float, required=True, help="contact arc length s (unit of --radius)"
    )
    parser.add_argument("--radius", type=float, required=True, help="cylinder radius R")
    parser.add_argument(
        "--theta",
        type=float,
        default=0.0,
        help="contact angle above the horizontal, degrees (default 0)",
    )
    parser.add_argument(
        "--normal-force",
        type=float,
        default=None,
        help="squeeze force per finger (N) for the slip angles "
        "(default: the resultant-cone squeeze force at --theta)",
    )
    parser.add_argument(
        "--load-angle",
        type=float,
        default=-90.0,
        help="direction of the weight, degrees from +x (default -90: straight down)",
    )
    add_n_points(parser, forces.DEFAULT_N_POINTS, "patch points per finger, set of cones")
    parser.add_argument(
        "--model",
        action="append",
        choices=(*forces.FORCE_MODELS, *forces.FORCE_MODEL_ALIASES),
        help=f"model(s) to print (repeatable; default all: {_HELP_MODELS})",
    )
    parser.add_argument(
        "--format", choices=("text", "json"), default="text", help="a table or JSON records"
    )


def _fmt(x: float, unit: str, digits: int = 4) -> str:
    if math.isnan(x):
        return "slips at every angle"
    if math.isinf(x):
        return "cannot hold"
    return f"{x:.{digits}f} {unit}"


def run(args: argparse.Namespace) -> int:
    """Compute and print; returns the exit status."""
    theta = math.radians(args.theta)
    psi = math.radians(args.load_angle)
    common = dict(load_angle=psi, n_points=args.n_points)
    grasp = (args.weight, args.mu)
    models = args.model or list(forces.FORCE_MODELS)
    squeeze = {
        m: float(forces.min_normal_force(*grasp, theta, args.arc_length, args.radius, m, **common))
        for m in models
    }
    n = args.normal_force
    if n is None:
        n = float(
            forces.min_normal_force(
                *grasp, theta, args.arc_length, args.radius, "resultant", **common
            )
        )
        if not math.isfinite(n) or n <= 0:
            raise ArgumentError(
                "the resultant cone cannot hold the object at this --theta; "
                "give --normal-force for the slip angles"
            )
    slip = {
        m: math.degrees(
            float(
                forces.slip_angle(
                    *grasp, n, args.arc_length, args.radius, m, on_fail="nan", **common
                )
            )
        )
        for m in models
    }
    if args.format == "json":
        rows = [
            {
                "model": m,
                "squeeze_force_N": None if math.isinf(squeeze[m]) else squeeze[m],
                "slip_angle_deg": None if math.isnan(slip[m]) else slip[m],
            }
            for m in models
        ]
        out = {
            "weight_N": args.weight,
            "mu": args.mu,
            "arc_length": args.arc_length,
            "radius": args.radius,
            "theta_deg": args.theta,
            "normal_force_N": n,
            "models": rows,
        }
        print(json.dumps(out, indent=2))
        return 0
    print(
        f"Two-finger grasp of a cylinder: W = {args.weight:g} N, mu = {args.mu:g}, "
        f"s = {args.arc_length:g}, R = {args.radius:g}, weight direction {args.load_angle:g} deg"
    )
    print(f"squeeze force per finger at theta = {args.theta:g} deg; slip angle at N = {n:.4f} N")
    print()
    w = max(len(m) for m in models)
    print(f"{'model':<{w}}  {'squeeze force':>16}  {'slip angle':>22}")
    for m in models:
        print(f"{m:<{w}}  {_fmt(squeeze[m], 'N'):>16}  {_fmt(slip[m], 'deg', 2):>22}")
    return 0
