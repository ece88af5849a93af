"""The nadir camera model: footprint, ground sampling distance, lane spacing and forward overlap.

Defaults follow the paper's Table 1 with a RedEdge-M-like lens: 640 x 480 px with the long side across the
track, 10 m altitude, 70 % side overlap, 1 frame per second, and the footprint DESIGN.md quotes: 8.89 m x
6.67 m, GSD 1.39 cm/px, lanes 2.67 m apart. DESIGN.md names 47.2 deg for that footprint, but
2 H tan(HFOV/2) = 8.89 m needs 47.92 deg (47.2 deg gives 8.74 m); the footprint is what the planner,
the tests and the paper comparison use, so the default HFOV is the one that produces it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mission.errors import UserError


@dataclass(frozen=True, kw_only=True)
class CameraModel:
    altitude_m: float = 10.0
    hfov_deg: float = 47.92
    width_px: int = 640  # across the track
    height_px: int = 480  # along the track
    side_overlap: float = 0.70
    frame_rate_hz: float = 1.0

    def __post_init__(self) -> None:
        if not self.altitude_m > 0:
            raise UserError(f"altitude must be positive, got {self.altitude_m} m")
        if not 0 < self.hfov_deg < 180:
            raise UserError(f"horizontal field of view must be in (0, 180) deg, got {self.hfov_deg}")
        if self.width_px <= 0 or self.height_px <= 0:
            raise UserError(f"image size must be positive, got {self.width_px} x {self.height_px}")
        if not 0 <= self.side_overlap < 1:
            raise UserError(f"side overlap must be in [0, 1), got {self.side_overlap}")
        if not self.frame_rate_hz > 0:
            raise UserError(f"frame rate must be positive, got {self.frame_rate_hz} Hz")

    @property
    def footprint_width_m(self) -> float:
        """Across-track ground width of one frame."""
        return 2.0 * self.altitude_m * math.tan(math.radians(self.hfov_deg) / 2.0)

    @property
    def gsd_m(self) -> float:
        """Ground sampling distance, metres per pixel (square pixels)."""
        return self.footprint_width_m / self.width_px

    @property
    def footprint_length_m(self) -> float:
        """Along-track ground length of one frame."""
        return self.gsd_m * self.height_px

    @property
    def lane_spacing_m(self) -> float:
        return (1.0 - self.side_overlap) * self.footprint_width_m

    @property
    def frame_interval_s(self) -> float:
        return 1.0 / self.frame_rate_hz

    def forward_overlap(self, speed_mps: float) -> float:
        """Fraction of a frame shared with the next one at this ground speed; negative means a gap."""
        return 1.0 - speed_mps * self.frame_interval_s / self.footprint_length_m

    @property
    def gapless_speed_mps(self) -> float:
        """The ground speed above which consecutive frames leave gaps along the track."""
        return self.footprint_length_m * self.frame_rate_hz

    def as_dict(self) -> dict:
        return {
            "altitude_m": self.altitude_m,
            "hfov_deg": self.hfov_deg,
            "width_px": self.width_px,
            "height_px": self.height_px,
            "side_overlap": self.side_overlap,
            "frame_rate_hz": self.frame_rate_hz,
        }

    @classmethod
    def from_dict(cls, data: dict) -> CameraModel:
        known = {k: data[k] for k in cls().as_dict() if k in data}
        return cls(**known)
