"""The speed adaptation while the vehicle flies: the planner and the commander (companion.control) tied to
the link. It sends DO_CHANGE_SPEED, watches the vehicle (mode changes, mission progress, the frame
watchdog) beside the frame loop, keeps the flight-time budget and sends the vehicle home when it must. The
guards for real vehicles (companion.guards) run here too: a stalled or rejected mission, the battery left
against the path left, the autopilot's failsafes (after which the companion commands nothing).
"""

from __future__ import annotations

import asyncio
import logging
import math

from pymavlink.dialects.v20 import common as mavlink

from companion.control import MISSION_MODE, SpeedCommander, SpeedPlanner, budget_verdict, remaining_path_m
from companion.guards import (
    HOLD,
    LAND,
    RTL,
    BatteryTrend,
    FailsafeMonitor,
    GuardConfig,
    MissionWatchdog,
    along_path_m,
    battery_verdict,
    mission_rejection_text,
)
from companion.mavsdk_native import CommandFailed
from companion.preflight import FlightPlan
from companion.tasks import BackgroundTasks

log = logging.getLogger(__name__)

RETURN_COMMANDS = frozenset({mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH, mavlink.MAV_CMD_NAV_LAND})


class SpeedControl:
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

    # -- the vehicle, as it changes ------------------------------------------------------------------------

    async def watch(self) -> None:
        """Observes the vehicle on every telemetry update, whatever goes wrong in one: a flying vehicle needs
        its watcher. It looks once at the start, so the state the flight starts from is always seen (not only
        when some telemetry happened to come before the first command changed it)."""
        while not self._stopping:
            try:
                await self.observe()
                await self.link.state.next_change(0.5)
            except asyncio.CancelledError:
                raise
            except Exception as exc:  # logged (traceback in debug), then back to watching
                log.debug("vehicle watcher", exc_info=True)
                self.events("error", f"vehicle watcher: {type(exc).__name__}: {exc}")
                await asyncio.sleep(0.1)

    async def observe(self) -> None:
        """Bring the adaptation up to date with the vehicle's state: mode changes, mission progress, the link,
        the frame watchdog, and whatever speed that calls for. The watcher calls it on every update, the frame
        pipeline at every frame (see `settle`); one at a time, so a caller finds the other's sends finished."""
        async with self._observe_lock:
            await self._observe_state()

    async def settle(self) -> None:
        """Observe, and let what is on the side (a budget return) finish: after this, everything the vehicle's
        state so far calls for has been sent and acknowledged. The pipeline settles before it decides a frame
        and before it acknowledges one, so that in lockstep every command lands at a frame's instant."""
        await self.observe()
        await self._background.wait(self.link.config.command_timeout_s)

    async def _observe_state(self) -> None:
        link, state = self.link, self.link.state
        if state.connected and not self._was_connected:
            self.commander.observe_link_restored()
        self._was_connected = state.connected
        await self._watchdog()
        note = self.commander.observe_mode(state.mode)
        if note:
            self.events("mode", note, mode=state.mode)
            if state.mode == MISSION_MODE and not self.commander.mission_finished:
                if not self.mission_started:
                    self.mission_started = True
                    self.planner.start(link.vehicle_time or 0.0)
                    if self.takeoff_t is None:
                        self.takeoff_t = link.vehicle_time
                else:
                    self.planner.resume(link.vehicle_time or 0.0)
                await self.send(self.planner.target, "mode change")
        if (
            self.mission_started
            and not self.survey_begun
            and self.commander.adapting
            and state.mission_current > self._first_waypoint
        ):
            self.survey_begun = True
            self.planner.start(link.vehicle_time or 0.0)  # from the nominal speed, with a fresh watchdog
            self.events(
                "survey", f"first waypoint reached (item {state.mission_current} next): adapting the speed"
            )
        if state.reboots == self.reboots_handled:
            self._last_vehicle_t = link.vehicle_time
            if state.mode == MISSION_MODE and self.mission_started:
                self._last_mission_current = state.mission_current
        if state.mission_current != self._progress_shown:
            self._progress_shown = state.mission_current
            if self.progress is not None:
                self.progress.mission(state.mission_current, state.mission_total)
        if self.mission_started and (state.mission_finished or self._on_return_leg(state.mission_current)):
            note = self.commander.observe_mission_finished()
            if note:
                self.events(
                    "mission_finished",
                    note
                    if state.mission_finished
                    else "survey done, the mission's return leg began: adaptation stopped",
                )
        await self._guard()

    # -- the guards (companion.guards) -----------------------------------------------------------------------

    async def _guard(self) -> None:
        state, t = self.link.state, self.link.vehicle_time
        texts, self._texts_seen = state.status_texts[self._texts_seen :], len(state.status_texts)
        started = self.failsafe.observe_status(state.system_status)
        for text in texts:
            started = self.failsafe.observe_text(text) or started
            if mission_rejection_text(text) and self._rejection is None:
                self._rejection = text.strip()
        if started:
            self.commander.halt(f"autopilot failsafe: {started}")
            self.events(
                "failsafe",
                f"autopilot failsafe ({started}): adaptation stopped; no more speed or mode commands "
                "from the companion",
                reason=started,
            )
        if self.failsafe.active or t is None:
            return
        flying_mission = (
            self.mission_started and state.mode == MISSION_MODE and not self.commander.mission_finished
        )
        if not flying_mission or self.return_reason is not None or self.hold_reason is not None:
            self.watchdog.pause()
            return
        if self.commander.halted is None:
            if self._rejection is not None:
                await self._stall(f"the autopilot rejected the mission: {self._rejection}")
                return
            here = self._here()
            if here is not None:
                along = along_path_m(self._remaining_m(here, state.mission_current), self._path_m)
                reason = self.watchdog.observe(t, state.mission_current, along)
                if reason:
                    await self._stall(reason)
                    return
        await self._check_battery(t, state)

    def _here(self) -> tuple[float, float] | None:
        latest = self.link.positions.latest
        if latest is None or not (math.isfinite(latest.lat) and math.isfinite(latest.lon)):
            return None
        return self.plan.local.to_local(latest.lat, latest.lon)

    def _remaining_m(self, here: tuple[float, float], current: int, *, home: bool = False) -> float:
        ahead = [(e, n) for seq, e, n in self.plan.waypoints if seq >= current]
        return remaining_path_m(here, ahead, 0, home=(0.0, 0.0) if home else None)

    async def _stall(self, reason: str) -> None:
        """The mission does not go on: stop adapting, say why, act per --on-stall."""
        action = self.guards.on_stall
        self.commander.halt(f"mission stalled: {reason}")
        self.watchdog.fired = True
        self.events(
            "stall",
            f"mission stalled: {reason}; adaptation stopped, --on-stall {action}",
            reason=reason,
            action=action,
        )
        if action == RTL:
            await self.return_to_launch(f"mission stalled: {reason}")
        elif action == HOLD:
            await self.hold(f"mission stalled: {reason}")

    async def _check_battery(self, t: float, state) -> None:
        """The battery left, less the reserve, against the rest of the path and the way home."""
        reserve = self.guards.battery_reserve_pct
        if reserve is None or state.battery_pct is None or not state.in_air:
            return
        self.battery.observe(t, state.battery_pct)
        here = self._here()
        if here is None:
            return
        limits = self.plan.limits
        ahead = [(e, n) for seq, e, n in self.plan.waypoints if seq >= state.mission_current]
        path_m = self._remaining_m(here, state.mission_current)
        home_m = math.dist(ahead[-1] if ahead else here, (0.0, 0.0))
        verdict = battery_verdict(
            remaining_pct=state.battery_pct,
            reserve_pct=reserve,
            rate_pct_per_s=self.battery.rate_pct_per_s,
            remaining_path_m=path_m,
            home_m=home_m,
            low=limits.low,
            high=limits.high,
            return_speed_mps=limits.nominal,
        )
        if verdict.return_now:
            self.commander.halt(f"battery: {verdict.reason}")
            self.events(
                "battery_rtl", f"{verdict.reason}: returning to launch", battery_pct=state.battery_pct
            )
            await self.return_to_launch(f"battery reserve {reserve:.0f} %")
            return
        floor = self._floors.get("battery")
        if verdict.floor is not None and (floor is None or abs(verdict.floor - floor) > 0.05):
            self.events(
                "battery_floor",
                f"battery {state.battery_pct:.0f} % left, reserve {reserve:.0f} %: speed floor raised to "
                f"{verdict.floor:.2f} m/s",
                floor=verdict.floor,
            )
            self._set_floor("battery", verdict.floor)
            await self.send(self.planner.target, "battery floor")
        elif verdict.floor is None and floor is not None:
            self._set_floor("battery", None)

    def _set_floor(self, source: str, floor: float | None) -> None:
        """The planner flies above the highest floor any guard asks for."""
        self._floors[source] = floor
        floors = [f for f in self._floors.values() if f is not None]
        self.planner.set_floor(max(floors) if floors else None)

    async def _watchdog(self) -> None:
        """Frames that stopped coming: back to nominal. Runs on every telemetry update, so its clock (the
        vehicle's) is as fine as the position stream."""
        now = self.link.vehicle_time
        if now is None or not self.adapting:
            return
        reason = self.planner.tick(now)
        if reason:
            self.events("fallback", reason, speed=self.planner.target)
            await self.send(self.planner.target, "fallback")

    def _on_return_leg(self, current: int) -> bool:
        """The mission's current item returns or lands: the survey part is over."""
        items = self.raw_mission
        return 0 <= current < len(items) and int(items[current].command) in RETURN_COMMANDS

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
        ahead = [(e, n) for seq, e, n in self.plan.waypoints if seq >= current]
        remaining = remaining_path_m(here, ahead, 0, home=(0.0, 0.0))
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
