"""The navigator's flight modes, one class per mode as in PX4's navigator (src/modules/navigator: takeoff.cpp,
loiter.cpp, land.cpp, rtl.cpp; mission.cpp is mission_mode.py), on a shared base with the setpoint helpers
(PX4's MissionBlock).

The navigator calls `on_activation` when it switches to a mode (also when it restarts the mode it is in),
`on_active` at every step while the mode flies, for the setpoint of the dynamics step, and
`on_inactivation` when it leaves the mode. The modes share the navigator's state: home, the hold point,
the cruise speed and the event list. Pure: no sockets, no clock (time is the state's `t`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

from sitl_bridge.vehicle.dynamics import PhysicalState, Setpoint
from sitl_bridge.vehicle.events import Text
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.params import ParamStore

if TYPE_CHECKING:
    from sitl_bridge.vehicle.navigator import Navigator

LANDING_TARGET_ALT_M = -5.0  # descend toward a point below ground: the descent-rate limit sets the rate


@dataclass
class Target:
    """A point to hold: metres north / east of the boot position, metres above home."""

    north: float
    east: float
    alt: float

    @classmethod
    def here(cls, state: PhysicalState) -> Target:
        return cls(state.north, state.east, state.alt)


def idle_setpoint(state: PhysicalState, params: ParamStore) -> Setpoint:
    """On the ground, disarmed or landed: stay where it is, never climb."""
    return Setpoint(
        target_north=state.north,
        target_east=state.east,
        target_alt=0.0,
        cruise_speed=0.0,
        horizontal=False,
        descent_rate_max=params["MPC_LAND_SPEED"],
    )


class NavigatorMode:
    """One flight mode of the navigator (PX4's NavigatorMode)."""

    flight_mode: ClassVar[FlightMode]

    def __init__(self, navigator: Navigator):
        self.navigator = navigator

    @property
    def params(self) -> ParamStore:
        return self.navigator.params

    def on_activation(self, state: PhysicalState | None) -> None:
        """The navigator switched to this mode (state: None when the switch happens between steps)."""

    def on_active(self, state: PhysicalState) -> Setpoint:
        """One step in this mode: the setpoint for the dynamics."""
        raise NotImplementedError

    def on_inactivation(self) -> None:
        """The navigator left this mode for another."""

    @property
    def is_landing(self) -> bool:
        """In the final descent: what EXTENDED_SYS_STATE reports as LANDING, where touch-down ends a flight."""
        return False

    def on_touchdown(self) -> None:
        """The commander detected the touch-down that ends this mode's landing."""


class MissionBlock(NavigatorMode):
    """The setpoints that the modes share: hold a point, fly to a point and descend there."""

    def rate_limits(self) -> dict[str, float]:
        return {
            "climb_rate_max": self.params["MPC_Z_VEL_MAX_UP"],
            "descent_rate_max": self.params["MPC_Z_VEL_MAX_DN"],
        }

    def hold_setpoint(self, state: PhysicalState) -> Setpoint:
        """Hold the navigator's hold point (where the vehicle is, if none)."""
        if state.on_ground:
            return idle_setpoint(state, self.params)
        navigator = self.navigator
        hold = navigator.hold or Target.here(state)
        navigator.hold = hold
        return Setpoint(
            target_north=hold.north,
            target_east=hold.east,
            target_alt=hold.alt,
            cruise_speed=navigator.cruise_speed,
            **self.rate_limits(),
        )

    def landing_descent_rate(self, alt: float) -> float:
        """PX4's landing slow-down: MPC_Z_VEL_MAX_DN above MPC_LAND_ALT1, MPC_LAND_SPEED below ALT2."""
        fast, slow = self.params["MPC_Z_VEL_MAX_DN"], self.params["MPC_LAND_SPEED"]
        alt1, alt2 = self.params["MPC_LAND_ALT1"], self.params["MPC_LAND_ALT2"]
        if alt >= alt1:
            return fast
        if alt <= alt2 or alt1 <= alt2:
            return slow
        return slow + (fast - slow) * (alt - alt2) / (alt1 - alt2)

    def descend_setpoint(self, state: PhysicalState, north: float, east: float) -> Setpoint:
        """Fly to (north, east) at the current altitude, then descend there to the ground."""
        cruise = self.navigator.cruise_speed
        if math.hypot(north - state.north, east - state.east) > self.params["NAV_ACC_RAD"]:
            return Setpoint(
                target_north=north,
                target_east=east,
                target_alt=state.alt,
                cruise_speed=cruise,
                **self.rate_limits(),
            )
        return Setpoint(
            target_north=north,
            target_east=east,
            target_alt=LANDING_TARGET_ALT_M,
            cruise_speed=cruise,
            climb_rate_max=0.0,
            descent_rate_max=self.landing_descent_rate(state.alt),
        )


class TakeoffMode(MissionBlock):
    """AUTO.TAKEOFF: climb vertically to the take-off altitude, then hold there (AUTO.LOITER)."""

    flight_mode = FlightMode.TAKEOFF

    def __init__(self, navigator: Navigator):
        super().__init__(navigator)
        self.altitude = 0.0  # m above home of the last take-off

    def on_active(self, state: PhysicalState) -> Setpoint:
        navigator = self.navigator
        hold = navigator.hold or Target.here(state)
        if state.alt >= self.altitude - self.params["NAV_MC_ALT_RAD"] * 0.5:
            navigator.events.append(Text.info("Takeoff complete"))
            navigator.activate(FlightMode.LOITER, None)
            navigator.hold = Target(hold.north, hold.east, self.altitude)
            return self.hold_setpoint(state)
        return Setpoint(
            target_north=hold.north,
            target_east=hold.east,
            target_alt=self.altitude,
            cruise_speed=0.0,
            horizontal=False,
            climb_rate_max=self.params["MPC_TKO_SPEED"],
        )


class LoiterMode(MissionBlock):
    """AUTO.LOITER: hold the hold point (where the mode began, or a DO_REPOSITION target)."""

    flight_mode = FlightMode.LOITER

    def on_active(self, state: PhysicalState) -> Setpoint:
        return self.hold_setpoint(state)


class LandMode(MissionBlock):
    """AUTO.LAND: descend where the vehicle is."""

    flight_mode = FlightMode.LAND

    def on_active(self, state: PhysicalState) -> Setpoint:
        return self.descend_setpoint(state, state.north, state.east)

    @property
    def is_landing(self) -> bool:
        return True


class RtlMode(MissionBlock):
    """AUTO.RTL: climb to RTL_RETURN_ALT (unless within RTL_MIN_DIST of home), fly home, land there.
    The mission's RETURN_TO_LAUNCH item switches the vehicle to this mode, as in PX4."""

    flight_mode = FlightMode.RTL

    def __init__(self, navigator: Navigator):
        super().__init__(navigator)
        self.phase = ""  # "" (not started), "climb", "return", "land"

    def on_activation(self, state: PhysicalState | None) -> None:
        self.phase = "climb"

    @property
    def is_landing(self) -> bool:
        return self.phase == "land"

    def on_active(self, state: PhysicalState) -> Setpoint:
        navigator, params = self.navigator, self.params
        home_north, home_east = navigator.home_north, navigator.home_east
        to_home = math.hypot(home_north - state.north, home_east - state.east)
        if self.phase == "climb":
            return_alt = params["RTL_RETURN_ALT"] if to_home > params["RTL_MIN_DIST"] else state.alt
            target = max(state.alt, return_alt)
            navigator.hold = Target(state.north, state.east, target)
            self.phase = "return"
            navigator.events.append(
                Text.info(
                    "RTL: climbing to return altitude"
                    if target > state.alt + 0.5
                    else "RTL: returning at current altitude"
                )
            )
        hold = navigator.hold or Target.here(state)
        if self.phase == "return":
            if state.alt < hold.alt - params["NAV_MC_ALT_RAD"]:
                return Setpoint(
                    target_north=state.north,
                    target_east=state.east,
                    target_alt=hold.alt,
                    cruise_speed=0.0,
                    horizontal=False,
                    **self.rate_limits(),
                )
            if to_home > params["NAV_ACC_RAD"] * 0.5:
                return Setpoint(
                    target_north=home_north,
                    target_east=home_east,
                    target_alt=hold.alt,
                    cruise_speed=navigator.cruise_speed,
                    **self.rate_limits(),
                )
            self.phase = "land"
            navigator.events.append(Text.info("RTL: landing at home"))
        return self.descend_setpoint(state, home_north, home_east)
