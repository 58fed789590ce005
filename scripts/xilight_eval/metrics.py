"""Image error metrics: RMSE, relative MSE and bias on linear radiance, mean FLIP on sRGB-encoded images.

Each can be restricted to a mask, because the thesis's model only changes
shadowed pixels and a whole-image mean would dilute exactly the difference
being measured. Images are (H, W, 3) float arrays; masks are (H, W) bool.
"""

from __future__ import annotations

import numpy as np

# relMSE's epsilon (Rousselle et al. 2011): keeps black reference pixels from dominating.
RELMSE_EPSILON = 1e-2
# FLIP's default observer: 0.7 m from a 0.7 m wide 3840-pixel monitor, 67 pixels per degree.
FLIP_PPD = 67.0


def _selected(image: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    if mask is None:
        return image.reshape(-1, image.shape[-1])
    if mask.shape != image.shape[:2]:
        raise ValueError(f"mask {mask.shape} does not match image {image.shape[:2]}")
    if not mask.any():
        raise ValueError("empty mask")
    return image[mask]


def _check(test: np.ndarray, reference: np.ndarray) -> None:
    if test.shape != reference.shape:
        raise ValueError(f"image sizes differ: {test.shape} vs {reference.shape}")


def rmse(test: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Root mean squared difference over pixels and channels, in the images' units."""
    _check(test, reference)
    d = _selected(test.astype(np.float64) - reference, mask)
    return float(np.sqrt(np.mean(d * d)))


def bias(test: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Mean signed difference test - reference: whether an error is too much light or too little."""
    _check(test, reference)
    return float(np.mean(_selected(test.astype(np.float64) - reference, mask)))


def relmse(test: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None,
           epsilon: float = RELMSE_EPSILON) -> float:
    """Mean of (test - ref)^2 / (ref^2 + epsilon) over pixels and channels: error relative to brightness."""
    _check(test, reference)
    ref = _selected(reference.astype(np.float64), mask)
    d = _selected(test.astype(np.float64), mask) - ref
    return float(np.mean(d * d / (ref * ref + epsilon)))


def mean_radiance(image: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Mean linear radiance over the pixels (and channels) of ``mask``: how much light a region gets."""
    return float(np.mean(_selected(image.astype(np.float64), mask)))


def region_ratio(test: np.ndarray, reference: np.ndarray, mask: np.ndarray) -> dict[str, float]:
    """The mean radiance of a region in both images and their ratio test / reference (1: as bright)."""
    _check(test, reference)
    mine, truth = mean_radiance(test, mask), mean_radiance(reference, mask)
    return {"mean": mine, "reference_mean": truth, "ratio": mine / truth if truth > 0.0 else float("inf")}


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """Linear radiance to display sRGB in [0, 1], clipped as an 8-bit PNG would be (no tone mapping)."""
    x = np.clip(linear.astype(np.float64), 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1.0 / 2.4) - 0.055).astype(np.float32)


def flip_map(test: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Per-pixel LDR-FLIP error in [0, 1] between the sRGB encodings of two linear images."""
    import flip_evaluator

    _check(test, reference)
    error, _, _ = flip_evaluator.evaluate(srgb_encode(reference), srgb_encode(test), "LDR", inputsRGB=True,
                                          applyMagma=False, computeMeanError=False,
                                          parameters={"ppd": FLIP_PPD})
    return np.asarray(error, dtype=np.float64).reshape(test.shape[:2])


def mean_flip(test: np.ndarray, reference: np.ndarray, mask: np.ndarray | None = None,
              error_map: np.ndarray | None = None) -> float:
    """Mean FLIP over the image or a mask; FLIP filters spatially, so the map is always of the whole image."""
    error = flip_map(test, reference) if error_map is None else error_map
    return float(np.mean(_selected(error[..., None], mask)))


def evaluate(test: np.ndarray, reference: np.ndarray, masks: dict[str, np.ndarray | None]) -> dict[str, float]:
    """Every metric on every mask, keyed ``{metric}_{mask}``, e.g. ``rmse_image``, ``flip_shadow``."""
    error = flip_map(test, reference)
    result: dict[str, float] = {}
    for name, mask in masks.items():
        result[f"rmse_{name}"] = rmse(test, reference, mask)
        result[f"bias_{name}"] = bias(test, reference, mask)
        result[f"relmse_{name}"] = relmse(test, reference, mask)
        result[f"flip_{name}"] = mean_flip(test, reference, mask, error)
    return result
