"""The mosaic as a GeoTIFF: RGB with an internal mask (uncovered = nodata), on a north-up grid (GDAL's
corner convention)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pyproj import CRS

from ground_tools.stitching.mosaic import MosaicGrid
from mission.errors import UserError
from mission.files import atomic_path


def _rasterio_crs(crs: CRS):
    from rasterio.crs import CRS as RioCRS

    return RioCRS.from_wkt(crs.to_wkt())


def write_mosaic(
    path: str | Path, rgb: np.ndarray, covered: np.ndarray, grid: MosaicGrid, *, tags: dict | None = None
) -> Path:
    """Write an RGB GeoTIFF with an internal mask (uncovered = nodata), atomically."""
    import rasterio

    path = Path(path)
    profile = {
        "driver": "GTiff",
        "width": grid.width,
        "height": grid.height,
        "count": 3,
        "dtype": "uint8",
        "crs": _rasterio_crs(grid.crs),
        "transform": grid.transform,
        "photometric": "RGB",
        "compress": "deflate",
        "tiled": True,
        "blockxsize": 256,
        "blockysize": 256,
    }
    with atomic_path(path) as staged, rasterio.Env(GDAL_TIFF_INTERNAL_MASK=True):
        with rasterio.open(staged, "w", **profile) as dst:
            dst.write(np.moveaxis(rgb, -1, 0))
            dst.write_mask(np.where(covered, 255, 0).astype(np.uint8))
            if tags:
                dst.update_tags(**{k: str(v) for k, v in tags.items()})
    return path


@dataclass(kw_only=True)
class Mosaic:
    rgb: np.ndarray
    covered: np.ndarray
    grid: MosaicGrid
    tags: dict


def read_mosaic(path: str | Path) -> Mosaic:
    """Read a mosaic GeoTIFF: RGB, the covered mask (from its mask or nodata), and its grid."""
    import rasterio
    from rasterio.errors import RasterioIOError

    path = Path(path)
    try:
        with rasterio.open(path) as src:
            if src.count < 3:
                raise UserError(f"{path} has {src.count} band(s); a mosaic is an RGB GeoTIFF")
            if src.crs is None:
                raise UserError(
                    f"{path} has no coordinate reference system; it is not a georeferenced mosaic"
                )
            t = src.transform
            if abs(t.b) > 1e-12 or abs(t.d) > 1e-12 or abs(abs(t.a) - abs(t.e)) > 1e-9 * abs(t.a):
                raise UserError(f"{path} is not a north-up raster with square pixels")
            rgb = np.moveaxis(src.read([1, 2, 3]), 0, -1)
            covered = src.dataset_mask() > 0
            grid = MosaicGrid(
                crs=CRS.from_wkt(src.crs.to_wkt()),
                west=t.c,
                north=t.f,
                gsd_m=t.a,
                width=src.width,
                height=src.height,
            )
            tags = src.tags()
    except RasterioIOError as exc:
        raise UserError(f"cannot read mosaic {path}: {exc}") from None
    return Mosaic(rgb=rgb, covered=covered, grid=grid, tags=tags)
