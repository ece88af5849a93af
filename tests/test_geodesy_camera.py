import math

import numpy as np
import pytest

from mission.camera import CameraModel
from mission.errors import UserError
from mission.geodesy import LocalFrame, raster_crs_for

PLACES = {
    "bonn": (50.6146, 6.9898),
    "southern_hemisphere": (-33.87, 151.21),
    "utm_zone_boundary": (45.0, 5.9999),  # a 2 km field straddles the 31/32 boundary at 6 deg E
    "high_latitude": (78.22, 15.65),
    "near_antimeridian": (-16.5, 179.99),
}


@pytest.mark.parametrize("place", PLACES)
def test_round_trip_within_1cm_over_2km(place):
    lat0, lon0 = PLACES[place]
    frame = LocalFrame(lat0, lon0)
    east, north = np.meshgrid(np.linspace(-1000, 1000, 21), np.linspace(-1000, 1000, 21))
    lat, lon = frame.to_wgs84(east, north)
    east2, north2 = frame.to_local(lat, lon)
    assert np.max(np.hypot(east2 - east, north2 - north)) < 0.01


@pytest.mark.parametrize("place", PLACES)
def test_local_distances_match_geodesic(place):
    from pyproj import Geod

    lat0, lon0 = PLACES[place]
    frame = LocalFrame(lat0, lon0)
    lat, lon = frame.to_wgs84(np.array([-1000.0, 1000.0]), np.array([-700.0, 900.0]))
    _, _, geodesic = Geod(ellps="WGS84").inv(lon[0], lat[0], lon[1], lat[1])
    assert math.hypot(2000.0, 1600.0) == pytest.approx(geodesic, abs=0.01)


def test_raster_crs_is_utm_where_utm_exists():
    assert raster_crs_for(50.6146, 6.9898).to_epsg() == 32632
    assert raster_crs_for(-33.87, 151.21).to_epsg() == 32756
    assert raster_crs_for(88.0, 10.0).to_epsg() is None  # beyond UTM: a local transverse Mercator


def test_numpy_scalars_are_accepted_as_the_origin():
    frame = LocalFrame(np.float64(50.6146), np.float32(6.9898))
    assert frame.to_local(50.6146, frame.lon0) == pytest.approx((0.0, 0.0), abs=1e-6)


def test_bad_coordinates_are_user_errors():
    with pytest.raises(UserError, match="latitude"):
        LocalFrame(95.0, 0.0)


def test_default_camera_matches_design():
    cam = CameraModel()
    assert cam.footprint_width_m == pytest.approx(8.89, abs=0.005)
    assert cam.footprint_length_m == pytest.approx(6.67, abs=0.005)
    assert cam.gsd_m == pytest.approx(0.0139, abs=0.00005)
    assert cam.lane_spacing_m == pytest.approx(2.67, abs=0.005)
    assert cam.gsd_m == pytest.approx(cam.footprint_width_m / 640)
    assert cam.lane_spacing_m == pytest.approx(0.3 * cam.footprint_width_m)
    assert cam.forward_overlap(0.0) == 1.0
    assert cam.forward_overlap(cam.gapless_speed_mps) == pytest.approx(0.0)
