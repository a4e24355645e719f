"""``softgrasp reproduce``: the summary first; every recomputed thesis number with ``--all``.

Text output without ``--all`` or ``--table`` is one screen (:func:`.summary.screen`): verdict
counts per group, the mismatches split into printed numbers and model-vs-measurement rows,
and the headline findings. ``--all`` (or ``--table``) groups the records by table (thesis
order), one aligned row each; notes are numbered per table and printed under it; the claims
follow. ``--format json`` prints a JSON
list of records with keys ``kind`` (``"number"`` or ``"claim"``), ``table, quantity,
thesis, recomputed, verdict, note`` (and ``thesis_printed, difference, unit, thesis_line,
from_printed_intermediates, convention, convention_value``); a claim's ``thesis`` is its
quoted words, its verdict one of ``supported, refuted, not supported, not testable`` (and keys
``test, evidence, caveat, contact_model, simulation, mismatch_kind, hypothesis,
should_be``; ``simulation`` is the committed Drake study's evidence, read from the shipped
results file, never run). ``--report DIR``
also writes ``DIR/findings.md`` (and PNG figures if matplotlib is installed). Exit status 0
when the run completes (mismatches are findings), 2 on a malformed data file.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter

from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reproduce import (
    CLAIM_TABLES,
    CLAIM_VERDICTS,
    TABLE_ORDER,
    VERDICTS,
    Claim,
    Record,
    findings,
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--data",
        metavar="DIR",
        default=None,
        help="directory of raw-data CSV files in the shipped format (default: the thesis data)",
    )
    parser.add_argument("--format", choices=("text", "json"), default="text", help="output format")
    parser.add_argument(
        "--table",
        action="append",
        metavar="NAME",
        help="only this group, e.g. '5', 'Table 5', '7.1', 'Appendix 8' (repeatable)",
    )
    parser.add_argument(
        "--all",
        action="store_true",
        help="print every record (text output; default: the one-screen summary)",
    )
    parser.add_argument(
        "--report",
        metavar="DIR",
        default=None,
        help="also write DIR/findings.md (and PNG figures if matplotlib is installed)",
    )
    parser.epilog = (
        "Verdicts: match = the printed value is the recomputation correctly rounded "
        "(|diff| <= half a unit of its last digit); rounding = it follows from the thesis's "
        "own rounded intermediates (named in the note); convention = a variant found by the "
        "convention search reproduces it (named in the note); mismatch = none of these. "
        "Claims: supported (the numbers agree within the stated test), refuted (excluded at "
        "the stated level, or a construction contradicts it), not supported (the test cannot "
        "tell) or not testable (no number bears on it)."
    )


_GROUPS = TABLE_ORDER + CLAIM_TABLES


def _wanted(tables: list[str] | None) -> set[str]:
    if not tables:
        return set(_GROUPS)
    wanted = set()
    for name in tables:
        key = name.strip().lower()
        hits = [t for t in _GROUPS if t.lower() in (key, f"table {key}", f"section {key}")]
        if not hits:
            raise ArgumentError(f"unknown table {name!r}; expected one of: {', '.join(_GROUPS)}")
        wanted.update(hits)
    return wanted


def _value(x: float, printed: str) -> str:
    """The recomputed value with two more decimals than the thesis printed."""
    decimals = len(printed.split(".", 1)[1]) if "." in printed else 0
    return f"{x:.{decimals + 2}f}"


def render_text(records: list[Record], claims: list[Claim] | None = None) -> str:
    claims = claims or []
    lines: list[str] = []
    width = max((len(r.quantity) + len(r.unit) + 3 for r in records), default=10)
    for table in TABLE_ORDER:
        group = [r for r in records if r.table == table]
        if not group:
            continue
        lines.append(f"\n{table}")
        lines.append(
            f"  {'quantity':<{width}} {'thesis':>12} {'recomputed':>14} {'difference':>11}  verdict"
        )
        notes: list[str] = []
        for r in group:
            mark = ""
            if r.note:
                if r.note not in notes:
                    notes.append(r.note)
                mark = f" [{notes.index(r.note) + 1}]"
            name = f"{r.quantity} ({r.unit})" if r.unit else r.quantity
            lines.append(
                f"  {name:<{width}} {r.printed:>12} {_value(r.recomputed, r.printed):>14} "
                f"{r.difference:>+11.2g}  {r.verdict}{mark}"
            )
        lines += [f"    [{i}] {n}" for i, n in enumerate(notes, start=1)]
    for table in CLAIM_TABLES:
        claim_group = [c for c in claims if c.table == table]
        if not claim_group:
            continue
        lines.append(f"\n{table}")
        for c in claim_group:
            lines.append(f"  line {c.line:>4}  {c.verdict:<13}  {c.quantity}")
            lines.append(f"              “{c.quote}”")
            lines += [
                f"              {label + ': ' if label else ''}{text}"
                for label, text in c.details()
            ]
    lines.append("\n" + _summary(records, claims))
    return "\n".join(lines).lstrip("\n")


def _summary(records: list[Record], claims: list[Claim]) -> str:
    """The one-line verdict counts (the last line of the text output)."""
    counts = Counter(r.verdict for r in records)
    summary = ", ".join(f"{counts.get(v, 0)} {v}" for v in VERDICTS) + f" ({len(records)} numbers)"
    if claims:
        cc = Counter(c.verdict for c in claims)
        summary += "; " + ", ".join(f"{cc.get(v, 0)} {v}" for v in CLAIM_VERDICTS)
        summary += f" ({len(claims)} claims)"
    return summary


def as_json(records: list[Record], claims: list[Claim]) -> list[dict[str, object]]:
    """The JSON list: the number records, then the claims."""
    return [r.as_dict() for r in records] + [c.as_dict() for c in claims]


def run(args: argparse.Namespace) -> int:
    wanted = _wanted(args.table)
    all_records, all_claims = findings(args.data)
    if args.report:
        from softgrasp_rs.reproduce import report

        path = report.write(args.report, all_records, all_claims, args.data)
        print(f"wrote {path}", file=sys.stderr)
    records = [r for r in all_records if r.table in wanted]
    claims = [c for c in all_claims if c.table in wanted]
    if args.format == "json":
        text = json.dumps(as_json(records, claims), indent=1, ensure_ascii=False)
    elif args.all or args.table:
        text = render_text(records, claims)
    else:
        from softgrasp_rs.reproduce import summary

        text = summary.screen(records, claims) + "\n\n" + _summary(records, claims)
    try:
        print(text)
    except BrokenPipeError:  # e.g. `softgrasp reproduce | head`
        sys.stdout = open(os.devnull, "w")  # silence the flush at exit
    return 0
