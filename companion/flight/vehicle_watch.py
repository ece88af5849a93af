"""The vehicle watcher of the speed adaptation (companion.flight.adaptation.SpeedControl): on every telemetry
update it follows the vehicle (mode changes, mission progress, the link, the frame watchdog) and runs the
guards for real vehicles (companion.flight.guards): a stalled or rejected mission, the battery left against the path
left, the autopilot's failsafes.
"""

from __future__ import annotations

import asyncio
import logging
import math

from pymavlink.dialects.v20 import common as mavlink

from companion.flight.guards import HOLD, RTL, along_path_m, battery_verdict, mission_rejection_text
from companion.law.control import MISSION_MODE, remaining_path_m
from companion.link.autopilot import mission_mode_name

log = logging.getLogger(__name__)

RETURN_COMMANDS = frozenset({mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH, mavlink.MAV_CMD_NAV_LAND})


class VehicleWatch:
    """SpeedControl's watcher and guard wiring, a part of that class kept in a module of its own: the state
    it reads (set up in SpeedControl.__init__, `adapting`) and the commands it sends (`send`,
    `return_to_launch`, `hold`) are SpeedControl's."""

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
        note = self.commander.observe_mode(state.mode, state.autopilot_mode)
        if note:
            self.events("mode", note, mode=state.mode_name)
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

    # -- the guards (companion.flight.guards) ----------------------------------------------------------------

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
                reason = self.watchdog.observe(
                    t, state.mission_current, along, mission_mode_name(state.autopilot)
                )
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
        return remaining_path_m(
            here, self.plan.waypoints_ahead(current), 0, home=(0.0, 0.0) if home else None
        )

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
        ahead = self.plan.waypoints_ahead(state.mission_current)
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
