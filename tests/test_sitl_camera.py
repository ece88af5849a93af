"""The camera emulator: frame geometry against the orthomosaic (position, yaw, altitude), nodata outside
it, motion blur by speed, and clear errors for unusable mosaics."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from pyproj import Geod
from sitl_fixtures import ORIGIN, write_field

from mission.camera import CameraModel
from mission.errors import FieldError
from mission.footprint import ground_axes
from mission.geodesy import WGS84, transformer
from mission.motion_blur import blur_length_px, motion_blur
from sitl_bridge.camera.emulator import CameraEmulator, CameraPose, load_mosaic, render_frame

CAMERA = CameraModel()


@pytest.fixture(scope="module")
def exact_field(tmp_path_factory):
    """A mosaic whose pixels are exactly the camera's at 10 m (UTM scale included), 1000 x 800 px."""
    from pyproj import CRS

    from mission.geodesy import raster_crs_for

    crs = CRS.from_user_input(raster_crs_for(*ORIGIN))
    _, east, _ = ground_axes(ORIGIN[0], ORIGIN[1], transformer(WGS84, crs))
    scale = math.hypot(*east)  # grid metres per true metre (0.9996 on the central meridian)
    rng = np.random.default_rng(3)
    import cv2

    small = rng.integers(0, 256, (102, 127, 3), dtype=np.uint8)
    image = cv2.resize(small, (1000, 800), interpolation=cv2.INTER_CUBIC)
    folder = write_field(tmp_path_factory.mktemp("exact"), image=image, gsd_m=CAMERA.gsd_m * scale)
    return load_mosaic(folder / "orthomosaic.tif", target_gsd_m=CAMERA.gsd_m), image


def test_nadir_frame_at_the_mosaic_centre_is_the_central_crop(exact_field):
    mosaic, image = exact_field
    frame = render_frame(
        mosaic.image,
        mosaic.transform,
        mosaic.crs,
        CameraPose(lat=ORIGIN[0], lon=ORIGIN[1], alt=10.0, yaw_deg=0.0),
        CAMERA,
        blur=False,
    )
    assert frame.shape == (480, 640, 3) and frame.dtype == np.uint8
    crop = image[400 - 240 : 400 + 240, 500 - 320 : 500 + 320]
    diff = np.abs(frame.astype(int) - crop.astype(int))
    assert diff.max() <= 1 and diff.mean() < 0.05


def test_heading_east_rotates_the_frame_so_that_up_is_the_heading(exact_field):
    mosaic, image = exact_field
    frame = render_frame(
        mosaic.image,
        mosaic.transform,
        mosaic.crs,
        CameraPose(lat=ORIGIN[0], lon=ORIGIN[1], alt=10.0, yaw_deg=90.0),
        CAMERA,
        blur=False,
    )
    region = image[400 - 320 : 400 + 320, 500 - 240 : 500 + 240]  # 640 rows north-south, 480 columns
    diff = np.abs(frame.astype(int) - np.rot90(region).astype(int))
    assert diff.max() <= 1 and diff.mean() < 0.05


def _keys_weights(t: float, a: float = -0.75) -> np.ndarray:
    """Weights of the 4 taps at offsets -1, 0, 1, 2 for a sample t in [0, 1) past tap 0."""

    def kernel(d):
        d = abs(d)
        if d <= 1:
            return (a + 2) * d**3 - (a + 3) * d**2 + 1
        return a * d**3 - 5 * a * d**2 + 8 * a * d - 4 * a if d < 2 else 0.0

    return np.array([kernel(t + 1), kernel(t), kernel(1 - t), kernel(2 - t)])


def test_any_pose_matches_an_independent_per_pixel_projection(exact_field):
    mosaic, image = exact_field
    pose = CameraPose(lat=ORIGIN[0] + 1.5e-5, lon=ORIGIN[1] - 2.0e-5, alt=8.0, yaw_deg=33.0)
    frame = render_frame(mosaic.image, mosaic.transform, mosaic.crs, pose, CAMERA, blur=False)
    gsd = 2 * pose.alt * math.tan(math.radians(CAMERA.hfov_deg) / 2) / CAMERA.width_px
    geod, to_utm, inverse = Geod(ellps="WGS84"), transformer(WGS84, mosaic.crs), ~mosaic.transform
    rng = np.random.default_rng(0)
    errors = []
    for x, y in zip(rng.integers(0, 640, 60), rng.integers(0, 480, 60), strict=True):
        forward, right = (240 - (y + 0.5)) * gsd, (x + 0.5 - 320) * gsd
        azimuth = pose.yaw_deg + math.degrees(math.atan2(right, forward))
        lon, lat, _ = geod.fwd(pose.lon, pose.lat, azimuth, math.hypot(forward, right))
        col, row = inverse @ to_utm.transform(lon, lat)
        c0, r0 = int(math.floor(col - 0.5)), int(math.floor(row - 0.5))
        fc, fr = col - 0.5 - c0, row - 0.5 - r0
        # The emulator resamples bicubically (OpenCV's Keys kernel, a = -0.75): the same kernel here.
        patch = image[r0 - 1 : r0 + 3, c0 - 1 : c0 + 3].astype(float)
        weights = np.outer(_keys_weights(fr), _keys_weights(fc))
        expected = np.einsum("ij,ijc->c", weights, patch)
        errors.append(np.abs(frame[y, x] - np.clip(expected, 0, 255)).max())
    assert max(errors) <= 2.0, errors


def test_outside_the_mosaic_is_black_not_an_error(exact_field):
    mosaic, _ = exact_field
    _, east, _ = ground_axes(ORIGIN[0], ORIGIN[1], transformer(WGS84, mosaic.crs))
    half_width_m = 500 * CAMERA.gsd_m  # the mosaic's east edge, in true metres from its centre
    lon_edge = Geod(ellps="WGS84").fwd(ORIGIN[1], ORIGIN[0], 90.0, half_width_m)[0]
    frame = render_frame(
        mosaic.image,
        mosaic.transform,
        mosaic.crs,
        CameraPose(lat=ORIGIN[0], lon=lon_edge, alt=10.0, yaw_deg=0.0),
        CAMERA,
        blur=False,
    )
    assert not frame[:, 322:].any()  # east of the edge: nodata
    assert (frame[:, :318].sum(axis=2) > 0).mean() > 0.99
    far = render_frame(
        mosaic.image,
        mosaic.transform,
        mosaic.crs,
        CameraPose(lat=ORIGIN[0] + 0.01, lon=ORIGIN[1], alt=10.0, yaw_deg=0.0),
        CAMERA,
    )
    assert not far.any()


def test_blur_follows_the_speed_law_and_grows_with_speed(exact_field):
    mosaic, _ = exact_field
    emulator = CameraEmulator(mosaic, CAMERA)
    pose = CameraPose(lat=ORIGIN[0], lon=ORIGIN[1], alt=10.0, yaw_deg=0.0)
    sharp = emulator.render(pose, blur=False)
    vertical, horizontal = [], []
    for speed in (2.0, 3.0, 4.0, 6.0):
        frame = emulator.render(replace(pose, speed_mps=speed))
        assert np.array_equal(frame, motion_blur(sharp, blur_length_px(speed)))
        vertical.append(np.abs(np.diff(frame.astype(float), axis=0)).mean())
        horizontal.append(np.abs(np.diff(frame.astype(float), axis=1)).mean())
    assert vertical[0] == pytest.approx(np.abs(np.diff(sharp.astype(float), axis=0)).mean())  # L(2) = 1
    assert all(a > b for a, b in zip(vertical, vertical[1:], strict=False))  # sharper before, blurrier after
    assert horizontal[-1] > 0.8 * horizontal[0]  # across the motion the detail stays


def test_a_fine_mosaic_is_reduced_to_about_the_camera_gsd(tmp_path):
    folder = write_field(tmp_path / "fine", size_m=(6.0, 5.0), gsd_m=0.005)
    mosaic = load_mosaic(folder / "orthomosaic.tif", target_gsd_m=CAMERA.gsd_m)
    assert mosaic.gsd_m == pytest.approx(CAMERA.gsd_m, rel=0.02)
    assert mosaic.image.shape[1] == round(1200 * 0.005 / CAMERA.gsd_m)


def test_unusable_mosaics_are_clear_field_errors(tmp_path):
    import rasterio
    from affine import Affine

    with pytest.raises(FieldError, match="no orthomosaic"):
        load_mosaic(tmp_path / "missing.tif")
    garbage = tmp_path / "garbage.tif"
    garbage.write_bytes(b"not a tiff at all")
    with pytest.raises(FieldError, match="cannot read"):
        load_mosaic(garbage)
    floats = tmp_path / "floats.tif"
    with rasterio.open(
        floats,
        "w",
        driver="GTiff",
        width=4,
        height=4,
        count=3,
        dtype="float32",
        crs="EPSG:32632",
        transform=Affine(0.01, 0, 500000, 0, -0.01, 5600000),
    ) as dst:
        dst.write(np.zeros((3, 4, 4), np.float32))
    with pytest.raises(FieldError, match="uint8"):
        load_mosaic(floats)


def test_a_frame_from_twice_the_altitude_is_area_averaged_not_aliased(exact_field):
    mosaic, image = exact_field
    emulator = CameraEmulator(mosaic, CAMERA)
    frame = emulator.render(CameraPose(lat=ORIGIN[0], lon=ORIGIN[1], alt=20.0, yaw_deg=0.0), blur=False)
    assert emulator.level_for(20.0).gsd_m == pytest.approx(2 * mosaic.gsd_m)
    blocks = image.reshape(400, 2, 500, 2, 3).astype(float).mean(axis=(1, 3))  # 2 x 2 pixel means
    inside = frame[40 + 2 : 440 - 2, 70 + 2 : 570 - 2].astype(
        float
    )  # the mosaic covers this part of the frame
    assert np.abs(inside - blocks[2:-2, 2:-2]).max() <= 1.0
    assert not frame[:, :68].any() and not frame[:, 572:].any()  # beyond the mosaic's west and east edges
