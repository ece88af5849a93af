"""Mission items for a survey, and the QGC .plan / .waypoints files: written, read back, the same mission."""

import json
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import Point, box

from mission.camera import CameraModel
from mission.errors import MissionError
from mission.field import Field
from mission.formats import read_mission, write_mission
from mission.geodesy import LocalFrame
from mission.items import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_NAV_RETURN_TO_LAUNCH,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
    Mission,
    build_mission,
)
from mission.planning import plan_coverage


@pytest.fixture(scope="module")
def field():
    frame = LocalFrame(-33.87, 151.21)
    poly = box(0, 0, 40, 30).difference(Point(20, 15).buffer(4))

    def to_lonlat(xy):
        lat, lon = frame.to_wgs84(xy[:, 0], xy[:, 1])
        return np.column_stack([lon, lat])

    return Field(name="holed", outline=shapely.normalize(shapely.transform(poly, to_lonlat)))


@pytest.fixture(scope="module")
def mission(field):
    plan = plan_coverage(field)
    return build_mission(plan, field, nominal_speed=4.0, camera=CameraModel(altitude_m=12.0))


def test_survey_items_in_order(mission, field):
    items = mission.items
    assert [it.seq for it in items] == list(range(len(items)))
    assert items[0].command == MAV_CMD_NAV_TAKEOFF and items[0].z == 12.0 and items[0].current == 1
    assert items[1].command == MAV_CMD_DO_CHANGE_SPEED and items[1].params[:3] == (1.0, 4.0, -1.0)
    assert items[-1].command == MAV_CMD_NAV_RETURN_TO_LAUNCH
    waypoints = items[2:-1]
    assert waypoints and all(it.command == MAV_CMD_NAV_WAYPOINT for it in waypoints)
    assert all(it.frame == MAV_FRAME_GLOBAL_RELATIVE_ALT_INT and it.z == 12.0 for it in waypoints)
    assert all(math.isnan(it.param4) for it in waypoints)  # yaw follows the track
    # exactly one speed change, degrees that survive MISSION_ITEM_INT's 1e-7 deg
    assert sum(it.command == MAV_CMD_DO_CHANGE_SPEED for it in items) == 1
    assert all(round(it.x * 1e7) / 1e7 == it.x for it in waypoints)
    assert mission.nominal_speed() == 4.0
    assert mission.home[:2] == (items[0].x, items[0].y)
    lat, lon, _ = mission.waypoints()[0]
    assert field.outline.buffer(1e-6).contains(Point(lon, lat))


def test_plan_round_trip_is_exact(mission, tmp_path):
    path = write_mission(mission, tmp_path / "m.plan")
    data = json.loads(path.read_text())
    assert data["fileType"] == "Plan"
    assert data["mission"]["items"][0]["type"] == "SimpleItem"
    assert data["mission"]["plannedHomePosition"] == list(mission.home)
    assert [p["inclusion"] for p in data["geoFence"]["polygons"]] == [True, False]
    back = read_mission(path)
    assert back.same_as(mission)
    assert back.items == mission.items
    assert back.cruise_speed_mps == 4.0


def test_waypoints_round_trip_is_exact(mission, tmp_path):
    path = write_mission(mission, tmp_path / "m.waypoints")
    lines = path.read_text().splitlines()
    assert lines[0] == "QGC WPL 110"
    assert lines[1].split("\t")[:4] == ["0", "1", "0", "16"]  # home
    assert len(lines) == len(mission.items) + 2
    back = read_mission(path)
    assert back.items == mission.items
    assert back.home == mission.home
    assert back.waypoints() == mission.waypoints()


def test_waypoints_without_the_home_row_start_with_the_take_off_and_read_back(mission, tmp_path):
    # for PX4 through MAVProxy: `wp load` uploads row 0 as item 0, and PX4 wants its take-off first
    path = write_mission(mission, tmp_path / "m.waypoints", home_row=False)
    lines = path.read_text().splitlines()
    assert lines[1].split("\t")[:4] == ["0", "1", "6", "22"]  # the take-off, current, relative altitude
    assert len(lines) == len(mission.items) + 1
    back = read_mission(path)
    assert back.items == mission.items
    assert back.home[:2] == mission.home[:2]  # the take-off's position; its altitude is relative
    with pytest.raises(MissionError, match="must start with the take-off"):
        write_mission(
            Mission(items=mission.items[1:], home=mission.home), tmp_path / "n.waypoints", home_row=False
        )


def test_a_changed_item_is_not_the_same(mission, tmp_path):
    path = write_mission(mission, tmp_path / "m.plan")
    data = json.loads(path.read_text())
    data["mission"]["items"][3]["params"][4] += 1e-7
    path.write_text(json.dumps(data))
    assert not read_mission(path).same_as(mission)


@pytest.mark.parametrize(
    "name, content, message",
    [
        ("m.plan", "", "empty"),
        ("m.plan", "{nope", "not valid JSON"),
        (
            "m.plan",
            '{"fileType": "Plan", "mission": {"items": [{"type": "ComplexItem", "complexItemType": "survey"}],'
            ' "plannedHomePosition": [0, 0, 0]}}',
            "only SimpleItems",
        ),
        ("m.plan", '{"fileType": "Other"}', "not a QGroundControl plan"),
        ("m.waypoints", "hello\n", "not a QGC WPL file"),
        ("m.waypoints", "QGC WPL 110\n0\t1\t0\t16\n", "expected 12"),
        (
            "m.waypoints",
            "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n5\t0\t6\t16\t0\t0\t0\t0\t1\t2\t3\t1\n",
            "out of order",
        ),
        ("m.txt", "x", "unknown mission file type"),
    ],
)
def test_bad_mission_files(tmp_path, name, content, message):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(MissionError, match=message):
        read_mission(path)


def test_write_is_atomic_and_refuses_bad_targets(mission, tmp_path):
    target = tmp_path / "m.plan"
    target.write_text("old")
    with pytest.raises(MissionError, match="does not exist"):
        write_mission(mission, tmp_path / "missing" / "m.plan")
    with pytest.raises(MissionError, match="unknown mission file type"):
        write_mission(mission, tmp_path / "m.kml")
    assert target.read_text() == "old"
    write_mission(mission, target)
    assert read_mission(target).same_as(mission)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.plan"]  # no temporary file left behind


def test_bad_nominal_speed(field):
    plan = plan_coverage(field)
    with pytest.raises(MissionError, match="nominal speed"):
        build_mission(plan, field, nominal_speed=0.0)


def test_a_written_plan_loads_back_as_the_field_outline(mission, field, tmp_path):
    from mission.field import load_outline

    path = write_mission(mission, tmp_path / "survey.plan")
    loaded = load_outline(path)
    assert loaded.outline.equals_exact(field.outline, 1e-9)
    assert len(loaded.outline.interiors) == 1
