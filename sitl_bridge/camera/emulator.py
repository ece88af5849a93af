"""The camera emulator: the frame a gimbal-stabilised nadir camera sees at a vehicle pose, cut from the
field's orthomosaic.

Geometry: mission.footprint (centre below the vehicle, image 'up' along the heading, the long side, 640 px
by default, across the track, the GSD following the altitude; one affine map from frame pixels to mosaic
pixels, true north included), shared with the oracle's ground truth. Resampling is bilinear
from a copy of the mosaic pre-reduced (area averaging) to about the camera's GSD, which is what a lens
and sensor do to a 1 cm/px scene. Outside the mosaic the frame is black (nodata), never an error.
Motion blur: `mission.motion_blur` along the image's vertical axis (the direction of flight).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pyproj import CRS, Transformer

from mission.camera import CameraModel
from mission.errors import FieldError
from mission.footprint import frame_to_raster
from mission.geodesy import WGS84
from mission.motion_blur import blur_length_px, motion_blur
from mission.resample import reduce_image, reduced_transform

PREREDUCE_BELOW = 0.8  # pre-reduce the mosaic when its GSD is finer than 0.8 x the camera's


@dataclass(frozen=True, kw_only=True)
class CameraPose:
    """Where the camera is: WGS84 degrees, metres above the ground (home), heading in degrees clockwise
    from true north, and the ground speed that sets the motion blur."""

    lat: float
    lon: float
    alt: float
    yaw_deg: float
    speed_mps: float = 0.0


@dataclass(frozen=True)
class Mosaic:
    """An RGB orthomosaic in memory: H x W x 3 uint8, its affine transform (rasterio convention: pixel
    corner (0, 0) at the top left) and its CRS."""

    image: np.ndarray
    transform: object  # affine.Affine
    crs: CRS

    @property
    def gsd_m(self) -> float:
        return float(math.hypot(self.transform.a, self.transform.d))


def load_mosaic(path: str | Path, *, target_gsd_m: float | None = None) -> Mosaic:
    """Read an RGB GeoTIFF (3 or 4 bands of uint8; 1 band is shown as grey), reduced by area averaging to
    about `target_gsd_m` when it is finer. Raises FieldError for a missing or unusable file."""
    import rasterio

    path = Path(path)
    if not path.exists():
        raise FieldError(
            f"{path}: no orthomosaic; the camera emulator needs FIELD/orthomosaic.tif "
            "(make one with `overfomo field synth`)"
        )
    try:
        with rasterio.open(path) as src:
            if src.crs is None:
                raise FieldError(f"{path}: the orthomosaic has no CRS; it must be georeferenced")
            if src.count not in (1, 3, 4):
                raise FieldError(f"{path}: the orthomosaic has {src.count} bands; expected RGB (3)")
            if src.dtypes[0] != "uint8":
                raise FieldError(f"{path}: the orthomosaic is {src.dtypes[0]}; expected 8-bit RGB (uint8)")
            transform = src.transform
            crs = CRS.from_user_input(src.crs.to_wkt())
            data = src.read(indexes=[1, 2, 3] if src.count >= 3 else [1, 1, 1])
    except rasterio.errors.RasterioError as exc:
        raise FieldError(f"{path}: cannot read the orthomosaic: {exc}") from None
    if abs(transform.b) > 1e-12 or abs(transform.d) > 1e-12:
        raise FieldError(f"{path}: the orthomosaic is rotated; it must be north-up")
    image = np.ascontiguousarray(np.moveaxis(data, 0, -1))
    gsd = abs(transform.a)
    if target_gsd_m is not None and gsd < PREREDUCE_BELOW * target_gsd_m:
        reduced = reduce_image(image, gsd / target_gsd_m)  # the reduction training samples get too
        transform = reduced_transform(transform, image.shape[:2], reduced.shape[:2])
        image = reduced
    return Mosaic(image=image, transform=transform, crs=crs)


def frame_matrix(
    transform, crs: CRS, pose: CameraPose, camera: CameraModel, to_raster: Transformer | None = None
) -> np.ndarray:
    """The 2 x 3 affine map from frame pixel indices (x right, y down) to mosaic pixel indices."""
    to_raster = to_raster or Transformer.from_crs(WGS84, crs, always_xy=True)
    return frame_to_raster(
        transform, to_raster, camera, lat=pose.lat, lon=pose.lon, yaw_deg=pose.yaw_deg, alt=pose.alt
    )


def frame_gsd_m(camera: CameraModel, alt: float) -> float:
    """The ground sampling distance of a frame taken `alt` metres up (it scales with the height; on the
    ground, the camera's nominal one)."""
    return camera.gsd_m * alt / camera.altitude_m if alt > 0 else camera.gsd_m


def frame_blur_px(
    camera: CameraModel, speed_mps: float, alt: float, exposure_s: float | None = None
) -> float:
    """The motion-blur length of a frame: the paper's law, or speed x exposure / GSD at the frame's GSD."""
    return blur_length_px(
        speed_mps, exposure_s=exposure_s, gsd_m=frame_gsd_m(camera, alt) if exposure_s else None
    )


def render_frame(
    mosaic: np.ndarray,
    transform,
    crs: CRS,
    pose: CameraPose,
    camera: CameraModel,
    *,
    blur: bool = True,
    exposure_s: float | None = None,
    to_raster: Transformer | None = None,
) -> np.ndarray:
    """The H x W x 3 uint8 frame at `pose`: resampled from `mosaic` (H x W x 3 uint8 with its affine
    `transform` and `crs`), black outside it, blurred vertically by the speed's kernel when `blur`."""
    import cv2

    matrix = frame_matrix(transform, crs, pose, camera, to_raster)
    frame = cv2.warpAffine(
        mosaic,
        matrix,
        (camera.width_px, camera.height_px),
        flags=cv2.INTER_CUBIC | cv2.WARP_INVERSE_MAP,  # bilinear softens too much (SSIM 0.988)
        borderMode=cv2.BORDER_CONSTANT,
        borderValue=(0, 0, 0),
    )
    if blur:
        frame = motion_blur(frame, frame_blur_px(camera, pose.speed_mps, pose.alt, exposure_s))
    return frame


def halve(mosaic: Mosaic) -> Mosaic:
    """The mosaic at twice the GSD, by area averaging (corner-aligned, so the transform just scales)."""
    import cv2
    from affine import Affine

    height, width = mosaic.image.shape[0] // 2, mosaic.image.shape[1] // 2
    even = mosaic.image[: 2 * height, : 2 * width]
    image = cv2.resize(even, (max(1, width), max(1, height)), interpolation=cv2.INTER_AREA)
    return Mosaic(image=image, transform=mosaic.transform @ Affine.scale(2.0), crs=mosaic.crs)


class CameraEmulator:
    """A mosaic loaded once, with its CRS transformer: renders frames at poses. Above the camera's nominal
    altitude the frame's GSD grows; frames then sample a copy of the mosaic reduced by powers of two (made
    on first use) so that a high frame is area-averaged too, not aliased."""

    def __init__(self, mosaic: Mosaic, camera: CameraModel, *, exposure_s: float | None = None):
        self.mosaic = mosaic
        self.camera = camera
        self.exposure_s = exposure_s
        self._to_raster = Transformer.from_crs(WGS84, mosaic.crs, always_xy=True)
        self._levels = [mosaic]

    def level_for(self, alt: float) -> Mosaic:
        """The coarsest reduction of the mosaic whose GSD is still at most the frame's at `alt`."""
        frame_gsd = frame_gsd_m(self.camera, alt)
        level = 0
        while (
            self.mosaic.gsd_m * 2 ** (level + 1) <= frame_gsd * 1.0001
            and min(self._levels[level].image.shape[:2]) > 16
        ):
            if level + 1 == len(self._levels):
                self._levels.append(halve(self._levels[level]))
            level += 1
        return self._levels[level]

    @classmethod
    def from_file(
        cls, path: str | Path, camera: CameraModel, *, exposure_s: float | None = None
    ) -> CameraEmulator:
        return cls(load_mosaic(path, target_gsd_m=camera.gsd_m), camera, exposure_s=exposure_s)

    def render(self, pose: CameraPose, *, blur: bool = True) -> np.ndarray:
        mosaic = self.level_for(pose.alt)
        return render_frame(
            mosaic.image,
            mosaic.transform,
            mosaic.crs,
            pose,
            self.camera,
            blur=blur,
            exposure_s=self.exposure_s,
            to_raster=self._to_raster,
        )
