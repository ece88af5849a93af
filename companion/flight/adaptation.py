"""The speed adaptation while the vehicle flies: the planner and the commander (companion.law.control) tied to
the link. It sends DO_CHANGE_SPEED, watches the vehicle (mode changes, mission progress, the frame
watchdog) beside the frame loop, keeps the flight-time budget and sends the vehicle home when it must. The
guards for real vehicles (companion.flight.guards) run here too: a stalled or rejected mission, the battery left
against the path left, the autopilot's failsafes (after which the companion commands nothing). The watcher
and the guards' wiring are in companion.flight.vehicle_watch (VehicleWatch, a part of SpeedControl).
"""

from __future__ import annotations

import asyncio
import math

from pymavlink.dialects.v20 import common as mavlink

from companion.flight.guards import HOLD, LAND, BatteryTrend, FailsafeMonitor, GuardConfig, MissionWatchdog
from companion.flight.preflight import FlightPlan
from companion.flight.tasks import BackgroundTasks
from companion.flight.vehicle_watch import RETURN_COMMANDS, VehicleWatch
from companion.law.control import SpeedCommander, SpeedPlanner, budget_verdict, remaining_path_m
from companion.link.mavsdk_native import CommandFailed


class SpeedControl(VehicleWatch):
    """One flight's adaptation. `watch()` runs as a task for the whole flight; `close()` ends what it
    started."""

    def __init__(
        self,
        link,
        plan: FlightPlan,
        planner: SpeedPlanner,
        raw_mission: list,
        *,
        events,
        progress=None,
        guards: GuardConfig | None = None,
    ):
        self.link, self.plan, self.planner = link, plan, planner
        self.guards = guards or GuardConfig()
        self.raw_mission = raw_mission
        self.events, self.progress = events, progress
        self.commander = SpeedCommander(min_step_mps=plan.limits.min_step_mps)
        self.commands = 0
        self.mission_started = False
        self.survey_begun = False
        # The survey starts at the first waypoint: frames of the take-off's climb and of the way to the first
        # line (a small footprint, partly off the field) say nothing about the crop the law should react to.
        # (after plan.mission.first_item: a QGC WPL home row uploaded as item 0 is no waypoint of the survey)
        self._first_waypoint = next(
            (
                i
                for i, item in enumerate(raw_mission)
                if i >= plan.mission.first_item and int(item.command) == mavlink.MAV_CMD_NAV_WAYPOINT
            ),
            0,
        )
        self.takeoff_t: float | None = None
        self.reboots_handled = 0
        self.return_reason: str | None = None
        self._elapsed_before_reboot = 0.0
        self._last_vehicle_t: float | None = None
        self._last_mission_current = 0
        self._send_lock = asyncio.Lock()
        self._observe_lock = asyncio.Lock()
        self._was_connected = True
        self._progress_shown = -1
        self._background = BackgroundTasks()
        self._stopping = False
        # The guards. STATUSTEXTs from before this flight's upload are about another mission.
        self.watchdog = MissionWatchdog(self.guards.stall_after_s, self.guards.min_progress_m)
        self.failsafe = FailsafeMonitor()
        self.battery = BatteryTrend()
        self.hold_reason: str | None = None  # why the companion switched the vehicle to Hold, if it did
        self._texts_seen = len(link.state.status_texts)
        self._rejection: str | None = None  # the autopilot's words rejecting the mission
        self._floors: dict[str, float | None] = {}  # the speed floors' sources: budget, battery
        self._path_m = remaining_path_m((0.0, 0.0), [(e, n) for _, e, n in plan.waypoints], 0)
        self.mission_returns = any(int(item.command) in RETURN_COMMANDS for item in raw_mission)

    @property
    def adapting(self) -> bool:
        """The law sets the speed: AUTO.MISSION, past the survey's first waypoint, before its end."""
        return self.survey_begun and self.commander.adapting

    # -- commands --------------------------------------------------------------------------------------------

    async def send(self, speed_target: float, why: str) -> float | None:
        """Send the target if the commander says so; returns the ack latency in seconds (None: not sent)."""
        async with self._send_lock:
            if not self.link.state.connected:
                return None  # never queue a speed for later: it would be stale when the link returns
            speed = self.commander.speed_to_send(speed_target)
            if speed is None:
                return None
            try:
                ack_s = await self.link.set_speed(speed)
            except CommandFailed as exc:
                self.commander.refused()
                self.events("speed_refused", f"DO_CHANGE_SPEED {speed} m/s ({why}) failed: {exc.result}")
                return None
            self.commander.acknowledged(speed)
            self.commands += 1
            if why != "frame":
                self.events(
                    "speed_sent",
                    f"DO_CHANGE_SPEED {speed} m/s sent ({why}), acknowledged in {ack_s * 1000:.0f} ms",
                    speed=speed,
                )
            return ack_s

    async def return_to_launch(self, why: str) -> None:
        if self.return_reason is not None:
            return
        if self._in_failsafe(f"return to launch ({why})"):
            return
        self.return_reason = why
        self.events("rtl", f"return to launch: {why}")
        try:
            await self.link.return_to_launch()
        except CommandFailed as exc:
            self.events("rtl_refused", f"return to launch refused: {exc}")

    async def hold(self, why: str) -> None:
        if self.hold_reason is not None or self._in_failsafe(f"hold ({why})"):
            return
        self.hold_reason = why
        self.events("hold", f"hold: {why}")
        try:
            await self.link.hold()
        except CommandFailed as exc:
            self.events("hold_refused", f"hold refused: {exc}")

    async def land(self, why: str) -> None:
        if self.return_reason is not None or self._in_failsafe(f"land ({why})"):
            return
        self.return_reason = why
        self.events("land", f"land: {why}")
        try:
            await self.link.land()
        except CommandFailed as exc:
            self.events("land_refused", f"land refused: {exc}")

    async def end_of_mission(self, why: str) -> None:
        """The mission ended without returning (no RTL / LAND item): what --on-end asks for."""
        action = self.guards.on_end
        if action == HOLD:
            await self.hold(f"{why} (--on-end hold)")
        elif action == LAND:
            await self.land(why)
        else:
            await self.return_to_launch(why)

    def _in_failsafe(self, what: str) -> bool:
        """Never fight the autopilot: in a failsafe it alone decides where the vehicle goes."""
        if not self.failsafe.active:
            return False
        self.events("command_withheld", f"{what} not sent: the autopilot is in a failsafe")
        return True

    # -- restarts and the budget ---------------------------------------------------------------------------

    def autopilot_restarted(self) -> int:
        """The autopilot restarted (its clock went back): its mission and state are gone. Returns the item
        to resume at, the leg that was interrupted; adaptation starts over once the mission runs again."""
        self.reboots_handled = self.link.state.reboots
        if self.takeoff_t is not None and self._last_vehicle_t is not None:
            self._elapsed_before_reboot += max(0.0, self._last_vehicle_t - self.takeoff_t)
        self.takeoff_t = None
        self.mission_started = False
        self.survey_begun = False
        self.commander = SpeedCommander(min_step_mps=self.plan.limits.min_step_mps)
        self.watchdog = MissionWatchdog(self.guards.stall_after_s, self.guards.min_progress_m)
        self.battery = BatteryTrend()
        first_waypoint = min((seq for seq, *_ in self.plan.waypoints if seq > 0), default=0)
        return max(first_waypoint, self._last_mission_current - 1)

    def check_budget(self, t: float | None, position) -> None:
        """Will the rest of the path fit in the flight-time budget, seen from a frame's capture (vehicle time t,
        the geotag `position`)? Raise the speed floor so it does, or send the vehicle home (on the side, and
        settled before the frame's ack)."""
        limits = self.plan.limits
        max_s = limits.max_flight_time_s
        if (
            max_s is None
            or t is None
            or position is None
            or self.takeoff_t is None
            or not (math.isfinite(position.lat) and math.isfinite(position.lon))
        ):
            return
        here = self.plan.local.to_local(position.lat, position.lon)
        current = self.link.state.mission_current
        remaining = remaining_path_m(here, self.plan.waypoints_ahead(current), 0, home=(0.0, 0.0))
        elapsed = self._elapsed_before_reboot + t - self.takeoff_t
        verdict = budget_verdict(
            remaining_m=remaining,
            elapsed_s=elapsed,
            max_flight_time_s=max_s,
            low=limits.low,
            high=limits.high,
            margin=limits.budget_margin,
        )
        if verdict.return_now:
            if self.return_reason is None and not len(self._background):
                self.events(
                    "budget_rtl",
                    f"{remaining:.0f} m left need {verdict.required_mps:.1f} m/s, more "
                    f"than {limits.high} m/s: the flight-time budget forces a return",
                )
                self._background.spawn(self.return_to_launch("flight-time budget"), name="budget-rtl")
            return
        floor = self._floors.get("budget")
        if verdict.floor is not None and (floor is None or abs(verdict.floor - floor) > 0.05):
            self.events(
                "budget_floor",
                f"flight-time budget: speed floor raised to {verdict.floor:.2f} m/s",
                floor=verdict.floor,
            )
            self._set_floor("budget", verdict.floor)
        elif verdict.floor is None and floor is not None:
            self._set_floor("budget", None)

    async def close(self) -> None:
        """Stop watching; a return-to-launch still waiting for its ack gets the command timeout to finish."""
        self._stopping = True
        await self._background.aclose(grace_s=self.link.config.command_timeout_s)
