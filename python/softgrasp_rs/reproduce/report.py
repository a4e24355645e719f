"""``softgrasp reproduce --report DIR``: ``DIR/findings.md`` (and PNG figures), generated from
the records and claims of :func:`softgrasp_rs.reproduce.findings` only.

Every number of the report is a record's or a claim's (formatted as the text output formats
it, :func:`fmt`); the figures plot the same computations. Nothing is typed by hand.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from pathlib import Path

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import patch_law, thesis_data
from softgrasp_rs.reproduce import (
    CLAIM_TABLES,
    TABLE_ORDER,
    VERDICTS,
    conventions,
    summary,
    threed,
)
from softgrasp_rs.reproduce.claims import KERNEL_ADDS, Claim
from softgrasp_rs.reproduce.derive import SOFT, derive
from softgrasp_rs.reproduce.records import Record

REPORT = "findings.md"
MODEL_COMPARISONS = conventions.MODEL_COMPARISONS


def fmt(x: float | None, printed: str) -> str:
    """A recomputed value with two more decimals than the printed text (as the text output)."""
    if x is None or not math.isfinite(x):
        return "—"
    decimals = len(printed.split(".", 1)[1]) if "." in printed else 0
    return f"{x:.{decimals + 2}f}"


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def _counts(records: list[Record]) -> list[str]:
    out = ["| group | " + " | ".join(VERDICTS) + " | numbers |", "|---" * (len(VERDICTS) + 2) + "|"]
    total: Counter[str] = Counter()
    for table in TABLE_ORDER:
        c = Counter(r.verdict for r in records if r.table == table)
        if not c:
            continue
        total += c
        cells = " | ".join(str(c.get(v, 0)) for v in VERDICTS)
        out.append(f"| {table} | {cells} | {sum(c.values())} |")
    cells = " | ".join(str(total.get(v, 0)) for v in VERDICTS)
    out.append(f"| **all** | {cells} | {sum(total.values())} |")
    return out


def _conventions(records: list[Record]) -> list[str]:
    found: dict[str, list[Record]] = {}
    for r in records:
        if r.verdict == "convention" and r.convention:
            found.setdefault(r.convention, []).append(r)
    out = [
        f"{len(found)} conventions explain {sum(len(v) for v in found.values())} numbers. "
        "Each row: the printed number, the stated computation from the raw data, and the value "
        "under the convention found (which renders to the printed digits).",
        "",
    ]
    for label, rows in found.items():
        out += [f"### {_md(label)}", ""]
        out.append(f"Scope: {_md(_scope(rows[0].note))}")
        out += ["", "| table | quantity | printed | stated computation | under the convention |"]
        out.append("|---|---|---|---|---|")
        for r in rows:
            out.append(
                f"| {r.table} | {_md(r.quantity)} | {r.printed} | {fmt(r.recomputed, r.printed)} "
                f"| {fmt(r.convention_value, r.printed)} |"
            )
        out.append("")
    return out


def _scope(note: str) -> str:
    m = re.search(r"scope: (.*?); (\d+ variants tried)", note)
    return f"{m.group(1)} ({m.group(2)})" if m else ""


def _unexplained(records: list[Record]) -> list[str]:
    rows = [r for r in records if r.verdict == "mismatch" and r.table not in MODEL_COMPARISONS]
    by_table: dict[str, list[Record]] = {}
    for r in rows:
        by_table.setdefault(r.table, []).append(r)
    out = [
        f"{len(rows)} printed numbers follow neither the stated computation nor any variant "
        "the search tried:",
        "",
        "| table | numbers | largest difference | search or hypothesis |",
        "|---|---|---|---|",
    ]
    for table, group in by_table.items():
        worst = max(group, key=lambda r: abs(r.difference))
        tried = worst.hypothesis or worst.note.rsplit("convention search: ", 1)[-1]
        out.append(
            f"| {table} | {len(group)} | {worst.quantity}: {worst.printed} vs "
            f"{fmt(worst.recomputed, worst.printed)} | {_md(tried)} |"
        )
    return out


def _claims(claims: list[Claim], table: str) -> list[str]:
    out = []
    for c in claims:
        if c.table != table:
            continue
        out.append(f"- **{c.verdict}** — {_md(c.quantity)} (line {c.line}: “{_md(c.quote)}”)")
        out += [f"  - {label + ': ' if label else ''}{_md(text)}" for label, text in c.details()]
    return out


def _evidence(claims: list[Claim]) -> list[str]:
    """Appendix: the long evidence of every claim."""
    out = []
    for c in claims:
        if c.evidence:
            out.append(f"- line {c.line}, {_md(c.quantity)}: {_md(c.evidence)}")
    return out


def _hypotheses(records: list[Record]) -> list[str]:
    """Each convention as a hypothesis: numbers and printed digits it explains, where, the
    independent alternatives; then the typos and last-digit slips."""
    found: dict[str, list[Record]] = {}
    for r in records:
        if r.verdict == "convention" and r.convention:
            found.setdefault(r.convention, []).append(r)
    out = [
        "A convention is a hypothesis about how the thesis computed a printed number. Its "
        "support is the numbers (and printed digits) it reproduces across columns; one that "
        "rests on a single number is a guess, and one that explains a single number while the "
        "rest of its column follows the stated computation is reported as a typo.",
        "",
        "| convention | numbers | printed digits | groups | support |",
        "|---|---|---|---|---|",
    ]
    for label, rows in found.items():
        digits = sum(conventions._digits(r.printed) for r in rows)
        groups = ", ".join(dict.fromkeys(r.table for r in rows))
        alts = max((r.hypothesis or "" for r in rows), key=len).split("; ")[1:]
        support = "a guess: one number" if len(rows) == 1 else f"{len(rows)} numbers"
        if alts:
            support += "; " + "; ".join(alts)
        out.append(f"| {_md(label)} | {len(rows)} | {digits} | {groups} | {_md(support)} |")
    slips = [r for r in records if r.mismatch_kind == "printed number" and r.hypothesis]
    if slips:
        out += ["", "Typos and slips (verdict mismatch, printed numbers):", ""]
        for r in slips:
            out.append(
                f"- {r.table}, {_md(r.quantity)}: printed {r.printed}, should be {r.should_be} "
                f"— {_md(r.hypothesis or '')}"
            )
    return out


def _law(records: list[Record]) -> list[str]:
    """The model comparisons through the fitted law (the records of MODEL_COMPARISONS)."""
    rows = [r for r in records if r.table in MODEL_COMPARISONS]
    out = [
        "Each model's predicted squeeze force turned into an arc length by the fitted law, "
        "against the measured slip arc (and the squeeze force the measured arc implies):",
        "",
        "| quantity | thesis | through the law | evidence |",
        "|---|---|---|---|",
    ]
    for r in rows:
        evidence = r.note.split("; law", 1)[0] if r.note.startswith("N =") else r.note
        evidence = evidence.split("closest model: ", 1)[-1].split("; a model's", 1)[0]
        out.append(
            f"| {_md(r.quantity)} | {r.printed} | {fmt(r.recomputed, r.printed)} | "
            f"{_md(evidence)} |"
        )
    return out


def _corrections(records: list[Record], claims: list[Claim]) -> list[str]:
    """Per convention found, the numbers to correct (up to 6 listed); then refuted claims."""
    out = []
    found: dict[str, list[Record]] = {}
    for r in records:
        if r.verdict == "convention" and r.convention:
            found.setdefault(r.convention, []).append(r)
    for label, rows in found.items():
        tables = ", ".join(dict.fromkeys(r.table for r in rows))
        count = f"{len(rows)} number{'s' if len(rows) > 1 else ''}"
        out.append(f"- {_md(label)} — {count} ({tables}); the stated computation:")
        for r in rows[:6]:
            out.append(
                f"  - {r.table}, {_md(r.quantity)}: printed {r.printed}"
                f"{r.unit and ' ' + r.unit}, should be {r.should_be}"
            )
        if len(rows) > 6:
            out.append(f"  - … and {len(rows) - 6} more (see the table above)")
    for r in records:
        if r.mismatch_kind == "printed number":
            out.append(
                f"- {r.table}, {_md(r.quantity)}: printed {r.printed}{r.unit and ' ' + r.unit}, "
                f"should be {r.should_be} (the stated computation at the printed precision)"
            )
    for c in claims:
        if c.verdict in ("refuted", "not supported") and c.table != KERNEL_ADDS:
            out.append(f"- line {c.line}, “{_md(c.quote)}”: {c.verdict} — {_md(c.quantity)}")
    return out


def write(
    directory: str | Path,
    records: list[Record],
    claims: list[Claim],
    data_dir: str | Path | None = None,
    figures: bool = True,
) -> Path:
    """Write ``findings.md`` (and, if ``figures`` and matplotlib is installed, its PNG
    figures) into ``directory``; returns the report's path. The report opens with its
    Summary (before any table): counts, headline findings, the verdict standard."""
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    pngs = _figures(folder, data_dir) if figures else []
    numbers, text = summary.counts_line(records, claims)
    source = "the shipped thesis data" if data_dir is None else f"`{data_dir}`"
    lines = [
        "# The thesis under the microscope: findings",
        "",
        "## Summary",
        "",
        f"Generated by `softgrasp reproduce --report DIR` from the raw data ({source}); every "
        "number below is a record of `softgrasp reproduce --format json`. Regenerate with "
        "`softgrasp reproduce --report docs/findings`.",
        "",
        numbers,
        text,
        "",
        "Headline findings:",
        "",
        *[f"- {_md(h)}" for h in summary.headlines(records, claims)],
        "",
        "The verdict standard (claims, applied by code; every record states its test):",
        "",
        *[
            f"- **{_md(line.split(': ', 1)[0])}**: {_md(line.split(': ', 1)[1])}"
            for line in summary.standard()
        ],
        "",
        f"(The {', '.join(MODEL_COMPARISONS)} rows compare each model's prediction with the "
        "measured slip arc: their mismatches are model errors, not arithmetic; they are counted "
        "apart from the wrong printed numbers.)",
        "",
        "## Claims of the text",
        "",
        *_claims(claims, CLAIM_TABLES[0]),
        "",
        "## Conventions as hypotheses",
        "",
        *_hypotheses(records),
        "",
        "## Numbers no convention explains",
        "",
        *_unexplained(records),
        "",
        "## The 3-D experiment against the 2-D model",
        "",
        *_claims(claims, CLAIM_TABLES[1]),
        "",
        "## What the kernel adds",
        "",
        "Results of the package itself, not claims of the thesis:",
        "",
        *_claims(claims, KERNEL_ADDS),
        "",
        "## The patch-size law",
        "",
        *[f"- {_md(c.note)}" for c in claims if c.line == 780],
        "",
        *_law(records),
        "",
        "## What a reader of the thesis should correct",
        "",
        *_corrections(records, claims),
        "",
    ]
    if pngs:
        lines += ["## Figures", ""]
        for f in pngs:
            lines += [f"![{f.stem}]({f.name})", "", f"*{_md(CAPTIONS.get(f.stem, ''))}*", ""]
    lines += [
        "## Appendix A: the evidence behind each claim",
        "",
        *_evidence(claims),
        "",
        "## Appendix B: verdicts by table",
        "",
        *_counts(records),
        "",
        "## Appendix C: the conventions, number by number",
        "",
        *_conventions(records),
    ]
    path = folder / REPORT
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


#: the figures' captions
CAPTIONS = {
    "patch_law": "The patch-size law s = k N^p fitted to the scale tests (points; arcs by eq. 24). "
    "Dotted: the slip-experiment arcs; vertical marks: each model's predicted squeeze force "
    "(eq. 29 resultant, eq. 30 centre = symmetric per-point cones, free per-point cones) and the "
    "force the slip arc implies through the law.",
    "theta_max_3d": "θ_max: the measured slip angle, eq. 19 (centre point), eq. 22 (lowest arc "
    "point) and the kernel's 3-D patch grasp, per soft fingertip.",
    "scale_arcs": "Tables 16–19: the printed arc column against eq. 24 (circles) and against "
    "R·asin((d1 − d2)/R) (crosses); the diagonal is equality.",
    "test_vs_slip": "Scale-test mean arcs (eq. 24, and the thesis's printed column) against the "
    "slip-experiment mean arc, both models, error bars ±2 SE.",
}


def _figures(folder: Path, data_dir: str | Path | None) -> list[Path]:
    """PNG figures (empty if matplotlib is not installed)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    data = thesis_data.load(data_dir)
    d = derive(data)
    out = []
    pairs = patch_law.thesis_scale_pairs(data)
    fits = patch_law.thesis_fits(data)
    fig, ax = plt.subplots(figsize=(6, 4))
    for tip, colour in zip(SOFT, ("C0", "C1"), strict=True):
        force, arc = pairs[tip]
        ax.plot(force, arc, "o", color=colour, ms=3, label=f"{tip} scale tests (eq. 24)")
        grid = np.linspace(0.9 * np.min(force), 1.1 * np.max(force), 50)
        f = fits[tip]["power"]
        ax.plot(
            grid,
            patch_law.arc_length_from_force(f, grid),
            "-",
            color=colour,
            label=f"{tip}: s = {f.k:.3f} N^{f.p:.3f}",
        )
        ax.axhline(d.arc_exp[tip], color=colour, ls=":", lw=1)
        marks = {
            "eq. 29": d.normal_resultant[tip],
            "eq. 30": d.normal_centre[tip],
            "free": float(
                sg.min_normal_force(
                    d.weight,
                    d.mu[tip],
                    d.theta_exp[tip],
                    d.arc_exp[tip],
                    d.radius,
                    "set_of_cones_free",
                )
            ),
            "implied": float(patch_law.force_from_arc_length(f, d.arc_exp[tip])),
        }
        for (name, force_mark), ls in zip(marks.items(), ("-", "--", "-.", ":"), strict=True):
            ax.axvline(force_mark, color=colour, ls=ls, lw=0.8)
            ax.text(
                force_mark,
                ax.get_ylim()[0],
                f" {tip} {name}",
                rotation=90,
                fontsize=5,
                color=colour,
                va="bottom",
            )
    ax.set_xlabel("squeeze force N (N)")
    ax.set_ylabel("arc length s (cm)")
    ax.legend(fontsize=7)
    ax.set_title("patch-size law (dotted: slip-experiment arcs)")
    path = folder / "patch_law.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out.append(path)

    geo = threed.geometry(d, data)
    fig, ax = plt.subplots(figsize=(6, 4))
    labels = ["measured slip", "eq. 19 (centre)", "eq. 22 (lowest point)", "3-D patch (kernel)"]
    x = np.arange(len(labels))
    for i, g in enumerate(geo):
        vals = [g.theta_exp, g.theta_max_eq19, g.theta_max_eq22, g.theta_max_3d]
        ax.bar(x + 0.38 * i, np.degrees(vals), width=0.36, label=g.tip)
    ax.set_xticks(x + 0.19, labels, fontsize=8)
    ax.set_ylabel("angle (°)")
    ax.set_title("θ_max: 2-D models, the 3-D patch and the measured slip angle")
    ax.legend()
    path = folder / "theta_max_3d.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out.append(path)

    fig, ax = plt.subplots(figsize=(5, 5))
    for (model, tip), (table, _file) in conventions._SCALE.items():
        t = data.tables[f"scale_{model}_{tip.lower()}"]
        eq24 = conventions._arc(t["d1_cm"], t["d2_cm"], d.radius, "eq24")
        slip = conventions._arc(t["d1_cm"], t["d2_cm"], d.radius, "asin_of_difference")
        printed = conventions._printed_arcs(model, tip)
        n = min(printed.size, eq24.size)  # a lab's data may have other trial counts
        eq24, slip, printed = eq24[:n], slip[:n], printed[:n]
        ax.plot(eq24, printed, "o", ms=3, label=f"{table}: eq. 24")
        ax.plot(slip, printed, "k+", ms=4)
    lims = [0.2, 0.75]
    ax.plot(lims, lims, "k-", lw=0.8)
    ax.set_xlabel("recomputed arc (cm); +: R asin((d1 − d2)/R)")
    ax.set_ylabel("printed arc (cm)")
    ax.set_title("tables 16–19: the printed arc column")
    ax.legend(fontsize=7)
    path = folder / "scale_arcs.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out.append(path)

    fig, axes = plt.subplots(1, len(SOFT), figsize=(8, 3.6))
    for ax, tip in zip(np.atleast_1d(axes), SOFT, strict=True):
        exp = d.main[tip].arc_average
        rows = [("slip experiment", exp, "k")]
        for model in ("resultant", "centre"):
            rows.append((f"{model} test (eq. 24)", d.scale[(model, tip)].arcs, "C0"))
            rows.append((f"{model} test (printed)", conventions._printed_arcs(model, tip), "C1"))
        for i, (_label, arcs, colour) in enumerate(rows):
            se = float(np.std(arcs, ddof=1) / math.sqrt(arcs.size)) if arcs.size > 1 else 0.0
            ax.errorbar(i, float(np.mean(arcs)), yerr=2 * se, fmt="o", color=colour, capsize=3)
        ax.axhline(float(np.mean(exp)), color="k", ls=":", lw=0.8)
        ax.set_xticks(range(len(rows)), [r[0] for r in rows], rotation=30, ha="right", fontsize=7)
        ax.set_ylabel("mean arc length s (cm)")
        ax.set_title(f"{tip}: test arcs vs the slip arc (±2 SE)", fontsize=9)
    path = folder / "test_vs_slip.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out.append(path)
    return out
