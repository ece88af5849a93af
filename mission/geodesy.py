"""WGS84 <-> a local metric frame, right anywhere on Earth.

The local frame is a transverse Mercator projection centred on the frame's origin (scale 1 there), so it
has no zone boundaries, works in both hemispheres and up to high latitudes, and distorts lengths by less
than 1e-6 within 5 km of the origin. Axes: x east, y north, metres. NED helpers are for MAVLink.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pyproj import CRS, Transformer
from pyproj.aoi import AreaOfInterest
from pyproj.database import query_utm_crs_info

from mission.errors import UserError

WGS84 = CRS.from_epsg(4326)


def check_lat_lon(lat: float, lon: float) -> None:
    """Raise a UserError for coordinates that are not WGS84 degrees."""
    if not (np.isfinite(lat) and np.isfinite(lon)):
        raise UserError(f"coordinate ({lat}, {lon}) is not a number")
    if not -90.0 <= lat <= 90.0:
        raise UserError(f"latitude {lat} is out of range [-90, 90]; are lat and lon swapped?")
    if not -180.0 <= lon <= 180.0:
        raise UserError(f"longitude {lon} is out of range [-180, 180]")


@dataclass(frozen=True)
class LocalFrame:
    """A local east/north metric frame with its origin at (lat0, lon0)."""

    lat0: float
    lon0: float
    _forward: Transformer = field(init=False, repr=False, compare=False)
    _inverse: Transformer = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "lat0", float(self.lat0))
        object.__setattr__(self, "lon0", float(self.lon0))
        check_lat_lon(self.lat0, self.lon0)
        local = CRS.from_proj4(
            f"+proj=tmerc +lat_0={self.lat0!r} +lon_0={self.lon0!r} +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m"
        )
        object.__setattr__(self, "_forward", Transformer.from_crs(WGS84, local, always_xy=True))
        object.__setattr__(self, "_inverse", Transformer.from_crs(local, WGS84, always_xy=True))

    @property
    def crs(self) -> CRS:
        return self._forward.target_crs

    def to_local(self, lat, lon):
        """WGS84 degrees -> (east, north) metres. Scalars or arrays."""
        east, north = self._forward.transform(lon, lat)
        return east, north

    def to_wgs84(self, east, north):
        """(east, north) metres -> (lat, lon) degrees. Scalars or arrays."""
        lon, lat = self._inverse.transform(east, north)
        return lat, lon

    def ned_to_wgs84(self, north, east):
        return self.to_wgs84(east, north)

    def wgs84_to_ned(self, lat, lon):
        east, north = self.to_local(lat, lon)
        return north, east


def raster_crs_for(lat: float, lon: float) -> CRS:
    """The CRS to write a field's rasters in: its UTM zone (what GIS tools expect), or, beyond UTM's
    latitude range, a transverse Mercator centred on the point."""
    check_lat_lon(lat, lon)
    if -80.0 <= lat <= 84.0:
        infos = query_utm_crs_info(
            datum_name="WGS 84",
            area_of_interest=AreaOfInterest(lon, lat, lon, lat),
        )
        if infos:
            return CRS.from_epsg(int(infos[0].code))
    return LocalFrame(lat, lon).crs


def transformer(src: CRS, dst: CRS) -> Transformer:
    """An always_xy transformer (x = lon / east first), the only axis order this project uses."""
    return Transformer.from_crs(src, dst, always_xy=True)
