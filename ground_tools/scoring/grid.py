"""The scoring grid and the field's rasters on it.

The scoring grid is the mosaic's own grid (its CRS, origin and GSD), grown by whole pixels until it also
holds the field, so that field pixels no frame saw still count (as predicted background). The field's
labels (mode: the class covering most of a pixel, the camera's rule in mission.resample) and orthomosaic
(area average, as the camera reduces it) are resampled onto it with rasterio's reproject. A mosaic that does
not lie over the field is refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.stitching.geotiff import Mosaic
from ground_tools.stitching.mosaic import MosaicGrid
from mission.errors import FieldError, UserError

MIN_OVERLAP_FRACTION = 0.05  # of the mosaic's covered pixels that must lie over the field


@dataclass(kw_only=True)
class FieldRasters:
    """What scoring needs from a field folder; either raster may be missing."""

    folder: Path
    name: str
    outline_wgs84: object | None  # shapely geometry, lon/lat
    ortho_path: Path | None
    labels_path: Path | None  # a label GeoTIFF
    labels_png: Path | None = None  # WeedMap-style colour labels on the orthomosaic's grid


def load_field_rasters(folder: str | Path) -> FieldRasters:
    """A field folder's outline, orthomosaic and labels (the field folder contract, mission.field)."""
    from mission.field import load_field_dir

    loaded = load_field_dir(folder)
    labels = loaded.labels
    fr = FieldRasters(
        folder=loaded.path,
        name=loaded.field.name,
        outline_wgs84=loaded.field.outline,
        ortho_path=loaded.orthomosaic,
        labels_path=labels if labels is not None and labels.suffix.lower() in (".tif", ".tiff") else None,
        labels_png=labels if labels is not None and labels.suffix.lower() == ".png" else None,
    )
    if fr.ortho_path is None and fr.labels_path is None:
        raise FieldError(
            f"field {fr.folder} has neither orthomosaic.tif nor labels.tif; nothing to score against"
        )
    if fr.labels_png is not None and fr.ortho_path is None:
        raise FieldError(f"field {fr.folder}: labels.png needs orthomosaic.tif for its georeference")
    return fr


@dataclass(kw_only=True)
class ScoringGrid:
    grid: MosaicGrid
    mosaic_offset: tuple[int, int]  # (row, col) of the mosaic's upper-left pixel in this grid


def _rio_crs(crs):
    from rasterio.crs import CRS as RioCRS

    return RioCRS.from_wkt(crs.to_wkt())


def field_bounds_in(field_rasters: FieldRasters, crs) -> tuple[float, float, float, float]:
    """The field's raster (or outline) bounds in `crs`: (west, south, east, north)."""
    import rasterio
    from rasterio.warp import transform_bounds

    path = field_rasters.labels_path or field_rasters.ortho_path
    with rasterio.open(path) as src:
        if src.crs is None:
            raise FieldError(f"{path} has no coordinate reference system")
        return transform_bounds(src.crs, _rio_crs(crs), *src.bounds)


def scoring_grid(mosaic_grid: MosaicGrid, field_bounds: tuple[float, float, float, float]) -> ScoringGrid:
    """The mosaic grid grown by whole pixels to hold the field's bounds too."""
    g = mosaic_grid.gsd_m
    west, south, east, north = mosaic_grid.bounds
    fw, fs, fe, fn = field_bounds
    left = max(0, math.ceil((west - fw) / g - 1e-6))
    top = max(0, math.ceil((fn - north) / g - 1e-6))
    right = max(0, math.ceil((fe - east) / g - 1e-6))
    bottom = max(0, math.ceil((south - fs) / g - 1e-6))
    grid = MosaicGrid(
        crs=mosaic_grid.crs,
        west=west - left * g,
        north=north + top * g,
        gsd_m=g,
        width=mosaic_grid.width + left + right,
        height=mosaic_grid.height + top + bottom,
    )
    return ScoringGrid(grid=grid, mosaic_offset=(top, left))


def resample_onto(
    path: Path, grid: MosaicGrid, *, bands: list[int], categorical: bool
) -> tuple[np.ndarray, np.ndarray]:
    """A raster resampled onto `grid` and where it has data. Labels take the class that covers most of each
    grid pixel (mode: the camera's resolution rule, mission.resample), images its area average."""
    import rasterio
    from rasterio.warp import Resampling, reproject

    with rasterio.open(path) as src:
        data = src.read(bands)
        dst = np.zeros((len(bands), grid.height, grid.width), dtype=data.dtype)
        known = np.zeros((grid.height, grid.width), dtype=np.uint8)
        kwargs = {
            "src_transform": src.transform,
            "src_crs": src.crs,
            "dst_transform": grid.transform,
            "dst_crs": _rio_crs(grid.crs),
        }
        # images: area average, as the camera emulator reduces an orthomosaic (mission.resample), so that the
        # SSIM reference is what a sharp frame at the mosaic's GSD shows
        reproject(data, dst, resampling=Resampling.mode if categorical else Resampling.average, **kwargs)
        src_valid = (src.dataset_mask() > 0).astype(np.uint8)
        reproject(src_valid, known, resampling=Resampling.nearest, **kwargs)
    return np.moveaxis(dst, 0, -1), known > 0


def labels_from_png(field_rasters: FieldRasters, grid: MosaicGrid) -> tuple[np.ndarray, np.ndarray]:
    import rasterio
    from rasterio.io import MemoryFile

    from mission.labels import read_labels

    with rasterio.open(field_rasters.ortho_path) as src:
        classes = read_labels(field_rasters.labels_png, shape=(src.height, src.width))
        profile = {
            "driver": "GTiff",
            "width": src.width,
            "height": src.height,
            "count": 1,
            "dtype": "uint8",
            "crs": src.crs,
            "transform": src.transform,
            "nodata": 255,
        }
    with MemoryFile() as mem:
        with mem.open(**profile) as ds:
            ds.write(classes[None])
        with mem.open() as ds:
            return resample_labels_dataset(ds, grid)


def resample_labels_dataset(src, grid: MosaicGrid) -> tuple[np.ndarray, np.ndarray]:
    from rasterio.warp import Resampling, reproject

    dst = np.full((grid.height, grid.width), 255, np.uint8)
    reproject(
        src.read(1),
        dst,
        src_transform=src.transform,
        src_crs=src.crs,
        dst_transform=grid.transform,
        dst_crs=_rio_crs(grid.crs),
        resampling=Resampling.mode,
        src_nodata=255,
        dst_nodata=255,
    )
    return dst, dst != 255


def rasterize_outline(outline_wgs84, grid: MosaicGrid) -> np.ndarray:
    import shapely
    from rasterio.features import rasterize

    from mission.geodesy import WGS84, transformer

    to_grid = transformer(WGS84, grid.crs)
    geom = shapely.transform(outline_wgs84, lambda xy: np.column_stack(to_grid.transform(xy[:, 0], xy[:, 1])))
    return rasterize(
        [(geom, 1)], out_shape=(grid.height, grid.width), transform=grid.transform, fill=0, dtype="uint8"
    ).astype(bool)


def check_overlap(mosaic: Mosaic, field_bounds, field_rasters: FieldRasters) -> None:
    """A UserError unless enough of the mosaic's covered pixels lie within the field's bounds."""
    g = mosaic.grid
    if not mosaic.covered.any():
        raise UserError("the mosaic covers no pixel; nothing to score")
    fw, fs, fe, fn = field_bounds
    # Which covered pixels' centres lie within the field's bounds.
    xs = g.west + (np.arange(g.width) + 0.5) * g.gsd_m
    ys = g.north - (np.arange(g.height) + 0.5) * g.gsd_m
    in_x = (xs >= fw) & (xs <= fe)
    in_y = (ys >= fs) & (ys <= fn)
    over = int(np.count_nonzero(mosaic.covered[np.ix_(in_y, in_x)]))
    total = int(np.count_nonzero(mosaic.covered))
    if over < MIN_OVERLAP_FRACTION * total:
        mw, ms, me, mn = g.bounds
        gap = math.hypot(max(0.0, fw - me, mw - fe), max(0.0, fs - mn, ms - fn))
        where = f"{gap:.0f} m away from it" if gap > 0 else f"only {over / total:.1%} of it over it"
        raise UserError(
            f"the mosaic does not lie over field {field_rasters.folder} ({where}); "
            "is it a mosaic of another field?"
        )
