"""The ground truth under a camera frame: what share of the frame's ground is crop or weed, read from a
field folder's labels. It is the paper's coverage ratio cr with the truth in place of the model's classes,
for the evaluation's `oracle` law; no real flight has it.

The footprint is the camera emulator's, from mission.footprint: centred below the vehicle, image 'up' along
its heading, the long side across the track, the GSD scaling with the height. The labels are sampled at
every `step_px`-th frame pixel centre (nearest label pixel). Ground off the raster, or outside a twin's
outline (label 255), counts as background: the camera sees soil or nothing there, and cr's denominator is
the whole frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mission.camera import CameraModel
from mission.errors import FieldError
from mission.footprint import frame_to_raster
from mission.geodesy import WGS84, transformer

VEGETATION = (1, 2)  # crop, weed


@dataclass(frozen=True)
class FieldLabels:
    """A field folder's label raster as stored (0 background, 1 crop, 2 weed; 255 outside a twin's outline)
    with its georeference."""

    labels: np.ndarray
    transform: object  # affine.Affine, rasterio convention
    crs: str  # WKT
    source: str


def read_field_labels(folder: str | Path) -> FieldLabels:
    """The labels of a field folder (labels.tif, or labels.png on the orthomosaic's grid). FieldError when
    the folder has none."""
    import rasterio

    from mission.field import load_field_dir
    from mission.labels import read_labels

    loaded = load_field_dir(folder)
    if loaded.labels is None:
        raise FieldError(
            f"{loaded.path} has no labels.tif or labels.png: the ground truth under the frames is read "
            "from the field's labels"
        )
    georeferenced = loaded.labels if loaded.labels.suffix.lower() in (".tif", ".tiff") else loaded.orthomosaic
    if georeferenced is None:
        raise FieldError(f"{loaded.labels} needs orthomosaic.tif beside it for its georeference")
    try:
        with rasterio.open(georeferenced) as src:
            if src.crs is None:
                raise FieldError(f"{georeferenced} has no coordinate reference system")
            transform, crs, shape = src.transform, src.crs.to_wkt(), (src.height, src.width)
            labels = src.read(1) if georeferenced == loaded.labels else read_labels(loaded.labels, shape)
    except rasterio.errors.RasterioError as exc:
        raise FieldError(f"{georeferenced}: cannot read it: {exc}") from None
    return FieldLabels(labels=labels, transform=transform, crs=crs, source=str(loaded.labels))


class LabelCover:
    """A field's labels in memory (as a vegetation mask), ready to give the true cr under frames."""

    def __init__(
        self,
        vegetation: np.ndarray,
        transform,
        crs,
        *,
        camera: CameraModel | None = None,
        step_px: int = 2,
        source: str = "labels",
    ):
        from pyproj import CRS

        self.vegetation = np.asarray(vegetation, bool)
        self.transform = transform
        self.camera = camera or CameraModel()
        self.source = source
        self._to_raster = transformer(WGS84, CRS.from_user_input(crs))
        cam = self.camera
        # the samples as frame pixel indices (x right, y down): every step_px-th block's centre
        xs = np.arange(step_px / 2.0, cam.width_px, step_px) - 0.5
        ys = np.arange(step_px / 2.0, cam.height_px, step_px) - 0.5
        self._grid_x, self._grid_y = (g.ravel() for g in np.meshgrid(xs, ys))

    @classmethod
    def from_field_dir(cls, folder: str | Path, *, camera: CameraModel | None = None) -> LabelCover:
        """The labels of a field folder (`read_field_labels`). FieldError when the folder has none."""
        field_labels = read_field_labels(folder)
        return cls(
            np.isin(field_labels.labels, VEGETATION),
            field_labels.transform,
            field_labels.crs,
            camera=camera,
            source=field_labels.source,
        )

    def cover(self, lat: float, lon: float, yaw_deg: float, alt_m: float | None = None) -> float | None:
        """The true cr of a frame taken at this pose (None for a pose with no position)."""
        if not all(v is not None and math.isfinite(v) for v in (lat, lon, yaw_deg)):
            return None
        cam = self.camera
        alt = alt_m if alt_m is not None and math.isfinite(alt_m) and alt_m > 0 else cam.altitude_m
        matrix = frame_to_raster(
            self.transform, self._to_raster, cam, lat=lat, lon=lon, yaw_deg=yaw_deg, alt=alt
        )
        # raster pixel-centre indices of the samples; rounding them (floor of + 0.5) picks the nearest pixel
        col = np.floor(matrix[0, 0] * self._grid_x + matrix[0, 1] * self._grid_y + matrix[0, 2] + 0.5).astype(
            np.int64
        )
        row = np.floor(matrix[1, 0] * self._grid_x + matrix[1, 1] * self._grid_y + matrix[1, 2] + 0.5).astype(
            np.int64
        )
        h, w = self.vegetation.shape
        on = (row >= 0) & (row < h) & (col >= 0) & (col < w)
        hits = self.vegetation[row[on], col[on]]
        return float(np.count_nonzero(hits)) / float(self._grid_x.size)
