"""The commander, as PX4's (src/modules/commander): arming and disarming, the failsafes, landing detection
with auto-disarm, and which flight mode a command may start; the navigator then flies it.

Failsafes as PX4's failsafe framework (commander/failsafe/failsafe.cpp): RC loss (NAV_RCL_ACT, only if RC
was present at arming), geofence breach (GF_ACTION), battery (COM_LOW_BAT_ACT: by default it only warns),
and the loss of the position estimate (GPS lost for longer than EKF2_NOAID_TOUT: land). An action other
than Hold is preceded by COM_FAIL_ACT_T seconds of Hold; during a failsafe HEARTBEAT says MAV_STATE_CRITICAL.

Commands return a MAV_RESULT for the COMMAND_ACK and leave their STATUSTEXT in the navigator's event list,
so that the protocol layer announces everything in the order it happened. Pure: no sockets, no clock.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.dynamics import PhysicalState, Setpoint
from sitl_bridge.vehicle.events import Disarmed, Event, Landed, Text
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.modes import idle_setpoint
from sitl_bridge.vehicle.navigator import Navigator
from sitl_bridge.vehicle.params import ParamStore

LIFT_OFF_ALT_M = 0.3  # above this, the vehicle has taken off
LANDED_ALT_M = 0.1  # below this, a normal disarm is allowed

# What NAV_RCL_ACT / GF_ACTION / the battery levels ask for, as modes the navigator flies.
RC_LOSS_ACTIONS = {1: FlightMode.LOITER, 2: FlightMode.RTL, 3: FlightMode.LAND}
GEOFENCE_ACTIONS = {2: FlightMode.LOITER, 3: FlightMode.RTL, 5: FlightMode.LAND}
ACTION_WORDS = {FlightMode.LOITER: "holding", FlightMode.RTL: "returning", FlightMode.LAND: "landing"}
RCL_EXCEPT_MISSION = 1  # COM_RCL_EXCEPT bit 0: no RC-loss action in AUTO.MISSION


@dataclass
class Failsafe:
    cause: str  # e.g. "RC loss"
    action: FlightMode
    act_at: float  # simulated time of the action (after the COM_FAIL_ACT_T hold)
    acted: bool = False


class Commander:
    def __init__(self, params: ParamStore, navigator: Navigator):
        self.params = params
        self.navigator = navigator
        self.armed = False
        self.takeoff_time: float | None = None  # simulated time of the last lift-off
        self.flights: list[tuple[float, float]] = []  # (lift-off, touch-down) per flight
        self._armed_at = 0.0
        self._took_off = False
        self._landed_at: float | None = None
        self._battery_level = 0  # 0 fine, 1 low, 2 critical, 3 emergency (what was announced)
        self._critical_battery = False
        self.failsafe: Failsafe | None = None
        self._rc_at_arming = False
        self._rc_signal = False  # an RC link with signal (as of the last update)
        self._rc_lost_since: float | None = None
        self._rc_announced = False
        self._gps_lost_since: float | None = None
        self._gps_announced = False
        self._outside_fence = False

    def _say(self, event: Event) -> None:
        self.navigator.events.append(event)

    # -- what the protocol layer reports ---------------------------------------------------------------
    def landed_state(self, state: PhysicalState) -> int:
        """EXTENDED_SYS_STATE.landed_state (MAV_LANDED_STATE)."""
        if state.on_ground or not self.armed:
            on_ground = state.alt <= 0.05
            return mavlink.MAV_LANDED_STATE_ON_GROUND if on_ground else mavlink.MAV_LANDED_STATE_IN_AIR
        if self.navigator.is_landing:
            return mavlink.MAV_LANDED_STATE_LANDING
        if state.climb > 0.2 and state.alt < self.navigator.takeoff_mode.altitude - 0.5:
            return mavlink.MAV_LANDED_STATE_TAKEOFF
        return mavlink.MAV_LANDED_STATE_IN_AIR

    def idle_on_ground(self, state: PhysicalState) -> bool:
        """On the ground with nothing under way: disarmed, or armed with no take-off begun and no timer running
        (no preflight auto-disarm, no landing's auto-disarm). Nothing here changes until a command comes."""
        if not state.on_ground:
            return False
        if not self.armed:
            return True
        return (
            not self._took_off
            and self.params["COM_DISARM_PRFLT"] <= 0
            and self.navigator.mode not in (FlightMode.TAKEOFF, FlightMode.MISSION)
        )

    # -- arming ----------------------------------------------------------------------------------------
    @property
    def in_failsafe(self) -> bool:
        """What HEARTBEAT reports as MAV_STATE_CRITICAL."""
        return self.failsafe is not None

    def arm(self, state: PhysicalState, *, has_fix: bool, force: bool = False) -> int:
        if self.armed:
            return mavlink.MAV_RESULT_ACCEPTED
        if not force and not has_fix:
            self._say(Text.warning("Arming denied: no position fix yet"))
            return mavlink.MAV_RESULT_DENIED
        if not force and self._critical_battery:
            self._say(Text.warning("Arming denied: battery critical"))
            return mavlink.MAV_RESULT_DENIED
        self.armed = True
        self._rc_at_arming = self._rc_lost_since is None and self._rc_signal
        self._armed_at = state.t
        self._took_off = False
        self._landed_at = None
        self._say(Text.info("Armed by external command"))
        return mavlink.MAV_RESULT_ACCEPTED

    def disarm(self, state: PhysicalState, *, force: bool = False) -> int:
        if not self.armed:
            return mavlink.MAV_RESULT_ACCEPTED
        if not force and state.alt > LANDED_ALT_M:
            self._say(Text.warning("Disarming denied: not landed"))
            return mavlink.MAV_RESULT_DENIED
        self._disarm("external command")
        return mavlink.MAV_RESULT_ACCEPTED

    def _disarm(self, reason: str) -> None:
        self.armed = False
        self._took_off = False
        self.failsafe = None
        self._say(Disarmed(reason))
        self._say(Text.info(f"Disarmed by {reason}"))

    # -- mode arbitration ------------------------------------------------------------------------------
    def takeoff(self, state: PhysicalState, alt_amsl: float = math.nan) -> int:
        if not self.armed:
            self._say(Text.warning("Takeoff denied: disarm and arm first"))
            return mavlink.MAV_RESULT_DENIED
        # Idempotent, as MAVLink asks: a take-off resent because its ack was lost must not fail the flight
        # nor pull a vehicle that has moved on (mission, hold) back into AUTO.TAKEOFF.
        if (state.alt > 0.5 and self._took_off) or self.navigator.mode == FlightMode.TAKEOFF:
            return mavlink.MAV_RESULT_ACCEPTED
        return self.navigator.takeoff(state, alt_amsl)

    def set_mode(self, mode: FlightMode, state: PhysicalState) -> int:
        """A mode the navigator flies (the protocol layer refuses the manual ones before asking)."""
        if mode == FlightMode.MISSION and not self.navigator.mission:
            self._say(Text.warning("Mission mode denied: no mission"))
            return mavlink.MAV_RESULT_DENIED
        if mode == FlightMode.TAKEOFF:
            return self.takeoff(state)
        if mode == self.navigator.mode:
            # PX4 re-enters nothing for the mode it is in (navigator_main.cpp resets only on a new mode), so a
            # DO_SET_MODE resent after a lost ack keeps the commanded speed and the hold point.
            return mavlink.MAV_RESULT_ACCEPTED
        self.navigator.activate(mode, state)
        return mavlink.MAV_RESULT_ACCEPTED

    def mission_start(self, state: PhysicalState, first: int = -1) -> int:
        if not self.navigator.mission:
            return mavlink.MAV_RESULT_DENIED
        self.navigator.start_mission(state, first)
        return mavlink.MAV_RESULT_ACCEPTED

    def return_to_launch(self, state: PhysicalState) -> int:
        if not self.armed or state.on_ground:
            return mavlink.MAV_RESULT_DENIED
        self.navigator.activate(FlightMode.RTL, state)
        return mavlink.MAV_RESULT_ACCEPTED

    def land(self, state: PhysicalState) -> int:
        if not self.armed:
            return mavlink.MAV_RESULT_DENIED
        self.navigator.activate(FlightMode.LAND, state)
        return mavlink.MAV_RESULT_ACCEPTED

    def reposition(self, state: PhysicalState, lat: float, lon: float, alt_amsl: float, speed: float) -> int:
        if not self.armed or state.on_ground:
            return mavlink.MAV_RESULT_DENIED
        return self.navigator.reposition(state, lat, lon, alt_amsl, speed)

    # -- the per-step logic ----------------------------------------------------------------------------
    def update(
        self,
        state: PhysicalState,
        *,
        battery_fraction: float = 1.0,
        rc_signal: bool | None = None,
        gps: bool = True,
    ) -> Setpoint:
        """Failsafes, lift-off and touch-down against the state, then the navigator's setpoint.
        `rc_signal`: None without an RC link, else whether its signal is there; `gps`: a GPS fix."""
        self.navigator.landed = not (self.armed and self._took_off)
        if state.alt > LIFT_OFF_ALT_M and self.armed and not self._took_off:
            self._took_off = True
            self.takeoff_time = state.t
        self._battery(state, battery_fraction)
        self._rc(state, rc_signal)
        self._gps(state, gps)
        self._geofence(state)
        self._run_failsafe(state)
        if not self.armed:
            return idle_setpoint(state, self.params)
        if self._check_landed(state):
            return idle_setpoint(state, self.params)
        prflt = self.params["COM_DISARM_PRFLT"]
        if (
            not self._took_off
            and prflt > 0
            and state.t - self._armed_at > prflt
            and self.navigator.mode not in (FlightMode.TAKEOFF, FlightMode.MISSION)
        ):
            self._disarm("auto preflight disarming")
            return idle_setpoint(state, self.params)
        return self.navigator.update(state)

    # -- failsafes -------------------------------------------------------------------------------------
    def _airborne(self) -> bool:
        return self.armed and self._took_off

    def _trigger(
        self, state: PhysicalState, cause: str, action: FlightMode | None, *, immediate: bool = False
    ) -> None:
        """Start a failsafe: hold for COM_FAIL_ACT_T (unless `immediate`), then `action` (None: warn only)."""
        if action is None or not self._airborne():
            self._say(Text.warning(f"Failsafe warning: {cause}"))
            return
        if self.failsafe is not None and self.failsafe.action in (FlightMode.LAND, action):
            return  # already doing it, or something more final
        if action == FlightMode.LAND and self.navigator.is_landing:
            return
        delay = self.params["COM_FAIL_ACT_T"] if action != FlightMode.LOITER and not immediate else 0.0
        self.failsafe = Failsafe(cause=cause, action=action, act_at=state.t + delay)
        if delay > 0:
            self.navigator.activate(FlightMode.LOITER, state)
            self._say(
                Text.critical(
                    f"Failsafe activated: {cause}, holding, {ACTION_WORDS[action]} in {delay:.0f} s"
                )
            )

    def _run_failsafe(self, state: PhysicalState) -> None:
        failsafe = self.failsafe
        if failsafe is None or failsafe.acted or state.t < failsafe.act_at:
            return
        failsafe.acted = True
        self._say(Text.critical(f"Failsafe activated: {failsafe.cause}, {ACTION_WORDS[failsafe.action]}"))
        self.navigator.activate(failsafe.action, state)  # also a Hold in LOITER: hold here, not at its target

    def _clear(self, cause: str) -> None:
        """The cause went away: the failsafe ends (the mode stays what it became)."""
        if self.failsafe is not None and self.failsafe.cause == cause:
            self.failsafe = None
            self._say(Text.info(f"Failsafe cleared: {cause} resolved"))

    def _rc(self, state: PhysicalState, signal: bool | None) -> None:
        """RC loss: after COM_RC_LOSS_T without signal, NAV_RCL_ACT, if RC was there at arming."""
        self._rc_signal = bool(signal)
        if signal is None or signal:
            if self._rc_lost_since is not None:
                self._rc_lost_since = None
                self._clear("RC loss")
            return
        if self._rc_lost_since is None:
            self._rc_lost_since = state.t
            self._rc_announced = False
        if self._rc_announced or state.t - self._rc_lost_since < self.params["COM_RC_LOSS_T"]:
            return
        self._rc_announced = True
        if not (self.armed and self._rc_at_arming):
            return
        in_mission = self.navigator.mode == FlightMode.MISSION
        if in_mission and int(self.params["COM_RCL_EXCEPT"]) & RCL_EXCEPT_MISSION:
            self._say(Text.warning("Manual control lost"))
            return
        self._trigger(state, "RC loss", RC_LOSS_ACTIONS.get(int(self.params["NAV_RCL_ACT"])))

    def _gps(self, state: PhysicalState, gps: bool) -> None:
        """GPS loss: dead reckoning for EKF2_NOAID_TOUT, then no position: land at once (no hold without one)."""
        if gps:
            if self._gps_lost_since is not None:
                self._gps_lost_since = None
                self._clear("GPS loss")
            return
        if self._gps_lost_since is None:
            self._gps_lost_since = state.t
            self._gps_announced = False
            self._say(Text.warning("GPS lost: dead reckoning"))
        timeout = self.params["EKF2_NOAID_TOUT"] / 1e6
        if self._gps_announced or state.t - self._gps_lost_since < timeout:
            return
        self._gps_announced = True
        if self._airborne():
            self.failsafe = Failsafe(cause="GPS loss", action=FlightMode.LAND, act_at=state.t)
            self._say(Text.critical("Failsafe activated: no global position, landing"))
            self.failsafe.acted = True
            self.navigator.activate(FlightMode.LAND, state)

    def _geofence(self, state: PhysicalState) -> None:
        """A breach of the stored geofence: GF_ACTION (default Hold)."""
        outside = self._airborne() and self.navigator.fence_breached(state)
        if outside == self._outside_fence:
            return
        self._outside_fence = outside
        if not outside:
            self._clear("geofence breach")
            return
        self._say(Text.critical("Geofence breached"))
        action = int(self.params["GF_ACTION"])
        if action != 0:
            self._trigger(state, "geofence breach", GEOFENCE_ACTIONS.get(action))

    def _battery(self, state: PhysicalState, fraction: float) -> None:
        """Warn at BAT_LOW_THR, BAT_CRIT_THR and BAT_EMERGEN_THR; act per COM_LOW_BAT_ACT (0: warn only, 1 return
        at critical, 2 land at emergency, 3 both). Below critical, arming is refused."""
        thresholds = (self.params["BAT_LOW_THR"], self.params["BAT_CRIT_THR"], self.params["BAT_EMERGEN_THR"])
        level = sum(fraction < threshold for threshold in thresholds)
        self._critical_battery = level >= 2
        if level <= self._battery_level:
            return
        self._battery_level = level
        percent = f"{fraction * 100:.0f} % remaining"
        act = int(self.params["COM_LOW_BAT_ACT"])
        if level == 1:
            self._say(Text.warning(f"Low battery level: {percent}"))
        elif level == 2:
            self._say(Text.critical(f"Critical battery level: {percent}"))
        else:
            self._say(Text.critical(f"Emergency battery level: {percent}"))
        if level == 3 and act in (2, 3):
            self._trigger(state, "emergency battery", FlightMode.LAND, immediate=True)  # no time left to wait
        elif level >= 2 and act in (1, 3):
            self._trigger(state, "critical battery", FlightMode.RTL)

    def _check_landed(self, state: PhysicalState) -> bool:
        """Touch-down in a landing phase: report it, and disarm after COM_DISARM_LAND seconds."""
        if not (state.alt <= 0.0 and self._took_off and self.navigator.is_landing):
            return False
        if self._landed_at is None:
            self._landed_at = state.t
            if self.takeoff_time is not None:
                self.flights.append((self.takeoff_time, state.t))
            self._say(Landed())
            self._say(Text.info("Landing detected"))
            self.navigator.touched_down()
        delay = self.params["COM_DISARM_LAND"]
        if delay >= 0 and state.t - self._landed_at >= delay:
            self._disarm("auto disarm on land")
            self._landed_at = None
        return True
