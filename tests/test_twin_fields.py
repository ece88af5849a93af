"""Field twins (a real outline filled with a synthetic field, `overfomo field synth --outline`), the ground
truth under a frame (mission.ground_truth) and the evaluation-only oracle law."""

from __future__ import annotations

import json

import numpy as np
import pytest
import rasterio
import shapely
from cli_fixtures import run_cli

from mission.errors import FieldError, UserError
from mission.field import load_field_dir, load_outline
from mission.fields import weedmap_outline
from mission.geodesy import WGS84, raster_crs_for, transformer
from mission.synth import (
    CROP,
    OUTSIDE_LABEL,
    WEEDMAP_TWIN_SEEDS,
    LongAxis,
    synthesize,
    write_field_twin,
    write_weedmap_twin,
)

GSD = 0.02  # coarse enough to be quick, fine enough to see rows 0.45-0.5 m apart


@pytest.fixture(scope="module")
def twin(tmp_path_factory):
    """The twin of WeedMap RedEdge field 004 (about 36 x 37 m of bounding box, rows diagonal)."""
    return write_weedmap_twin(tmp_path_factory.mktemp("twin") / "weedmap-004", "004", gsd_m=GSD)


def _outline_utm(field_name: str):
    outline = load_outline(weedmap_outline(field_name)).outline
    crs = raster_crs_for(outline.centroid.y, outline.centroid.x)
    to_utm = transformer(WGS84, crs)
    return shapely.transform(outline, lambda xy: np.column_stack(to_utm.transform(xy[:, 0], xy[:, 1]))), crs


def _long_side_bearing(polygon) -> float:
    corners = np.asarray(polygon.minimum_rotated_rectangle.exterior.coords)[:4]
    sides = np.diff(np.vstack([corners, corners[:1]]), axis=0)
    east, north = sides[int(np.argmax(np.hypot(sides[:, 0], sides[:, 1])))]
    return float(np.degrees(np.arctan2(east, north)) % 180.0)


def test_twin_lies_where_the_outline_is_and_labels_only_the_field(twin):
    utm, crs = _outline_utm("004")
    with rasterio.open(twin / "labels.tif") as labels, rasterio.open(twin / "orthomosaic.tif") as ortho:
        assert labels.crs == crs and ortho.crs == crs and labels.transform == ortho.transform
        t = labels.transform
        assert t.b == 0 and t.d == 0 and t.a == pytest.approx(GSD) and t.e == pytest.approx(-GSD)
        assert labels.nodata == OUTSIDE_LABEL
        grid = labels.read(1)
        bounds = labels.bounds
    # the raster is the outline's bounding box, to within a pixel
    minx, miny, maxx, maxy = utm.bounds
    for got, want in ((bounds.left, minx), (bounds.bottom, miny), (bounds.right, maxx), (bounds.top, maxy)):
        assert abs(got - want) <= GSD
    inside = grid != OUTSIDE_LABEL
    assert set(np.unique(grid[inside])) <= {0, 1, 2}
    # the field's pixels are the outline's area
    assert inside.sum() * GSD**2 == pytest.approx(utm.area, rel=0.01)
    meta = json.loads((twin / "field.json").read_text())
    counts = np.bincount(grid[inside], minlength=3)
    for k, cls in (("background", 0), ("crop", 1), ("weed", 2)):
        assert meta["class_fractions"][k] == pytest.approx(counts[cls] / inside.sum(), abs=1e-9)
    assert meta["seed"] == WEEDMAP_TWIN_SEEDS["004"] and meta["name"] == "weedmap-004"
    reference = meta["weedmap_reference"]
    assert (
        reference["class_fractions"]["crop"] > 0 and "Sa et al. 2018" in reference["class_fractions_source"]
    )
    # field.geojson is the outline itself: the planner plans the real field, the scorer counts only it
    folder = load_field_dir(twin)
    assert folder.field.area_m2 == pytest.approx(load_outline(weedmap_outline("004")).area_m2, rel=1e-6)
    assert folder.labels == twin / "labels.tif" and folder.metadata["twin_of"]["name"] == "004"


def test_twin_rows_and_zones_run_along_the_outlines_long_axis(twin):
    utm, _ = _outline_utm("004")
    expected = _long_side_bearing(utm)
    meta = json.loads((twin / "field.json").read_text())
    assert abs(meta["long_axis_bearing_deg"] - expected) < 0.5
    assert abs(meta["row_bearing_deg"] - meta["long_axis_bearing_deg"]) <= 4.0  # the generator's small angle
    assert expected % 90 > 20  # this outline is diagonal: a raster-aligned layout would fail here
    with rasterio.open(twin / "labels.tif") as src:
        crop = src.read(1) == CROP
    y, x = np.nonzero(crop)

    def peakiness(bearing: float) -> float:  # rows at this bearing make the across-row histogram peaky
        theta = np.radians(bearing)
        across = x * np.cos(theta) + y * np.sin(theta)  # constant along a line at compass bearing theta
        return float(np.var(np.bincount(np.rint(across - across.min()).astype(np.int64))))

    angles = np.arange(meta["row_bearing_deg"] - 10, meta["row_bearing_deg"] + 10.01, 0.5)
    best = angles[np.argmax([peakiness(a) for a in angles])]
    assert abs(best - meta["row_bearing_deg"]) <= 0.75
    assert {z["kind"] for z in meta["zones"]} == {"bare", "sparse", "lush"}


def test_plants_grow_only_inside_the_mask():
    h, w = 400, 300
    inside = np.zeros((h, w), bool)
    inside[:, :150] = True  # the west half of a 6 x 8 m raster at 2 cm
    axis = LongAxis.of_raster(w, h, GSD)
    _, labels, _ = synthesize(3, w, h, GSD, axis=axis, inside=inside)
    _, everywhere, _ = synthesize(3, w, h, GSD)
    assert (labels[:, :150] != 0).mean() > 0.02
    assert (labels[:, 170:] != 0).sum() == 0  # beyond a plant's reach (0.4 m) of the edge: bare soil
    assert (everywhere[:, 170:] != 0).mean() > 0.02


def test_same_seed_same_twin(twin, tmp_path):
    again = write_field_twin(
        tmp_path / "again",
        weedmap_outline("004"),
        seed=WEEDMAP_TWIN_SEEDS["004"],
        gsd_m=GSD,
        name="weedmap-004",
    )
    for name in ("orthomosaic.tif", "labels.tif"):
        assert (twin / name).read_bytes() == (again / name).read_bytes(), name


def test_every_weedmap_outline_gives_an_axis_along_its_long_side():
    from mission.synth import long_axis_of

    for name in WEEDMAP_TWIN_SEEDS:
        utm, _ = _outline_utm(name)
        minx, _, _, maxy = utm.bounds
        px = shapely.transform(
            utm, lambda xy, x0=minx, y0=maxy: np.column_stack([(xy[:, 0] - x0), (y0 - xy[:, 1])])
        )
        axis = long_axis_of(px, 1.0)
        assert (
            abs(axis.bearing_deg - _long_side_bearing(utm)) < 0.01
            or abs(abs(axis.bearing_deg - _long_side_bearing(utm)) - 180) < 0.01
        )
        assert axis.length_m >= axis.breadth_m
        # every corner of the rectangle lies in [0, length] x [0, breadth] from the origin
        corners = np.asarray(px.minimum_rotated_rectangle.exterior.coords)
        along, across = axis.along_across_px(corners[:, 0], corners[:, 1])
        assert along.min() > -1e-6 and along.max() < axis.length_m + 0.01
        assert across.min() > -1e-6 and across.max() < axis.breadth_m + 0.01


def test_cli_synth_outline_writes_a_twin(tmp_path):
    out = tmp_path / "twin"
    result = run_cli(
        "field",
        "synth",
        "--seed",
        "61",
        "--out",
        str(out),
        "--outline",
        str(weedmap_outline("001")),
        "--gsd",
        "0.05",
        "--no-progress",
    )
    assert result.returncode == 0, result.stderr
    assert "twin of" in result.stdout and "EPSG:32632" in result.stdout
    info = run_cli("field", "info", str(out))
    assert info.returncode == 0, info.stderr
    assert "of the field" in info.stdout and "outside it" in info.stdout


BOW_TIE = {
    "type": "Polygon",
    "coordinates": [
        [[6.9890, 50.6140], [6.9900, 50.6146], [6.9900, 50.6140], [6.9890, 50.6146], [6.9890, 50.6140]]
    ],
}
POINTS = {"type": "MultiPoint", "coordinates": [[6.9890, 50.6140], [6.9900, 50.6146]]}
TINY = {
    "type": "Polygon",
    "coordinates": [
        [
            [6.98900, 50.61400],
            [6.98905, 50.61400],
            [6.98905, 50.61403],
            [6.98900, 50.61403],
            [6.98900, 50.61400],
        ]
    ],
}  # 3.5 x 3.3 m


@pytest.mark.parametrize(
    "case, message",
    [
        ("points", "no polygon"),
        ("bow-tie", "crosses itself"),
        ("tiny", "smaller than one camera footprint"),
        ("with-size", "without --size"),
        ("missing", "no such file"),
    ],
)
def test_cli_bad_outline_is_one_line_exit_2_and_writes_nothing(tmp_path, case, message):
    outline = tmp_path / "outline.geojson"
    geometry = {"points": POINTS, "bow-tie": BOW_TIE, "tiny": TINY, "with-size": TINY}.get(case)
    if geometry is not None:
        outline.write_text(json.dumps(geometry))
    args = ["field", "synth", "--seed", "1", "--out", str(tmp_path / "out"), "--outline", str(outline)]
    if case == "with-size":
        args += ["--size", "30x30"]
    before = sorted(p.name for p in tmp_path.rglob("*"))
    result = run_cli(*args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert message in result.stderr
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_library_refuses_a_twin_too_small_for_a_footprint(tmp_path):
    outline = tmp_path / "tiny.geojson"
    outline.write_text(json.dumps(TINY))
    with pytest.raises(FieldError, match="camera footprint"):
        write_field_twin(tmp_path / "out", outline, seed=1)
    with pytest.raises(UserError, match="seed"):
        write_field_twin(tmp_path / "out", weedmap_outline("004"), seed=-1)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tiny.geojson"]


# --- the ground truth under a frame, and the oracle law ----------------------------------------------------


def test_true_cover_is_the_vegetation_share_of_the_emulated_frame(twin):
    """The oracle's footprint is the camera emulator's: render the vegetation mask as the bridge renders a
    frame and compare."""
    import cv2
    from pyproj import CRS

    from mission.camera import CameraModel
    from mission.ground_truth import LabelCover
    from sitl_bridge.camera.emulator import CameraPose, frame_matrix

    cover = LabelCover.from_field_dir(twin)
    with rasterio.open(twin / "labels.tif") as src:
        vegetation = np.isin(src.read(1), (1, 2)).astype(np.uint8)
        transform, crs = src.transform, CRS.from_user_input(src.crs.to_wkt())
    meta = json.loads((twin / "field.json").read_text())
    lat, lon = meta["origin"]["lat"], meta["origin"]["lon"]
    values = []
    for dlat, dlon, yaw, alt in ((0, 0, 0, 10), (5e-5, 2e-5, 37, 10), (-1e-4, 0, 200, 12), (0, 3e-4, 90, 10)):
        pose = CameraPose(lat=lat + dlat, lon=lon + dlon, alt=alt, yaw_deg=yaw)
        frame = cv2.warpAffine(
            vegetation,
            frame_matrix(transform, crs, pose, CameraModel()),
            (640, 480),
            flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
            borderValue=0,
        )
        got = cover.cover(pose.lat, pose.lon, yaw, alt)
        assert got == pytest.approx(float(frame.mean()), abs=0.01)
        values.append(got)
    assert max(values) > 0.05  # the poses see some vegetation: the comparison means something
    assert cover.cover(float("nan"), lon, 0.0, 10.0) is None
    assert cover.cover(lat + 0.01, lon, 0.0, 10.0) == 0.0  # a kilometre away: nothing under the frame


def test_the_oracle_needs_a_field_with_labels(tmp_path, twin):
    from companion.flight.preflight import load_oracle_truth

    with pytest.raises(UserError, match="evaluation flights in the simulator only"):
        load_oracle_truth("oracle", None)
    with pytest.raises(UserError, match="only for --law oracle"):
        load_oracle_truth("overfomo", twin)
    bare = tmp_path / "no-labels"
    bare.mkdir()
    for name in ("field.geojson", "orthomosaic.tif", "field.json"):
        (bare / name).write_bytes((twin / name).read_bytes())
    with pytest.raises(FieldError, match="no labels.tif"):
        load_oracle_truth("oracle", bare)
    assert load_oracle_truth("oracle", twin).vegetation.any()


@pytest.mark.parametrize(
    "args, message",
    [
        (["--law", "fastest"], "invalid choice"),
        (["--law", "oracle"], "simulator only"),
        (["--law", "oracle", "--oracle-field", "NOLABELS"], "no labels.tif"),
        (["--law", "constant", "--oracle-field", "TWIN"], "only for --law oracle"),
    ],
)
def test_fly_refuses_the_oracle_without_the_simulators_field(tmp_path, twin, args, message):
    bare = tmp_path / "no-labels"
    bare.mkdir()
    (bare / "field.geojson").write_bytes((twin / "field.geojson").read_bytes())
    args = [str(bare) if a == "NOLABELS" else str(twin) if a == "TWIN" else a for a in args]
    before = sorted(p.name for p in tmp_path.rglob("*"))
    result = run_cli(
        "fly",
        "--field",
        str(twin),
        "--connect",
        "udpin://0.0.0.0:14999",
        *args,
        "--log",
        str(tmp_path / "log"),
    )
    assert result.returncode == 2, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert message in result.stderr and "Traceback" not in result.stderr
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_oracle_law_is_the_vegetation_term_on_true_cr(tmp_path):
    from companion.law.config import LawConfig
    from companion.law.file import load_law, save_law_config
    from companion.law.g_law import KeyPoints, g1
    from companion.law.speed_law import OracleLaw

    law = OracleLaw(nominal=4.0, q=1.0)
    assert law.G(0.0, 0.34) == 1.0 and law.G(0.40, 0.99) == -1.0  # cl does not matter
    assert law.G(0.1, 0.5) == pytest.approx(g1(0.1)) == pytest.approx(law.G(0.1, 0.95))
    assert law.step(0.0, 0.5) == 5.0 and law.step(0.0, 0.5) == 5.0  # eq. 10, clipped at nominal + q
    assert law.step(0.40, 0.9) == 4.0 and law.step(0.40, 0.9) == 3.0
    assert law.as_dict()["law"]["kind"] == "oracle"
    # the model's calibrated file never feeds the oracle; a law file given on purpose gives its cr points
    custom = tmp_path / "custom.toml"
    save_law_config(custom, LawConfig(nominal=3.0, q=1.0, key_points=KeyPoints(cr_points=(0.0, 0.05, 0.2))))
    loaded = load_law(None, kind="oracle", nominal=3.0, q=1.0, calibrated=custom)
    assert isinstance(loaded.law, OracleLaw) and loaded.law.key_points == KeyPoints.paper()
    assert "evaluation only" in loaded.source
    chosen = load_law(custom, kind="oracle").law
    assert chosen.key_points.cr_points == (0.0, 0.05, 0.2) and chosen.G(0.2, 0.5) == -1.0
