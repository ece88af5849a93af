"""Mission transfer: our mission items as MAVSDK's raw ones (`mission.items.item_from_wire` reads them back),
and an upload that the vehicle proves by giving the same mission back. The conversion and the comparison are
pure; `upload_and_verify` drives a link's upload / download commands.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
from collections.abc import Callable
from typing import Protocol

from pymavlink.dialects.v20 import common as mavlink

from companion.link.connection_url import LinkError
from companion.link.mavsdk_native import CommandFailed
from mission.items import ABSOLUTE_ALT_FRAMES, MissionItem, item_to_wire


def to_mavsdk_item(item: MissionItem, mission_type: int = mavlink.MAV_MISSION_TYPE_MISSION):
    """A mission item (x = lat deg, y = lon deg) as MAVSDK's raw MissionItem (x, y scaled to int32 for
    global frames)."""
    from mavsdk.plugins.mission_raw import MissionItem as RawMissionItem

    return RawMissionItem(**item_to_wire(item), mission_type=mission_type)


def is_wpl_home_row(items: list) -> bool:
    """Is item 0 a QGC WPL file's home row, uploaded as a mission item (MAVProxy's `wp load`, and other
    ground stations that follow ArduPilot's convention, send row 0 too)? Its signature: a NAV_WAYPOINT in
    MAV_FRAME_GLOBAL (absolute altitude, where every other position of such a file is relative) before the
    rest of the mission. PX4 would fly to it, at that absolute altitude (often 0 m): it is not a survey
    waypoint, and the mission starts after it. PX4 hands the mission back with the _INT frames
    (MAV_FRAME_GLOBAL_INT for the home row: PX4 SITL, 2026-12-22), which mean the same."""
    if len(items) < 2:
        return False
    first = items[0]
    return (
        int(first.seq) == 0
        and int(first.command) == mavlink.MAV_CMD_NAV_WAYPOINT
        and int(first.frame) in ABSOLUTE_ALT_FRAMES
        and any(int(item.frame) not in ABSOLUTE_ALT_FRAMES for item in items[1:])
    )


async def download_vehicle_mission(
    link: MissionLink, *, attempts: int = 4, on_event: Callable[[str, str], None] | None = None
) -> list:
    """The mission the vehicle holds (raw items), downloaded; a LinkError when it holds none."""
    on_event = on_event or (lambda kind, message: None)
    for attempt in range(1, attempts + 1):
        try:
            raw_items = list(await link.download_mission())
            break
        except CommandFailed as exc:
            if exc.result == "NO_MISSION_AVAILABLE":
                raw_items = []
                break
            if attempt == attempts:
                raise LinkError(f"could not download the vehicle's mission: {exc}") from None
            on_event("download_retry", f"mission download failed ({exc}); trying again")
    if not raw_items:
        raise LinkError(
            "--mission-from-vehicle: the vehicle holds no mission; upload one from the ground "
            "station first (or fly --mission FILE / --field DIR)"
        )
    return raw_items


def _same_param(a: float, b: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-3 * max(1.0, abs(a))


# ArduPilot stores a frame in its float spelling, whatever was sent: the _INT one means the same
FLOAT_SPELLING = {
    mavlink.MAV_FRAME_GLOBAL_INT: mavlink.MAV_FRAME_GLOBAL,
    mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT: mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT,
    mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT: mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT,
}


def _same_frame(a, b, *, ardupilot: bool) -> bool:
    if not ardupilot:
        return int(a.frame) == int(b.frame)
    if int(a.x) == 0 and int(a.y) == 0:  # a command without a place (RTL, DO_CHANGE_SPEED): MAV_FRAME_MISSION
        return True
    return FLOAT_SPELLING.get(int(a.frame), int(a.frame)) == FLOAT_SPELLING.get(int(b.frame), int(b.frame))


def mission_differences(sent: list, got: list, *, ardupilot: bool = False) -> list[str]:
    """What differs between the uploaded and the downloaded raw items (empty: they match). On ArduPilot,
    what it stores its own way means the same: item 0 (it writes its home there), a frame in its float
    spelling or none for a command without a place, and NaN ("unchanged") as 0."""
    if len(sent) != len(got):
        return [f"{len(sent)} items uploaded, {len(got)} downloaded"]
    problems = []
    for a, b in zip(sent, got, strict=True):
        if ardupilot and int(a.seq) == 0:
            continue
        if not _same_frame(a, b, ardupilot=ardupilot):
            problems.append(f"item {a.seq}: frame {a.frame} != {b.frame}")
        for name in ("command", "x", "y"):
            if int(getattr(a, name)) != int(getattr(b, name)):
                problems.append(f"item {a.seq}: {name} {getattr(a, name)} != {getattr(b, name)}")
        for name in ("param1", "param2", "param3", "param4", "z"):
            value, stored = float(getattr(a, name)), float(getattr(b, name))
            if ardupilot and math.isnan(value) and stored == 0.0:
                continue
            if not _same_param(value, stored):
                problems.append(f"item {a.seq}: {name} {getattr(a, name)} != {getattr(b, name)}")
    return problems


class MissionLink(Protocol):
    """The link's mission commands (companion.link.vehicle_link.VehicleLink)."""

    async def upload_mission(self, raw_items: list) -> None: ...

    async def download_mission(self) -> list: ...

    async def cancel_mission_upload(self) -> None: ...


async def upload_and_verify(
    link: MissionLink,
    raw_items: list,
    *,
    attempts: int = 4,
    on_event: Callable[[str, str], None] | None = None,
    ardupilot: bool = False,
) -> None:
    """Upload, download, compare: the vehicle flies exactly the mission we planned or we do not fly.
    A lossy link may fail a transfer: try again, a few times. The link's CommandFailed comes through
    when the last attempt fails; a LinkError when the vehicle keeps giving back another mission."""
    on_event = on_event or (lambda kind, message: None)
    for attempt in range(1, attempts + 1):
        try:
            await link.upload_mission(raw_items)
            problems = mission_differences(raw_items, await link.download_mission(), ardupilot=ardupilot)
        except CommandFailed as exc:
            if attempt == attempts:
                raise
            on_event("upload_retry", f"mission transfer failed ({exc}); trying again")
            with contextlib.suppress(CommandFailed, TimeoutError):
                await asyncio.wait_for(link.cancel_mission_upload(), 2.0)
            continue
        if not problems:
            return
        if attempt == attempts:
            raise LinkError(
                "the mission read back from the vehicle differs from the one sent: " + "; ".join(problems[:3])
            )
        on_event("upload_retry", f"mission read back differs ({problems[0]}); uploading again")
