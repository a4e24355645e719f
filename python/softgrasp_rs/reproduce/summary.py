"""The one-screen summary of ``softgrasp reproduce`` and of ``findings.md``: verdict counts per
group, the mismatches split into printed numbers and model-vs-measurement rows, and the
headline findings — every number taken from a record or a claim (nothing typed by hand).
"""

from __future__ import annotations

from collections import Counter

from softgrasp_rs.reproduce import CLAIM_TABLES, CLAIM_VERDICTS, TABLE_ORDER, VERDICTS
from softgrasp_rs.reproduce.claims import VERDICT_STANDARD, Claim
from softgrasp_rs.reproduce.records import Record

#: the four section 7.1 arc-length errors, in the thesis's order
_ERRORS = [
    ("Section 7.1", f"{tip} arc-length error, {model} test")
    for model in ("resultant-cone", "centre-point")
    for tip in ("30A", "15A")
]


def counts_line(records: list[Record], claims: list[Claim]) -> tuple[str, str]:
    """(numbers line, claims line): the verdict counts, mismatches split by kind."""
    vc = Counter(r.verdict for r in records)
    kinds = Counter(r.mismatch_kind for r in records if r.verdict == "mismatch")
    numbers = (
        f"{len(records)} printed numbers: "
        + ", ".join(f"{vc.get(v, 0)} {v}" for v in VERDICTS)
        + f" ({kinds.get('printed number', 0)} printed numbers wrong, "
        f"{kinds.get('model vs measurement', 0)} model-vs-measurement rows)"
    )
    cc = Counter(c.verdict for c in claims)
    text = (
        f"{len(claims)} claims: " + ", ".join(f"{cc.get(v, 0)} {v}" for v in CLAIM_VERDICTS) + "."
    )
    return numbers + ".", text


def group_counts(records: list[Record], claims: list[Claim]) -> list[tuple[str, str]]:
    """(group, its verdict counts) for every group present, in thesis order."""
    out = []
    for table in TABLE_ORDER:
        c = Counter(r.verdict for r in records if r.table == table)
        if c:
            out.append((table, ", ".join(f"{c[v]} {v}" for v in VERDICTS if c.get(v))))
    for table in CLAIM_TABLES:
        c = Counter(x.verdict for x in claims if x.table == table)
        if c:
            out.append((table, ", ".join(f"{c[v]} {v}" for v in CLAIM_VERDICTS if c.get(v))))
    return out


def _lines(claims: list[Claim], verdict: str) -> str:
    return ", ".join(
        str(c.line) for c in sorted(claims, key=lambda c: c.line) if c.verdict == verdict
    )


def headlines(records: list[Record], claims: list[Claim]) -> list[str]:
    """The headline findings, one line each (skipped when a lab's data lacks the record)."""
    by_key = {(r.table, r.quantity): r for r in records}
    thesis_claims = [c for c in claims if c.table != CLAIM_TABLES[-1]]
    out = []
    for verdict, word in (
        ("supported", "holds"),
        ("refuted", "does not hold"),
        ("not supported", "the data cannot tell"),
        ("not testable", "untestable"),
    ):
        lines = _lines(thesis_claims, verdict)
        if lines:
            n = sum(c.verdict == verdict for c in thesis_claims)
            out.append(f"{word} ({n} {verdict}): thesis lines {lines}")
    errors = [by_key.get(k) for k in _ERRORS]
    if all(errors):
        printed = " / ".join(r.printed for r in errors if r)
        recomputed = " / ".join(f"{r.recomputed:.1f}" for r in errors if r)
        out.append(
            f"the headline arc-length errors {printed} % (section 7.1) are {recomputed} % from "
            "the raw data (eq. 24)"
        )
    wrong = [r for r in records if r.mismatch_kind == "printed number"]
    if wrong:
        out.append(
            f"{len(wrong)} printed numbers are wrong (no convention explains them): "
            + "; ".join(
                f"{r.table} {r.quantity} {r.printed}"
                + (f" ({r.hypothesis.split(' (')[0]})" if r.hypothesis else "")
                for r in wrong
            )
        )
    by_line = {(c.line, c.quantity): c for c in claims}
    picks = [
        (943, "predicted forces within the SE range of the test forces", "SE claim"),
        (945, "resultant-cone test arcs agree with the slip arcs", "test arcs"),
        (1106, "no push-only equilibrium beyond 90°", "§8 counterexample"),
        (971, "the set of cones needs more squeeze than the centre cone", "§7.2 mechanics"),
        (1053, "the contact arc widens the force-closure range", "force closure"),
    ]
    for line, quantity, label in picks:
        c = by_line.get((line, quantity))
        if c is None:
            continue
        text = c.caveat if label in ("test arcs", "force closure") and c.caveat else c.note
        out.append(f"{label} (line {line}, {c.verdict}): {text.split('; ' + 'no simulation')[0]}")
    return out


def standard() -> list[str]:
    """The verdict standard, one line per verdict (claims), then the numbers' rule."""
    out = [f"{v}: {text}" for v, text in VERDICT_STANDARD]
    out.append(
        "numbers: match = the printed value is the recomputation correctly rounded; rounding = "
        "it follows from the thesis's own rounded intermediates; convention = a variant found "
        "by the convention search reproduces it; mismatch = none of these"
    )
    return out


def screen(records: list[Record], claims: list[Claim]) -> str:
    """The summary screen of ``softgrasp reproduce`` (≤ 40 lines)."""
    numbers, text = counts_line(records, claims)
    lines = [
        "softgrasp reproduce: the thesis's printed numbers and claims, recomputed from its raw "
        "data",
        "",
        numbers,
        text,
        "",
        "Verdicts by group:",
    ]
    groups = group_counts(records, claims)
    width = max((len(g) for g, _ in groups), default=10)
    half = (len(groups) + 1) // 2
    cells = max((len(c) for _, c in groups[:half]), default=10)
    for left, right in zip(groups[:half], [*groups[half:], ("", "")], strict=False):
        cell = f"  {left[0]:<{width}}  {left[1]:<{cells}}"
        lines.append((cell + (f"  {right[0]:<{width}}  {right[1]}" if right[0] else "")).rstrip())
    lines += ["", "Headline findings:"]
    lines += [f"  - {h}" for h in headlines(records, claims)]
    lines += [
        "",
        "Every record: `softgrasp reproduce --all`; one group: `--table 5`; JSON: `--format "
        "json`; the report: `--report DIR`.",
    ]
    return "\n".join(lines)
