"""reference.experiment and reference.forces against numbers the thesis prints, and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from softgrasp_rs.reference import experiment as ex
from softgrasp_rs.reference import forces as fo

R = 3.0  # cylinder radius, cm
W = 0.0255 * 9.81  # cylinder weight, N (section 7.1)


def test_mu_from_incline_table10_is_mean_of_tan():
    """Table 10 prints 0.8310 (30A) and 1.1509 (15A): the mean of tan over the 3 trials."""
    for angles, printed in (([37, 40, 42], 0.8310), ([48, 49, 50], 1.1509)):
        mu = ex.mu_from_incline(np.radians(angles))
        assert mu.shape == (3,)
        assert round(float(mu.mean()), 4) == printed
    assert ex.mu_from_incline(np.radians(45.0)) == pytest.approx(1.0)


def test_appendix6_sample_contact_angle():
    """Appendix 6: d = 0.3528 cm, R = 3 cm -> 0.1179 rad = 6.754° (eq. 40)."""
    theta = ex.contact_angle(0.3528, R)
    assert round(float(theta), 4) == 0.1179
    assert round(float(np.degrees(theta)), 3) == 6.754


def test_table13_trial1_mid_angle_and_arc_length():
    """Tables 12/13 trial 1, LF: d1 = 1.1564, d2 = 0.7656 -> 18.72907548°, 0.412976918 cm."""
    assert np.degrees(ex.mid_angle(1.1564, 0.7656, R)) == pytest.approx(18.72907548, abs=5e-9)
    assert ex.arc_length_from_heights(1.1564, 0.7656, R) == pytest.approx(0.412976918, abs=5e-10)


def test_table21_negative_heights_and_broadcasting():
    """Table 20/21 trial 1, right finger (d2 < 0): −0.10152901°, 0.4662699 cm."""
    d1 = np.array([[0.2276], [1.8577]])
    d2 = np.array([-0.2382, 1.5084])
    mid = np.degrees(ex.mid_angle(d1, d2, R))
    assert mid.shape == (2, 2)
    assert mid[0, 0] == pytest.approx(-0.10152901, abs=5e-9)
    assert mid[1, 1] == pytest.approx(34.22279503, abs=5e-9)
    assert ex.arc_length_from_heights(0.2276, -0.2382, R) == pytest.approx(0.4662699, abs=5e-8)


def test_standard_error_and_scale_force():
    x = np.array([1.0, 2.0, 3.0, 4.0])
    assert ex.standard_error(x) == pytest.approx(np.std(x, ddof=1) / 2.0)
    # appendix 8: 0.3159 N is 32.20 g; a 34.58 g reading with a 2.38 g fingertip is 0.3159 N
    assert round(float(ex.grams_from_newtons(0.3159)), 2) == 32.20
    assert ex.scale_normal_force(34.58, 2.38) == pytest.approx(0.3159, abs=5e-5)
    assert ex.percentage_error(0.399, 0.335) == pytest.approx(16.04, abs=5e-3)


def test_table5_resultant_cone_forces_two_fingers():
    """Table 5: 30A R = 0.390 N, N = 0.316 N; 15A R = 0.395 N, N = 0.289 N (W = 0.2502 N)."""
    mu = np.array([0.8310, 1.1509])
    theta = np.radians([17.214, 24.490])
    s = np.array([0.39919, 0.63380])
    r = fo.resultant_force(W, mu, theta, s, R)
    n = fo.resultant_cone_normal_force(W, mu, theta, s, R)
    np.testing.assert_array_equal(np.round(r, 3), [0.390, 0.395])
    np.testing.assert_array_equal(np.round(n, 3), [0.316, 0.289])
    # one finger carrying the whole weight doubles the force
    assert fo.resultant_force(W, mu, theta, s, R, fingers=1) == pytest.approx(2 * r)


def test_eq30_centre_point_two_finger_convention():
    """Section 7.1: 0.251 N (30A, 17.2°) and 0.198 N (15A, 24.5°) need two fingers; 29.9°."""
    n = fo.centre_point_normal_force(W, [0.8310, 1.1509], np.radians([17.2, 24.5]))
    np.testing.assert_array_equal(np.round(n, 3), [0.251, 0.198])
    one = fo.centre_point_normal_force(W, 1.1509, np.radians(24.5), fingers=1)
    assert one == pytest.approx(2 * n[1])  # eq. 30 as printed: one finger
    theta = fo.centre_point_slip_angle(W, 1.1509, 0.251)
    assert round(float(np.degrees(theta)), 1) == 29.9
    # the inverse: the force found at that angle is the force given
    assert fo.centre_point_normal_force(W, 1.1509, theta) == pytest.approx(0.251)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: ex.mu_from_incline(-0.1), "angle must be >= 0"),
        (lambda: ex.mu_from_incline(np.pi / 2), "angle must be < pi/2"),
        (lambda: ex.mu_from_incline(np.nan), "angle must be finite"),
        (lambda: ex.contact_angle(3.5, R), r"\|d\| <= radius"),
        (lambda: ex.contact_angle(1.0, 0.0), "radius must be > 0"),
        (lambda: ex.contact_angle(np.nan, R), "height must be finite"),
        (lambda: ex.arc_length_from_heights(0.5, 1.0, R), "d1 .* must be >= d2"),
        (lambda: ex.standard_error([1.0]), "at least 2 values"),
        (lambda: ex.scale_normal_force(-1.0, 2.38), "scale_mass_g must be >= 0"),
        (lambda: ex.contact_angle("a", R), "height must be real numbers"),
        (lambda: fo.resultant_force(W, -0.5, 0.3, 0.4, R), "mu"),
        (lambda: fo.resultant_force(W, 0.83, 0.3, 7 * np.pi, R), "circumference"),
        (lambda: fo.resultant_force(W, 0.83, 0.7, 0.4, R), "cannot hold the weight"),
        (lambda: fo.resultant_force(W, 0.83, 0.3, 0.4, R, fingers=0), "fingers must be"),
        (lambda: fo.centre_point_normal_force(np.nan, 0.83, 0.3), "weight must be finite"),
        (lambda: fo.centre_point_normal_force(W, 0.83, 0.8), "below atan"),
        (lambda: fo.centre_point_slip_angle(W, 0.83, 0.01), "too small"),
    ],
)
def test_bad_input_is_a_clear_error(call, message):
    with pytest.raises((ValueError, TypeError), match=message):
        call()
