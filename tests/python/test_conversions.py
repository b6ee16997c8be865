"""Named radius conversions: diameters (HAIR thickness, pbrt width, USD widths) and the slides'
width polynomial, checked against the polynomials they stand for."""

import numpy as np
import pytest

import hairline


def test_diameters_are_halved():
    np.testing.assert_array_equal(hairline.diameters_to_radii([0.1, 2.0, 0.0]), [0.05, 1.0, 0.0])
    assert hairline.diameters_to_radii(np.float32(3.0)) == 1.5


@pytest.mark.parametrize("bad", [[0.1, -1.0], [np.nan], [[1.0, np.inf]]])
def test_bad_diameters_name_the_entry(bad):
    with pytest.raises(ValueError, match=r"widths\[.*\]"):
        hairline.diameters_to_radii(bad)


def test_slides_width_polynomial_equals_bernstein_radius():
    rng = np.random.default_rng(0)
    w = rng.uniform(0.01, 1.0, (20, 4))
    r = hairline.slides_width_to_radii(w)
    for u in np.linspace(0, 1, 11):
        slides = w[:, 3] * u**3 + w[:, 2] * u**2 * (1 - u) + w[:, 1] * u * (1 - u) ** 2 + w[:, 0] * (1 - u) ** 3
        bern = r[:, 0] * (1 - u) ** 3 + 3 * r[:, 1] * u * (1 - u) ** 2 + 3 * r[:, 2] * u**2 * (1 - u) + r[:, 3] * u**3
        np.testing.assert_allclose(bern, slides, rtol=1e-14, atol=1e-15)
    # Equal w's taken literally are half as thick in the middle: the conversion keeps that.
    mid = hairline.slides_width_to_radii([1.0, 1.0, 1.0, 1.0])
    assert np.isclose(mid[0] / 8 + 3 * mid[1] / 8 + 3 * mid[2] / 8 + mid[3] / 8, 0.5)
