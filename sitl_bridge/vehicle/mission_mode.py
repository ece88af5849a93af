"""AUTO.MISSION: the stored mission, flown item by item as PX4's navigator flies it
(src/modules/navigator/mission_base.cpp, mission.cpp and mission_block.cpp).

Flown: NAV_WAYPOINT (hold time, acceptance radius, yaw), NAV_LOITER_TIME, NAV_LOITER_UNLIM, NAV_TAKEOFF
(vertical from the ground; in the air, to its position like a waypoint), NAV_LAND, NAV_RETURN_TO_LAUNCH
(switches the vehicle to AUTO.RTL), NAV_DELAY, DO_CHANGE_SPEED and DO_JUMP; other DO_ / CONDITION_ items
complete at once, other NAV_ items are skipped with a warning. A waypoint passed without a hold is left
at the speed the turn into the next leg allows. A mission started on the ground takes off vertically to
MIS_TAKEOFF_ALT first. After the last item the vehicle stays in AUTO.MISSION and loiters there; a mission
the feasibility check rejected is not flown (it loiters, or stays on the ground). Pure: no sockets, no clock.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.dynamics import (
    PhysicalState,
    Setpoint,
    corner_speed,
    max_speed_from_distance,
    wrap_pi,
)
from sitl_bridge.vehicle.events import CurrentChanged, ItemReached, Text
from sitl_bridge.vehicle.flight_mode import FlightMode
from sitl_bridge.vehicle.mission_item import MissionItem, int_param
from sitl_bridge.vehicle.modes import MissionBlock, Target, idle_setpoint

if TYPE_CHECKING:
    from sitl_bridge.vehicle.navigator import Navigator

# Frames whose altitudes are above mean sea level (the others are taken as relative to home).
AMSL_FRAMES = (mavlink.MAV_FRAME_GLOBAL, mavlink.MAV_FRAME_GLOBAL_INT)
# Items that fly to a position and may hold there.
POSITION_ITEMS = (
    mavlink.MAV_CMD_NAV_WAYPOINT,
    mavlink.MAV_CMD_NAV_LOITER_TIME,
    mavlink.MAV_CMD_NAV_LOITER_UNLIM,
)


def is_nav_command(command: int) -> bool:
    """NAV_ commands take flight time; DO_ and CONDITION_ ones (numbered above MAV_CMD_NAV_LAST) do not."""
    return command <= mavlink.MAV_CMD_NAV_LAST


def _is_here(item: MissionItem) -> bool:
    """Latitude and longitude 0: 'where the vehicle is' (as PX4 reads them)."""
    return item.x == 0 and item.y == 0


class MissionMode(MissionBlock):
    """The mission, its current item, its MISSION_STATE, and how each item is flown."""

    flight_mode = FlightMode.MISSION

    def __init__(self, navigator: Navigator):
        super().__init__(navigator)
        self.items: list[MissionItem] = []
        self.current_seq = 0
        self.mission_state = mavlink.MISSION_STATE_NO_MISSION
        self._reached_current = False
        self._wait_until: float | None = None  # end of a hold time / loiter time / delay at the current item
        self._jump_counts: dict[int, int] = {}
        self._positions: dict[int, tuple[float, float, float]] = {}
        self._climbing_first = False
        self._launched_here = False  # this activation took off from the ground
        self.valid = True  # passed the feasibility check
        self._told_invalid = False

    # -- the stored mission ----------------------------------------------------------------------------
    def load(self, items: list[MissionItem], rejection: str | None = None) -> None:
        """A new mission replaced the stored one (PX4 restarts at item 0); `rejection`: why the feasibility
        check refused it (it stays stored and is not flown)."""
        self.items = list(items)
        self.valid = rejection is None
        self._told_invalid = False
        self._positions.clear()
        self._jump_counts.clear()
        self.select(0)
        self.mission_state = (
            mavlink.MISSION_STATE_NOT_STARTED
            if self.items and self.valid
            else mavlink.MISSION_STATE_NO_MISSION
        )
        if self.navigator.mode == FlightMode.MISSION and not self.items:
            self.navigator.activate(FlightMode.LOITER, None)

    def set_current(self, seq: int) -> bool:
        if not 0 <= seq < len(self.items):
            return False
        self.select(seq)
        if self.mission_state == mavlink.MISSION_STATE_COMPLETE:
            in_mission = self.navigator.mode == FlightMode.MISSION
            self.mission_state = mavlink.MISSION_STATE_ACTIVE if in_mission else mavlink.MISSION_STATE_PAUSED
        return True

    def restart_at(self, first: int) -> None:
        """Before MISSION_START: begin at `first` if it is an item, at 0 after a completed mission."""
        if 0 <= first < len(self.items):
            self.select(first)
        elif self.mission_state == mavlink.MISSION_STATE_COMPLETE:
            self.select(0)

    def select(self, seq: int) -> None:
        """Make `seq` the current item, not yet reached."""
        self.current_seq = seq
        self._reached_current = False
        self._wait_until = None
        self.navigator.next_waypoint()
        self.navigator.events.append(CurrentChanged(seq))

    def current_item(self) -> MissionItem | None:
        return self.items[self.current_seq] if 0 <= self.current_seq < len(self.items) else None

    def item_position(self, item: MissionItem, state: PhysicalState) -> tuple[float, float, float]:
        """(north, east, alt above home) of a positional item."""
        cached = self._positions.get(item.seq)
        if cached is not None:
            return cached
        navigator = self.navigator
        if _is_here(item):
            north, east = state.north, state.east
        else:
            north, east = navigator.frame.wgs84_to_ned(item.lat, item.lon)
        alt = item.z - navigator.home_amsl if item.frame in AMSL_FRAMES else item.z
        if not math.isfinite(alt):
            alt = state.alt
        result = (float(north), float(east), float(alt))
        if not _is_here(item):
            self._positions[item.seq] = result
        return result

    def forget_positions(self) -> None:
        """Home moved: the altitudes above home change."""
        self._positions.clear()

    # -- the mode --------------------------------------------------------------------------------------
    def on_activation(self, state: PhysicalState | None) -> None:
        self._reached_current = False
        self._wait_until = None
        self._launched_here = False
        self._told_invalid = False
        if not self.valid:
            return
        if self.mission_state != mavlink.MISSION_STATE_COMPLETE:
            self.mission_state = mavlink.MISSION_STATE_ACTIVE
        if self.navigator.profile.resume_replays_speed:
            self._replay_speed()

    def on_inactivation(self) -> None:
        if self.mission_state == mavlink.MISSION_STATE_ACTIVE:
            self.mission_state = mavlink.MISSION_STATE_PAUSED

    @property
    def is_landing(self) -> bool:
        item = self.current_item()
        return item is not None and item.command == mavlink.MAV_CMD_NAV_LAND and self._reached_current

    def on_touchdown(self) -> None:
        """A mission that ends in LAND or RTL completes at touch-down."""
        item = self.current_item()
        if item is not None:
            self.navigator.events.append(ItemReached(item.seq))
            self.mission_state = mavlink.MISSION_STATE_COMPLETE

    def _replay_speed(self) -> None:
        """On entering a mission, re-apply the last DO_CHANGE_SPEED item before the current one (PX4 v1.15+,
        mission.cpp's resume; v1.14 resumes at MPC_XY_CRUISE)."""
        for item in reversed(self.items[: self.current_seq]):
            if item.command == mavlink.MAV_CMD_DO_CHANGE_SPEED:
                self.navigator.change_speed(
                    int_param(item.param1, mavlink.SPEED_TYPE_GROUNDSPEED), item.param2
                )
                self.navigator.next_waypoint()  # the leg being resumed is the next one
                return

    def on_active(self, state: PhysicalState) -> Setpoint:
        navigator, params = self.navigator, self.params
        if not self.valid:
            return self._not_flown(state)
        if self.mission_state == mavlink.MISSION_STATE_COMPLETE:
            return self.hold_setpoint(state)  # PX4 stays in AUTO.MISSION after the last item, loitering
        if state.on_ground:
            self._climbing_first = True
            self._launched_here = True
        if self._climbing_first and state.alt < params["MIS_TAKEOFF_ALT"] - 0.3:
            hold = navigator.hold or Target(state.north, state.east, 0.0)
            navigator.hold = hold
            return Setpoint(
                target_north=hold.north,
                target_east=hold.east,
                target_alt=params["MIS_TAKEOFF_ALT"],
                cruise_speed=0.0,
                horizontal=False,
                climb_rate_max=params["MPC_TKO_SPEED"],
            )
        self._climbing_first = False
        for _ in range(len(self.items) + 1):  # non-positional items complete at once
            item = self.current_item()
            if item is None:
                self._finish(state)
                return self.hold_setpoint(state)
            setpoint = self._fly_item(item, state)
            if setpoint is not None:
                return setpoint
            if navigator.mode != FlightMode.MISSION or self.mission_state == mavlink.MISSION_STATE_COMPLETE:
                return self.hold_setpoint(state)
        return self.hold_setpoint(state)

    def _not_flown(self, state: PhysicalState) -> Setpoint:
        """A mission the feasibility check rejected: MissionBase::update_mission's answer."""
        if not self._told_invalid:
            self._told_invalid = True
            where = "refusing takeoff" if state.on_ground else "loitering"
            self.navigator.events.append(Text.critical(f"No valid mission available, {where}"))
        return idle_setpoint(state, self.params) if state.on_ground else self.hold_setpoint(state)

    # -- the items -------------------------------------------------------------------------------------
    def _finish(self, state: PhysicalState) -> None:
        """After the last item PX4 stays in AUTO.MISSION and loiters where the mission ended."""
        self.mission_state = mavlink.MISSION_STATE_COMPLETE
        self.navigator.hold = Target.here(state)
        self.navigator.events.append(Text.info("Mission finished, loitering"))

    def _advance(self, state: PhysicalState) -> None:
        """The current item is done: report it and move to the next (or finish the mission)."""
        item = self.current_item()
        if item is not None:
            self.navigator.events.append(ItemReached(item.seq))
        if self.current_seq + 1 >= len(self.items):
            self._finish(state)
            return
        self.select(self.current_seq + 1)

    def _fly_item(self, item: MissionItem, state: PhysicalState) -> Setpoint | None:
        """The setpoint for the current item, or None when the item completed in this step."""
        command, params, navigator = item.command, self.params, self.navigator
        if command == mavlink.MAV_CMD_DO_CHANGE_SPEED:
            navigator.change_speed(int_param(item.param1, mavlink.SPEED_TYPE_GROUNDSPEED), item.param2)
            self._advance(state)
            return None
        if command == mavlink.MAV_CMD_DO_JUMP:
            self._jump(item, state)
            return None
        if command == mavlink.MAV_CMD_NAV_DELAY:
            if self._wait_until is None:
                self._wait_until = state.t + max(0.0, item.param1)
                navigator.hold = Target.here(state)  # wait where the delay began
            if state.t >= self._wait_until:
                self._advance(state)
                return None
            return self.hold_setpoint(state)
        if command == mavlink.MAV_CMD_NAV_TAKEOFF and not self._launched_here:
            return self._fly_to(item, state)  # in the air, PX4 flies a take-off item like a waypoint
        if command == mavlink.MAV_CMD_NAV_TAKEOFF:
            target_alt = self.item_position(item, state)[2]
            if state.alt >= target_alt - params["NAV_MC_ALT_RAD"]:
                self._advance(state)
                navigator.hold = Target(state.north, state.east, max(state.alt, target_alt))
                return None
            hold = navigator.hold or Target(state.north, state.east, target_alt)
            return Setpoint(
                target_north=hold.north,
                target_east=hold.east,
                target_alt=target_alt,
                cruise_speed=0.0,
                horizontal=False,
                climb_rate_max=params["MPC_TKO_SPEED"],
            )
        if command == mavlink.MAV_CMD_NAV_LAND:
            north, east, _ = self.item_position(item, state)
            distance = math.hypot(north - state.north, east - state.east)
            self._reached_current = distance <= params["NAV_ACC_RAD"]
            return self.descend_setpoint(state, north, east)
        if command == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            # Reached at once; the vehicle switches to AUTO.RTL (the mission is complete if it was the last).
            navigator.events.append(ItemReached(item.seq))
            if self.current_seq + 1 >= len(self.items):
                self.mission_state = mavlink.MISSION_STATE_COMPLETE
            else:
                self.select(self.current_seq + 1)
            navigator.activate(FlightMode.RTL, state)
            return None
        if command in POSITION_ITEMS:
            return self._fly_to(item, state)
        if is_nav_command(command):
            navigator.events.append(
                Text.warning(f"Mission item {item.seq}: command {command} not supported, skipped")
            )
        self._advance(state)  # DO_* / CONDITION_* items without an effect here: done at once
        return None

    def _jump(self, item: MissionItem, state: PhysicalState) -> None:
        """DO_JUMP: back to item param1, param2 times (-1: for ever), then on."""
        done = self._jump_counts.get(item.seq, 0)
        repeat, target = int_param(item.param2, 0), int_param(item.param1, -1)
        self.navigator.events.append(ItemReached(item.seq))
        if (repeat < 0 or done < repeat) and 0 <= target < len(self.items):
            self._jump_counts[item.seq] = done + 1
            self.select(target)
        elif self.current_seq + 1 < len(self.items):
            self.select(self.current_seq + 1)
        else:
            self._finish(state)

    def _fly_to(self, item: MissionItem, state: PhysicalState) -> Setpoint | None:
        """A waypoint or loiter item: fly there, hold for its time, then on."""
        params = self.params
        north, east, alt = self.item_position(item, state)
        came_from = self._previous_position(state)
        waypoint = item.command == mavlink.MAV_CMD_NAV_WAYPOINT
        if waypoint:
            hold_s = max(0.0, item.param1) if math.isfinite(item.param1) else 0.0
        elif item.command == mavlink.MAV_CMD_NAV_TAKEOFF:
            hold_s = 0.0
        else:
            hold_s = item.param1 if item.command == mavlink.MAV_CMD_NAV_LOITER_TIME else math.inf
        own_radius = waypoint and math.isfinite(item.param2) and item.param2 > 0
        radius = item.param2 if own_radius else params["NAV_ACC_RAD"]
        yaw = math.radians(item.param4) if waypoint and math.isfinite(item.param4) else None
        distance = math.hypot(north - state.north, east - state.east)
        arrived = distance <= radius and abs(alt - state.alt) <= params["NAV_MC_ALT_RAD"]
        if not self._reached_current and arrived:
            self._reached_current = True
            if hold_s > 0:
                self._wait_until = state.t + hold_s if math.isfinite(hold_s) else math.inf
                self.navigator.events.append(ItemReached(item.seq))
        cruise = self.navigator.cruise_speed
        if self._reached_current:
            if self._wait_until is None:
                self._advance(state)
                return None
            if state.t >= self._wait_until:
                # The reached event went out on arrival; move on without repeating it.
                if self.current_seq + 1 >= len(self.items):
                    self._finish(state)
                    return self.hold_setpoint(state)
                self.select(self.current_seq + 1)
                return None
            return Setpoint(
                target_north=north,
                target_east=east,
                target_alt=alt,
                cruise_speed=cruise,
                yaw=yaw,
                **self.rate_limits(),
            )
        at_target = 0.0
        if hold_s <= 0:
            at_target = self._turn_speed(
                state, self.current_seq, (north, east, alt), came_from or (state.north, state.east), radius
            )
        return Setpoint(
            target_north=north,
            target_east=east,
            target_alt=alt,
            cruise_speed=cruise,
            speed_at_target=at_target,
            acceptance_radius=radius,
            line_start=came_from,
            yaw=yaw,
            **self.rate_limits(),
        )

    def _turn_speed(
        self,
        state: PhysicalState,
        index: int,
        here: tuple[float, float, float],
        came_from: tuple[float, float],
        radius: float,
    ) -> float:
        """The speed allowed at waypoint `index` given the turn toward the next positional item."""
        for item in self.items[index + 1 :]:
            if item.command == mavlink.MAV_CMD_DO_JUMP:
                return 0.0
            if not is_nav_command(item.command):
                continue  # DO_ / CONDITION_ items take no time: look past them
            if item.command != mavlink.MAV_CMD_NAV_WAYPOINT:
                return 0.0
            nxt = self.item_position(item, state)
            heading_in = math.atan2(here[1] - came_from[1], here[0] - came_from[0])
            heading_out = math.atan2(nxt[1] - here[1], nxt[0] - here[0])
            next_leg = math.hypot(nxt[0] - here[0], nxt[1] - here[1])
            if next_leg < 0.1:
                return 0.0
            # As PX4: the turn's centripetal acceleration is MPC_XY_TRAJ_P of MPC_ACC_HOR (the jerk limit
            # allows no instant line-to-arc transition), and the vehicle must still be able to stop
            # within the next leg.
            acc = self.params["MPC_ACC_HOR"]
            turn = corner_speed(
                wrap_pi(heading_out - heading_in),
                acc_hor=self.params["MPC_XY_TRAJ_P"] * acc,
                acceptance_radius=radius,
                cruise=self.navigator.cruise_speed,
            )
            return min(turn, max_speed_from_distance(self.params["MPC_JERK_AUTO"], acc, next_leg, 0.0))
        return 0.0

    def _previous_position(self, state: PhysicalState) -> tuple[float, float] | None:
        """Where the leg to the current item starts: the last positional item before it."""
        for item in reversed(self.items[: self.current_seq]):
            if item.command in (*POSITION_ITEMS, mavlink.MAV_CMD_NAV_TAKEOFF) and not _is_here(item):
                north, east, _ = self.item_position(item, state)
                return north, east
        return None
