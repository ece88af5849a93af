"""The autopilot's flight logic, PX4-style: arming, flight modes, mission execution, take-off, RTL, landing.

Pure: it reads the vehicle state and the parameters, keeps its own mode state, and returns the setpoint
for the dynamics step plus events (item reached, current item changed, text for STATUSTEXT, landed,
disarmed) for the protocol layer to announce. No sockets, no clock: time is the state's `t`.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

from mission.geodesy import LocalFrame
from sitl_bridge.dynamics import Setpoint, VehicleState, corner_speed, wrap_pi
from sitl_bridge.mission import MissionItem
from sitl_bridge.params import ParamStore

# MAV_CMD values the navigator executes in missions.
NAV_WAYPOINT = 16
NAV_LOITER_UNLIM = 17
NAV_LOITER_TIME = 19
NAV_RETURN_TO_LAUNCH = 20
NAV_LAND = 21
NAV_TAKEOFF = 22
NAV_DELAY = 93
DO_JUMP = 177
DO_CHANGE_SPEED = 178

MAX_RANGE_M = 20_000.0  # a target farther from home than this is refused
MAX_ALT_M = 500.0  # nor above this (m above home)

# MAV_FRAME values with altitudes above mean sea level (the others are treated as relative to home).
AMSL_FRAMES = (0, 5)  # GLOBAL, GLOBAL_INT

# MAV_RESULT
ACCEPTED = 0
TEMPORARILY_REJECTED = 1
DENIED = 2
UNSUPPORTED = 3
FAILED = 4

# MAV_LANDED_STATE
LANDED_ON_GROUND = 1
LANDED_IN_AIR = 2
LANDED_TAKEOFF = 3
LANDED_LANDING = 4

# MISSION_STATE (MISSION_CURRENT.mission_state)
MISSION_STATE_NO_MISSION = 1
MISSION_STATE_NOT_STARTED = 2
MISSION_STATE_ACTIVE = 3
MISSION_STATE_PAUSED = 4
MISSION_STATE_COMPLETE = 5

# PX4 main modes and AUTO sub-modes; custom_mode = main << 16 | sub << 24.
PX4_MAIN_MANUAL, PX4_MAIN_ALTCTL, PX4_MAIN_POSCTL, PX4_MAIN_AUTO = 1, 2, 3, 4
PX4_MAIN_ACRO, PX4_MAIN_OFFBOARD, PX4_MAIN_STABILIZED = 5, 6, 7
PX4_AUTO_READY, PX4_AUTO_TAKEOFF, PX4_AUTO_LOITER, PX4_AUTO_MISSION = 1, 2, 3, 4
PX4_AUTO_RTL, PX4_AUTO_LAND = 5, 6


class FlightMode(enum.Enum):
    """The modes this simulator flies, with their PX4 (main, sub) encoding."""

    MANUAL = (PX4_MAIN_MANUAL, 0)
    ALTCTL = (PX4_MAIN_ALTCTL, 0)
    POSCTL = (PX4_MAIN_POSCTL, 0)
    TAKEOFF = (PX4_MAIN_AUTO, PX4_AUTO_TAKEOFF)
    LOITER = (PX4_MAIN_AUTO, PX4_AUTO_LOITER)
    MISSION = (PX4_MAIN_AUTO, PX4_AUTO_MISSION)
    RTL = (PX4_MAIN_AUTO, PX4_AUTO_RTL)
    LAND = (PX4_MAIN_AUTO, PX4_AUTO_LAND)

    @property
    def custom_mode(self) -> int:
        main, sub = self.value
        return (main << 16) | (sub << 24)

    @classmethod
    def from_px4(cls, main: int, sub: int) -> FlightMode | None:
        if main == PX4_MAIN_AUTO and sub == PX4_AUTO_READY:
            return cls.LOITER
        for mode in cls:
            if mode.value == (main, sub) or (main != PX4_MAIN_AUTO and mode.value[0] == main):
                return mode
        return None


@dataclass(frozen=True)
class ItemReached:
    seq: int


@dataclass(frozen=True)
class CurrentChanged:
    seq: int


@dataclass(frozen=True)
class Text:
    severity: int  # MAV_SEVERITY: 2 critical, 4 warning, 6 info
    text: str


@dataclass(frozen=True)
class Landed:
    pass


@dataclass(frozen=True)
class Disarmed:
    reason: str


@dataclass(frozen=True)
class ModeChanged:
    mode: FlightMode


@dataclass
class _Target:
    north: float
    east: float
    alt: float


@dataclass
class Navigator:
    params: ParamStore
    frame: LocalFrame  # the local frame of the boot position; home is a point in it
    home_amsl: float
    home_north: float = 0.0
    home_east: float = 0.0
    armed: bool = False
    mode: FlightMode = FlightMode.LOITER
    mission: list[MissionItem] = field(default_factory=list)
    current_seq: int = 0
    mission_state: int = MISSION_STATE_NO_MISSION
    speed_override: float | None = None  # a DO_CHANGE_SPEED (command or mission item) in force
    events: list = field(default_factory=list)
    takeoff_time: float | None = None  # simulated time of the last lift-off
    flights: list[tuple[float, float]] = field(default_factory=list)  # (lift-off, touch-down) per flight
    _hold: _Target | None = None
    _takeoff_alt: float = 0.0
    _rtl_phase: str = ""
    _wait_until: float | None = None  # end of a hold time / loiter time / delay at the current item
    _reached_current: bool = False
    _jump_counts: dict[int, int] = field(default_factory=dict)
    _local_items: dict[int, tuple[float, float, float]] = field(default_factory=dict)
    _landed_at: float | None = None
    _armed_at: float = 0.0
    _took_off: bool = False
    _mission_climb: bool = False
    _last_t: float = 0.0
    _low_battery_warned: bool = False
    _critical_battery: bool = False

    # -- state that the protocol layer reports ----------------------------------------------------------
    @property
    def cruise_speed(self) -> float:
        speed = self.speed_override if self.speed_override is not None else self.params["MPC_XY_CRUISE"]
        return min(speed, self.params["MPC_XY_VEL_MAX"])

    def landed_state(self, state: VehicleState) -> int:
        if state.on_ground or not self.armed:
            return LANDED_ON_GROUND if state.alt <= 0.05 else LANDED_IN_AIR
        if self.mode == FlightMode.LAND or self._rtl_phase == "land" or self._landing_in_mission():
            return LANDED_LANDING
        if state.climb > 0.2 and state.alt < self._takeoff_alt - 0.5:
            return LANDED_TAKEOFF
        return LANDED_IN_AIR

    def _landing_in_mission(self) -> bool:
        item = self._current_item()
        return self.mode == FlightMode.MISSION and item is not None and item.command == NAV_LAND \
            and self._reached_current

    # -- missions --------------------------------------------------------------------------------------
    def set_mission(self, items: list[MissionItem]) -> None:
        """A new mission replaced the stored one (PX4 restarts at item 0)."""
        self.mission = list(items)
        self._local_items.clear()
        self._jump_counts.clear()
        self._set_current(0, announce=True)
        self.mission_state = MISSION_STATE_NOT_STARTED if self.mission else MISSION_STATE_NO_MISSION
        if self.mode == FlightMode.MISSION and not self.mission:
            self._enter(FlightMode.LOITER, None)

    def set_current(self, seq: int) -> bool:
        if not 0 <= seq < len(self.mission):
            return False
        self._set_current(seq, announce=True)
        if self.mission_state == MISSION_STATE_COMPLETE:
            self.mission_state = MISSION_STATE_PAUSED
        return True

    def _set_current(self, seq: int, *, announce: bool) -> None:
        self.current_seq = seq
        self._reached_current = False
        self._wait_until = None
        if announce:
            self.events.append(CurrentChanged(seq))

    def _current_item(self) -> MissionItem | None:
        return self.mission[self.current_seq] if 0 <= self.current_seq < len(self.mission) else None

    def _item_local(self, item: MissionItem, state: VehicleState) -> tuple[float, float, float]:
        """(north, east, alt above home) of a positional item; lat/lon 0 means 'where the vehicle is'."""
        cached = self._local_items.get(item.seq)
        if cached is not None:
            return cached
        if item.x == 0 and item.y == 0:
            north, east = state.north, state.east
        else:
            north, east = self.frame.wgs84_to_ned(item.lat, item.lon)
        alt = item.z - self.home_amsl if item.frame in AMSL_FRAMES else item.z
        if not math.isfinite(alt):
            alt = state.alt
        result = (float(north), float(east), float(alt))
        if not (item.x == 0 and item.y == 0):
            self._local_items[item.seq] = result
        return result

    def _replay_speed(self) -> None:
        """On entering a mission, re-apply the last DO_CHANGE_SPEED item before the current one (PX4 1.14)."""
        for item in reversed(self.mission[: self.current_seq]):
            if item.command == DO_CHANGE_SPEED:
                self._apply_speed(item.param2)
                return

    def _apply_speed(self, speed: float) -> None:
        if not math.isfinite(speed) or speed == -1.0:
            return
        if speed == -2.0 or speed <= 0.0:
            self.speed_override = None
            return
        self.speed_override = min(speed, self.params["MPC_XY_VEL_MAX"])

    # -- commands (each returns a MAV_RESULT) -------------------------------------------------------------
    def arm(self, state: VehicleState, *, has_fix: bool, force: bool = False) -> int:
        if self.armed:
            return ACCEPTED
        if not force and not has_fix:
            self.events.append(Text(4, "Arming denied: no position fix yet"))
            return DENIED
        if not force and self._critical_battery:
            self.events.append(Text(4, "Arming denied: battery critical"))
            return DENIED
        self.armed = True
        self._armed_at = state.t
        self._took_off = False
        self._landed_at = None
        self.events.append(Text(6, "Armed by external command"))
        return ACCEPTED

    def disarm(self, state: VehicleState, *, force: bool = False) -> int:
        if not self.armed:
            return ACCEPTED
        if not force and state.alt > 0.1:
            self.events.append(Text(4, "Disarming denied: not landed"))
            return DENIED
        self._disarm("external command")
        return ACCEPTED

    def _disarm(self, reason: str) -> None:
        self.armed = False
        self._took_off = False
        self.events.append(Disarmed(reason))
        self.events.append(Text(6, f"Disarmed by {reason}"))

    def takeoff(self, state: VehicleState, alt_amsl: float = math.nan) -> int:
        if not self.armed:
            self.events.append(Text(4, "Takeoff denied: disarm and arm first"))
            return DENIED
        if state.alt > 0.5 and self._took_off:
            self.events.append(Text(4, "Takeoff denied: already in air"))
            return DENIED
        alt = alt_amsl - self.home_amsl if math.isfinite(alt_amsl) else self.params["MIS_TAKEOFF_ALT"]
        if not 0 < alt < MAX_ALT_M:
            self.events.append(Text(4, "Takeoff denied: altitude out of range"))
            return DENIED
        self._takeoff_alt = max(1.0, alt)
        self._enter(FlightMode.TAKEOFF, state)
        return ACCEPTED

    def set_mode(self, mode: FlightMode, state: VehicleState) -> int:
        if mode == FlightMode.MISSION and not self.mission:
            self.events.append(Text(4, "Mission mode denied: no mission"))
            return DENIED
        if mode == FlightMode.TAKEOFF:
            return self.takeoff(state)
        self._enter(mode, state)
        return ACCEPTED

    def mission_start(self, state: VehicleState, first: int = -1) -> int:
        if not self.mission:
            return DENIED
        if 0 <= first < len(self.mission):
            self._set_current(first, announce=True)
        elif self.mission_state == MISSION_STATE_COMPLETE:
            self._set_current(0, announce=True)
        self._enter(FlightMode.MISSION, state)
        return ACCEPTED

    def change_speed(self, speed_type: int, speed: float) -> int:
        if speed_type in (2, 3):  # climb / descent speed: not simulated, PX4 accepts and ignores too
            return ACCEPTED
        if not math.isfinite(speed):
            return DENIED
        self._apply_speed(speed)
        return ACCEPTED

    def return_to_launch(self, state: VehicleState) -> int:
        if not self.armed or state.on_ground:
            return DENIED
        self._enter(FlightMode.RTL, state)
        return ACCEPTED

    def land(self, state: VehicleState) -> int:
        if not self.armed:
            return DENIED
        self._enter(FlightMode.LAND, state)
        return ACCEPTED

    def _reachable(self, lat: float, lon: float) -> bool:
        """WGS84 coordinates within MAX_RANGE_M of home (farther is a mistake, not a destination)."""
        if not (math.isfinite(lat) and math.isfinite(lon) and -90 <= lat <= 90 and -180 <= lon <= 180):
            return False
        north, east = self.frame.wgs84_to_ned(lat, lon)
        return bool(math.hypot(north - self.home_north, east - self.home_east) <= MAX_RANGE_M)

    def reposition(self, state: VehicleState, lat: float, lon: float, alt_amsl: float, speed: float) -> int:
        """DO_REPOSITION (MAVSDK goto_location): hold at a new point."""
        if not self.armed or state.on_ground:
            return DENIED
        if not (math.isnan(lat) and math.isnan(lon)) and not self._reachable(lat, lon):
            self.events.append(Text(4, "Reposition denied: target out of range"))
            return DENIED
        if not math.isnan(alt_amsl) and not -100 < alt_amsl - self.home_amsl < MAX_ALT_M:
            return DENIED  # NaN keeps the altitude; anything else must be a sane one
        north, east = (state.north, state.east) if not (math.isfinite(lat) and math.isfinite(lon)) \
            else self.frame.wgs84_to_ned(lat, lon)
        alt = alt_amsl - self.home_amsl if math.isfinite(alt_amsl) else state.alt
        self._enter(FlightMode.LOITER, state)
        self._hold = _Target(float(north), float(east), max(1.0, alt))
        if math.isfinite(speed) and speed > 0:
            self._apply_speed(speed)
        return ACCEPTED

    def set_home(self, state: VehicleState, lat: float | None = None, lon: float | None = None,
                 alt_amsl: float | None = None) -> int:
        if lat is not None and lon is not None and not self._reachable(lat, lon):
            return DENIED
        if alt_amsl is not None and not math.isfinite(alt_amsl):
            alt_amsl = None
        if lat is None or lon is None:
            self.home_north, self.home_east = state.north, state.east
            self.home_amsl = self.home_amsl + state.alt if alt_amsl is None else alt_amsl
        else:
            self.home_north, self.home_east = (float(v) for v in self.frame.wgs84_to_ned(lat, lon))
            if alt_amsl is not None and math.isfinite(alt_amsl):
                self.home_amsl = alt_amsl
        self._local_items.clear()
        return ACCEPTED

    def _enter(self, mode: FlightMode, state: VehicleState | None) -> None:
        previous = self.mode
        self.mode = mode
        self.speed_override = None  # PX4 resets the cruise speed on a mode change
        self._rtl_phase = ""
        if state is not None:
            self._hold = _Target(state.north, state.east, state.alt)
        if mode == FlightMode.MISSION:
            self._reached_current = False
            self._wait_until = None
            self.mission_state = MISSION_STATE_ACTIVE
            self._replay_speed()
        elif self.mission_state == MISSION_STATE_ACTIVE:
            self.mission_state = MISSION_STATE_PAUSED
        if mode == FlightMode.RTL:
            self._rtl_phase = "climb"
        if mode != previous:
            self.events.append(ModeChanged(mode))

    # -- the per-step logic -------------------------------------------------------------------------------
    def update(self, state: VehicleState, *, battery_fraction: float = 1.0) -> Setpoint:
        """Check progress against the state, then return this step's setpoint."""
        self._last_t = state.t
        self._battery(state, battery_fraction)
        if not self.armed:
            return self._idle(state)
        if state.alt > 0.3 and not self._took_off:
            self._took_off = True
            self.takeoff_time = state.t
        if self._check_landed(state):
            return self._idle(state)
        prflt = self.params["COM_DISARM_PRFLT"]
        if not self._took_off and prflt > 0 and state.t - self._armed_at > prflt \
                and self.mode not in (FlightMode.TAKEOFF, FlightMode.MISSION):
            self._disarm("auto preflight disarming")
            return self._idle(state)
        if self.mode == FlightMode.TAKEOFF:
            return self._fly_takeoff(state)
        if self.mode == FlightMode.MISSION:
            return self._fly_mission(state)
        if self.mode == FlightMode.RTL:
            return self._fly_rtl(state)
        if self.mode == FlightMode.LAND:
            return self._descend(state, state.north, state.east)
        return self._fly_hold(state)

    def _battery(self, state: VehicleState, fraction: float) -> None:
        if fraction < self.params["BAT_LOW_THR"] and not self._low_battery_warned:
            self._low_battery_warned = True
            self.events.append(Text(4, f"Low battery: {fraction * 100:.0f} % remaining"))
        if fraction < self.params["BAT_CRIT_THR"] and not self._critical_battery:
            self._critical_battery = True
            self.events.append(Text(2, "Critical battery: returning to launch"))
            if self.armed and not state.on_ground and self.mode not in (FlightMode.RTL, FlightMode.LAND):
                self._enter(FlightMode.RTL, state)

    def _check_landed(self, state: VehicleState) -> bool:
        """Touch-down in a landing phase: report it, and disarm after COM_DISARM_LAND seconds."""
        landing = self.mode == FlightMode.LAND or self._rtl_phase == "land" or self._landing_in_mission()
        if state.alt <= 0.0 and self._took_off and landing:
            if self._landed_at is None:
                self._landed_at = state.t
                if self.takeoff_time is not None:
                    self.flights.append((self.takeoff_time, state.t))
                self.events.append(Landed())
                self.events.append(Text(6, "Landing detected"))
                item = self._current_item()
                if self.mode == FlightMode.MISSION and item is not None:
                    self.events.append(ItemReached(item.seq))
                    self.mission_state = MISSION_STATE_COMPLETE
            delay = self.params["COM_DISARM_LAND"]
            if delay >= 0 and state.t - self._landed_at >= delay:
                self._disarm("auto disarm on land")
                self._landed_at = None
            return True
        return False

    def _idle(self, state: VehicleState) -> Setpoint:
        return Setpoint(target_north=state.north, target_east=state.east, target_alt=0.0, cruise_speed=0.0,
                        horizontal=False, descent_rate_max=self.params["MPC_LAND_SPEED"])

    def _limits_kwargs(self) -> dict:
        return {"climb_rate_max": self.params["MPC_Z_VEL_MAX_UP"],
                "descent_rate_max": self.params["MPC_Z_VEL_MAX_DN"]}

    def _fly_takeoff(self, state: VehicleState) -> Setpoint:
        hold = self._hold or _Target(state.north, state.east, state.alt)
        if state.alt >= self._takeoff_alt - self.params["NAV_MC_ALT_RAD"] * 0.5:
            self.events.append(Text(6, "Takeoff complete"))
            self._enter(FlightMode.LOITER, None)
            self._hold = _Target(hold.north, hold.east, self._takeoff_alt)
            return self._fly_hold(state)
        return Setpoint(target_north=hold.north, target_east=hold.east, target_alt=self._takeoff_alt,
                        cruise_speed=0.0, horizontal=False, climb_rate_max=self.params["MPC_TKO_SPEED"])

    def _fly_hold(self, state: VehicleState) -> Setpoint:
        if state.on_ground:
            return self._idle(state)
        hold = self._hold or _Target(state.north, state.east, state.alt)
        self._hold = hold
        return Setpoint(target_north=hold.north, target_east=hold.east, target_alt=hold.alt,
                        cruise_speed=self.cruise_speed, **self._limits_kwargs())

    def _landing_descent_rate(self, alt: float) -> float:
        fast, slow = self.params["MPC_Z_VEL_MAX_DN"], self.params["MPC_LAND_SPEED"]
        alt1, alt2 = self.params["MPC_LAND_ALT1"], self.params["MPC_LAND_ALT2"]
        if alt >= alt1:
            return fast
        if alt <= alt2 or alt1 <= alt2:
            return slow
        return slow + (fast - slow) * (alt - alt2) / (alt1 - alt2)

    def _descend(self, state: VehicleState, north: float, east: float) -> Setpoint:
        """Fly to (north, east) at the current altitude, then descend there to the ground."""
        if math.hypot(north - state.north, east - state.east) > self.params["NAV_ACC_RAD"]:
            return Setpoint(target_north=north, target_east=east, target_alt=state.alt,
                            cruise_speed=self.cruise_speed, **self._limits_kwargs())
        # Descend toward a point below ground so the climb-rate limit, not the altitude gain, sets the rate.
        rate = self._landing_descent_rate(state.alt)
        return Setpoint(target_north=north, target_east=east, target_alt=-5.0, cruise_speed=self.cruise_speed,
                        climb_rate_max=0.0, descent_rate_max=rate)

    def _fly_rtl(self, state: VehicleState) -> Setpoint:
        to_home = math.hypot(self.home_north - state.north, self.home_east - state.east)
        if self._rtl_phase == "climb":
            return_alt = self.params["RTL_RETURN_ALT"] if to_home > self.params["RTL_MIN_DIST"] else state.alt
            target = max(state.alt, return_alt)
            self._hold = _Target(state.north, state.east, target)
            self._rtl_phase = "return"
            self.events.append(Text(6, "RTL: climbing to return altitude" if target > state.alt + 0.5
                                    else "RTL: returning at current altitude"))
        hold = self._hold or _Target(state.north, state.east, state.alt)
        if self._rtl_phase == "return":
            if state.alt < hold.alt - self.params["NAV_MC_ALT_RAD"]:
                return Setpoint(target_north=state.north, target_east=state.east, target_alt=hold.alt,
                                cruise_speed=0.0, horizontal=False, **self._limits_kwargs())
            if to_home > self.params["NAV_ACC_RAD"] * 0.5:
                return Setpoint(target_north=self.home_north, target_east=self.home_east, target_alt=hold.alt,
                                cruise_speed=self.cruise_speed, **self._limits_kwargs())
            self._rtl_phase = "land"
            self.events.append(Text(6, "RTL: landing at home"))
        return self._descend(state, self.home_north, self.home_east)

    # -- missions in flight ------------------------------------------------------------------------------
    def _advance(self, state: VehicleState) -> None:
        """The current item is done: report it and move to the next (or finish the mission)."""
        item = self._current_item()
        if item is not None:
            self.events.append(ItemReached(item.seq))
        if self.current_seq + 1 >= len(self.mission):
            self.mission_state = MISSION_STATE_COMPLETE
            self.events.append(Text(6, "Mission finished, loitering"))
            self._enter(FlightMode.LOITER, state)
            return
        self._set_current(self.current_seq + 1, announce=True)

    def _next_nav_turn_speed(self, state: VehicleState, index: int, here: tuple[float, float, float],
                             came_from: tuple[float, float], radius: float) -> float:
        """The speed allowed at waypoint `index` given the turn toward the next positional item."""
        for item in self.mission[index + 1:]:
            if item.command == DO_JUMP:
                return 0.0
            if item.command >= 100:
                continue  # DO_ / CONDITION_ items take no time: look past them
            if item.command != NAV_WAYPOINT:
                return 0.0
            nxt = self._item_local(item, state)
            heading_in = math.atan2(here[1] - came_from[1], here[0] - came_from[0])
            heading_out = math.atan2(nxt[1] - here[1], nxt[0] - here[0])
            next_leg = math.hypot(nxt[0] - here[0], nxt[1] - here[1])
            if next_leg < 0.1:
                return 0.0
            # As PX4: the turn's centripetal acceleration is MPC_XY_TRAJ_P of MPC_ACC_HOR (the jerk limit
            # allows no instant line-to-arc transition), and the vehicle must still be able to stop
            # within the next leg.
            acc = self.params["MPC_ACC_HOR"]
            turn = corner_speed(wrap_pi(heading_out - heading_in), acc_hor=self.params["MPC_XY_TRAJ_P"] * acc,
                                acceptance_radius=radius, cruise=self.cruise_speed)
            return min(turn, math.sqrt(2.0 * 0.5 * acc * next_leg))
        return 0.0

    def _previous_position(self, state: VehicleState) -> tuple[float, float] | None:
        for item in reversed(self.mission[: self.current_seq]):
            if item.command in (NAV_WAYPOINT, NAV_LOITER_TIME, NAV_LOITER_UNLIM) and not (item.x == 0 and item.y == 0):
                local = self._item_local(item, state)
                return local[0], local[1]
        return None

    def _fly_mission(self, state: VehicleState) -> Setpoint:
        # Like PX4, a mission started on the ground takes off vertically first.
        if state.on_ground:
            self._mission_climb = True
        if self._mission_climb and state.alt < self.params["MIS_TAKEOFF_ALT"] - 0.3:
            hold = self._hold or _Target(state.north, state.east, 0.0)
            self._hold = hold
            return Setpoint(target_north=hold.north, target_east=hold.east,
                            target_alt=self.params["MIS_TAKEOFF_ALT"], cruise_speed=0.0, horizontal=False,
                            climb_rate_max=self.params["MPC_TKO_SPEED"])
        self._mission_climb = False
        for _ in range(len(self.mission) + 1):  # non-positional items complete at once
            item = self._current_item()
            if item is None:
                self._enter(FlightMode.LOITER, state)
                return self._fly_hold(state)
            setpoint = self._fly_item(item, state)
            if setpoint is not None:
                return setpoint
            if self.mode != FlightMode.MISSION:
                return self._fly_hold(state)
        return self._fly_hold(state)

    def _fly_item(self, item: MissionItem, state: VehicleState) -> Setpoint | None:
        """The setpoint for the current item, or None when the item completed in this step."""
        command = item.command
        if command == DO_CHANGE_SPEED:
            self.change_speed(int(item.param1), item.param2)
            self._advance(state)
            return None
        if command == DO_JUMP:
            done = self._jump_counts.get(item.seq, 0)
            repeat = int(item.param2)
            target = int(item.param1)
            self.events.append(ItemReached(item.seq))
            if (repeat < 0 or done < repeat) and 0 <= target < len(self.mission):
                self._jump_counts[item.seq] = done + 1
                self._set_current(target, announce=True)
            elif self.current_seq + 1 < len(self.mission):
                self._set_current(self.current_seq + 1, announce=True)
            else:
                self.mission_state = MISSION_STATE_COMPLETE
                self._enter(FlightMode.LOITER, state)
            return None
        if command == NAV_DELAY:
            if self._wait_until is None:
                self._wait_until = state.t + max(0.0, item.param1)
            if state.t >= self._wait_until:
                self._advance(state)
                return None
            return self._fly_hold(state)
        if command == NAV_TAKEOFF:
            target_alt = self._item_local(item, state)[2]
            if state.alt >= target_alt - self.params["NAV_MC_ALT_RAD"]:
                self._advance(state)
                self._hold = _Target(state.north, state.east, max(state.alt, target_alt))
                return None
            hold = self._hold or _Target(state.north, state.east, target_alt)
            return Setpoint(target_north=hold.north, target_east=hold.east, target_alt=target_alt,
                            cruise_speed=0.0, horizontal=False, climb_rate_max=self.params["MPC_TKO_SPEED"])
        if command == NAV_LAND:
            north, east, _ = self._item_local(item, state)
            self._reached_current = math.hypot(north - state.north, east - state.east) <= self.params["NAV_ACC_RAD"]
            return self._descend(state, north, east)
        if command == NAV_RETURN_TO_LAUNCH:
            self._reached_current = True
            if not self._rtl_phase:
                self._rtl_phase = "climb"
            return self._fly_rtl(state)
        if command in (NAV_WAYPOINT, NAV_LOITER_TIME, NAV_LOITER_UNLIM):
            return self._fly_waypoint(item, state)
        if command < 100:
            self.events.append(Text(4, f"Mission item {item.seq}: command {command} not supported, skipped"))
        self._advance(state)  # DO_* / CONDITION_* items without an effect here: done at once
        return None

    def _fly_waypoint(self, item: MissionItem, state: VehicleState) -> Setpoint | None:
        north, east, alt = self._item_local(item, state)
        came_from = self._previous_position(state)
        hold_s = item.param1 if item.command in (NAV_WAYPOINT, NAV_LOITER_TIME) else math.inf
        if item.command == NAV_WAYPOINT:
            hold_s = max(0.0, item.param1) if math.isfinite(item.param1) else 0.0
        radius = item.param2 if item.command == NAV_WAYPOINT and math.isfinite(item.param2) and item.param2 > 0 \
            else self.params["NAV_ACC_RAD"]
        yaw = math.radians(item.param4) if item.command == NAV_WAYPOINT and math.isfinite(item.param4) else None
        distance = math.hypot(north - state.north, east - state.east)
        if not self._reached_current and distance <= radius and abs(alt - state.alt) <= self.params["NAV_MC_ALT_RAD"]:
            self._reached_current = True
            if hold_s > 0:
                self._wait_until = state.t + hold_s if math.isfinite(hold_s) else math.inf
                self.events.append(ItemReached(item.seq))
        if self._reached_current:
            if self._wait_until is None:
                self._advance(state)
                return None
            if state.t >= self._wait_until:
                # The reached event went out on arrival; move on without repeating it.
                if self.current_seq + 1 >= len(self.mission):
                    self.mission_state = MISSION_STATE_COMPLETE
                    self._enter(FlightMode.LOITER, state)
                    return self._fly_hold(state)
                self._set_current(self.current_seq + 1, announce=True)
                return None
            return Setpoint(target_north=north, target_east=east, target_alt=alt, cruise_speed=self.cruise_speed,
                            yaw=yaw, **self._limits_kwargs())
        at_target = 0.0
        if hold_s <= 0:
            at_target = self._next_nav_turn_speed(state, self.current_seq, (north, east, alt),
                                                  came_from or (state.north, state.east), radius)
        return Setpoint(target_north=north, target_east=east, target_alt=alt, cruise_speed=self.cruise_speed,
                        speed_at_target=at_target, acceptance_radius=radius, line_start=came_from, yaw=yaw,
                        **self._limits_kwargs())
