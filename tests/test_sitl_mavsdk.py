"""The real MAVSDK client (PyPI `mavsdk`, its asyncio API) flies the bridge exactly as it flies PX4."""

from __future__ import annotations

import asyncio
import math

import pytest
from sitl_fixtures import ORIGIN, free_port, write_field

from sitl_bridge.bridge import Bridge, BridgeConfig
from sitl_bridge.clock import ClockMode


async def bounded(awaitable, seconds: float = 15.0):
    return await asyncio.wait_for(awaitable, seconds)


async def first(stream, condition, seconds: float = 15.0):
    async def scan():
        async for value in stream:
            if condition(value):
                return value
        return None

    return await asyncio.wait_for(scan(), seconds)


async def fly_with_mavsdk(bridge: Bridge, port: int) -> dict:
    from mavsdk.asyncio import ComponentType, Configuration, Mavsdk
    from mavsdk.asyncio.plugins.action import ActionAsync
    from mavsdk.asyncio.plugins.mission import MissionAsync
    from mavsdk.asyncio.plugins.telemetry import TelemetryAsync
    from mavsdk.plugins.mission import MissionItem, MissionPlan
    from mavsdk.plugins.telemetry import FlightMode

    seen: dict = {"progress": [], "modes": set(), "speeds": []}
    async with Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION)) as mavsdk:
        await bounded(mavsdk.add_any_connection(f"udpin://127.0.0.1:{port}"))
        system = await mavsdk.first_autopilot(timeout_s=10.0)
        assert system is not None, "MAVSDK found no autopilot"
        action, mission, telemetry = ActionAsync(system), MissionAsync(system), TelemetryAsync(system)
        await first(telemetry.subscribe_health(), lambda h: h.is_global_position_ok and h.is_home_position_ok)

        frame = bridge.vehicle.frame

        def item(north: float, east: float, speed: float = math.nan) -> MissionItem:
            lat, lon = frame.ned_to_wgs84(north, east)
            return MissionItem(
                latitude_deg=lat,
                longitude_deg=lon,
                relative_altitude_m=10.0,
                speed_m_s=speed,
                is_fly_through=True,
                acceptance_radius_m=2.0,
            )

        plan = MissionPlan([item(0, 0, 3.0), item(-40, 0), item(-40, 2.67), item(0, 2.67)])
        await bounded(mission.upload_mission(plan))
        downloaded = await bounded(mission.download_mission())
        assert len(downloaded.mission_items) == 4
        await bounded(action.arm())
        await bounded(action.takeoff())
        await first(telemetry.subscribe_in_air(), bool)
        await bounded(mission.start_mission())

        async def watch_progress():
            async for progress in mission.subscribe_mission_progress():
                seen["progress"].append((progress.current, progress.total))
                if progress.current == progress.total:
                    return

        watcher = asyncio.create_task(watch_progress())
        await first(mission.subscribe_mission_progress(), lambda p: p.current >= 1)
        mode = await bounded(telemetry.flight_mode())
        seen["modes"].add(mode)
        await first(
            telemetry.subscribe_velocity_ned(), lambda v: math.hypot(v.north_m_s, v.east_m_s) > 2.9
        )  # the mission's 3 m/s
        await bounded(action.set_current_speed(5.0))
        fast = await first(
            telemetry.subscribe_velocity_ned(), lambda v: math.hypot(v.north_m_s, v.east_m_s) > 4.8
        )
        seen["speeds"].append(math.hypot(fast.north_m_s, fast.east_m_s))
        position = await bounded(telemetry.position())
        seen["position"] = (position.latitude_deg, position.longitude_deg, position.relative_altitude_m)
        await bounded(watcher, 30)
        seen["finished"] = await bounded(mission.is_mission_finished())
        seen["end_mode"] = await bounded(
            telemetry.flight_mode()
        )  # PX4 loiters in MISSION after the last item
        await bounded(action.return_to_launch())
        await first(telemetry.subscribe_in_air(), lambda in_air: not in_air, 30)
        seen["FlightMode"] = FlightMode
    return seen


@pytest.mark.slow
def test_mavsdk_uploads_arms_takes_off_flies_the_mission_changes_speed_and_sees_it_finish(tmp_path):
    field_dir = write_field(tmp_path / "field", size_m=(10.0, 10.0))
    port = free_port()
    bridge = Bridge(
        BridgeConfig(
            field_dir=field_dir,
            home=ORIGIN,
            mavlink_url=f"udpout://127.0.0.1:{port}",
            camera_url="tcp://127.0.0.1:0",
            clock=ClockMode.SPEEDUP,
            speedup=10.0,
            # the trajectory flown exactly, so that the speeds MAVSDK reports reach the commanded ones on
            # these short legs (with the airframe's drag, SIH_KDV 0.95, they creep up along a leg, as on PX4)
            params={"SIH_KDV": 0.0},
        )
    ).start()
    try:
        seen = asyncio.run(asyncio.wait_for(fly_with_mavsdk(bridge, port), 90))
    finally:
        bridge.stop()
    flight_mode = seen["FlightMode"]
    assert flight_mode.MISSION in seen["modes"] and seen["end_mode"] == flight_mode.MISSION
    currents = [c for c, _ in seen["progress"]]
    assert currents == sorted(currents) and currents[-1] == 4 and all(t == 4 for _, t in seen["progress"])
    assert seen["finished"] is True
    assert 4.8 < seen["speeds"][0] <= 5.0 + 1e-6
    lat, lon, rel_alt = seen["position"]
    assert abs(lat - ORIGIN[0]) < 5e-4 and abs(lon - ORIGIN[1]) < 5e-4
    assert rel_alt == pytest.approx(10.0, abs=1.0)
    assert bridge.vehicle.commander.flights, "the vehicle never landed"
