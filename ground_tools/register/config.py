"""Frame registration's settings: the geotags' accuracy, the matching's thresholds, the solve's weights
(ground_tools/register/registration.py ties the steps together)."""

import math
from dataclasses import dataclass

DEFAULT_GNSS_SIGMA_M = 2.0  # a GNSS receiver without RTK: 1 to 3 m


@dataclass(frozen=True, kw_only=True)
class RegistrationConfig:
    gnss_sigma_m: float = DEFAULT_GNSS_SIGMA_M  # the geotags' horizontal accuracy (1 sigma, per axis)
    # The heading's accuracy (EKF). It sets the block's rotation where GNSS barely can, so it must not be
    # optimistic: PX4 SITL's EKF heading was 3.7 deg off its truth (sd 2.4) through a survey, and at 1 deg
    # the solve kept that bias and turned the whole mosaic by it (35 px off even with 5 GCPs; 1 px at 5 deg).
    yaw_sigma_deg: float = 5.0
    scale_sigma: float = 0.02  # the altitude's relative accuracy (barometer: 20 cm at 10 m)
    match_sigma_px: float = 1.0  # a verified match's accuracy
    gcp_sigma_m: float = 0.03  # a ground control point's: surveyed by RTK, clicked in the frame
    max_features: int = 500
    coarse_features: int = 150  # a pair's similarity is first sought for this many of frame i's features
    guided_candidates: int = 4  # then each feature is matched among this many neighbours where it lands
    guided_max_hamming: int = 64  # of 256 bits; unrelated ORB descriptors differ in about 128
    feature_scale: float = 0.5  # detect on frames reduced by this factor: 4x fewer pixels, sub-pixel enough
    ratio: float = 0.8  # Lowe's ratio test
    ransac_px: float = 3.0
    min_inliers: int = 15  # fewer verified matches than this: the pair is not used
    max_turn_deg: float = 10.0  # a pair whose match turns one frame this much against its geotag is wrong
    max_scale_change: float = 0.1
    huber_px: float = 3.0  # beyond this a pair's residual counts linearly (a pair that slipped through)

    def margin_m(self) -> float:
        """How far two geotags may be off against each other (3 sigma of the difference of two errors)."""
        return 3.0 * math.sqrt(2.0) * self.gnss_sigma_m
