"""The link's pure parts: geotag interpolation, the vehicle clock (companion.link.geotag), mission item conversion
and comparison (companion.link.mission_transfer); and the link against no vehicle at all (a clear error of its
own kind, not a hang)."""

import asyncio
import math
import socket
from types import SimpleNamespace

import pytest

from companion.link.connection_url import LinkError, check_connection_url
from companion.link.geotag import PositionHistory, PositionSample, VehicleClock, parse_global_position_int
from companion.link.mission_transfer import mission_differences, to_mavsdk_item
from companion.link.vehicle_link import LinkConfig, VehicleLink
from mission.errors import UnreachableError, UserError
from mission.geodesy import LocalFrame

FRAME = LocalFrame(50.6146, 6.9898)


def sample(t, north, east, vn=0.0, ve=0.0, yaw=0.0):
    lat, lon = FRAME.ned_to_wgs84(north, east)
    return PositionSample(t=t, lat=lat, lon=lon, alt=10.0, vn=vn, ve=ve, yaw=yaw)


def metres_between(lat, lon, north, east):
    n, e = FRAME.wgs84_to_ned(lat, lon)
    return math.hypot(n - north, e - east)


def test_interpolation_between_samples_is_exact_on_straight_legs():
    history = PositionHistory()
    for i in range(11):  # 4 m/s east, 10 Hz
        history.add(sample(i * 0.1, 0.0, 0.4 * i, ve=4.0, yaw=90.0))
    tag = history.at(0.537)
    assert tag.source == "interpolated"
    assert metres_between(tag.lat, tag.lon, 0.0, 4.0 * 0.537) < 0.005
    assert tag.speed == pytest.approx(4.0) and tag.yaw == pytest.approx(90.0)


def test_extrapolation_past_the_last_sample_uses_the_velocity():
    history = PositionHistory()
    history.add(sample(1.0, 0.0, 0.0, vn=3.0))
    history.add(sample(1.1, 0.3, 0.0, vn=3.0))
    tag = history.at(1.25)
    assert tag.source == "extrapolated" and tag.gap_s == pytest.approx(0.15)
    assert metres_between(tag.lat, tag.lon, 0.75, 0.0) < 0.005
    assert history.at(5.0).source == "stale"
    assert PositionHistory().at(1.0).source == "none"


def test_yaw_interpolates_across_north():
    history = PositionHistory()
    history.add(sample(0.0, 0, 0, yaw=350.0))
    history.add(sample(1.0, 0, 0, yaw=10.0))
    yaw = history.at(0.5).yaw
    assert min(yaw, 360.0 - yaw) < 1e-6
    assert history.at(0.25).yaw == pytest.approx(355.0)


def test_a_clock_that_goes_back_means_a_reboot_and_restarts_the_history():
    history = PositionHistory()
    history.add(sample(100.0, 0, 0))
    history.add(sample(100.1, 0, 0))
    history.add(sample(100.1, 5, 5))  # duplicate time: ignored
    assert len(history) == 2
    history.add(sample(2.0, 0, 0))
    assert len(history) == 1 and history.latest.t == 2.0


def test_vehicle_clock_takes_the_least_delayed_offset():
    clock = VehicleClock()
    for vehicle_t, delay in ((10.0, 0.05), (10.1, 0.01), (10.2, 0.2)):
        clock.observe(vehicle_t, 1000.0 + vehicle_t + delay)
    assert clock.to_vehicle(1010.5) == pytest.approx(10.49)
    clock.observe(1.0, 2000.0)  # reboot: the offset jumps
    assert clock.to_vehicle(2000.0) == pytest.approx(1.0)


def test_global_position_int_fields():
    s = parse_global_position_int(
        {
            "time_boot_ms": 1500,
            "lat": 506146000,
            "lon": 69898000,
            "relative_alt": 10250,
            "vx": 300,
            "vy": -400,
            "hdg": 65535,
        },
        7.0,
    )
    assert (s.t, s.lat, s.alt, s.vn, s.ve) == (1.5, 50.6146, 10.25, 3.0, -4.0)
    assert s.yaw == pytest.approx(math.degrees(math.atan2(-4, 3)) % 360)


def item(**kw):
    base = dict(
        seq=0,
        frame=6,
        command=16,
        current=0,
        autocontinue=1,
        param1=0.0,
        param2=0.0,
        param3=0.0,
        param4=float("nan"),
        x=50.6146123,
        y=6.9898456,
        z=10.0,
    )
    return SimpleNamespace(**{**base, **kw})


def test_mission_items_convert_and_compare():
    waypoint = to_mavsdk_item(item())
    assert (waypoint.x, waypoint.y) == (506146123, 69898456)
    speed = to_mavsdk_item(item(seq=1, frame=2, command=178, param1=1.0, param2=3.0, param3=-1.0, x=0, y=0))
    assert (speed.x, speed.y) == (0, 0)
    assert mission_differences([waypoint, speed], [waypoint, speed]) == []
    moved = to_mavsdk_item(item(x=50.6147))
    assert "x" in mission_differences([waypoint], [moved])[0]
    assert "1 downloaded" in mission_differences([waypoint, speed], [waypoint])[0]
    assert "param4" in mission_differences([waypoint], [to_mavsdk_item(item(param4=0.0))])[0]


def test_no_autopilot_is_a_clear_error_within_the_timeout():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]

    async def run():
        link = VehicleLink(LinkConfig(url=f"udpin://127.0.0.1:{port}", connect_timeout_s=1.0))
        await link.connect()

    with pytest.raises(UnreachableError, match="no autopilot heard") as raised:
        asyncio.run(asyncio.wait_for(run(), 15))
    assert not isinstance(raised.value, UserError)  # not the user's input: its own kind and exit code


def test_a_malformed_connection_url_is_a_clear_error():
    async def run():
        await VehicleLink(LinkConfig(url="bogus://x", connect_timeout_s=1.0)).connect()

    with pytest.raises(LinkError, match="cannot open MAVLink connection"):
        asyncio.run(asyncio.wait_for(run(), 15))


@pytest.mark.parametrize(
    "url",
    [
        "udpin://0.0.0.0:14540",
        "udpout://127.0.0.1:14550",
        "tcpout://10.0.0.2:5760",
        "serial:///dev/ttyACM0:921600",
        "UDPIN://0.0.0.0:14540",
        "raw://",
    ],
)
def test_connection_urls_mavsdk_takes_pass(url):
    check_connection_url(url)


@pytest.mark.parametrize("url", ["bogus", "udpin:/0.0.0.0:14540", "http://x:1", "udpin://", ""])
def test_connection_urls_mavsdk_refuses_are_one_clear_error(url):
    with pytest.raises(LinkError, match="unknown form .*udpin://0.0.0.0:14540"):
        check_connection_url(url)


@pytest.mark.parametrize(
    "url", ["udpin://0.0.0.0:x", "udpin://0.0.0.0", "tcpout://10.0.0.2:70000", "udpout://h:0"]
)
def test_a_network_url_without_a_port_is_refused_before_anything_opens(url):
    with pytest.raises(LinkError, match="is not a port"):
        check_connection_url(url)
