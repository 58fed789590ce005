"""The metrics on images with known answers."""

import numpy as np
import pytest

from xilight_eval import metrics


@pytest.fixture
def image() -> np.ndarray:
    return np.random.default_rng(4).uniform(0.0, 0.8, (48, 64, 3)).astype(np.float32)


def test_identical_images_have_zero_error(image):
    assert metrics.rmse(image, image) == 0.0
    assert metrics.relmse(image, image) == 0.0
    assert metrics.mean_flip(image, image) == 0.0


def test_a_constant_offset_gives_that_rmse(image):
    assert metrics.rmse(image + 0.125, image) == pytest.approx(0.125, rel=1e-6)
    assert metrics.rmse(image - 0.125, image) == pytest.approx(0.125, rel=1e-6)


def test_relmse_of_a_known_offset():
    reference = np.full((8, 8, 3), 0.5, np.float32)
    expected = 0.1 ** 2 / (0.5 ** 2 + metrics.RELMSE_EPSILON)
    assert metrics.relmse(reference + 0.1, reference) == pytest.approx(expected, rel=1e-5)


def test_a_mask_restricts_the_metrics(image):
    mask = np.zeros(image.shape[:2], bool)
    mask[10:20, 5:30] = True
    test = image.copy()
    test[mask] += 0.25
    assert metrics.rmse(test, image, mask) == pytest.approx(0.25, rel=1e-6)
    assert metrics.rmse(test, image, ~mask) == 0.0
    assert metrics.rmse(test, image) == pytest.approx(0.25 * np.sqrt(mask.mean()), rel=1e-6)
    errors = metrics.evaluate(test, image, {"in": mask, "out": ~mask})
    assert errors["rmse_out"] == 0.0 and errors["rmse_in"] == pytest.approx(0.25, rel=1e-6)
    assert errors["flip_in"] > errors["flip_out"] >= 0.0


def test_flip_grows_with_the_difference(image):
    small = metrics.mean_flip(image * 0.95, image)
    large = metrics.mean_flip(image * 0.5, image)
    assert 0.0 < small < large <= 1.0


def test_srgb_encoding_known_values():
    encoded = metrics.srgb_encode(np.array([0.0, 0.0031308, 0.5, 1.0, 4.0]))
    assert encoded == pytest.approx([0.0, 0.04045, 0.735357, 1.0, 1.0], abs=1e-5)


def test_mismatched_or_empty_inputs_are_errors(image):
    with pytest.raises(ValueError):
        metrics.rmse(image[:10], image)
    with pytest.raises(ValueError):
        metrics.rmse(image, image, np.zeros(image.shape[:2], bool))


def test_bias_has_the_sign_of_the_difference(image):
    assert metrics.bias(image + 0.25, image) == pytest.approx(0.25, rel=1e-6)
    assert metrics.bias(image - 0.25, image) == pytest.approx(-0.25, rel=1e-6)
    assert metrics.bias(image, image) == 0.0
