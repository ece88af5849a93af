"""Preflight: everything checked before anything flies, in two steps, each returning a frozen result.

- `check_inputs`: the mission (or the field to plan), the law; no vehicle needed.
- `mission_for_home`, `plan_for_vehicle`: once the vehicle's home and top speed are known: the field planned
  from home, the mission checked to be for this place, the safety limits, the waypoints in a local frame.

Bad input is a UserError with a one-line message; nothing here writes anything.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from pymavlink.dialects.v20 import common as mavlink

from companion.law.control import SafetyLimits
from companion.law.file import LoadedLaw, load_law
from companion.link.autopilot import ARDUPILOT, PX4, with_home_item
from companion.link.mission_transfer import is_wpl_home_row
from mission.errors import UserError
from mission.items import GLOBAL_FRAMES, item_from_wire, takeoff_after_a_position

# Mission items that fly to a position (the rest are speeds, camera triggers, returns).
POSITIONAL_COMMANDS = frozenset(
    {
        mavlink.MAV_CMD_NAV_WAYPOINT,
        mavlink.MAV_CMD_NAV_LOITER_UNLIM,
        mavlink.MAV_CMD_NAV_LOITER_TURNS,
        mavlink.MAV_CMD_NAV_LOITER_TIME,
        mavlink.MAV_CMD_NAV_LAND,
        mavlink.MAV_CMD_NAV_TAKEOFF,
    }
)

Home = tuple[float, float, float]  # lat, lon, absolute altitude


@dataclass(frozen=True)
class MissionPlan:
    items: list  # objects with seq, frame, command, current, autocontinue, param1..4, x (lat), y (lon), z
    source: str
    description: dict
    first_item: int = 0  # the first item flown: 1 after a QGC WPL home row uploaded as item 0


@dataclass(frozen=True)
class FieldToPlan:
    folder: Any  # mission.field.FieldFolder

    def check_is_here(self, home: Home, max_distance_m: float) -> None:
        from shapely.geometry import Point, Polygon

        from mission.geodesy import LocalFrame

        frame = LocalFrame(home[0], home[1])
        outline = self.folder.field.outline  # x = lon, y = lat
        lat, lon = outline.centroid.y, outline.centroid.x
        if math.hypot(*frame.to_local(lat, lon)) <= max_distance_m:
            return
        # Far from the centroid; the nearest edge decides (a long field may still start here).
        east, north = frame.to_local(*zip(*[(y, x) for x, y in outline.exterior.coords], strict=True))
        distance = Polygon(list(zip(east, north, strict=True))).distance(Point(0.0, 0.0))
        if distance > max_distance_m:
            raise UserError(
                f"field {self.folder.path} is {_distance_text(distance)} from the vehicle's home ({home[0]:.6f}, "
                f"{home[1]:.6f}): is it for another place?"
            )

    def plan(self, home: Home, nominal: float) -> MissionPlan:
        """Plan the coverage from the vehicle's home, as `overfomo plan` would."""
        from mission.items import build_mission
        from mission.planning import plan_coverage

        plan = plan_coverage(self.folder.field, start=(home[0], home[1]))
        if plan.legs_outside:  # as `overfomo plan` refuses it: never fly out of the field or over a hole
            raise UserError(
                f"field {self.folder.path}: {len(plan.legs_outside)} legs of the planned path would "
                "leave the field or cross a hole; plan it with `overfomo plan --heading DEG` and "
                "fly --mission"
            )
        mission = build_mission(plan, self.folder.field, nominal_speed=nominal, home=(home[0], home[1]))
        items = list(mission.items)
        return MissionPlan(
            items=items,
            source=str(self.folder.path),
            description={
                "field": str(self.folder.path),
                "items": len(items),
                "planner": plan.planner,
                "heading_deg": plan.heading_deg,
                "lanes": plan.lanes,
                "length_m": plan.length_m,
            },
        )


def load_mission(mission: Path | None, field: Path | None) -> MissionPlan | FieldToPlan:
    """The mission from --mission FILE, or the field of --field DIR (planned once home is known)."""
    if (mission is None) == (field is None):
        raise ValueError("give exactly one of mission (a file) or field (a folder)")
    if mission is not None:
        from mission.formats import read_mission

        items = list(read_mission(mission).items)
        return MissionPlan(
            items=items, source=str(mission), description={"file": str(mission), "items": len(items)}
        )
    from mission.field import load_field_dir

    return FieldToPlan(folder=load_field_dir(field))


def mission_positions(items: list) -> list[tuple[int, float, float]]:
    """(seq, lat, lon) of the items the vehicle flies to."""
    out = []
    for item in items:
        if int(item.command) in POSITIONAL_COMMANDS and int(item.frame) in GLOBAL_FRAMES:
            lat, lon = float(item.x), float(item.y)
            if (lat, lon) != (0.0, 0.0) and math.isfinite(lat) and math.isfinite(lon):
                out.append((int(item.seq), lat, lon))
    return out


def check_mission_is_here(items: list, home: Home, max_distance_m: float) -> None:
    from mission.geodesy import LocalFrame

    positions = mission_positions(items)
    if not positions:
        raise UserError("the mission has no waypoint to fly to")
    frame = LocalFrame(home[0], home[1])
    nearest = min(math.hypot(*frame.to_local(lat, lon)) for _, lat, lon in positions)
    if nearest > max_distance_m:
        raise UserError(
            f"the mission's nearest waypoint is {_distance_text(nearest)} from the vehicle's home "
            f"({home[0]:.6f}, {home[1]:.6f}): is the mission for another place?"
        )


def _distance_text(metres: float) -> str:
    return f"{metres / 1000:.1f} km" if metres >= 1000 else f"{metres:.0f} m"


# --- the two steps ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Inputs:
    """What the command line gave, checked: the mission (or field) and the law."""

    mission: MissionPlan | FieldToPlan | None  # None: --mission-from-vehicle, read once connected
    law: LoadedLaw
    limits: SafetyLimits  # before the vehicle's own top speed is known
    truth: Any = None  # the oracle law's mission.ground_truth.LabelCover (evaluation only), else None


def load_oracle_truth(law_kind: str, oracle_field: Path | None):
    """The simulated field's labels for the evaluation-only oracle law; refused for any other law, and the
    oracle is refused without them (a real vehicle has no ground truth)."""
    if law_kind != "oracle":
        if oracle_field is not None:
            raise UserError("--oracle-field is only for --law oracle")
        return None
    if oracle_field is None:
        raise UserError(
            "--law oracle is for evaluation flights in the simulator only: it reads the ground truth "
            "from --oracle-field DIR (the simulated field's folder, with labels.tif)"
        )
    from mission.ground_truth import LabelCover

    return LabelCover.from_field_dir(oracle_field)


def check_inputs(
    *,
    mission: Path | None,
    field: Path | None,
    law_kind: str,
    law_file: Path | None,
    calibrated_law_file: Path | None,
    nominal: float | None,
    q: float | None,
    max_speed_mps: float | None,
    max_flight_time_s: float | None,
    frame_rate_hz: float,
    oracle_field: Path | None = None,
    from_vehicle: bool = False,
) -> Inputs:
    truth = load_oracle_truth(law_kind, oracle_field)
    plan = None if from_vehicle else load_mission(mission, field)
    loaded = load_law(law_file, kind=law_kind, nominal=nominal, q=q, calibrated=calibrated_law_file)
    limits = SafetyLimits(
        nominal=loaded.law.nominal,
        q=loaded.law.q,
        headroom=loaded.law.headroom,
        vehicle_max_mps=max_speed_mps,
        max_flight_time_s=max_flight_time_s,
        inference_budget_s=0.9 / frame_rate_hz,
    )
    return Inputs(mission=plan, law=loaded, limits=limits, truth=truth)


@dataclass(frozen=True)
class FlightPlan:
    """The flight for this vehicle: what to upload, where home is, the envelope, the path (for the budget)."""

    mission: MissionPlan
    home: Home
    limits: SafetyLimits
    local: Any  # mission.geodesy.LocalFrame centred on home
    waypoints: tuple[tuple[int, float, float], ...]  # (seq, east, north) in metres from home

    def waypoints_ahead(self, current: int) -> list[tuple[float, float]]:
        """(east, north) of the waypoints from mission item `current` on: the path still to fly."""
        return [(e, n) for seq, e, n in self.waypoints if seq >= current]


def mission_for_home(inputs: Inputs, home: Home, *, max_home_distance_m: float) -> MissionPlan:
    """The field planned from the vehicle's home, or the mission file's, checked to be for this place."""
    mission = inputs.mission
    if isinstance(mission, FieldToPlan):
        mission.check_is_here(home, max_home_distance_m)
        mission = mission.plan(home, inputs.law.law.nominal)
    check_mission_is_here(mission.items, home, max_home_distance_m)
    return mission


def mission_with_home_item(mission: MissionPlan, home: Home) -> MissionPlan:
    """The mission as ArduPilot holds it: its home at item 0, the survey from item 1."""
    return replace(
        mission,
        items=with_home_item(list(mission.items), home),
        first_item=1,
        description={**mission.description, "home_item": True},
    )


def mission_from_vehicle(
    raw_items: list, home: Home, *, max_home_distance_m: float, autopilot: str | None = PX4
) -> MissionPlan:
    """The mission downloaded from the vehicle (the ground station owns it), checked to be for this place
    and, on PX4, to be one it flies (its take-off first). Item 0 is skipped where it is home: always on
    ArduPilot, and on PX4 where it is a QGC WPL home row uploaded as an item."""
    items = [item_from_wire(raw) for raw in raw_items]
    first_item = 1 if autopilot == ARDUPILOT or is_wpl_home_row(items) else 0
    check_mission_is_here(items[first_item:], home, max_home_distance_m)
    takeoff = takeoff_after_a_position(item.command for item in items) if autopilot != ARDUPILOT else None
    if takeoff is not None:  # PX4's rule; ArduPilot's take-off follows its home item
        before = (
            "a QGC WPL home row at item 0, as MAVProxy's `wp load` uploads it" if first_item else "a waypoint"
        )
        raise UserError(
            f"the vehicle's mission has its take-off at item {takeoff}, after {before}: PX4 does not fly "
            "it ('takeoff not first waypoint item'); upload it with QGroundControl, write it with `overfomo "
            "plan --no-home-row` for MAVProxy, or let the companion upload it (--mission FILE)"
        )
    return MissionPlan(
        items=items,
        source="vehicle",
        first_item=first_item,
        description={
            "from_vehicle": True,
            "items": len(items),
            "first_item": first_item,
            "wpl_home_row": first_item == 1 and autopilot != ARDUPILOT,
        },
    )


def plan_for_vehicle(
    inputs: Inputs, mission: MissionPlan, home: Home, vehicle_max_mps: float | None
) -> FlightPlan:
    """The flight plan, with the vehicle's top speed when it is below the one given."""
    from mission.geodesy import LocalFrame

    nominal = inputs.law.law.nominal
    limits = inputs.limits
    if vehicle_max_mps is not None and (
        limits.vehicle_max_mps is None or vehicle_max_mps < limits.vehicle_max_mps
    ):
        if vehicle_max_mps < nominal:
            raise UserError(
                f"the vehicle's top speed {vehicle_max_mps} m/s is below the nominal speed {nominal} m/s"
            )
        limits = replace(limits, vehicle_max_mps=vehicle_max_mps)
    local = LocalFrame(home[0], home[1])
    waypoints = tuple(
        (seq, *local.to_local(lat, lon))
        for seq, lat, lon in mission_positions(mission.items)
        if seq >= mission.first_item
    )
    return FlightPlan(mission=mission, home=home, limits=limits, local=local, waypoints=waypoints)
