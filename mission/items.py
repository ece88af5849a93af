"""Mission items: what an autopilot flies. A survey is take-off to the survey altitude, one DO_CHANGE_SPEED
to the nominal speed, the coverage path's turning points as waypoints (altitude relative to home), and return
to launch.

Items follow MAVLink MISSION_ITEM_INT, except that x / y are float degrees (rounded to the 1e-7 deg that
MISSION_ITEM_INT carries, so an upload is lossless); seq starts at 0 with the first real item (PX4's
convention: home is not an item; the .waypoints format writes it as its line 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

# The MAVLink enums a survey mission is made of (MAV_FRAME_GLOBAL: re-exported for mission.formats).
from pymavlink.dialects.v20.common import (
    MAV_CMD_DO_CHANGE_SPEED,
    MAV_CMD_NAV_DELAY,
    MAV_CMD_NAV_LAST,
    MAV_CMD_NAV_RETURN_TO_LAUNCH,
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_VTOL_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_INT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
    MAV_FRAME_GLOBAL_TERRAIN_ALT,
    MAV_FRAME_GLOBAL_TERRAIN_ALT_INT,
    MAV_FRAME_MISSION,
    SPEED_TYPE_GROUNDSPEED,
    enums,
)
from pymavlink.dialects.v20.common import MAV_FRAME_GLOBAL as MAV_FRAME_GLOBAL
from shapely.geometry import Polygon

from mission.camera import CameraModel
from mission.errors import MissionError

DEGREE_DIGITS = 7  # MISSION_ITEM_INT: degrees * 1e7

# Frames whose x / y are WGS84 degrees (scaled by 1e7 in MISSION_ITEM_INT).
GLOBAL_FRAMES = frozenset(
    {
        MAV_FRAME_GLOBAL,
        MAV_FRAME_GLOBAL_RELATIVE_ALT,
        MAV_FRAME_GLOBAL_INT,
        MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
        MAV_FRAME_GLOBAL_TERRAIN_ALT,
        MAV_FRAME_GLOBAL_TERRAIN_ALT_INT,
    }
)
# Of those, the frames whose altitude is above mean sea level (the float and the _INT spelling).
ABSOLUTE_ALT_FRAMES = frozenset({MAV_FRAME_GLOBAL, MAV_FRAME_GLOBAL_INT})
TAKEOFF_COMMANDS = frozenset({MAV_CMD_NAV_TAKEOFF, MAV_CMD_NAV_VTOL_TAKEOFF})


def takeoff_after_a_position(commands) -> int | None:
    """The index of a take-off that follows an item with a position, or None. PX4 rejects such a mission
    ("Mission rejected: takeoff not first waypoint item", navigator's FeasibilityChecker::checkTakeoff): PX4
    SITL did, for a QGC WPL file whose home row MAVProxy's `wp load` uploaded as item 0. Of the commands,
    the NAV ones move the vehicle (a NAV_DELAY does not); the DO ones, the camera's and the speed's do not."""
    found_position = False
    for index, command in enumerate(commands):
        if int(command) in TAKEOFF_COMMANDS and found_position:
            return index
        found_position = found_position or (
            int(command) < MAV_CMD_NAV_LAST and int(command) != MAV_CMD_NAV_DELAY
        )
    return None


_INT_FIELDS = ("seq", "frame", "command", "current", "autocontinue", "x", "y")
_FLOAT_FIELDS = ("param1", "param2", "param3", "param4", "z")


def _same_float(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or a == b


@dataclass(frozen=True, kw_only=True, eq=False)
class MissionItem:
    seq: int
    frame: int
    command: int
    current: int = 0
    autocontinue: int = 1
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = 0.0
    x: float = 0.0  # latitude, degrees
    y: float = 0.0  # longitude, degrees
    z: float = 0.0  # altitude, metres (relative to home in the relative frames)

    @property
    def params(self) -> tuple[float, float, float, float]:
        return (self.param1, self.param2, self.param3, self.param4)

    def __eq__(self, other: object) -> bool:  # NaN (yaw "unchanged") equals NaN here
        if not isinstance(other, MissionItem):
            return NotImplemented
        ints = ("seq", "frame", "command", "current", "autocontinue")
        floats = ("param1", "param2", "param3", "param4", "x", "y", "z")
        return all(getattr(self, k) == getattr(other, k) for k in ints) and all(
            _same_float(getattr(self, k), getattr(other, k)) for k in floats
        )

    __hash__ = None  # type: ignore[assignment]

    @property
    def name(self) -> str:
        """The command's MAVLink name without the MAV_CMD_ prefix, e.g. NAV_WAYPOINT."""
        entry = enums["MAV_CMD"].get(self.command)
        return entry.name.removeprefix("MAV_CMD_") if entry is not None else f"MAV_CMD_{self.command}"


def wire_fields(wire) -> dict[str, int | float]:
    """The MISSION_ITEM_INT item fields of `wire` (a pymavlink message, MAVSDK's raw item, anything that has
    them), as ints and floats: x / y as they are on the wire."""
    return {name: int(getattr(wire, name)) for name in _INT_FIELDS} | {
        name: float(getattr(wire, name)) for name in _FLOAT_FIELDS
    }


def item_to_wire(item: MissionItem) -> dict[str, int | float]:
    """A mission item (x / y in float degrees) as MISSION_ITEM_INT's item fields: x / y are degrees * 1e7 in
    the global frames and unscaled in the others, rounded to ints."""
    scale = 1e7 if int(item.frame) in GLOBAL_FRAMES else 1.0
    return wire_fields(item) | {"x": round(float(item.x) * scale), "y": round(float(item.y) * scale)}


def item_from_wire(wire) -> MissionItem:
    """MISSION_ITEM_INT's item fields (see `wire_fields`) as a mission item, x / y in float degrees."""
    fields = wire_fields(wire)
    scale = 1e-7 if fields["frame"] in GLOBAL_FRAMES else 1.0
    return MissionItem(**(fields | {"x": fields["x"] * scale, "y": fields["y"] * scale}))


@dataclass(frozen=True, kw_only=True)
class Mission:
    items: list[MissionItem]
    home: tuple[float, float, float]  # lat, lon degrees; altitude AMSL metres (0 when unknown)
    geofence: Polygon | None = None  # inclusion polygon, WGS84 (x = lon, y = lat); holes are exclusions
    cruise_speed_mps: float | None = None
    metadata: dict = field(default_factory=dict, compare=False)

    def waypoints(self) -> list[tuple[float, float, float]]:
        """(lat, lon, alt) of the NAV_WAYPOINT items, in order."""
        return [(it.x, it.y, it.z) for it in self.items if it.command == MAV_CMD_NAV_WAYPOINT]

    def nominal_speed(self) -> float | None:
        """The speed of the first DO_CHANGE_SPEED item."""
        for it in self.items:
            if it.command == MAV_CMD_DO_CHANGE_SPEED:
                return it.param2
        return None

    def same_as(self, other: Mission, *, geofence_tolerance_deg: float = 1e-9) -> bool:
        """Same items, home and geofence (the comparison a file round trip must pass)."""
        if self.items != other.items or tuple(self.home) != tuple(other.home):
            return False
        if (self.geofence is None) != (other.geofence is None):
            return False
        if self.geofence is not None and not self.geofence.equals_exact(
            other.geofence, geofence_tolerance_deg
        ):
            return False
        return True


def build_mission(
    plan,
    field,
    *,
    nominal_speed: float,
    camera: CameraModel | None = None,
    home: tuple[float, float] | None = None,
) -> Mission:
    """The survey mission for a coverage plan (`mission.planning.CoveragePlan`) over `field`.

    `home` is the take-off point (lat, lon); by default the path's first turning point.
    """
    camera = camera or plan.camera
    if not (math.isfinite(nominal_speed) and nominal_speed > 0):
        raise MissionError(f"nominal speed must be positive, got {nominal_speed} m/s")
    points = plan.path_wgs84()
    if not points:
        raise MissionError("the coverage plan has no path")
    lat0, lon0 = home if home is not None else points[0]
    alt = float(camera.altitude_m)

    def deg(v: float) -> float:
        return round(float(v), DEGREE_DIGITS)

    items = [
        MissionItem(
            seq=0,
            frame=MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
            command=MAV_CMD_NAV_TAKEOFF,
            current=1,
            param4=math.nan,
            x=deg(lat0),
            y=deg(lon0),
            z=alt,
        ),
        MissionItem(
            seq=1,
            frame=MAV_FRAME_MISSION,
            command=MAV_CMD_DO_CHANGE_SPEED,
            param1=SPEED_TYPE_GROUNDSPEED,
            param2=float(nominal_speed),
            param3=-1.0,
        ),
    ]
    # param4 NaN: the autopilot keeps its yaw mode (face the next waypoint), so the camera's long side
    # stays across the track.
    for lat, lon in points:
        items.append(
            MissionItem(
                seq=len(items),
                frame=MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                command=MAV_CMD_NAV_WAYPOINT,
                param4=math.nan,
                x=deg(lat),
                y=deg(lon),
                z=alt,
            )
        )
    items.append(MissionItem(seq=len(items), frame=MAV_FRAME_MISSION, command=MAV_CMD_NAV_RETURN_TO_LAUNCH))
    return Mission(
        items=items,
        home=(deg(lat0), deg(lon0), 0.0),
        geofence=field.outline,
        cruise_speed_mps=float(nominal_speed),
        metadata={"field": field.name, "planner": plan.planner, "camera": camera.as_dict()},
    )
