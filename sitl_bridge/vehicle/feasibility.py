"""PX4's mission feasibility check (src/modules/navigator/MissionFeasibility/FeasibilityChecker.cpp), the
parts a multicopter survey meets: a take-off first, MIS_TKO_LAND_REQ and the geofence. PX4 runs it after the upload was
ACKed ACCEPTED; a rejected mission stays stored, and AUTO.MISSION then only hovers ("No valid mission
available, loitering"). Pure.
"""

from __future__ import annotations

from mission.geodesy import LocalFrame
from mission.items import GLOBAL_FRAMES, TAKEOFF_COMMANDS, takeoff_after_a_position
from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.geofence import Geofence
from sitl_bridge.vehicle.mission_item import MissionItem

LAND_COMMANDS = (mavlink.MAV_CMD_NAV_LAND, mavlink.MAV_CMD_NAV_VTOL_LAND)
# Items whose position the vehicle flies to (PX4 checks every item with a position against the fence).
FLOWN_COMMANDS = (
    mavlink.MAV_CMD_NAV_WAYPOINT,
    mavlink.MAV_CMD_NAV_LOITER_UNLIM,
    mavlink.MAV_CMD_NAV_LOITER_TIME,
    mavlink.MAV_CMD_NAV_LAND,
    mavlink.MAV_CMD_NAV_TAKEOFF,
    mavlink.MAV_CMD_NAV_LOITER_TO_ALT,
)


def takeoff_land_rejection(items: list[MissionItem], requirement: int, *, landed: bool) -> str | None:
    """checkTakeoffLandAvailable: 1 a takeoff, 2 a landing, 3 both, 4 both or neither, 5 a landing when
    in the air (as 4 when landed)."""
    has_takeoff = any(item.command in TAKEOFF_COMMANDS for item in items)
    has_land = any(item.command in LAND_COMMANDS for item in items)
    if requirement == 5:
        requirement = 4 if landed else 2
    if requirement == 1 and not has_takeoff:
        return "Mission rejected: Takeoff waypoint required."
    if requirement == 2 and not has_land:
        return "Mission rejected: Landing waypoint/pattern required."
    if requirement == 3 and not (has_takeoff and has_land):
        return "Mission rejected: Takeoff or Landing item missing."
    if requirement == 4 and has_takeoff != has_land:
        return (
            "Mission rejected: Landing waypoint/pattern required."
            if has_takeoff
            else "Mission rejected: Takeoff waypoint required."
        )
    return None


def geofence_rejection(items: list[MissionItem], fence: Geofence, frame: LocalFrame) -> str | None:
    """checkGeofence: every positional item inside the fence (PX4 counts the items from 1)."""
    for index, item in enumerate(items):
        if (
            item.command not in FLOWN_COMMANDS
            or item.frame not in GLOBAL_FRAMES
            or (item.x == 0 and item.y == 0)
        ):
            continue
        north, east = frame.wgs84_to_ned(item.lat, item.lon)
        if not fence.contains(float(north), float(east)):
            return f"Geofence violation for waypoint {index + 1}"
    return None


def mission_rejection(
    items: list[MissionItem],
    *,
    takeoff_land_req: int,
    landed: bool,
    fence: Geofence | None,
    frame: LocalFrame,
) -> str | None:
    """The STATUSTEXT PX4 sends when it rejects the mission, or None if the mission is feasible."""
    if takeoff_after_a_position(item.command for item in items) is not None:
        return "Mission rejected: takeoff not first waypoint item"
    rejection = takeoff_land_rejection(items, takeoff_land_req, landed=landed)
    if rejection is None and fence is not None:
        rejection = geofence_rejection(items, fence, frame)
    return rejection
