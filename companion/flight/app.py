"""`overfomo fly`: the onboard app, in the shape of a MAVSDK example.

    preflight   check the connection URL, the mission (or field) and the law; load the model; open the camera
    connect     MAVSDK link; wait for a position fix and home (bounded); check the mission is for here
    log         create the flight log (nothing is written before every input has been checked)
    upload      upload the mission and verify it by downloading it
    start       --auto-start: take off into the mission, each autopilot its way (companion.flight.takeoff);
                otherwise wait for the pilot to start it
    loop        every frame through the pipeline (companion.flight.pipeline); the outcome machine (companion.flight.outcome)
                says when and how the flight ends
    shutdown    after the mission (and the landing, if it returns), or when it cannot go on

What it is asked to do is a `FlyConfig` (companion.flight.fly_config). Nothing here knows whether the vehicle is
the SITL bridge or a real PX4 / ArduPilot.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path

from companion.flight.adaptation import SpeedControl
from companion.flight.cameras import LatestFrame, open_camera
from companion.flight.events import FlightEvents
from companion.flight.fly_config import FlyConfig, default_log_dir, law_file_for_model
from companion.flight.outcome import (
    CAMERA_ENDED,
    EXIT_ABORTED,
    EXIT_OK,
    FINISH,
    RESUME,
    RETURN,
    FlightOutcome,
    OutcomeRules,
    VehicleView,
)
from companion.flight.pipeline import FramePipeline
from companion.flight.preflight import (
    FlightPlan,
    check_inputs,
    mission_for_home,
    mission_from_vehicle,
    mission_with_home_item,
    plan_for_vehicle,
)
from companion.flight.takeoff import StartFailed, take_off_for
from companion.law.control import MISSION_MODE, SpeedPlanner
from companion.law.file import LoadedLaw
from companion.link.autopilot import (
    ARDUPILOT,
    BATTERY_FAILSAFE_PARAMS,
    battery_failsafe_note,
    mission_mode_name,
)
from companion.link.connection_url import LinkError, check_connection_url
from companion.link.mavsdk_native import CommandFailed
from companion.link.mission_transfer import download_vehicle_mission, to_mavsdk_item, upload_and_verify
from companion.link.signing import SigningRouter, mavutil_address
from companion.link.vehicle_link import LinkConfig, VehicleLink
from companion.log.flight_log import FlightLogWriter, check_log_folder
from companion.perception.segmenter import Segmenter, load_segmenter
from mission.errors import UserError
from mission.signing_key import load_signing_key

log = logging.getLogger(__name__)

__all__ = ["EXIT_ABORTED", "EXIT_OK", "FlightResult", "FlyConfig", "fly"]


@dataclass
class FlightResult:
    exit_code: int
    outcome: str
    log_dir: Path | None
    frames: int = 0
    commands: int = 0
    events: list[dict] = field(default_factory=list)


async def fly(config: FlyConfig, *, segmenter: Segmenter | None = None, progress=None) -> FlightResult:
    """Fly one mission. Before take-off, bad input is a UserError and an autopilot or camera that does not
    answer an UnreachableError; once flying, the result says how the flight ended."""
    check_connection_url(config.connect)  # before the camera and the model: a typo costs nothing
    inputs = check_inputs(
        mission=config.mission,
        field=config.field,
        law_kind=config.law,
        law_file=config.law_config,
        calibrated_law_file=law_file_for_model(config.model),
        nominal=config.nominal,
        q=config.q,
        max_speed_mps=config.max_speed_mps,
        max_flight_time_s=config.max_flight_time_s,
        frame_rate_hz=config.frame_rate_hz,
        oracle_field=config.oracle_field,
        from_vehicle=config.mission_from_vehicle,
    )
    signing_key = load_signing_key(config.signing_key) if config.signing_key is not None else None
    if signing_key is not None:
        mavutil_address(config.connect)  # a link the signing router cannot open is bad input, found now
    live_view = None
    if config.live_view is not None:  # a bad address is bad input, found before anything opens
        from companion.live.view import LiveView, parse_listen

        live_view = LiveView(parse_listen(config.live_view, token=config.live_view_token))
    elif config.live_view_token is not None:
        raise UserError("--live-view-token is the live view's: it needs --live-view HOST:PORT")
    if config.log_dir is not None:
        check_log_folder(config.log_dir)  # a log already there is never written over
    camera = open_camera(config.camera, frame_rate_hz=config.frame_rate_hz)  # its URL checked; not opened
    if segmenter is None:
        from mission.camera import CameraModel

        frame_hw = (CameraModel().height_px, CameraModel().width_px)  # compiled before the first frame
        segmenter = await asyncio.get_running_loop().run_in_executor(
            None, lambda: load_segmenter(config.model, config.backend, warm_up_hw=frame_hw)
        )
    await camera.open(config.camera_timeout_s)
    events = FlightEvents(progress=progress)
    # MAVSDK cannot sign: with a key it talks plain to the signing router, which signs toward the vehicle.
    router = SigningRouter(config.connect, signing_key) if signing_key is not None else None
    link = VehicleLink(
        LinkConfig(
            url=router.mavsdk_url if router else config.connect,
            connect_timeout_s=config.connect_timeout_s,
            ready_timeout_s=config.ready_timeout_s,
        ),
        on_event=events,
    )
    events.clock = lambda: link.vehicle_time
    try:
        if live_view is not None:
            await live_view.start()  # a port in use: bad input, before take-off
        if router is not None:
            router.start()
        await link.connect()
        home = await link.wait_ready()
        autopilot = link.state.autopilot
        if inputs.mission is None:  # --mission-from-vehicle: the ground station's, as the vehicle holds it
            mission = mission_from_vehicle(
                await download_vehicle_mission(link, on_event=events),
                home,
                max_home_distance_m=config.max_home_distance_m,
                autopilot=autopilot,
            )
        else:
            mission = mission_for_home(inputs, home, max_home_distance_m=config.max_home_distance_m)
            if autopilot == ARDUPILOT:  # its item 0 is home: the survey goes from item 1
                mission = mission_with_home_item(mission, home)
        plan = plan_for_vehicle(inputs, mission, home, await link.speed_limit())
        log_dir = config.log_dir or default_log_dir()
        events.writer = _open_log(
            log_dir, config, plan, inputs.law, segmenter, camera, gnss_accuracy_m=link.state.gnss_accuracy_m
        )
        if live_view is not None:
            events.writer = live_view.wrap(events.writer)  # each record also goes to the live view
        law = inputs.law.law
        events(
            "start",
            f"law: {law.kind}, {inputs.law.source}; nominal {law.nominal} m/s, q {law.q} m/s; log {log_dir}",
        )
        if autopilot == ARDUPILOT:  # which battery failsafe acts first: the autopilot's or the companion's
            params = {name: await link.param_value(name) for name in BATTERY_FAILSAFE_PARAMS}
            events("battery_failsafe", battery_failsafe_note(params, config.guards.battery_reserve_pct))
        flight = Flight(
            config,
            link,
            plan,
            inputs.law,
            segmenter,
            camera,
            events=events,
            progress=progress,
            truth=inputs.truth,
        )
        result = await flight.run()
        return FlightResult(
            exit_code=result.exit_code,
            outcome=result.outcome,
            log_dir=Path(log_dir),
            frames=result.frames,
            commands=result.commands,
            events=events.records,
        )
    finally:
        if live_view is not None:
            await live_view.stop()
        await link.close()
        if router is not None:
            router.close()
        with contextlib.suppress(Exception):
            await camera.close()
        if events.writer is not None:
            events.writer.close()


def _open_log(
    log_dir: Path,
    config: FlyConfig,
    plan: FlightPlan,
    law: LoadedLaw,
    segmenter,
    camera,
    *,
    gnss_accuracy_m: float | None = None,
):
    from companion.log.metadata import flight_metadata

    return FlightLogWriter(
        log_dir,
        flight_metadata(
            plan=plan,
            law=law,
            camera_url=config.camera,
            camera_description=camera.description,
            segmenter=segmenter,
            model_path=config.model,
            connection=config.connect,
            auto_start=config.auto_start,
            gnss_accuracy_m=gnss_accuracy_m,
        ),
    )


class Flight:
    """The flight proper, once everything is checked: upload, start, the loop, the end."""

    def __init__(
        self,
        config: FlyConfig,
        link: VehicleLink,
        plan: FlightPlan,
        law: LoadedLaw,
        segmenter,
        camera,
        *,
        events: FlightEvents,
        progress=None,
        truth=None,
    ):
        self.config, self.link, self.plan, self.events, self.progress = config, link, plan, events, progress
        self.raw_mission = [to_mavsdk_item(item) for item in plan.mission.items]
        self.control = SpeedControl(
            link,
            plan,
            SpeedPlanner(law.law, plan.limits),
            self.raw_mission,
            events=events,
            progress=progress,
            guards=config.guards,
        )
        self.latest = LatestFrame(camera, on_event=events)
        self.pipeline = FramePipeline(
            link,
            self.latest,
            segmenter,
            self.control,
            events=events,
            writer=events.writer,
            progress=progress,
            truth=truth,
        )
        self.outcome = FlightOutcome(
            OutcomeRules(
                auto_start=config.auto_start,
                link_loss_timeout_s=config.link_loss_timeout_s,
                end_timeout_s=config.end_timeout_s,
            )
        )
        self.verdict: tuple[str, int] | None = None  # (outcome, exit code), the first one found

    async def run(self) -> FlightResult:
        link, events = self.link, self.events
        if self.config.mission_from_vehicle:
            await self._use_vehicle_mission()
        else:
            events("upload", f"uploading {len(self.raw_mission)} mission items")
            try:
                await upload_and_verify(
                    link, self.raw_mission, on_event=events, ardupilot=link.state.autopilot == ARDUPILOT
                )
            except CommandFailed as exc:
                raise LinkError(f"the vehicle did not take the mission: {exc}") from None
            events("uploaded", "mission uploaded and verified")
        if self.progress is not None:
            self.progress.start(total=len(self.raw_mission))
        self.latest.start()
        watcher = asyncio.create_task(self.control.watch(), name="vehicle-watcher")
        try:
            if await self._start():
                await self._loop()
        finally:
            with contextlib.suppress(Exception):
                await self.pipeline.release()
            await self.control.close()
            watcher.cancel()
            await asyncio.wait({watcher}, timeout=2.0)
            await self.latest.stop()
            self.pipeline.close()
            if self.progress is not None:
                self.progress.close()
        outcome, exit_code = self.verdict or ("", EXIT_OK)
        events(
            "end",
            f"flight ended: {outcome}",
            frames=self.pipeline.frames,
            commands=self.control.commands,
            exit_code=exit_code,
        )
        return FlightResult(
            exit_code=exit_code,
            outcome=outcome,
            log_dir=None,
            frames=self.pipeline.frames,
            commands=self.control.commands,
        )

    async def _use_vehicle_mission(self) -> None:
        """--mission-from-vehicle: the ground station's mission as the vehicle holds it. After a QGC WPL home
        row uploaded as item 0 the flight starts at item 1 (else PX4 would first fly to the home row)."""
        first_item = self.plan.mission.first_item
        self.events(
            "mission_from_vehicle",
            f"flying the vehicle's mission ({len(self.raw_mission)} items), "
            "nothing uploaded" + (": item 0 is a QGC WPL home row, starting at item 1" if first_item else ""),
            first_item=first_item,
        )
        if first_item:
            try:
                await self.link.set_current_mission_item(first_item)
            except CommandFailed as exc:
                raise LinkError(f"could not set the vehicle's mission to item {first_item}: {exc}") from None

    def _finish(self, outcome: str, exit_code: int) -> bool:
        if self.verdict is None:
            self.verdict = (outcome, exit_code)
        return False

    async def _start(self, resume_at: int | None = None) -> bool:
        """Arm, take off and start the mission (--auto-start), or wait for the pilot to do it. `resume_at`:
        the mission item to go on from (after an autopilot restart)."""
        link, pipeline, events = self.link, self.pipeline, self.events
        if resume_at is not None:
            try:
                await pipeline.while_awaiting(link.set_current_mission_item(resume_at))
            except CommandFailed as exc:
                events("resume_failed", f"could not set the mission to item {resume_at}: {exc}")
                return self._finish(f"resume failed: {exc}", EXIT_ABORTED)
        if not self.config.auto_start:
            mode = mission_mode_name(link.state.autopilot)
            events("waiting", f"mission uploaded: waiting for the pilot to start it ({mode})")
            if not await pipeline.wait_until(lambda s: s.mode == MISSION_MODE, self.config.start_timeout_s):
                return self._finish(
                    f"the pilot did not start the mission within {self.config.start_timeout_s:.0f} s",
                    EXIT_ABORTED,
                )
            events("mission_start", "the pilot started the mission")
            return True
        try:
            self.control.takeoff_t = await take_off_for(link.state.autopilot)(link, pipeline, events)
        except StartFailed as exc:
            return self._finish(str(exc), EXIT_ABORTED)
        except CommandFailed as exc:
            events("start_failed", f"could not start the flight: {exc}")
            if link.state.in_air:
                await self.control.return_to_launch("start failed")
            return self._finish(f"start failed: {exc}", EXIT_ABORTED)
        return True

    def _view(self) -> VehicleView:
        state, control = self.link.state, self.control
        return VehicleView(
            connected=state.connected,
            in_air=state.in_air,
            armed=state.armed,
            mode=state.mode,
            reboot_pending=state.reboots != control.reboots_handled,
            mission_started=control.mission_started,
            mission_finished=control.commander.mission_finished,
            camera_ended=self.latest.ended,
            return_reason=control.return_reason,
            hold_reason=control.hold_reason,
            failsafe=control.failsafe.reason,
            mission_returns=control.mission_returns,
        )

    async def _loop(self) -> None:
        control = self.control
        while True:
            await self.pipeline.process_available(0.5)
            verdict = self.outcome.step(self._view(), time.monotonic())
            if verdict.action == FINISH:
                self._finish(verdict.outcome, verdict.exit_code)
                return
            if verdict.action == CAMERA_ENDED:
                self.events(
                    "camera_ended", "the camera stopped for good: adapting is over, flying on at nominal"
                )
                control.planner.on_frame(self.link.vehicle_time or 0.0, None, None, failure="camera ended")
                await control.send(control.planner.target, "camera ended")
            elif verdict.action == RETURN:
                await control.end_of_mission(verdict.reason)
            elif verdict.action == RESUME and not await self._resume_after_reboot():
                return

    async def _resume_after_reboot(self) -> bool:
        """The autopilot restarted (its clock went back): its mission and state are gone. Upload the mission
        again and go on from the leg that was interrupted (--auto-start), or wait for the pilot."""
        if self.control.failsafe.active:  # arming and taking off again would fight the autopilot
            self.events("autopilot_restarted", "the autopilot restarted after a failsafe: not resuming")
            return self._finish("the autopilot restarted after a failsafe; not resumed", EXIT_ABORTED)
        resume_at = self.control.autopilot_restarted()
        self.events(
            "autopilot_restarted",
            f"the autopilot restarted mid-flight: uploading the mission again and "
            f"resuming at item {resume_at}",
            resume_at=resume_at,
        )
        try:
            await self.link.wait_ready()
            await self.pipeline.while_awaiting(
                upload_and_verify(
                    self.link,
                    self.raw_mission,
                    on_event=self.events,
                    ardupilot=self.link.state.autopilot == ARDUPILOT,
                )
            )
        except (LinkError, CommandFailed) as exc:
            return self._finish(f"could not resume after the autopilot restarted: {exc}", EXIT_ABORTED)
        self.events("uploaded", "mission uploaded and verified again")
        self.outcome.resumed()
        return await self._start(resume_at)
