"""What differs between the autopilots the companion flies, told from their HEARTBEAT: pure rules, no I/O.

- PX4 (and the SITL bridge, which imitates it) streams what a client needs, flies a mission from its item 0,
  and takes off from the ground by its take-off command, then AUTO.MISSION.
- ArduPilot streams nothing on a port until asked (its SRn_* parameters, or SET_MESSAGE_INTERVAL on that
  link), keeps its home in mission item 0 (the survey starts at item 1: a mission uploaded without it loses
  its first waypoint), and takes off into a mission by arming in GUIDED and MAV_CMD_MISSION_START, which
  switches to AUTO and flies the mission's NAV_TAKEOFF. After the last item it stays in AUTO, hovering.
  Its flight modes are its own (AUTO, GUIDED, LOITER, RTL, LAND): pymavlink's table names them.
"""

from __future__ import annotations

from dataclasses import replace

from pymavlink import mavutil
from pymavlink.dialects.v20 import common as mavlink

from mission.items import MissionItem

PX4, ARDUPILOT = "PX4", "ArduPilot"

# ArduCopter's GUIDED: the mode it arms in before a mission starts (pymavlink's table, not a copied number)
ARDUCOPTER_MODES = {
    name: number for number, name in mavutil.mode_mapping_bynumber(mavlink.MAV_TYPE_QUADROTOR).items()
}
GUIDED = ARDUCOPTER_MODES["GUIDED"]

# What the companion asks ArduPilot to send on its link, and how often (Hz): the flight's clock, position,
# mission progress, state, battery and home. GLOBAL_POSITION_INT's rate is the link's own (LinkConfig).
ARDUPILOT_STREAMS = (
    (mavlink.MAVLINK_MSG_ID_SYS_STATUS, 2.0),
    (mavlink.MAVLINK_MSG_ID_SYSTEM_TIME, 2.0),
    (mavlink.MAVLINK_MSG_ID_GPS_RAW_INT, 2.0),
    (mavlink.MAVLINK_MSG_ID_ATTITUDE, 5.0),
    (mavlink.MAVLINK_MSG_ID_MISSION_CURRENT, 2.0),
    (mavlink.MAVLINK_MSG_ID_VFR_HUD, 2.0),
    (mavlink.MAVLINK_MSG_ID_BATTERY_STATUS, 1.0),
    (mavlink.MAVLINK_MSG_ID_HOME_POSITION, 0.5),
    (mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE, 2.0),
)


def autopilot_of(heartbeat: dict) -> str | None:
    """The autopilot a HEARTBEAT comes from (its `autopilot` field); None for a ground station, a camera or a
    gimbal. Everything that is not ArduPilot is flown as PX4 (the bridge says PX4)."""
    kind = int(heartbeat.get("autopilot", mavlink.MAV_AUTOPILOT_INVALID))
    if kind == mavlink.MAV_AUTOPILOT_INVALID:
        return None
    return ARDUPILOT if kind == mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA else PX4


def ardupilot_mode_name(heartbeat: dict) -> str | None:
    """ArduPilot's own name of the mode a HEARTBEAT reports (for its vehicle type), or None if unknown."""
    table = mavutil.mode_mapping_bynumber(int(heartbeat.get("type", mavlink.MAV_TYPE_QUADROTOR))) or {}
    return table.get(int(heartbeat.get("custom_mode", -1)))


# ArduCopter's modes as MAVSDK names them (its FlightMode), which the flight's logic reads: on ArduPilot both
# come from the same HEARTBEAT, so the log's name and the logic's mode never disagree. Others keep their name.
ARDUPILOT_AS_MAVSDK = {
    "AUTO": "MISSION",
    "GUIDED": "OFFBOARD",
    "LOITER": "HOLD",
    "BRAKE": "HOLD",
    "RTL": "RETURN_TO_LAUNCH",
    "SMART_RTL": "RETURN_TO_LAUNCH",
    "AUTO_RTL": "RETURN_TO_LAUNCH",
    "LAND": "LAND",
    "STABILIZE": "STABILIZED",
    "ALT_HOLD": "ALTCTL",
    "POSHOLD": "POSCTL",
    "ACRO": "ACRO",
}


def mission_mode_name(autopilot: str | None) -> str:
    """The mode a mission flies in, as the autopilot calls it."""
    return "AUTO" if autopilot == ARDUPILOT else "AUTO.MISSION"


def with_home_item(items: list[MissionItem], home: tuple[float, float, float]) -> list[MissionItem]:
    """The mission as ArduPilot holds it: home (lat, lon, metres AMSL) at item 0, the survey from item 1.
    ArduPilot replaces item 0 with its own home; what is sent there is only a place holder."""
    lat, lon, alt = home
    home_item = MissionItem(
        seq=0,
        frame=mavlink.MAV_FRAME_GLOBAL,
        command=mavlink.MAV_CMD_NAV_WAYPOINT,
        current=0,
        autocontinue=1,
        param1=0.0,
        param2=0.0,
        param3=0.0,
        param4=0.0,
        x=lat,
        y=lon,
        z=alt,
    )
    return [home_item, *(replace(item, seq=item.seq + 1) for item in items)]


# Each autopilot's top horizontal speed parameter, and its unit in m/s
SPEED_LIMIT_PARAM = {PX4: ("MPC_XY_VEL_MAX", 1.0), ARDUPILOT: ("WPNAV_SPEED", 0.01)}

# ArduPilot's battery failsafe: what BATT_FS_LOW_ACT does (ArduCopter's parameter table, not MAVLink)
BATTERY_FAILSAFE_ACTIONS = {
    0: "no action",
    1: "Land",
    2: "RTL",
    3: "SmartRTL or RTL",
    4: "SmartRTL or Land",
    5: "Terminate",
    6: "DO_LAND_START or RTL",
    7: "Brake or Land",
}
BATTERY_FAILSAFE_PARAMS = ("BATT_FS_LOW_ACT", "BATT_LOW_MAH", "BATT_CAPACITY", "BATT_LOW_VOLT")


def battery_failsafe_note(params: dict[str, float | None], reserve_pct: float | None) -> str:
    """What ArduPilot's low-battery failsafe will do beside the companion's battery guard, in one line, from
    its BATT_* parameters (any of them None: not read)."""
    action = params.get("BATT_FS_LOW_ACT")
    guard = (
        "no battery guard" if reserve_pct is None else f"the companion's guard returns at {reserve_pct:g} %"
    )
    if action is None:
        return f"ArduPilot's low-battery failsafe is unknown (BATT_FS_LOW_ACT not read); {guard}"
    what = BATTERY_FAILSAFE_ACTIONS.get(int(action), f"action {int(action)}")
    if int(action) == 0:
        return f"ArduPilot's low-battery failsafe takes no action (BATT_FS_LOW_ACT 0): {guard}, alone"
    triggers = []
    low_mah, capacity, low_volt = (params.get(k) for k in ("BATT_LOW_MAH", "BATT_CAPACITY", "BATT_LOW_VOLT"))
    low_pct = None
    if low_mah and capacity:
        low_pct = 100.0 * low_mah / capacity
        triggers.append(f"{low_pct:.0f} % left (BATT_LOW_MAH {low_mah:g} of {capacity:g} mAh)")
    if low_volt:
        triggers.append(f"{low_volt:g} V (BATT_LOW_VOLT)")
    when = " or ".join(triggers) or "no threshold set"
    order = ""
    if low_pct is not None and reserve_pct is not None:
        order = (
            ": before the companion's guard, which then commands nothing"
            if low_pct >= reserve_pct
            else ": after the companion's guard"
        )
    return f"ArduPilot's low-battery failsafe ({what}) acts at {when}{order}; {guard}"
