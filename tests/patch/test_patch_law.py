"""The patch-size law s = k·N^p (softgrasp_rs.patch_law): against SciPy, on synthetic data,
and on the thesis's shipped scale-test data (appendix 8)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from scipy import stats

from softgrasp_rs import patch_law as pl
from softgrasp_rs import thesis_data


@pytest.mark.parametrize("dof", [1, 2, 5, 18, 38, 200])
@pytest.mark.parametrize("prob", [0.6, 0.9, 0.975, 0.995, 0.025])
def test_t_quantile_matches_scipy(dof, prob):
    assert pl.student_t_quantile(prob, dof) == pytest.approx(stats.t.ppf(prob, dof), rel=1e-10)


def test_power_fit_matches_scipy_linregress():
    rng = np.random.default_rng(7)
    n = np.exp(rng.uniform(-2, 1, 30))
    s = 0.8 * n**0.45 * np.exp(rng.normal(0, 0.05, 30))
    fit = pl.fit_power_law(n, s, confidence=0.9)
    lr = stats.linregress(np.log(n), np.log(s))
    assert fit.p == pytest.approx(lr.slope, rel=1e-12)
    assert math.log(fit.k) == pytest.approx(lr.intercept, rel=1e-12)
    assert fit.p_se == pytest.approx(lr.stderr, rel=1e-10)
    q = stats.t.ppf(0.95, 28)
    assert fit.p_interval == pytest.approx((lr.slope - q * lr.stderr, lr.slope + q * lr.stderr))
    assert fit.contains(0.45)


def test_exact_laws_are_recovered_and_inverted():
    n = np.array([0.1, 0.2, 0.4, 0.8])
    fit = pl.fit_power_law(n, 2.0 * n**0.7)
    assert fit.p == pytest.approx(0.7, rel=1e-12) and fit.k == pytest.approx(2.0, rel=1e-12)
    hz = pl.fit_hertz_law(n, 0.5 * n ** (1 / 3))
    assert hz.k == pytest.approx(0.5, rel=1e-12) and hz.fixed_exponent
    for f in (fit, hz):
        s = pl.arc_length_from_force(f, 0.3)
        assert pl.force_from_arc_length(f, s) == pytest.approx(0.3, rel=1e-12)


def test_interval_coverage_on_noisy_data():
    rng = np.random.default_rng(1)
    hits = 0
    for _ in range(200):
        n = np.exp(rng.uniform(-1.5, -0.5, 20))
        s = 0.9 * n ** (1 / 3) * np.exp(rng.normal(0, 0.08, 20))
        hits += pl.fit_power_law(n, s, 0.95).contains(1 / 3)
    assert 0.90 <= hits / 200 <= 0.99


def test_thesis_exponents_from_the_shipped_data():
    fits = pl.thesis_fits()
    pairs = pl.thesis_scale_pairs()
    for tip in ("30A", "15A"):
        n, s = pairs[tip]
        assert n.size == 40 and s.size == 40  # tables 16+18 / 17+19
        p = fits[tip]["power"]
        assert p.n == 40
        # The thesis's proportionality (p = 1) is rejected; Hertz's 1/3 is not.
        assert not p.contains(1.0)
        assert p.contains(1 / 3)
    # appendix 8 first trial of table 16: (33.21 g − 2.38 g) · 9.81 / 1000 N
    assert pairs["30A"][0][0] == pytest.approx((33.21 - 2.38) * 9.81e-3, rel=1e-12)


def test_perturbing_the_data_moves_the_exponents(tmp_path):
    base = pl.thesis_fits()
    folder = tmp_path / "data"
    shutil.copytree(thesis_data.shipped_data_dir(), folder)
    path = folder / "table16_scale_resultant_30a.csv"
    lines = path.read_text().splitlines()
    cells = lines[1].split(",")
    cells[-1] = "45.00"  # trial 1 scale reading 33.21 g -> 45 g
    lines[1] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    moved = pl.thesis_fits(thesis_data.load(folder))
    assert moved["30A"]["power"].p != pytest.approx(base["30A"]["power"].p, rel=1e-3)
    assert moved["15A"]["power"].p == base["15A"]["power"].p


def test_forward_question_with_the_law():
    fit = pl.thesis_fits()["30A"]["power"]
    w, mu, th = 0.2502, 0.831, math.radians(17.2)
    n, s = pl.squeeze_force_with_law(w, mu, th, 3.0, fit, "resultant")
    from softgrasp_rs import forces

    # A fixed point: the squeeze holds the object with the arc it produces.
    assert s == pytest.approx(float(pl.arc_length_from_force(fit, n)), rel=1e-12)
    assert forces.min_normal_force(w, mu, th, s, 3.0, "resultant") == pytest.approx(n, rel=1e-9)
    t, s2 = pl.slip_angle_with_law(w, mu, n, 3.0, fit, "resultant")
    assert t == pytest.approx(th, abs=1e-8) and s2 == pytest.approx(s, rel=1e-12)
    assert pl.squeeze_force_with_law(w, 0.3, 0.5, 3.0, fit, "centre")[0] == math.inf


@pytest.mark.parametrize(
    ("n", "s", "match"),
    [
        ([0.1, 0.2], [0.3, 0.4], "at least 3"),
        ([0.1, 0.2, 0.3], [0.3, 0.4], "pair up"),
        ([0.1, -0.2, 0.3], [0.3, 0.4, 0.5], "normal_force"),
        ([0.2, 0.2, 0.2], [0.3, 0.4, 0.5], "not all be equal"),
        ([0.1, 0.2, 0.3], [0.3, float("nan"), 0.5], "arc_length"),
    ],
)
def test_bad_fits_are_clear_errors(n, s, match):
    with pytest.raises(ValueError, match=match):
        pl.fit_power_law(n, s)


def test_bad_options():
    with pytest.raises(ValueError, match="confidence"):
        pl.fit_power_law([0.1, 0.2, 0.3], [0.3, 0.4, 0.5], confidence=1.5)
    with pytest.raises(ValueError, match="arc_source"):
        pl.thesis_scale_pairs(arc_source="photo")
    with pytest.raises(ValueError, match="prob"):
        pl.student_t_quantile(1.0, 3)
