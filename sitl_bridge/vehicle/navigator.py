"""The navigator, as PX4's (src/modules/navigator): it keeps the state its flight modes share (home, the
hold point, the cruise speed, the mission), switches between the modes, and runs the active one each step.

Which mode may fly, and when, is the commander's decision (commander.py); the navigator executes it. Pure:
it reads the vehicle state and the parameters and returns the setpoint for the dynamics step; what
happened (item reached, current item changed, text, mode changed) goes to `events` for the protocol layer.
No sockets, no clock: time is the state's `t`.
"""

from __future__ import annotations

import math

from mission.geodesy import LocalFrame
from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.dynamics import PhysicalState, Setpoint
from sitl_bridge.vehicle.events import Event, ModeChanged, Text
from sitl_bridge.vehicle.feasibility import mission_rejection
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.geofence import Geofence
from sitl_bridge.vehicle.mission_item import MissionItem
from sitl_bridge.vehicle.mission_mode import MissionMode
from sitl_bridge.vehicle.modes import LandMode, LoiterMode, NavigatorMode, RtlMode, TakeoffMode, Target
from sitl_bridge.vehicle.params import ParamStore
from sitl_bridge.vehicle.px4_profile import DEFAULT_PROFILE, Px4Profile

MAX_RANGE_M = 20_000.0  # a target farther from home than this is refused
MAX_ALT_M = 500.0  # nor above this (m above home)

SPEED_RESET = -1.0  # DO_CHANGE_SPEED param2: back to the default (MPC_XY_CRUISE) at once


class Navigator:
    def __init__(
        self, params: ParamStore, frame: LocalFrame, home_amsl: float, profile: Px4Profile = DEFAULT_PROFILE
    ):
        self.params = params
        self.profile = profile
        self.frame = frame  # the local frame of the boot position; home is a point in it
        self.home_amsl = home_amsl
        self.home_north = 0.0
        self.home_east = 0.0
        self.speed_override: float | None = None  # a DO_CHANGE_SPEED (command or mission item) in force
        # A DO_CHANGE_SPEED that takes effect at the next waypoint: a speed, or None (back to the default).
        self.pending_speed: tuple[float | None] | None = None
        self.fence: Geofence | None = None
        self.landed = True  # the commander's land detector, for the feasibility check
        self.hold: Target | None = None  # the point the hold, take-off and return setpoints use
        self.events: list[Event] = []
        self.takeoff_mode = TakeoffMode(self)
        self.mission_mode = MissionMode(self)
        self._modes: dict[FlightMode, NavigatorMode] = {
            mode.flight_mode: mode
            for mode in (
                self.takeoff_mode,
                LoiterMode(self),
                self.mission_mode,
                RtlMode(self),
                LandMode(self),
            )
        }
        self.mode = FlightMode.LOITER

    # -- what the protocol layer reports ---------------------------------------------------------------
    @property
    def cruise_speed(self) -> float:
        speed = self.speed_override if self.speed_override is not None else self.params["MPC_XY_CRUISE"]
        return min(speed, self.params["MPC_XY_VEL_MAX"])

    @property
    def mission(self) -> list[MissionItem]:
        return self.mission_mode.items

    @property
    def current_seq(self) -> int:
        return self.mission_mode.current_seq

    @property
    def mission_state(self) -> int:
        """MISSION_CURRENT.mission_state (MISSION_STATE)."""
        return self.mission_mode.mission_state

    @property
    def is_landing(self) -> bool:
        return self._modes[self.mode].is_landing

    # -- modes -----------------------------------------------------------------------------------------
    def activate(self, mode: FlightMode, state: PhysicalState | None) -> None:
        """Switch to `mode`, or restart it: as PX4, the cruise speed resets and the hold point becomes where
        the vehicle is (state None: keep the hold point)."""
        new = self._modes.get(mode)
        if new is None:
            raise ValueError(f"the navigator has no {mode.name} mode; the commander must not ask for one")
        previous = self.mode
        self.mode = mode
        self.speed_override = None
        self.pending_speed = None
        if state is not None:
            self.hold = Target.here(state)
        if mode != previous:
            self._modes[previous].on_inactivation()
        new.on_activation(state)
        if mode != previous:
            self.events.append(ModeChanged(mode))

    def update(self, state: PhysicalState) -> Setpoint:
        """One step of the active mode."""
        return self._modes[self.mode].on_active(state)

    def touched_down(self) -> None:
        self._modes[self.mode].on_touchdown()

    # -- the mission -----------------------------------------------------------------------------------
    def set_mission(self, items: list[MissionItem]) -> None:
        """A new mission (PX4 checks its feasibility after the upload was ACKed ACCEPTED)."""
        self.mission_mode.load(items, rejection=self._check(items))

    def set_fence(self, items: list[MissionItem]) -> None:
        """A new geofence: the stored mission is checked against it again."""
        self.fence = Geofence.from_items(items, self.frame)
        if self.mission:
            self.mission_mode.valid = self._check(self.mission) is None

    def _check(self, items: list[MissionItem]) -> str | None:
        """PX4's feasibility check; a rejection is announced as PX4 announces it, as a critical STATUSTEXT."""
        if not items:
            return None
        rejection = mission_rejection(
            items,
            takeoff_land_req=int(self.params["MIS_TKO_LAND_REQ"]),
            landed=self.landed,
            fence=self.fence,
            frame=self.frame,
        )
        if rejection is not None:
            self.events.append(Text.critical(rejection))
        return rejection

    def fence_breached(self, state: PhysicalState) -> bool:
        return self.fence is not None and not self.fence.contains(state.north, state.east)

    def set_current(self, seq: int) -> bool:
        return self.mission_mode.set_current(seq)

    def start_mission(self, state: PhysicalState, first: int = -1) -> None:
        self.mission_mode.restart_at(first)
        self.activate(FlightMode.MISSION, state)

    # -- requests the modes carry out (each returns a MAV_RESULT) ------------------------------------
    def change_speed(self, speed_type: int, speed: float) -> int:
        """DO_CHANGE_SPEED as PX4 (navigator_main.cpp, mission_block.cpp): a positive ground speed (type 1)
        applies at once; a positive speed of another type (air, climb, descent) sets the horizontal speed
        from the next waypoint on; -1 resets to MPC_XY_CRUISE at once; 0, another negative value or NaN
        resets it at the next waypoint. Always ACCEPTED."""
        if math.isfinite(speed) and speed > 0.0:
            speed = min(speed, self.params["MPC_XY_VEL_MAX"])
            if speed_type == mavlink.SPEED_TYPE_GROUNDSPEED:
                self.speed_override, self.pending_speed = speed, None
            else:
                self.pending_speed = (speed,)
        elif speed == SPEED_RESET:
            self.speed_override, self.pending_speed = None, None
        else:
            self.pending_speed = (None,)
        return mavlink.MAV_RESULT_ACCEPTED

    def next_waypoint(self) -> None:
        """The mission moved on to its next item: a pending DO_CHANGE_SPEED takes effect."""
        if self.pending_speed is not None:
            self.speed_override, self.pending_speed = self.pending_speed[0], None

    def takeoff(self, state: PhysicalState, alt_amsl: float) -> int:
        """Take off to `alt_amsl` (NaN: MIS_TAKEOFF_ALT above home)."""
        alt = alt_amsl - self.home_amsl if math.isfinite(alt_amsl) else self.params["MIS_TAKEOFF_ALT"]
        if not 0 < alt < MAX_ALT_M:
            self.events.append(Text.warning("Takeoff denied: altitude out of range"))
            return mavlink.MAV_RESULT_DENIED
        self.takeoff_mode.altitude = max(1.0, alt)
        self.activate(FlightMode.TAKEOFF, state)
        return mavlink.MAV_RESULT_ACCEPTED

    def reposition(self, state: PhysicalState, lat: float, lon: float, alt_amsl: float, speed: float) -> int:
        """DO_REPOSITION (MAVSDK goto_location): hold at a new point (NaN lat/lon or altitude: keep it)."""
        if not (math.isnan(lat) and math.isnan(lon)) and not self._reachable(lat, lon):
            self.events.append(Text.warning("Reposition denied: target out of range"))
            return mavlink.MAV_RESULT_DENIED
        if not math.isnan(alt_amsl) and not -100 < alt_amsl - self.home_amsl < MAX_ALT_M:
            return mavlink.MAV_RESULT_DENIED  # NaN keeps the altitude; anything else must be a sane one
        north, east = (
            (state.north, state.east)
            if not (math.isfinite(lat) and math.isfinite(lon))
            else self.frame.wgs84_to_ned(lat, lon)
        )
        alt = alt_amsl - self.home_amsl if math.isfinite(alt_amsl) else state.alt
        self.activate(FlightMode.LOITER, state)
        self.hold = Target(float(north), float(east), max(1.0, alt))
        if math.isfinite(speed) and speed > 0:
            self.speed_override = min(speed, self.params["MPC_XY_VEL_MAX"])
        return mavlink.MAV_RESULT_ACCEPTED

    def set_home(
        self,
        state: PhysicalState,
        lat: float | None = None,
        lon: float | None = None,
        alt_amsl: float | None = None,
    ) -> int:
        """DO_SET_HOME: here (no lat/lon), or at a point (altitude NaN or None: keep it)."""
        if lat is not None and lon is not None and not self._reachable(lat, lon):
            return mavlink.MAV_RESULT_DENIED
        if alt_amsl is not None and not math.isfinite(alt_amsl):
            alt_amsl = None
        if lat is None or lon is None:
            self.home_north, self.home_east = state.north, state.east
            self.home_amsl = self.home_amsl + state.alt if alt_amsl is None else alt_amsl
        else:
            self.home_north, self.home_east = (float(v) for v in self.frame.wgs84_to_ned(lat, lon))
            if alt_amsl is not None:
                self.home_amsl = alt_amsl
        self.mission_mode.forget_positions()
        return mavlink.MAV_RESULT_ACCEPTED

    def _reachable(self, lat: float, lon: float) -> bool:
        """WGS84 coordinates within MAX_RANGE_M of home (farther is a mistake, not a destination)."""
        if not (math.isfinite(lat) and math.isfinite(lon) and -90 <= lat <= 90 and -180 <= lon <= 180):
            return False
        north, east = self.frame.wgs84_to_ned(lat, lon)
        return bool(math.hypot(north - self.home_north, east - self.home_east) <= MAX_RANGE_M)
