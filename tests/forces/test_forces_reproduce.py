"""``softgrasp reproduce`` groups of softgrasp_rs.reproduce.forces_tables."""

from __future__ import annotations

import shutil

import pytest

from softgrasp_rs import thesis_data
from softgrasp_rs.reproduce import forces_tables as ft
from softgrasp_rs.reproduce import reproduce
from softgrasp_rs.reproduce.derive import derive


def _by_quantity(folder=None):
    return {(r.table, r.quantity): r for r in reproduce(folder)}


def test_kernel_tables_agree_with_the_reference_records():
    recs = _by_quantity()
    kernel = {q: r for (t, q), r in recs.items() if t == ft.KERNEL}
    assert len(kernel) == 6
    assert all(r.verdict == "match" for r in kernel.values())
    # The reference-layer Table 5 (another module) and the kernel agree to 1e-12.
    t5 = {q: r for (t, q), r in recs.items() if t == "Table 5"}
    for tip in ("30A", "15A"):
        ref = next(r for q, r in t5.items() if q.startswith(tip) and "normal" in q)
        ker = kernel[f"{tip} resultant-cone normal force (eq. 29)"]
        assert ker.recomputed == pytest.approx(ref.recomputed, rel=1e-12)


def test_best_model_rows_follow_the_raw_data(tmp_path):
    base = _by_quantity()
    folder = tmp_path / "data"
    shutil.copytree(thesis_data.shipped_data_dir(), folder)
    path = folder / "table19_scale_centre_15a.csv"
    lines = path.read_text().splitlines()
    cells = lines[3].split(",")
    cells[-1] = "30.00"
    lines[3] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    moved = _by_quantity(folder)
    key = (ft.BEST, "15A squeeze force implied by the measured arc (inverse law)")
    assert moved[key].recomputed != pytest.approx(base[key].recomputed, rel=1e-4)
    key30 = (ft.BEST, "30A squeeze force implied by the measured arc (inverse law)")
    assert moved[key30].recomputed == base[key30].recomputed
    data = thesis_data.load()
    assert len(ft.best_model_table(derive(data), data)) == 2 * (len(ft.MODELS) + 1)
