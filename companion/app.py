"""`overfomo fly`: the onboard app, in the shape of a MAVSDK example.

    preflight   load the mission (or plan the field), the law, the model; open the camera
    connect     MAVSDK link; wait for a position fix and home (bounded); check the mission is for here
    log         create the flight log (nothing is written before every input has been checked)
    upload      upload the mission and verify it by downloading it
    start       --auto-start: arm, take off, AUTO.MISSION; otherwise wait for the pilot to start it
    loop        every frame: geotag, segment, law, DO_CHANGE_SPEED when needed, ack the frame, log it
    shutdown    after the mission (and the landing, if it returns), or when it cannot go on

Nothing here knows whether the vehicle is the SITL bridge or a real PX4 / ArduPilot.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import logging
import math
import platform
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

from companion.cameras import DEFAULT_CAMERA_URL, Frame, LatestFrame, open_camera
from companion.control import (
    MISSION_MODE,
    RETURN_MODES,
    SafetyLimits,
    SpeedCommander,
    SpeedPlanner,
    budget_verdict,
    remaining_path_m,
)
from companion.link import (
    GLOBAL_FRAMES,
    CommandFailed,
    LinkConfig,
    LinkError,
    VehicleLink,
    check_connection_url,
    to_mavsdk_item,
)
from mission.errors import UserError

log = logging.getLogger(__name__)

DEFAULT_MODEL_FILE = Path(__file__).parent / "models" / "default.onnx"


def law_file_for_model(model: Path | None) -> Path:
    """Where the law calibrated to a model lives: NAME-law.toml beside NAME.onnx (the shipped model has
    none, so the paper's key points fly with it: see README, "What falls short")."""
    model = Path(model) if model is not None else DEFAULT_MODEL_FILE
    return model.with_name(f"{model.stem}-law.toml")
NAV_WAYPOINT, NAV_RETURN_TO_LAUNCH, NAV_LAND, NAV_TAKEOFF = 16, 20, 21, 22
POSITIONAL_COMMANDS = frozenset({NAV_WAYPOINT, 17, 18, 19, NAV_LAND, NAV_TAKEOFF})

EXIT_OK = 0
EXIT_ABORTED = 3  # the flight started but did not complete its mission (failsafe, RTL, pilot, link)


class Segmenter(Protocol):
    def metrics(self, rgb) -> tuple[float, float]: ...


@dataclass(frozen=True, kw_only=True)
class FlyConfig:
    connect: str = "udpin://0.0.0.0:14540"
    camera: str = DEFAULT_CAMERA_URL
    mission: Path | None = None
    field: Path | None = None
    law: str = "overfomo"
    law_config: Path | None = None
    nominal: float | None = None  # None: the law file's, else 3 m/s
    q: float | None = None  # None: the law file's, else 1 m/s
    model: Path | None = None
    backend: str = "onnxruntime"  # companion.perception.BACKENDS; openvino-int8 is the fast one on Intel CPUs
    log_dir: Path | None = None
    auto_start: bool = False
    max_flight_time_s: float | None = None
    max_speed_mps: float | None = None  # the vehicle's limit when it does not report one
    max_home_distance_m: float = 1000.0  # a mission further than this from home is for another place
    connect_timeout_s: float = 10.0
    ready_timeout_s: float = 30.0
    camera_timeout_s: float = 5.0
    start_timeout_s: float = 600.0  # how long to wait for the pilot (or the take-off)
    end_timeout_s: float = 180.0  # after the mission: how long to wait for the landing
    link_loss_timeout_s: float = 120.0  # give up on a vehicle silent this long
    frame_rate_hz: float = 1.0
    progress: bool = True


@dataclass
class FlightResult:
    exit_code: int
    outcome: str
    log_dir: Path | None
    frames: int = 0
    commands: int = 0
    events: list[dict] = field(default_factory=list)


# --- preflight ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MissionPlan:
    items: list  # objects with seq, frame, command, current, autocontinue, param1..4, x (lat), y (lon), z
    source: str
    description: dict


def load_mission(config: FlyConfig) -> MissionPlan | FieldToPlan:
    """The mission from --mission FILE, or the field of --field DIR (planned once home is known)."""
    if (config.mission is None) == (config.field is None):
        raise UserError("give exactly one of --mission FILE or --field DIR")
    if config.mission is not None:
        from mission.formats import read_mission

        mission = read_mission(config.mission)
        items = list(mission.items)
        return MissionPlan(items=items, source=str(config.mission),
                           description={"file": str(config.mission), "items": len(items)})
    from mission.field import load_field_dir

    return FieldToPlan(folder=load_field_dir(config.field))


@dataclass(frozen=True)
class FieldToPlan:
    folder: Any  # mission.field.FieldFolder

    def check_is_here(self, home: tuple[float, float, float], max_distance_m: float) -> None:
        from shapely.geometry import Point, Polygon

        from mission.geodesy import LocalFrame

        frame = LocalFrame(home[0], home[1])
        outline = self.folder.field.outline  # x = lon, y = lat
        lat, lon = outline.centroid.y, outline.centroid.x
        if math.hypot(*frame.to_local(lat, lon)) <= max_distance_m:
            return
        # Far from the centroid; the nearest edge decides (a long field may still start here).
        east, north = frame.to_local(*zip(*[(y, x) for x, y in outline.exterior.coords], strict=True))
        distance = Polygon(list(zip(east, north, strict=True))).distance(Point(0.0, 0.0))
        if distance > max_distance_m:
            raise UserError(f"field {self.folder.path} is {_distance_text(distance)} from the vehicle's home ({home[0]:.6f}, "
                            f"{home[1]:.6f}): is it for another place?")

    def plan(self, home: tuple[float, float, float], nominal: float) -> MissionPlan:
        """Plan the coverage from the vehicle's home, as `overfomo plan` would."""
        from mission.items import build_mission
        from mission.planning import plan_coverage

        plan = plan_coverage(self.folder.field, start=(home[0], home[1]))
        if plan.legs_outside:  # as `overfomo plan` refuses it: never fly out of the field or over a hole
            raise UserError(f"field {self.folder.path}: {len(plan.legs_outside)} legs of the planned path would "
                            "leave the field or cross a hole; plan it with `overfomo plan --heading DEG` and "
                            "fly --mission")
        mission = build_mission(plan, self.folder.field, nominal_speed=nominal, home=(home[0], home[1]))
        items = list(mission.items)
        return MissionPlan(items=items, source=str(self.folder.path), description={
            "field": str(self.folder.path), "items": len(items), "planner": plan.planner,
            "heading_deg": plan.heading_deg, "lanes": plan.lanes, "length_m": plan.length_m})


def build_law(config: FlyConfig):
    """(law, description): --law constant, --law-config FILE, the calibrated default, or the paper preset."""
    from companion.speed_law import ConstantLaw, OverFomoLaw, load_law_config

    if config.law not in ("overfomo", "constant"):
        raise UserError(f"unknown --law {config.law!r}; choose overfomo or constant")
    law_file = config.law_config
    source = str(law_file) if law_file else None
    calibrated = law_file_for_model(config.model)
    if law_file is None and config.law == "overfomo" and calibrated.is_file():
        law_file, source = calibrated, f"key points calibrated to the model ({calibrated})"
    file_config = load_law_config(law_file) if law_file is not None else None
    nominal = config.nominal if config.nominal is not None else (file_config.nominal if file_config else 3.0)
    if config.law == "constant":
        return ConstantLaw(nominal=nominal), f"constant {nominal} m/s (STC-PA)"
    q = config.q if config.q is not None else (file_config.q if file_config else 1.0)
    if file_config is None:
        return OverFomoLaw(nominal=nominal, q=q), "paper preset key points"
    if file_config.kind != "overfomo":
        raise UserError(f"{law_file} describes a {file_config.kind} law; use --law {file_config.kind} or another file")
    return OverFomoLaw(nominal=nominal, q=q, key_points=file_config.key_points,
                       calibration=file_config.calibration), source


def load_segmenter(model: Path | None, backend: str = "onnxruntime"):
    """The onboard model: the given NAME.onnx, or the shipped default, run by `backend`."""
    from companion.perception import Segmenter

    if model is not None:
        if not Path(model).is_file():
            raise UserError(f"model {model} does not exist")
        return Segmenter.load(model, backend)
    return Segmenter.default(backend)


def mission_positions(items: list) -> list[tuple[int, float, float]]:
    """(seq, lat, lon) of the items the vehicle flies to."""
    out = []
    for item in items:
        if int(item.command) in POSITIONAL_COMMANDS and int(item.frame) in GLOBAL_FRAMES:
            lat, lon = float(item.x), float(item.y)
            if (lat, lon) != (0.0, 0.0) and math.isfinite(lat) and math.isfinite(lon):
                out.append((int(item.seq), lat, lon))
    return out


def check_mission_is_here(items: list, home: tuple[float, float, float], max_distance_m: float) -> None:
    from mission.geodesy import LocalFrame

    positions = mission_positions(items)
    if not positions:
        raise UserError("the mission has no waypoint to fly to")
    frame = LocalFrame(home[0], home[1])
    nearest = min(math.hypot(*frame.to_local(lat, lon)) for _, lat, lon in positions)
    if nearest > max_distance_m:
        raise UserError(f"the mission's nearest waypoint is {_distance_text(nearest)} from the vehicle's home "
                        f"({home[0]:.6f}, {home[1]:.6f}): is the mission for another place?")


def _distance_text(metres: float) -> str:
    return f"{metres / 1000:.1f} km" if metres >= 1000 else f"{metres:.0f} m"


def versions() -> dict[str, str]:
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for name in ("overfomo", "mavsdk", "onnxruntime", "numpy", "opencv-python-headless"):
        with contextlib.suppress(md.PackageNotFoundError):
            out[name] = md.version(name)
    return out


def default_log_dir() -> Path:
    return Path("runs") / time.strftime("flight-%Y%m%d-%H%M%S")


# --- the flight ---------------------------------------------------------------------------------------------


class Flight:
    """One flight: the link, the camera, the law, the log and the progress display, tied together."""

    def __init__(self, config: FlyConfig, *, segmenter: Segmenter | None = None, progress=None):
        self.config = config
        self.segmenter = segmenter
        self.progress = progress
        self.writer = None
        self.events: list[dict] = []
        self.frames = 0
        self.commands = 0
        self.mission_started = False
        self.takeoff_t: float | None = None
        self.outcome: str | None = None
        self.exit_code = EXIT_OK
        self._send_lock = asyncio.Lock()
        self._inference = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="inference")
        self._inference_busy: concurrent.futures.Future | None = None
        self._rtl_requested = False
        self._rtl_reason: str | None = None
        self._background: set[asyncio.Task] = set()
        self._stopping = False
        self._reboots_handled = 0
        self._last_mission_current = 0
        self._last_vehicle_t: float | None = None
        self._elapsed_before_reboot = 0.0
        self._landed_since: float | None = None

    # -- events ----------------------------------------------------------------------------------------------

    def event(self, kind: str, message: str, **extra: Any) -> None:
        t = getattr(getattr(self, "link", None), "vehicle_time", None)
        record = {"t": t, "kind": kind, "message": message, **extra}
        self.events.append(record)
        level = logging.WARNING if kind in WARNING_EVENTS else logging.INFO
        if self.progress is None:
            log.log(level, "%s", message)
        else:
            self.progress.event(kind, message)
        if self.writer is not None:
            try:
                self.writer.event(kind, message, t=t, **extra)
            except OSError as exc:  # a full disk must not take the flight down
                log.warning("could not log event: %s", exc)

    # -- preflight -------------------------------------------------------------------------------------------

    async def run(self) -> FlightResult:
        config = self.config
        check_connection_url(config.connect)  # before the camera and the model: a typo costs nothing
        mission = load_mission(config)
        law, law_source = build_law(config)
        if self.segmenter is None:
            self.segmenter = await asyncio.get_running_loop().run_in_executor(None, load_segmenter, config.model,
                                                                                 config.backend)
        self.law, self.law_source = law, law_source
        limits = SafetyLimits(nominal=law.nominal, q=law.q, vehicle_max_mps=config.max_speed_mps,
                              max_flight_time_s=config.max_flight_time_s,
                              inference_budget_s=0.9 / config.frame_rate_hz)
        camera = open_camera(config.camera, frame_rate_hz=config.frame_rate_hz)
        await camera.open(config.camera_timeout_s)
        self.link = VehicleLink(LinkConfig(url=config.connect, connect_timeout_s=config.connect_timeout_s,
                                           ready_timeout_s=config.ready_timeout_s), on_event=self.event)
        try:
            await self.link.connect()
            home = await self.link.wait_ready()
            if isinstance(mission, FieldToPlan):
                mission.check_is_here(home, config.max_home_distance_m)
                mission = mission.plan(home, law.nominal)
            check_mission_is_here(mission.items, home, config.max_home_distance_m)
            vehicle_max = await self._vehicle_speed_limit()
            if vehicle_max is not None and (limits.vehicle_max_mps is None or vehicle_max < limits.vehicle_max_mps):
                if vehicle_max < law.nominal:
                    raise UserError(f"the vehicle's top speed {vehicle_max} m/s is below the nominal speed "
                                    f"{law.nominal} m/s")
                limits = SafetyLimits(**{**asdict(limits), "vehicle_max_mps": vehicle_max})
            self.limits = limits
            self.planner = SpeedPlanner(law, limits)
            self.commander = SpeedCommander(min_step_mps=limits.min_step_mps)
            self._prepare_budget(mission, home)
            self._open_log(mission, home, camera)
            return await self._fly(mission, camera)
        finally:
            await self.link.close()
            with contextlib.suppress(Exception):
                await camera.close()
            self._inference.shutdown(wait=False, cancel_futures=True)
            if self.writer is not None:
                self.writer.close()

    async def _vehicle_speed_limit(self) -> float | None:
        """PX4's MPC_XY_VEL_MAX, if the vehicle answers within a second (ArduPilot: WPNAV_SPEED, cm/s)."""
        from mavsdk.asyncio.plugins.param import ParamAsync

        try:
            param = ParamAsync(self.link._system)
        except Exception:  # noqa: BLE001 - no param plugin, no limit
            return None
        try:
            for name, scale in (("MPC_XY_VEL_MAX", 1.0), ("WPNAV_SPEED", 0.01)):
                try:
                    value = await asyncio.wait_for(param.get_param_float(name), 1.5)
                except Exception:  # noqa: BLE001 - unknown parameter or no answer
                    continue
                if value and value > 0:
                    return float(value) * scale
            return None
        finally:
            with contextlib.suppress(Exception):
                param.destroy()

    def _prepare_budget(self, mission: MissionPlan, home) -> None:
        from mission.geodesy import LocalFrame

        self.local = LocalFrame(home[0], home[1])
        self.waypoints = [(seq, *self.local.to_local(lat, lon)) for seq, lat, lon in mission_positions(mission.items)]

    def _open_log(self, mission: MissionPlan, home, camera) -> None:
        from companion.flight_log import FlightLogWriter
        from mission.camera import CameraModel

        config = self.config
        log_dir = config.log_dir or default_log_dir()
        metadata = {
            "kind": "overfomo-flight",
            "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "mission": {**mission.description, "items": [_item_dict(i) for i in mission.items]},
            "law": _law_metadata(self.law, self.law_source),
            "limits": asdict(self.limits),
            "camera": {"url": config.camera, "description": camera.description, **CameraModel().as_dict()},
            "model": _describe_segmenter(self.segmenter, config.model),
            "connection": config.connect,
            "home": {"lat": home[0], "lon": home[1], "alt_amsl": home[2]},
            "auto_start": config.auto_start,
            "versions": versions(),
        }
        self.writer = FlightLogWriter(log_dir, metadata)
        self.log_dir = Path(log_dir)
        self.event("start", f"law: {self.law.kind}, {self.law_source}; nominal {self.law.nominal} m/s, "
                            f"q {self.law.q} m/s; log {log_dir}")

    # -- the flight ------------------------------------------------------------------------------------------

    async def _fly(self, mission: MissionPlan, camera) -> FlightResult:
        raw = [to_mavsdk_item(item) for item in mission.items]
        self.event("upload", f"uploading {len(raw)} mission items")
        try:
            await self.link.upload_and_verify(raw)
        except CommandFailed as exc:
            raise LinkError(f"the vehicle did not take the mission: {exc}") from None
        self.event("uploaded", "mission uploaded and verified")
        self.raw_mission = raw
        if self.progress is not None:
            self.progress.start(total=len(raw))
        self.latest = LatestFrame(camera, on_event=self.event)
        self.latest.start()
        watcher = asyncio.create_task(self._watch_vehicle(), name="vehicle-watcher")
        try:
            started = await self._start()
            if started:
                await self._frame_loop()
        finally:
            self._stopping = True
            watcher.cancel()
            await asyncio.wait({watcher}, timeout=2.0)
            await self.latest.stop()
            if self.progress is not None:
                self.progress.close()
        self.event("end", f"flight ended: {self.outcome}", frames=self.frames, commands=self.commands,
                   exit_code=self.exit_code)
        return FlightResult(exit_code=self.exit_code, outcome=self.outcome or "", log_dir=self.log_dir,
                            frames=self.frames, commands=self.commands, events=self.events)

    async def _start(self, resume_at: int | None = None) -> bool:
        """Arm, take off and start the mission (--auto-start), or wait for the pilot to do it. `resume_at`:
        the mission item to go on from (after an autopilot restart)."""
        link = self.link
        if resume_at is not None:
            try:
                await self._with_frames(link.set_current_mission_item(resume_at))
            except CommandFailed as exc:
                self.event("resume_failed", f"could not set the mission to item {resume_at}: {exc}")
                return self._finish(f"resume failed: {exc}", EXIT_ABORTED)
        if not self.config.auto_start:
            self.event("waiting", "mission uploaded: waiting for the pilot to start it (AUTO.MISSION)")
            deadline = time.monotonic() + self.config.start_timeout_s
            while link.state.mode != MISSION_MODE:
                await self._process_available_frame(0.05)  # keep acking a lockstep camera while we wait
                if time.monotonic() > deadline:
                    return self._finish(f"the pilot did not start the mission within "
                                        f"{self.config.start_timeout_s:.0f} s", EXIT_ABORTED)
            self.event("mission_start", "the pilot started the mission")
            return True
        try:
            for attempt in range(1, 4):
                self.event("arm", "arming")
                await self._with_frames(link.arm())
                self.event("takeoff", "taking off")
                try:
                    await self._with_frames(link.takeoff())
                    break
                except CommandFailed as exc:
                    # An autopilot disarms by itself when the take-off does not follow the arming soon
                    # enough (PX4: COM_DISARM_PRFLT); on a lossy link the take-off can come late.
                    if attempt == 3 or link.state.in_air:
                        raise
                    self.event("takeoff_retry", f"take-off refused ({exc.result}); arming again")
            if not await self._wait_with_frames(lambda s: s.in_air, 60.0):
                return self._finish("the vehicle did not take off within 60 s", EXIT_ABORTED)
            self.takeoff_t = link.vehicle_time
            self.event("mission_start", "starting the mission (AUTO.MISSION)")
            await self._with_frames(link.start_mission())
        except CommandFailed as exc:
            self.event("start_failed", f"could not start the flight: {exc}")
            if self.link.state.in_air:
                await self._return_to_launch("start failed")
            return self._finish(f"start failed: {exc}", EXIT_ABORTED)
        return True

    async def _with_frames(self, coro):
        """Await a command while frames keep being processed (a lockstep camera must not stall time)."""
        task = asyncio.ensure_future(coro)
        while not task.done():
            await asyncio.wait({task}, timeout=0.05)
            if not task.done():
                await self._process_available_frame(0.0)
        return task.result()

    async def _wait_with_frames(self, predicate, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while not predicate(self.link.state):
            if time.monotonic() > deadline:
                return False
            await self._process_available_frame(0.1)
        return True

    def _finish(self, outcome: str, exit_code: int) -> bool:
        if self.outcome is None:
            self.outcome, self.exit_code = outcome, exit_code
        return False

    async def _watch_vehicle(self) -> None:
        """Keeps watching whatever goes wrong in one update: a flying vehicle needs its watcher."""
        while not self._stopping:
            try:
                await self._watch_vehicle_updates()
            except asyncio.CancelledError:
                raise
            except Exception as exc:  # noqa: BLE001 - logged, then back to watching
                log.debug("vehicle watcher", exc_info=True)
                self.event("error", f"vehicle watcher: {type(exc).__name__}: {exc}")
                await asyncio.sleep(0.1)

    async def _watch_vehicle_updates(self) -> None:
        """Mode changes, mission progress and the link, as they happen (not only when a frame comes)."""
        state = self.link.state
        last_current = -1
        was_connected = True
        while not self._stopping:
            await state.next_change(0.5)
            if state.connected and not was_connected:
                self.commander.observe_link_restored()
            was_connected = state.connected
            await self._watchdog()
            note = self.commander.observe_mode(state.mode)
            if note:
                self.event("mode", note, mode=state.mode)
                if state.mode == MISSION_MODE and not self.commander.mission_finished:
                    if not self.mission_started:
                        self.mission_started = True
                        self.planner.start(self.link.vehicle_time or 0.0)
                        if self.takeoff_t is None:
                            self.takeoff_t = self.link.vehicle_time
                    else:
                        self.planner.resume(self.link.vehicle_time or 0.0)
                    await self._send(self.planner.target, "mode change")
            if state.reboots == self._reboots_handled:
                self._last_vehicle_t = self.link.vehicle_time
                if state.mode == MISSION_MODE and self.mission_started:
                    self._last_mission_current = state.mission_current
            if state.mission_current != last_current:
                last_current = state.mission_current
                if self.progress is not None:
                    self.progress.mission(state.mission_current, state.mission_total)
            if self.mission_started and (state.mission_finished or self._on_return_leg(state.mission_current)):
                note = self.commander.observe_mission_finished()
                if note:
                    self.event("mission_finished", note if state.mission_finished else
                               "survey done, the mission's return leg began: adaptation stopped")

    async def _watchdog(self) -> None:
        """Frames that stopped coming: back to nominal. Runs on every telemetry update, so its clock (the
        vehicle's) is as fine as the position stream."""
        now = self.link.vehicle_time
        if now is None or not self.commander.adapting:
            return
        reason = self.planner.tick(now)
        if reason:
            self.event("fallback", reason, speed=self.planner.target)
            await self._send(self.planner.target, "fallback")

    def _on_return_leg(self, current: int) -> bool:
        """The mission's current item returns or lands: the survey part is over."""
        items = self.raw_mission
        return 0 <= current < len(items) and int(items[current].command) in (NAV_RETURN_TO_LAUNCH, NAV_LAND)

    async def _send(self, speed_target: float, why: str) -> float | None:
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
                self.event("speed_refused", f"DO_CHANGE_SPEED {speed} m/s ({why}) failed: {exc.result}")
                return None
            self.commander.acknowledged(speed)
            self.commands += 1
            if why != "frame":
                self.event("speed_sent", f"DO_CHANGE_SPEED {speed} m/s sent ({why}), acknowledged in "
                                         f"{ack_s * 1000:.0f} ms", speed=speed)
            return ack_s

    async def _frame_loop(self) -> None:
        link, config = self.link, self.config
        lost_since: float | None = None
        end_deadline: float | None = None
        while True:
            await self._process_available_frame(0.5)
            state = link.state
            now = link.vehicle_time
            if self.latest.ended:
                self.event("camera_ended", "the camera stopped for good: adapting is over, flying on at nominal")
                self.planner.on_frame(now or 0.0, None, None, failure="camera ended")
                await self._send(self.planner.target, "camera ended")
                return await self._wait_for_end()
            # link
            if not state.connected:
                lost_since = lost_since or time.monotonic()
                if time.monotonic() - lost_since > config.link_loss_timeout_s:
                    self._finish(f"the vehicle was silent for {config.link_loss_timeout_s:.0f} s", EXIT_ABORTED)
                    return
                continue
            lost_since = None
            if state.reboots != self._reboots_handled:
                if not await self._resume_after_reboot():
                    return
                continue
            # ends
            if self.commander.mission_finished:
                if end_deadline is None:
                    end_deadline = time.monotonic() + config.end_timeout_s
                    if config.auto_start and state.in_air and state.mode not in (*RETURN_MODES, MISSION_MODE):
                        await self._return_to_launch("mission finished")  # it loiters at the last waypoint
                # Landed: on the ground, or disarmed (the landed-state message may be lost; a landed
                # vehicle disarms itself within seconds).
                if not state.in_air or not state.armed or not config.auto_start:
                    self._finish("mission complete", EXIT_OK)
                    return
                if time.monotonic() > end_deadline:
                    self._finish("mission complete; the landing was not seen", EXIT_OK)
                    return
            elif self.mission_started and state.mode in RETURN_MODES:
                if not state.in_air:
                    why = f" ({self._rtl_reason})" if self._rtl_reason else ""
                    self._finish(f"the vehicle returned and landed before the mission's end{why}", EXIT_ABORTED)
                    return
            elif self.mission_started and not state.in_air and not state.armed:
                # Debounced: right after an autopilot restart the new heartbeat may come before the clock
                # jump that tells it was a restart.
                self._landed_since = self._landed_since or time.monotonic()
                if time.monotonic() - self._landed_since > 2.0:
                    self._finish("the vehicle landed and disarmed before the mission's end", EXIT_ABORTED)
                    return
            else:
                self._landed_since = None

    async def _resume_after_reboot(self) -> bool:
        """The autopilot restarted (its clock went back): its mission and state are gone. Upload the mission
        again and go on from the leg that was interrupted (--auto-start), or wait for the pilot."""
        link = self.link
        self._reboots_handled = link.state.reboots
        if self.takeoff_t is not None and self._last_vehicle_t is not None:
            self._elapsed_before_reboot += max(0.0, self._last_vehicle_t - self.takeoff_t)
        self.takeoff_t = None
        first_waypoint = min((seq for seq, *_ in self.waypoints if seq > 0), default=0)
        resume_at = max(first_waypoint, self._last_mission_current - 1)
        self.event("autopilot_restarted", f"the autopilot restarted mid-flight: uploading the mission again and "
                                          f"resuming at item {resume_at}", resume_at=resume_at)
        self.mission_started = False
        self.commander = SpeedCommander(min_step_mps=self.limits.min_step_mps)
        try:
            await link.wait_ready()
            await self._with_frames(link.upload_and_verify(self.raw_mission))
        except (LinkError, CommandFailed) as exc:
            self._finish(f"could not resume after the autopilot restarted: {exc}", EXIT_ABORTED)
            return False
        self.event("uploaded", "mission uploaded and verified again")
        self._landed_since = None
        return await self._start(resume_at)

    async def _wait_for_end(self) -> None:
        deadline = time.monotonic() + self.config.end_timeout_s
        while time.monotonic() < deadline:
            if self.commander.mission_finished or not self.link.state.in_air:
                self._finish("mission complete (without the camera)" if self.commander.mission_finished
                             else "the vehicle landed", EXIT_ABORTED)
                return
            await asyncio.sleep(0.5)
        self._finish("the camera stopped and the mission did not end in time", EXIT_ABORTED)

    async def _return_to_launch(self, why: str) -> None:
        if self._rtl_requested:
            return
        self._rtl_requested = True
        self._rtl_reason = why
        self.event("rtl", f"return to launch: {why}")
        try:
            await self.link.return_to_launch()
        except CommandFailed as exc:
            self.event("rtl_refused", f"return to launch refused: {exc}")

    # -- one frame -------------------------------------------------------------------------------------------

    async def _process_available_frame(self, timeout_s: float) -> None:
        frame = await self.latest.next(timeout_s)
        if frame is None:
            return
        try:
            await self._process(frame)
        except Exception as exc:  # noqa: BLE001 - one bad frame must not end a flight in the air
            log.debug("frame %s", frame.seq, exc_info=True)
            self.event("error", f"frame {frame.seq} not processed: {type(exc).__name__}: {exc}", seq=frame.seq)
            await self.latest.camera.ack(frame.seq)

    def _capture_time(self, frame: Frame) -> float | None:
        if frame.clock == "vehicle":
            return frame.t
        return self.link.clock.to_vehicle(frame.t)

    async def _infer(self, image) -> tuple[float | None, float | None, str | None, float]:
        """(cr, cl, failure, seconds). Inference runs in its own thread; one still running from an earlier
        frame means this one is skipped (never a queue)."""
        if self._inference_busy is not None and not self._inference_busy.done():
            return None, None, "inference still busy with an earlier frame", 0.0
        started = time.monotonic()
        future = self._inference.submit(self.segmenter.metrics, image)
        self._inference_busy = future
        # A hung model: give up on this frame after a while (the frame watchdog has long since brought the
        # nominal speed back on a real vehicle; a lockstep simulator is waiting for us).
        hang_s = max(5.0, 5 * self.limits.inference_budget_s)
        try:
            cr, cl = await asyncio.wait_for(asyncio.wrap_future(future), hang_s)
        except TimeoutError:
            return None, None, f"inference hung for {hang_s:.0f} s", time.monotonic() - started
        except Exception as exc:  # noqa: BLE001 - any model failure means: fly nominal, log it, go on
            return None, None, f"inference failed: {type(exc).__name__}: {exc}", time.monotonic() - started
        return float(cr), float(cl), None, time.monotonic() - started

    async def _process(self, frame: Frame) -> None:
        link = self.link
        t = self._capture_time(frame)
        waited = time.monotonic()
        tag = await link.position_at(t) if t is not None else None
        geotag_wait_ms = (time.monotonic() - waited) * 1000.0
        adapting = self.commander.adapting
        cr, cl, failure, infer_s = await self._infer(frame.image)
        G = law_speed = None
        speed_cmd = None
        fallback = None
        if adapting:
            self._check_budget()
            # Late in vehicle time, not wall time: a lockstep simulator waits for us, a real vehicle does not.
            now = link.vehicle_time
            late_s = now - t if now is not None and t is not None else infer_s
            decision = self.planner.on_frame(t if t is not None else 0.0, cr, cl, failure=failure, late_s=late_s)
            G, law_speed, speed_cmd, fallback = decision.G, decision.law_speed, decision.target, decision.fallback
            if fallback:
                self.event("fallback", f"frame {frame.seq}: {fallback}; nominal speed", seq=frame.seq)
        elif failure is not None:
            self.event("inference_error", f"frame {frame.seq}: {failure}", seq=frame.seq)
        elif cr is not None:
            with contextlib.suppress(ValueError):
                G = float(self.law.G(cr, cl))
        ack_s = await self._send(speed_cmd, "frame") if speed_cmd is not None else None
        command_latency_ms = (time.monotonic() - frame.received) * 1000.0 if ack_s is not None else None
        await self.latest.camera.ack(frame.seq)
        latency_ms = (time.monotonic() - frame.received) * 1000.0
        self.frames += 1
        state = link.state
        record = {
            "seq": frame.seq, "t": t,
            "lat": _num(tag.lat) if tag else None, "lon": _num(tag.lon) if tag else None,
            "alt": _num(tag.alt) if tag else None, "yaw": _num(tag.yaw) if tag else None,
            "speed": _num(tag.speed) if tag else None,
            "speed_cmd": speed_cmd, "cr": cr, "cl": cl, "G": G,
            "infer_ms": round(infer_s * 1000.0, 2),
            "law_speed": law_speed, "sent": ack_s is not None,
            "ack_ms": round(ack_s * 1000.0, 2) if ack_s is not None else None,
            "latency_ms": round(latency_ms, 2),
            "command_latency_ms": round(command_latency_ms, 2) if command_latency_ms is not None else None,
            "mode": state.mode, "mission_current": state.mission_current, "adapting": adapting,
            "floor": self.planner.floor, "fallback": fallback or failure,
            "geotag": tag.source if tag else "none", "geotag_gap_s": round(tag.gap_s, 3) if tag else None,
            "geotag_wait_ms": round(geotag_wait_ms, 2),
        }
        header = frame.header
        for key in ("lat", "lon", "alt", "yaw", "speed"):
            if key in header:
                record[f"true_{key}"] = header[key]
        if self.writer is not None:
            try:
                await asyncio.get_running_loop().run_in_executor(None, self.writer.write_frame, record, frame.image)
            except OSError as exc:
                self.event("log_error", f"frame {frame.seq} not logged: {exc}")
        if self.progress is not None:
            self.progress.frame(record)

    def _check_budget(self) -> None:
        max_s = self.limits.max_flight_time_s
        now = self.link.vehicle_time
        latest = self.link.positions.latest
        if max_s is None or now is None or latest is None or self.takeoff_t is None:
            return
        here = self.local.to_local(latest.lat, latest.lon)
        current = self.link.state.mission_current
        ahead = [(e, n) for seq, e, n in self.waypoints if seq >= current]
        remaining = remaining_path_m(here, ahead, 0, home=(0.0, 0.0))
        elapsed = self._elapsed_before_reboot + now - self.takeoff_t
        verdict = budget_verdict(remaining_m=remaining, elapsed_s=elapsed, max_flight_time_s=max_s,
                                 low=self.limits.low, high=self.limits.high, margin=self.limits.budget_margin)
        if verdict.return_now:
            self.event("budget_rtl", f"{remaining:.0f} m left need {verdict.required_mps:.1f} m/s, more than "
                                     f"{self.limits.high} m/s: the flight-time budget forces a return")
            task = asyncio.ensure_future(self._return_to_launch("flight-time budget"))
            self._background.add(task)
            task.add_done_callback(self._background.discard)
            return
        if verdict.floor != self.planner.floor:
            if verdict.floor is not None and (self.planner.floor is None
                                              or abs(verdict.floor - self.planner.floor) > 0.05):
                self.event("budget_floor", f"flight-time budget: speed floor raised to {verdict.floor:.2f} m/s",
                           floor=verdict.floor)
                self.planner.set_floor(verdict.floor)
            elif verdict.floor is None:
                self.planner.set_floor(None)


WARNING_EVENTS = frozenset({
    "fallback", "speed_refused", "error", "inference_error", "autopilot_restarted", "link_lost", "camera_lost",
    "vehicle_rebooted", "rtl", "budget_rtl", "start_failed", "rtl_refused", "resume_failed", "log_error",
    "camera_ended",
})


def _num(value: float) -> float | None:
    return value if value is not None and math.isfinite(value) else None


def _item_dict(item) -> dict:
    return {name: _num(float(getattr(item, name))) for name in
            ("seq", "frame", "command", "current", "autocontinue", "param1", "param2", "param3", "param4",
             "x", "y", "z")}


def _law_metadata(law, source: str) -> dict:
    data = law.as_dict()
    out = {**data.get("law", {}), "source": source}
    for key in ("key_points", "calibration", "format_version"):
        if key in data:
            out[key] = data[key]
    return out


def _describe_segmenter(segmenter, model_path) -> dict:
    described = {"path": str(model_path) if model_path else "default", "class": type(segmenter).__name__}
    info = getattr(segmenter, "info", None)
    if getattr(info, "architecture", None):
        described["architecture"] = info.architecture
    for attr in ("path", "backend", "temperature"):
        value = getattr(segmenter, attr, None)
        if value is not None and isinstance(value, str | int | float | Path):
            described[attr] = str(value) if isinstance(value, Path) else value
    return described


async def fly(config: FlyConfig, *, segmenter: Segmenter | None = None, progress=None) -> FlightResult:
    """Fly one mission. Raises UserError before take-off for bad input; returns how the flight ended."""
    loop = asyncio.get_running_loop()
    loop.set_default_executor(concurrent.futures.ThreadPoolExecutor(max_workers=16, thread_name_prefix="fly"))
    return await Flight(config, segmenter=segmenter, progress=progress).run()
