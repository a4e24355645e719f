"""One comparison of a printed thesis number with its recomputation, and the verdict rule.

Verdict rule (``u`` = one unit of the last digit the thesis prints, e.g. u = 0.001 for
``0.390``, u = 1 for ``49``):

- **match**: |recomputed − thesis| ≤ u/2, the recomputation being done from the raw CSVs
  at full precision. The printed value is the recomputed one, correctly rounded.
- **rounding**: not a match, but the *same formula* applied to rounded intermediate values
  gives the printed value within u/2. The intermediates are named in the note; they are
  either the thesis's own printed values (e.g. μ = 0.8310 instead of 0.831019…, 0.3159 N
  instead of 0.31593… N, N = 0.251 N in the 29.9° claim), used only when they are
  themselves reproduced from the raw data, or, for Table 10's μ, the per-trial tan θ_i
  rounded to the 4 decimals the thesis prints μ with.
- **convention**: not a match nor a rounding, but a variant of the computation found by the
  convention search (:mod:`.conventions`: a slip or alternative convention such as SD for SE,
  a transposed constant, another formula) reproduces it; the variant is ``convention``, its
  value ``convention_value``, and the note says what the stated computation gives instead.
- **mismatch**: anything else (the search found no variant).

A tolerance of 1e-9·max(1, |thesis|) is added to u/2 for binary floating point only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

VERDICTS = ("match", "rounding", "convention", "mismatch")
#: the keys of every JSON record, a number's and a claim's alike, in this order
RECORD_KEYS = (
    "kind", "table", "quantity", "thesis", "thesis_printed", "recomputed", "difference",
    "unit", "verdict", "note", "thesis_line", "from_printed_intermediates", "convention",
    "convention_value", "test", "evidence", "caveat", "contact_model", "simulation",
    "mismatch_kind", "hypothesis", "should_be",
)  # fmt: skip
#: groups whose "printed" value is a measurement a model is compared with, not the result of
#: a computation of the thesis: their mismatches are model errors (``mismatch_kind``)
MODEL_COMPARISONS = ("Best model (fitted law)",)


def record_dict(**values: object) -> dict[str, object]:
    """A JSON record: every key of :data:`RECORD_KEYS`, None where ``values`` has none."""
    unknown = set(values) - set(RECORD_KEYS)
    if unknown:
        raise KeyError(f"not record keys: {sorted(unknown)}")
    return {k: values.get(k) for k in RECORD_KEYS}


def last_digit_unit(printed: str) -> float:
    """One unit of the last printed digit: ``"0.390"`` → 0.001, ``"49"`` → 1."""
    text = printed.strip().lstrip("+-")
    if "." not in text:
        return 1.0
    return 10.0 ** -len(text.split(".", 1)[1])


def within_half_unit(printed: str, value: float | None) -> bool:
    """Whether ``value`` rounds to ``printed`` (|value − printed| ≤ u/2, float slack)."""
    if value is None or not math.isfinite(value):
        return False
    thesis = float(printed)
    slack = 1e-9 * max(1.0, abs(thesis))
    return abs(value - thesis) <= 0.5 * last_digit_unit(printed) + slack


def verdict(
    printed: str,
    recomputed: float,
    from_printed: float | None = None,
    convention_value: float | None = None,
    convention_holds: bool = False,
) -> str:
    """The verdict rule of this module's docstring.

    ``convention_holds``: the convention search accepted ``convention_value`` for this number
    under its rendering (rounded, truncated or digit-transposed); otherwise the convention
    value must round to the printed text.
    """
    if within_half_unit(printed, recomputed):
        return "match"
    if within_half_unit(printed, from_printed):
        return "rounding"
    if convention_value is not None and (
        convention_holds or within_half_unit(printed, convention_value)
    ):
        return "convention"
    return "mismatch"


@dataclass(frozen=True)
class Record:
    """A printed thesis number, its recomputation from the raw data, and the verdict.

    ``from_printed`` is the same formula evaluated on the thesis's printed (rounded)
    intermediates, when that is a meaningful alternative; see :func:`verdict`.
    """

    table: str
    quantity: str
    printed: str
    recomputed: float
    unit: str = ""
    note: str = ""
    line: int | None = None
    from_printed: float | None = None
    convention: str | None = None
    convention_value: float | None = None
    convention_holds: bool = False
    #: the convention as a hypothesis with its support, or "typo …" / "last-digit slip …"
    hypothesis: str | None = None

    @property
    def thesis(self) -> float:
        return float(self.printed)

    @property
    def difference(self) -> float:
        return self.recomputed - self.thesis

    @property
    def verdict(self) -> str:
        return verdict(
            self.printed,
            self.recomputed,
            self.from_printed,
            self.convention_value,
            self.convention_holds,
        )

    @property
    def mismatch_kind(self) -> str | None:
        """For a mismatch: ``"model vs measurement"`` (a model's prediction against a
        measured value, :data:`MODEL_COMPARISONS`) or ``"printed number"``; else None."""
        if self.verdict != "mismatch":
            return None
        return "model vs measurement" if self.table in MODEL_COMPARISONS else "printed number"

    @property
    def should_be(self) -> str | None:
        """For a convention or a printed-number mismatch: the value the stated computation
        gives at the printed precision, from the thesis's printed inputs where the record has
        them (``from_printed``), else from the raw data; None otherwise."""
        if self.verdict not in ("convention", "mismatch") or self.mismatch_kind == (
            "model vs measurement"
        ):
            return None
        value = self.from_printed if self.from_printed is not None else self.recomputed
        decimals = len(self.printed.split(".", 1)[1]) if "." in self.printed else 0
        return f"{value:.{decimals}f}"

    def as_dict(self) -> dict[str, object]:
        """The JSON record: ``table, quantity, thesis, recomputed, verdict, note`` and more
        (every key of :data:`RECORD_KEYS`)."""
        return record_dict(
            kind="number",
            table=self.table,
            quantity=self.quantity,
            thesis=self.thesis,
            thesis_printed=self.printed,
            recomputed=self.recomputed,
            difference=self.difference,
            unit=self.unit,
            verdict=self.verdict,
            note=self.note,
            thesis_line=self.line,
            from_printed_intermediates=self.from_printed,
            convention=self.convention,
            convention_value=self.convention_value,
            mismatch_kind=self.mismatch_kind,
            hypothesis=self.hypothesis,
            should_be=self.should_be,
        )
