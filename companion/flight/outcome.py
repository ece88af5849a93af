"""How a flight ends, as a pure state machine: the vehicle's state in, a verdict out. No I/O, no clock of
its own (the caller passes `now`, seconds of time.monotonic()), so every ending is tested directly.
"""

from __future__ import annotations

from dataclasses import dataclass

from companion.law.control import MISSION_MODE, RETURN_MODES

EXIT_OK = 0
EXIT_ABORTED = 3  # the flight started but did not complete its mission (failsafe, RTL, pilot, link)


@dataclass(frozen=True, kw_only=True)
class VehicleView:
    """What the ending depends on: the link's VehicleState and the companion's own view of the mission."""

    connected: bool
    in_air: bool
    armed: bool
    mode: str
    reboot_pending: bool  # the autopilot restarted and the companion has not resumed yet
    mission_started: bool  # the survey began (AUTO.MISSION was entered)
    mission_finished: bool  # the survey part is over (companion.law.control.SpeedCommander)
    camera_ended: bool = False
    return_reason: str | None = None  # why the companion sent it home, if it did
    hold_reason: str | None = None  # why the companion switched it to Hold, if it did (a stall, --on-end)
    failsafe: str | None = (
        None  # the autopilot's failsafe, if it went into one: the companion commands nothing
    )
    mission_returns: bool = True  # the mission ends in RTL / LAND: the autopilot brings the vehicle back


@dataclass(frozen=True)
class Verdict:
    action: str  # one of the constants below
    outcome: str | None = None  # for FINISH
    exit_code: int | None = None  # for FINISH
    reason: str | None = None  # for RETURN


FLY_ON = "fly on"
FINISH = "finish"
RETURN = "return to launch"  # the mission is over but the vehicle loiters: what --on-end asks (RTL)
RESUME = "resume after reboot"  # the autopilot restarted: upload again, go on from the interrupted leg
CAMERA_ENDED = "camera ended"  # adapting is over: fly on at nominal until the mission ends


@dataclass(frozen=True, kw_only=True)
class OutcomeRules:
    auto_start: bool
    link_loss_timeout_s: float = 120.0  # give up on a vehicle silent this long
    end_timeout_s: float = 180.0  # after the mission (or the camera's end): how long to wait for the landing
    landed_debounce_s: float = (
        2.0  # right after an autopilot restart its heartbeat may come before the clock jump
    )


class FlightOutcome:
    """Feed it `step(view, now)` after every frame (or every half second); act on the verdict. After a
    RESUME, call `resumed()`."""

    def __init__(self, rules: OutcomeRules):
        self.rules = rules
        self._lost_since: float | None = None
        self._end_deadline: float | None = None
        self._landed_since: float | None = None
        self._camera_deadline: float | None = None

    def resumed(self) -> None:
        self._landed_since = None

    def step(self, view: VehicleView, now: float) -> Verdict:
        rules = self.rules
        if self._camera_deadline is not None:
            return self._without_camera(view, now)
        if view.camera_ended:
            self._camera_deadline = now + rules.end_timeout_s
            return Verdict(CAMERA_ENDED)
        if not view.connected:
            self._lost_since = self._lost_since if self._lost_since is not None else now
            if now - self._lost_since > rules.link_loss_timeout_s:
                return _finish(f"the vehicle was silent for {rules.link_loss_timeout_s:.0f} s", EXIT_ABORTED)
            return Verdict(FLY_ON)
        self._lost_since = None
        if view.reboot_pending:
            return Verdict(RESUME)
        if view.hold_reason is not None and view.failsafe is None:
            if view.mission_finished:
                return _finish(
                    f"mission complete; the vehicle holds at its end ({view.hold_reason})", EXIT_OK
                )
            return _finish(f"{view.hold_reason}: the vehicle holds, the pilot has it", EXIT_ABORTED)
        if view.mission_finished:
            if self._end_deadline is None:
                self._end_deadline = now + rules.end_timeout_s
                # It loiters at the last waypoint: PX4 stays in AUTO.MISSION there (mission_base.cpp), other
                # autopilots switch to Hold. A mission that returns by itself switches to RTL / LAND next.
                loitering = view.mode != MISSION_MODE or not view.mission_returns
                if (
                    rules.auto_start
                    and view.in_air
                    and view.failsafe is None
                    and view.mode not in RETURN_MODES
                    and loitering
                ):
                    return Verdict(RETURN, reason="mission finished")
            # Landed: on the ground, or disarmed (the landed-state message may be lost; a landed vehicle
            # disarms itself within seconds).
            if not view.in_air or not view.armed or not rules.auto_start:
                return _finish("mission complete", EXIT_OK)
            if now > self._end_deadline:
                return _finish("mission complete; the landing was not seen", EXIT_OK)
        elif view.mission_started and view.mode in RETURN_MODES:
            if not view.in_air:
                return _finish(
                    f"the vehicle returned and landed before the mission's end{_why(view)}", EXIT_ABORTED
                )
        elif view.mission_started and not view.in_air and not view.armed:
            self._landed_since = self._landed_since if self._landed_since is not None else now
            if now - self._landed_since > rules.landed_debounce_s:
                return _finish(
                    f"the vehicle landed and disarmed before the mission's end{_why(view)}", EXIT_ABORTED
                )
        else:
            self._landed_since = None
        return Verdict(FLY_ON)

    def _without_camera(self, view: VehicleView, now: float) -> Verdict:
        if view.mission_finished:
            return _finish("mission complete (without the camera)", EXIT_ABORTED)
        if not view.in_air:
            return _finish("the vehicle landed", EXIT_ABORTED)
        if now > self._camera_deadline:
            return _finish("the camera stopped and the mission did not end in time", EXIT_ABORTED)
        return Verdict(FLY_ON)


def _why(view: VehicleView) -> str:
    reason = view.return_reason or (f"autopilot failsafe: {view.failsafe}" if view.failsafe else None)
    return f" ({reason})" if reason else ""


def _finish(outcome: str, exit_code: int) -> Verdict:
    return Verdict(FINISH, outcome, exit_code)
