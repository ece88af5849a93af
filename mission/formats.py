"""Mission files: QGroundControl `.plan` (JSON) and `QGC WPL 110` `.waypoints` (text), written and read back
so that a round trip gives the same mission.

`.plan`: mission items as SimpleItems (MAVLink command, frame, the seven params with NaN written as null),
plannedHomePosition, and the field as the geoFence inclusion polygon (its holes as exclusion polygons).
`.waypoints`: one tab-separated line per item; line 0 is home, as QGC writes it, or, written `home_row=False`
for PX4 through MAVProxy (whose `wp load` uploads line 0 as item 0, and PX4 rejects a mission whose take-off
is not its first item), the take-off itself; a file whose line 0 is a NAV_TAKEOFF is read as one without.
Files are written to a temporary name beside the target and renamed, so a failure leaves no partial file.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from shapely.geometry import Polygon

from mission.errors import MissionError
from mission.files import write_text_atomic
from mission.items import (
    MAV_CMD_NAV_TAKEOFF,
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL,
    Mission,
    MissionItem,
)

SUFFIXES = (".plan", ".waypoints")
WPL_HEADER = "QGC WPL 110"
QGC_FIRMWARE_PX4 = 12
QGC_VEHICLE_MULTIROTOR = 2


def write_mission(mission: Mission, path: str | Path, *, home_row: bool = True) -> Path:
    """Write a .plan or .waypoints file (by suffix), atomically; `home_row=False`: a .waypoints without
    QGC's home line (for PX4 through MAVProxy)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".plan":
        try:
            text = json.dumps(plan_json(mission), indent=2, allow_nan=False) + "\n"
        except ValueError:
            raise MissionError(
                f"{path}: the mission holds a NaN outside the params (home or speed)"
            ) from None
    elif suffix == ".waypoints":
        text = waypoints_text(mission, home_row=home_row)
    else:
        raise MissionError(
            f"{path}: unknown mission file type {suffix or '(none)'!r}; use .plan or .waypoints"
        )
    _write_file(path, text)
    return path


def read_mission(path: str | Path) -> Mission:
    """Read a .plan or .waypoints file (by suffix)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        if not path.exists():  # a typo in the name: say so, not that the (missing) type is unknown
            raise MissionError(f"{path}: no such file")
        raise MissionError(
            f"{path}: unknown mission file type {suffix or '(none)'!r}; use .plan or .waypoints"
        )
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise MissionError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MissionError(f"{path}: cannot read: {exc}") from None
    if not text.strip():
        raise MissionError(f"{path}: the file is empty")
    if suffix == ".plan":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise MissionError(f"{path}: not valid JSON (line {exc.lineno}: {exc.msg})") from None
        return mission_from_plan_json(data, source=str(path))
    return mission_from_waypoints_text(text, source=str(path))


def _write_file(path: Path, text: str) -> None:
    """Write atomically (`mission.files`); the user's mistakes are one-line MissionErrors."""
    if path.is_dir():
        raise MissionError(f"{path}: is a folder; give a file name ending in .plan or .waypoints")
    if not path.parent.is_dir():
        raise MissionError(f"{path}: cannot write: folder {path.parent} does not exist")
    try:
        write_text_atomic(path, text)
    except OSError as exc:
        raise MissionError(f"{path}: cannot write: {exc.strerror}") from None


# ---------------------------------------------------------------- QGC .plan


def _json_float(v: float):
    return None if math.isnan(v) else v


def _float(v, source: str) -> float:
    if v is None:
        return math.nan
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise MissionError(f"{source}: expected a number, got {v!r}")
    return float(v)


def _ring_latlon(coords) -> list[list[float]]:
    return [[float(y), float(x)] for x, y in list(coords)[:-1]]


def plan_json(mission: Mission) -> dict:
    items = []
    for it in mission.items:
        items.append(
            {
                "autoContinue": bool(it.autocontinue),
                "command": it.command,
                "doJumpId": it.seq + 1,
                "frame": it.frame,
                "params": [_json_float(v) for v in (*it.params, it.x, it.y, it.z)],
                "type": "SimpleItem",
            }
        )
    polygons = []
    if mission.geofence is not None:
        polygons.append(
            {"inclusion": True, "polygon": _ring_latlon(mission.geofence.exterior.coords), "version": 1}
        )
        polygons.extend(
            {"inclusion": False, "polygon": _ring_latlon(h.coords), "version": 1}
            for h in mission.geofence.interiors
        )
    speed = mission.cruise_speed_mps if mission.cruise_speed_mps is not None else mission.nominal_speed()
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": polygons, "version": 2},
        "groundStation": "OverFOMO",
        "mission": {
            "cruiseSpeed": speed,
            "firmwareType": QGC_FIRMWARE_PX4,
            "hoverSpeed": speed,
            "items": items,
            "plannedHomePosition": list(mission.home),
            "vehicleType": QGC_VEHICLE_MULTIROTOR,
            "version": 2,
        },
        "rallyPoints": {"points": [], "version": 2},
        "version": 1,
    }


def mission_from_plan_json(data, *, source: str = "plan") -> Mission:
    if not isinstance(data, dict) or data.get("fileType") != "Plan":
        raise MissionError(f"{source}: not a QGroundControl plan (fileType is not 'Plan')")
    mission = data.get("mission")
    if not isinstance(mission, dict):
        raise MissionError(f"{source}: the plan has no mission")
    items = []
    for k, raw in enumerate(mission.get("items") or []):
        if not isinstance(raw, dict):
            raise MissionError(f"{source}: mission item {k} is not an object")
        if raw.get("type") != "SimpleItem":
            raise MissionError(
                f"{source}: mission item {k} is a {raw.get('type')} "
                f"({raw.get('complexItemType', 'unknown')}); only SimpleItems can be flown as they are"
            )
        params = raw.get("params")
        if not isinstance(params, list) or len(params) != 7:
            raise MissionError(f"{source}: mission item {k} needs 7 params")
        p = [_float(v, source) for v in params]
        try:
            command, frame = int(raw["command"]), int(raw["frame"])
        except (KeyError, TypeError, ValueError):
            raise MissionError(f"{source}: mission item {k} lacks an integer command or frame") from None
        items.append(
            MissionItem(
                seq=k,
                frame=frame,
                command=command,
                current=1 if k == 0 else 0,
                autocontinue=int(bool(raw.get("autoContinue", True))),
                param1=p[0],
                param2=p[1],
                param3=p[2],
                param4=p[3],
                x=p[4],
                y=p[5],
                z=p[6],
            )
        )
    home_raw = mission.get("plannedHomePosition")
    if not isinstance(home_raw, list) or len(home_raw) != 3:
        raise MissionError(f"{source}: the plan has no plannedHomePosition [lat, lon, alt]")
    home = tuple(_float(v, source) for v in home_raw)
    geofence = None
    fences = (data.get("geoFence") or {}).get("polygons") or []
    inclusions = [f["polygon"] for f in fences if f.get("inclusion", True) and f.get("polygon")]
    exclusions = [f["polygon"] for f in fences if not f.get("inclusion", True) and f.get("polygon")]
    if inclusions:
        try:
            geofence = Polygon(
                [(lon, lat) for lat, lon in inclusions[0]],
                [[(lon, lat) for lat, lon in ring] for ring in exclusions],
            )
        except (TypeError, ValueError):
            raise MissionError(f"{source}: malformed geofence polygon") from None
    speed = mission.get("cruiseSpeed")
    return Mission(
        items=items,
        home=home,
        geofence=geofence,
        cruise_speed_mps=float(speed) if isinstance(speed, int | float) else None,
    )


# ---------------------------------------------------------------- QGC WPL 110 .waypoints


def waypoints_text(mission: Mission, *, home_row: bool = True) -> str:
    lat, lon, alt = mission.home
    if not home_row and (not mission.items or mission.items[0].command != MAV_CMD_NAV_TAKEOFF):
        raise MissionError("a .waypoints file without a home row must start with the take-off")
    offset = 1 if home_row else 0
    lines = [
        WPL_HEADER,
        "\t".join(
            [
                "0",
                "1",
                str(MAV_FRAME_GLOBAL),
                str(MAV_CMD_NAV_WAYPOINT),
                "0",
                "0",
                "0",
                "0",
                repr(float(lat)),
                repr(float(lon)),
                repr(float(alt)),
                "1",
            ]
        ),
    ][: 2 if home_row else 1]
    for it in mission.items:
        fields = [
            str(it.seq + offset),
            str(it.current),
            str(it.frame),
            str(it.command),
            *(repr(float(v)) for v in (*it.params, it.x, it.y, it.z)),
            str(it.autocontinue),
        ]
        lines.append("\t".join(fields))
    return "\n".join(lines) + "\n"


def mission_from_waypoints_text(text: str, *, source: str = "waypoints") -> Mission:
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines or not lines[0].startswith("QGC WPL"):
        raise MissionError(f"{source}: not a QGC WPL file (the first line must be '{WPL_HEADER}')")
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        cols = line.split("\t") if "\t" in line else line.split()
        if len(cols) != 12:
            raise MissionError(f"{source}: line {n} has {len(cols)} fields, expected 12")
        try:
            rows.append(([int(c) for c in cols[:4]], [float(c) for c in cols[4:11]], int(cols[11])))
        except ValueError:
            raise MissionError(f"{source}: line {n}: a field is not a number") from None
    if not rows:
        raise MissionError(f"{source}: no home line")
    (_, _, _, first_command), home_f, _ = rows[0]
    home_row = first_command != MAV_CMD_NAV_TAKEOFF  # else written without one: the take-off is home
    home = (home_f[4], home_f[5], home_f[6] if home_row else 0.0)
    offset = 1 if home_row else 0
    items = []
    for k, (ints, fl, autocontinue) in enumerate(rows[offset:]):
        seq, current, frame, command = ints
        if seq != k + offset:
            raise MissionError(
                f"{source}: item {k + offset} has sequence number {seq}; the file is out of order"
            )
        items.append(
            MissionItem(
                seq=k,
                frame=frame,
                command=command,
                current=current,
                autocontinue=autocontinue,
                param1=fl[0],
                param2=fl[1],
                param3=fl[2],
                param4=fl[3],
                x=fl[4],
                y=fl[5],
                z=fl[6],
            )
        )
    return Mission(items=items, home=home)
