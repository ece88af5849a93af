"""The frame pipeline: one frame -> geotag and metrics -> the law's speed (and DO_CHANGE_SPEED) -> one log
record (with the model's class map) -> the frame's ack, once the app is ready for the next frame. Inference and log writing run in threads
of their own, so a slow model or disk never stalls the event loop, and an inference still busy means the next
frame is skipped, never queued.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import logging
import math
import time
from typing import Any

from companion.flight.adaptation import SpeedControl
from companion.flight.cameras import Frame, LatestFrame
from companion.flight.tasks import await_while
from companion.perception.segmenter import FrameAnalysis

log = logging.getLogger(__name__)


# How long a frame waits for the telemetry of its instant. A camera on the vehicle's clock (the simulator's
# stream) sends it right after the frame, and a lockstep one lets no time pass until the ack: waiting long
# there costs no flight time, and a loaded host that delivers the burst late must not change the flight. A
# camera on this computer's clock waits at most a position period and a frame interval.
GEOTAG_WAIT_S = {"vehicle": 5.0, "local": 1.0}
HUNG_WALL_S = 60.0  # an inference this long in wall time is hung even where vehicle time cannot be seen


class FramePipeline:
    """Frames one at a time. A processed frame is held: its ack goes out when the app is ready for the next
    frame (`process_available` again, or `release`), after `SpeedControl.settle`. A lockstep camera's time
    therefore stands still until everything the app decides after a frame (start the mission, send the speed,
    go home) has been sent and acknowledged: it all lands at that frame's instant, and no decision depends
    on how fast this computer was."""

    def __init__(
        self,
        link,
        latest: LatestFrame,
        segmenter,
        control: SpeedControl,
        *,
        events,
        writer=None,
        progress=None,
        truth=None,
    ):
        self.link, self.latest, self.segmenter, self.control = link, latest, segmenter, control
        self.events, self.writer, self.progress = events, writer, progress
        self.truth = (
            truth  # the evaluation's oracle law: mission.ground_truth.LabelCover, whose cr it flies on
        )
        self.frames = 0
        self._held: Frame | None = None
        self._inference = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="inference")
        self._inference_busy: concurrent.futures.Future | None = None
        # One writer thread: records reach the log in frame order.
        self._log_writer = concurrent.futures.ThreadPoolExecutor(
            max_workers=1, thread_name_prefix="flight-log"
        )

    async def process_available(self, timeout_s: float) -> bool:
        """Release the frame held, then process the newest frame if one comes within timeout_s, and hold it.
        True if a frame came. A frame that fails is logged (and held like any other)."""
        await self.release()
        frame = await self.latest.next(timeout_s)
        if frame is None:
            return False
        self._held = frame
        try:
            await self.process(frame)
        except (
            Exception
        ) as exc:  # one bad frame must not end a flight in the air (logged, traceback in debug)
            log.debug("frame %s", frame.seq, exc_info=True)
            self.events(
                "error", f"frame {frame.seq} not processed: {type(exc).__name__}: {exc}", seq=frame.seq
            )
        return True

    async def release(self) -> None:
        """Acknowledge the frame held, once what the vehicle's state so far calls for has been sent."""
        frame, self._held = self._held, None
        if frame is None:
            return
        try:
            await self.control.settle()
        except Exception as exc:  # the frame is acknowledged whatever happened
            log.debug("settling before the ack of frame %s", frame.seq, exc_info=True)
            self.events("error", f"before the ack of frame {frame.seq}: {type(exc).__name__}: {exc}")
        finally:
            await self.latest.camera.ack(frame.seq)

    async def while_awaiting(self, awaitable):
        """Await a command while new frames keep being processed. The frame held stays held: the command
        lands at its instant (a lockstep camera sends nothing new meanwhile; another camera's next frame is
        processed, which releases it)."""

        async def new_frames():
            if self.latest.waiting:
                await self.process_available(0.0)

        return await await_while(awaitable, new_frames)

    async def wait_until(self, predicate, timeout_s: float, *, poll_s: float = 2.0) -> bool:
        """Process frames until the vehicle's state satisfies predicate (True) or timeout_s passes (False). The
        state is looked at with a frame held, right after its processing (so the caller's next step happens at
        that frame's instant), and every poll_s while no frame comes."""
        deadline = time.monotonic() + timeout_s
        looked = time.monotonic()
        while True:
            now = time.monotonic()
            if self._held is not None or now - looked >= poll_s:
                if predicate(self.link.state):
                    return True
                looked = now
            if now > deadline:
                return False
            await self.process_available(0.1)

    def _capture_time(self, frame: Frame) -> float | None:
        if frame.clock == "vehicle":
            return frame.t
        return self.link.clock.to_vehicle(frame.t)

    async def _infer(self, image, t: float | None) -> tuple[FrameAnalysis | None, str | None, float]:
        """(the model's analysis, failure, seconds). One inference still running from an earlier frame means
        this one is skipped (never a queue)."""
        if self._inference_busy is not None and not self._inference_busy.done():
            return None, "inference still busy with an earlier frame", 0.0
        started = time.monotonic()
        future = self._inference.submit(self.segmenter.analyse, image)
        self._inference_busy = future
        result = asyncio.wrap_future(future)
        # A hung model: give up on this frame once hang_s of vehicle time passed since the capture (a real
        # vehicle flies on meanwhile; a lockstep simulator waits for this frame, so a slow computer changes
        # nothing), or after HUNG_WALL_S of wall time where vehicle time cannot be seen.
        hang_s = max(5.0, 5 * self.control.plan.limits.inference_budget_s)
        while not result.done():
            await asyncio.wait({result}, timeout=0.1)
            now, wall_s = self.link.vehicle_time, time.monotonic() - started
            waited_s = now - t if now is not None and t is not None else wall_s
            if not result.done() and (waited_s > hang_s or wall_s > HUNG_WALL_S):
                result.cancel()
                return None, f"inference hung for {hang_s:.0f} s", wall_s
        try:
            analysis = result.result()
        except Exception as exc:  # noqa: BLE001 - any model failure means: fly nominal, log it, go on
            return None, f"inference failed: {type(exc).__name__}: {exc}", time.monotonic() - started
        return analysis, None, time.monotonic() - started

    async def process(self, frame: Frame) -> dict[str, Any]:
        link, control = self.link, self.control
        planner = control.planner
        t = self._capture_time(frame)
        waited = time.monotonic()
        tag = await link.position_at(t, GEOTAG_WAIT_S[frame.clock]) if t is not None else None
        geotag_wait_ms = (time.monotonic() - waited) * 1000.0
        await control.settle()  # the vehicle's state as of the capture: mode, mission progress
        adapting = control.adapting
        # what the frame is decided on, as logged (a pilot's command may change the mode meanwhile)
        mode, mission_current = link.state.mode_name, link.state.mission_current
        analysis, failure, infer_s = await self._infer(frame.image, t)
        cr, cl = (analysis.cr, analysis.cl) if analysis is not None else (None, None)
        law_cr, true_cr = cr, None
        if (
            self.truth is not None
        ):  # the oracle: the law reads the ground truth under the frame, not the model
            true_cr = law_cr = (
                self.truth.cover(tag.lat, tag.lon, tag.yaw, tag.alt) if tag is not None else None
            )
            if true_cr is None and failure is None:
                failure = "oracle: no geotag to read the ground truth at"
        G = law_speed = speed_cmd = fallback = None
        if adapting:
            control.check_budget(t, tag)
            # Late in vehicle time, not wall time: a lockstep simulator waits for us, a real vehicle does not.
            now = link.vehicle_time
            late_s = now - t if now is not None and t is not None else infer_s
            decision = planner.on_frame(
                t if t is not None else 0.0, law_cr, cl, failure=failure, late_s=late_s
            )
            G, law_speed, speed_cmd, fallback = (
                decision.G,
                decision.law_speed,
                decision.target,
                decision.fallback,
            )
            if fallback:
                self.events("fallback", f"frame {frame.seq}: {fallback}; nominal speed", seq=frame.seq)
        elif failure is not None:
            self.events("inference_error", f"frame {frame.seq}: {failure}", seq=frame.seq)
        elif law_cr is not None:
            with contextlib.suppress(ValueError):
                G = float(planner.law.G(law_cr, cl))
        ack_s = await control.send(speed_cmd, "frame") if speed_cmd is not None else None
        command_latency_ms = (time.monotonic() - frame.received) * 1000.0 if ack_s is not None else None
        latency_ms = (time.monotonic() - frame.received) * 1000.0
        self.frames += 1
        record = {
            "seq": frame.seq,
            "t": t,
            "lat": _num(tag.lat) if tag else None,
            "lon": _num(tag.lon) if tag else None,
            "alt": _num(tag.alt) if tag else None,
            "yaw": _num(tag.yaw) if tag else None,
            "speed": _num(tag.speed) if tag else None,
            "speed_cmd": speed_cmd,
            "cr": cr,
            "cl": cl,
            "G": G,
            "infer_ms": round(infer_s * 1000.0, 2),
            "law_speed": law_speed,
            "sent": ack_s is not None,
            "ack_ms": round(ack_s * 1000.0, 2) if ack_s is not None else None,
            "latency_ms": round(latency_ms, 2),
            "command_latency_ms": round(command_latency_ms, 2) if command_latency_ms is not None else None,
            "mode": mode,
            "mission_current": mission_current,
            "adapting": adapting,
            "floor": planner.floor,
            "fallback": fallback or failure,
            "geotag": tag.source if tag else "none",
            "geotag_gap_s": round(tag.gap_s, 3) if tag else None,
            "geotag_wait_ms": round(geotag_wait_ms, 2),
        }
        if self.truth is not None:
            record["true_cr"] = true_cr
        for key in ("lat", "lon", "alt", "yaw", "speed"):
            if key in frame.header:
                record[f"true_{key}"] = frame.header[key]
        if "blur_px" in frame.header:  # the motion blur the simulator rendered the frame with
            record["blur_px"] = frame.header["blur_px"]
        if self.writer is not None:
            try:
                await asyncio.get_running_loop().run_in_executor(
                    self._log_writer,
                    self.writer.write_frame,
                    record,
                    frame.image,
                    analysis.classes if analysis is not None else None,
                )
            except OSError as exc:
                self.events("log_error", f"frame {frame.seq} not logged: {exc}")
        if self.progress is not None:
            self.progress.frame(record)
        return record

    def close(self) -> None:
        self._inference.shutdown(wait=False, cancel_futures=True)
        self._log_writer.shutdown(wait=True)  # the last record reaches the disk before the log is closed


def _num(value: float) -> float | None:
    return value if value is not None and math.isfinite(value) else None
