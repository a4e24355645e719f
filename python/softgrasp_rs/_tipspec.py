"""Fingertip specs as text (``ball:R``, ``capsule:R:HALF_LENGTH``, ``box:A:B:C``): the one
parser shared by ``softgrasp grasp`` and :func:`softgrasp_rs.plot.plot_labels` (which
rebuilds the fingertip a label file names)."""

from __future__ import annotations

from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.objects import Fingertip

#: the fingertip ``softgrasp grasp`` uses when ``--fingertip`` is not given (the mesh's units)
DEFAULT_SPEC = "ball:0.01"
#: the forms a spec may take, as the error messages and ``--help`` show them
FORMS = "ball:R | capsule:R:HALF_LENGTH | box:A:B:C (half-extents)"


def parse_fingertip(spec: str, profile: str) -> Fingertip:
    """The fingertip of ``spec`` with pressure ``profile``; ``ValueError`` naming the allowed
    forms when ``spec`` is malformed (sizes are checked by :class:`Fingertip`)."""
    kind, _, rest = spec.partition(":")
    try:
        values = [float(x) for x in rest.split(":")] if rest else []
    except ValueError:
        raise ArgumentError(f"--fingertip {spec!r}: sizes must be numbers ({FORMS})") from None
    if kind == "ball" and len(values) == 1:
        return Fingertip.ball(values[0], profile)
    if kind == "capsule" and len(values) == 2:
        return Fingertip.capsule(values[0], values[1], profile)
    if kind == "box" and len(values) == 3:
        return Fingertip.box(values, profile)
    raise ArgumentError(f"--fingertip {spec!r}: expected {FORMS}, in the mesh's units")
