"""``softgrasp reproduce``: print every recomputed thesis number next to the printed one.

Text output groups the records by table (thesis order), one aligned row each; notes are
numbered per table and printed under it. ``--format json`` prints a JSON list of records
with keys ``table, quantity, thesis, recomputed, verdict, note`` (and ``thesis_printed,
difference, unit, thesis_line, from_printed_intermediates``). Exit status 0 when the run
completes (mismatches are findings), 2 on a malformed data file.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter

from softgrasp_rs.reproduce import TABLE_ORDER, VERDICTS, Record, reproduce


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
    parser.epilog = (
        "Verdicts: match = the printed value is the recomputation correctly rounded "
        "(|diff| <= half a unit of its last digit); rounding = it follows from the thesis's "
        "own rounded intermediates (named in the note); mismatch = neither."
    )


def _selected(records: list[Record], tables: list[str] | None) -> list[Record]:
    if not tables:
        return records
    wanted = set()
    for name in tables:
        key = name.strip().lower()
        hits = [t for t in TABLE_ORDER if t.lower() in (key, f"table {key}", f"section {key}")]
        if not hits:
            raise ValueError(f"unknown table {name!r}; expected one of: {', '.join(TABLE_ORDER)}")
        wanted.update(hits)
    return [r for r in records if r.table in wanted]


def _value(x: float, printed: str) -> str:
    """The recomputed value with two more decimals than the thesis printed."""
    decimals = len(printed.split(".", 1)[1]) if "." in printed else 0
    return f"{x:.{decimals + 2}f}"


def render_text(records: list[Record]) -> str:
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
    counts = Counter(r.verdict for r in records)
    lines.append(
        "\n" + ", ".join(f"{counts.get(v, 0)} {v}" for v in VERDICTS) + f" ({len(records)} numbers)"
    )
    return "\n".join(lines).lstrip("\n")


def run(args: argparse.Namespace) -> int:
    records = _selected(reproduce(args.data), args.table)
    if args.format == "json":
        text = json.dumps([r.as_dict() for r in records], indent=1, ensure_ascii=False)
    else:
        text = render_text(records)
    try:
        print(text)
    except BrokenPipeError:  # e.g. `softgrasp reproduce | head`
        sys.stdout = open(os.devnull, "w")  # silence the flush at exit
    return 0
