"""Scores of a rebuilt orthomosaic, pure: arrays in, numbers and arrays out.

- IoU per class (DESIGN.md "Evaluation protocol"): pixels that no frame covered count as predicted
  background, so a flight that misses a weed patch loses that patch's IoU.
- Coverage: the fraction of the field that at least one frame saw.
- SSIM (Wang et al. 2004) with their parameters as scikit-image spells them: an 11 x 11 Gaussian window
  with sigma 1.5 (gaussian_weights=True, sigma=1.5) and population statistics (use_sample_covariance=False),
  on luminance with a data range of 255.
"""

from __future__ import annotations

from dataclasses import astuple, dataclass

import numpy as np

BACKGROUND, CROP, WEED = 0, 1, 2
CLASS_NAMES = {BACKGROUND: "background", CROP: "crop", WEED: "weed"}
SSIM_PARAMS = {"gaussian_weights": True, "sigma": 1.5, "use_sample_covariance": False}


def _check_same_shape(**arrays: np.ndarray) -> None:
    shapes = {name: a.shape[:2] for name, a in arrays.items() if a is not None}
    if len(set(shapes.values())) > 1:
        raise ValueError(f"arrays must share one grid, got {shapes}")


def effective_prediction(predicted: np.ndarray, covered: np.ndarray) -> np.ndarray:
    """The labels a flight produced: the model's where a frame saw the ground, background elsewhere."""
    _check_same_shape(predicted=predicted, covered=covered)
    return np.where(covered, predicted, BACKGROUND).astype(np.uint8)


def iou_per_class(
    predicted: np.ndarray,
    truth: np.ndarray,
    *,
    covered: np.ndarray | None = None,
    valid: np.ndarray | None = None,
    classes: tuple[int, ...] = (CROP, WEED),
) -> dict[int, float | None]:
    """IoU = |P & T| / |P | T| per class, over the `valid` pixels (all when None). Uncovered pixels are
    predicted background. A class absent from both prediction and truth has no IoU (None)."""
    _check_same_shape(predicted=predicted, truth=truth, covered=covered, valid=valid)
    labels = predicted if covered is None else effective_prediction(predicted, covered)
    if valid is not None:
        labels, truth = labels[valid], truth[valid]
    result: dict[int, float | None] = {}
    for cls in classes:
        pred_c, true_c = labels == cls, truth == cls
        union = int(np.count_nonzero(pred_c | true_c))
        result[cls] = None if union == 0 else int(np.count_nonzero(pred_c & true_c)) / union
    return result


def coverage_fraction(covered: np.ndarray, region: np.ndarray | None = None) -> float:
    """Fraction of `region` (the field; everything when None) that at least one frame covered."""
    _check_same_shape(covered=covered, region=region)
    if region is None:
        return float(np.count_nonzero(covered)) / max(1, covered.size)
    total = int(np.count_nonzero(region))
    return 0.0 if total == 0 else int(np.count_nonzero(covered & region)) / total


def luminance(rgb: np.ndarray) -> np.ndarray:
    """ITU-R BT.601 luma of an RGB image, float32 in [0, 255]."""
    if rgb.ndim == 2:
        return rgb.astype(np.float32)
    weights = np.array([0.299, 0.587, 0.114], dtype=np.float32)
    return rgb[..., :3].astype(np.float32) @ weights


@dataclass(frozen=True, kw_only=True)
class SsimResult:
    mean: float | None  # mean SSIM over the scored pixels; None when nothing was scored
    map: np.ndarray  # float32 H x W, NaN where not scored
    scored: np.ndarray  # bool H x W: covered by the mosaic and valid in the reference


def ssim_map(reference: np.ndarray, test: np.ndarray, *, mask: np.ndarray | None = None) -> SsimResult:
    """SSIM of `test` against `reference` (RGB or grey, uint8 range) with Wang et al.'s parameters.

    Outside `mask` (pixels the mosaic did not cover), `test` takes the reference's values before
    filtering, so that windows at the edge of the coverage judge only what the frames contributed; the map
    is reported (and averaged) over the mask only."""
    from skimage.metrics import structural_similarity

    _check_same_shape(reference=reference, test=test, mask=mask)
    ref, tst = luminance(reference), luminance(test)
    if mask is not None:
        tst = np.where(mask, tst, ref)
    else:
        mask = np.ones(ref.shape, dtype=bool)
    if min(ref.shape) < 7:
        raise ValueError(f"SSIM needs images of at least 7 x 7 px, got {ref.shape}")
    _, full = structural_similarity(ref, tst, data_range=255.0, full=True, **SSIM_PARAMS)
    full = full.astype(np.float32)
    full[~mask] = np.nan
    mean = float(np.nanmean(full)) if mask.any() else None
    return SsimResult(mean=mean, map=full, scored=mask)


def ssim_histogram(ssim: SsimResult, *, bins: int = 200) -> dict:
    """Histogram of the SSIM map over the scored pixels, as fractions of them, on [-1, 1]."""
    values = ssim.map[ssim.scored]
    counts, edges = np.histogram(values, bins=bins, range=(-1.0, 1.0))
    total = max(1, int(counts.sum()))
    return {"edges": edges.tolist(), "fraction": (counts / total).tolist(), "count": int(counts.sum())}


def confusion_matrix(predicted: np.ndarray, truth: np.ndarray, *, n_classes: int = 3) -> np.ndarray:
    """counts[true, predicted] over all pixels of two label arrays (values >= n_classes are ignored)."""
    _check_same_shape(predicted=predicted, truth=truth)
    p, t = predicted.ravel().astype(np.int64), truth.ravel().astype(np.int64)
    keep = (p < n_classes) & (t < n_classes)
    return np.bincount(t[keep] * n_classes + p[keep], minlength=n_classes * n_classes).reshape(
        n_classes, n_classes
    )


@dataclass(frozen=True)
class ThinClassCounts:
    """Pixel counts of one class, strict and with a 1-pixel tolerance. A truth pixel is "thin" when no 3 x 3
    block of the class covers it (a structure under 3 px wide, e.g. a grass blade at the camera's GSD). With
    the tolerance (as boundary F-scores count), a predicted pixel is right when truth lies within 1 px (8
    neighbours) and a truth pixel is found when a prediction does."""

    truth: int
    thin: int
    thin_found: int  # thin truth pixels predicted as the class (strict)
    wide_found: int
    false_calls: int  # predicted, not truth (strict)
    false_calls_next_to_truth: int  # of those, within 1 px of a truth pixel
    found_within_1px: int  # truth pixels with a prediction within 1 px
    false_calls_beyond_1px: int

    def __add__(self, other: ThinClassCounts) -> ThinClassCounts:
        return ThinClassCounts(*(a + b for a, b in zip(astuple(self), astuple(other), strict=True)))

    @property
    def iou(self) -> float:
        found = self.thin_found + self.wide_found
        return found / max(self.truth + self.false_calls, 1)

    @property
    def iou_within_1px(self) -> float:
        return self.found_within_1px / max(self.truth + self.false_calls_beyond_1px, 1)


def thin_class_counts(predicted: np.ndarray, truth: np.ndarray, cls: int) -> ThinClassCounts:
    """`ThinClassCounts` of class `cls` in one predicted / truth label map pair."""
    from scipy import ndimage

    _check_same_shape(predicted=predicted, truth=truth)
    block = np.ones((3, 3), dtype=bool)
    is_truth, is_called = truth == cls, predicted == cls
    wide = ndimage.binary_dilation(ndimage.binary_erosion(is_truth, block), block) & is_truth
    thin = is_truth & ~wide
    near_truth = ndimage.binary_dilation(is_truth, block)
    near_call = ndimage.binary_dilation(is_called, block)
    false = is_called & ~is_truth
    return ThinClassCounts(
        truth=int(is_truth.sum()),
        thin=int(thin.sum()),
        thin_found=int((thin & is_called).sum()),
        wide_found=int((wide & is_called).sum()),
        false_calls=int(false.sum()),
        false_calls_next_to_truth=int((false & near_truth).sum()),
        found_within_1px=int((is_truth & near_call).sum()),
        false_calls_beyond_1px=int((is_called & ~near_truth).sum()),
    )
