"""End-to-end: the real companion (MAVSDK client, camera stream client, ONNX inference, flight log) against
the real SITL bridge in lockstep, over a small synthetic field. Few flights, each shared by several
assertions:

- an OverFOMO flight and a constant-law flight that complete; records, geotags, the law, lush vs bare;
- a faulty flight: 10 % MAVLink packet loss (a UDP relay), a camera that stalls for 5 s (a stream proxy),
  inference that raises; it still finishes, and the log says what happened;
- the bridge restarting mid-flight; kill -9 of the companion; bad input before take-off.

The segmentation model (conftest.py's `model`) is a tiny ONNX graph, an excess-green threshold, so the
tests neither need the trained default model nor torch, and cr / cl still respond to the vegetation.
"""

from __future__ import annotations

import asyncio
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from sitl_fixtures import FLIGHT_FIELD_SIZE, LossyUdpRelay, bridge_home, free_port, planned_survey

from companion.flight.app import EXIT_OK, FlyConfig, fly
from companion.law.speed_law import OverFomoLaw
from companion.log.flight_log import read_flight_log
from mission.frame_stream import ACK_MAGIC, FRAME_MAGIC, encode_ack
from mission.geodesy import LocalFrame

REPO = Path(__file__).resolve().parents[1]
NOMINAL = 3.0

pytestmark = pytest.mark.slow  # every test here flies, or starts the bridge and the companion


# --- the bridge and what stands between it and the companion (workdir, model, field_dir: conftest.py) ---------


class SitlBridge:
    """The real SITL bridge (sitl_bridge.bridge.Bridge) in lockstep, in a background thread of this process:
    MAVLink out to `mavlink_port`, frames served on `camera_port`. `restart()` is a fresh autopilot on the
    same addresses, as after a reboot."""

    def __init__(
        self,
        field: Path,
        *,
        mavlink_port: int,
        camera_port: int,
        speedup: float | None = None,
        gcs_port: int | None = None,
    ):
        self.field, self.mavlink_port, self.camera_port = field, mavlink_port, camera_port
        self.speedup, self.gcs_port = speedup, gcs_port
        self.bridge = None

    def start(self) -> SitlBridge:
        from sitl_bridge.bridge import Bridge, BridgeConfig
        from sitl_bridge.clock import ClockMode

        self.bridge = Bridge(
            BridgeConfig(
                field_dir=self.field,
                mavlink_url=f"udpout://127.0.0.1:{self.mavlink_port}",
                camera_url=f"tcp://127.0.0.1:{self.camera_port}",
                gcs_url=f"udpout://127.0.0.1:{self.gcs_port}" if self.gcs_port else None,
                clock=ClockMode.LOCKSTEP,
                speedup=self.speedup,
                lockstep_timeout_s=10.0,
            )
        )
        self.bridge.start()
        return self

    def restart(self) -> None:
        self.stop()
        self.start()

    def stop(self) -> None:
        if self.bridge is not None:
            self.bridge.stop()
            self.bridge = None


class StallingCameraProxy(threading.Thread):
    """Between the bridge's camera and the companion: forwards frames and acks, except that frames whose
    capture time falls in [stall_from_t, stall_from_t + stall_s) are swallowed (and acked here, so that the
    lockstep simulation goes on): to the companion the camera stalls."""

    def __init__(self, bridge_port: int, *, stall_after_s: float, stall_s: float):
        super().__init__(daemon=True)
        self.bridge_port = bridge_port
        self.listener = socket.socket()
        self.listener.bind(("127.0.0.1", 0))
        self.listener.listen(4)
        self.port = self.listener.getsockname()[1]
        self.stall_after_s, self.stall_s = stall_after_s, stall_s
        self.first_t: float | None = None
        self.swallowed: list[float] = []
        self._halt = threading.Event()

    @staticmethod
    def _exact(sock, n: int) -> bytes:
        data = b""
        while len(data) < n:
            chunk = sock.recv(n - len(data))
            if not chunk:
                raise ConnectionError("closed")
            data += chunk
        return data

    def run(self) -> None:
        self.listener.settimeout(0.2)
        while not self._halt.is_set():
            try:
                client, _ = self.listener.accept()
            except (TimeoutError, OSError):
                continue
            try:
                upstream = socket.create_connection(("127.0.0.1", self.bridge_port), timeout=5)
            except OSError:
                client.close()
                continue
            acks = threading.Thread(target=self._acks, args=(client, upstream), daemon=True)
            acks.start()
            try:
                self._frames(client, upstream)
            except OSError:
                pass
            finally:
                client.close()
                upstream.close()

    def _frames(self, client, upstream) -> None:
        upstream.settimeout(None)
        while not self._halt.is_set():
            magic = self._exact(upstream, 4)
            assert magic == FRAME_MAGIC
            header_bytes = self._exact(upstream, struct.unpack("<I", self._exact(upstream, 4))[0])
            payload = self._exact(upstream, struct.unpack("<I", self._exact(upstream, 4))[0])
            header = json.loads(header_bytes)
            t = float(header["t"])
            if self.first_t is None and header.get("alt", 0) > 8.0:
                self.first_t = t  # count from when the survey is under way
            if self.first_t is not None and 0 <= t - self.first_t - self.stall_after_s < self.stall_s:
                self.swallowed.append(t)
                upstream.sendall(encode_ack(int(header["seq"])))
                continue
            client.sendall(
                magic
                + struct.pack("<I", len(header_bytes))
                + header_bytes
                + struct.pack("<I", len(payload))
                + payload
            )

    def _acks(self, client, upstream) -> None:
        try:
            while True:
                data = self._exact(client, 8)
                assert data[:4] == ACK_MAGIC
                upstream.sendall(data)
        except (OSError, AssertionError):
            pass

    def stop(self) -> None:
        self._halt.set()
        self.listener.close()
        self.join(2)


class Pilot(threading.Thread):
    """A ground-station pilot on the bridge's second link (pymavlink): once the survey reaches mission item
    `at_item`, switches to HOLD for `hold_s` of vehicle time, then back to AUTO.MISSION."""

    def __init__(self, port: int, *, at_item: int | None = None, hold_s: float = 0.0, start: bool = False):
        super().__init__(daemon=True)
        self.start_mission = start
        self.started_at: float | None = None
        os.environ.setdefault("MAVLINK20", "1")
        from pymavlink import mavutil

        self.conn = mavutil.mavlink_connection(
            f"udpin:127.0.0.1:{port}", source_system=255, source_component=190
        )
        self.at_item, self.hold_s = at_item, hold_s
        self.held_at: float | None = None
        self.resumed_at: float | None = None
        self._halt = threading.Event()

    def _mode(self, sub: int) -> None:  # PX4 AUTO (4) with a sub-mode: 3 LOITER, 4 MISSION
        self.conn.mav.command_long_send(1, 1, 176, 0, 1, 4, sub, 0, 0, 0, 0)

    def run(self) -> None:
        t = 0.0
        while not self._halt.is_set() and (self.resumed_at is None or self.at_item is None):
            msg = self.conn.recv_match(
                type=["GLOBAL_POSITION_INT", "MISSION_CURRENT"], blocking=True, timeout=0.2
            )
            if msg is None:
                continue
            if msg.get_type() == "GLOBAL_POSITION_INT":
                t = msg.time_boot_ms / 1000.0
            if (
                self.start_mission
                and self.started_at is None
                and msg.get_type() == "MISSION_CURRENT"
                and msg.total >= 3
            ):
                # the companion has uploaded the survey: arm and switch to AUTO.MISSION, which takes off
                self.conn.mav.command_long_send(1, 1, 400, 0, 1, 0, 0, 0, 0, 0, 0)
                time.sleep(0.05)
                self._mode(4)
                self.started_at = t
            if self.at_item is None:
                continue
            if self.held_at is None and msg.get_type() == "MISSION_CURRENT" and msg.seq >= self.at_item:
                self._mode(3)
                self.held_at = t
            elif self.held_at is not None and t >= self.held_at + self.hold_s:
                self._mode(4)
                self.resumed_at = t

    def stop(self) -> None:
        self._halt.set()
        self.join(2)
        self.conn.close()


class FlakySegmenter:
    """The real segmenter, raising on a few calls: inference failures in flight."""

    def __init__(self, inner, fail_calls: set[int]):
        self.inner, self.fail_calls, self.calls = inner, fail_calls, 0

    def analyse(self, rgb):
        self.calls += 1
        if self.calls in self.fail_calls:
            raise RuntimeError(f"injected inference failure on call {self.calls}")
        return self.inner.analyse(rgb)


def fly_bounded(config: FlyConfig, *, segmenter=None, timeout_s: float = 150.0, stacks_after_s: float = 40.0):
    """Fly, bounded; a flight still going after `stacks_after_s` writes its tasks' stacks beside its log
    (these flights take 5 to 30 s: a longer one is stuck somewhere worth knowing)."""

    async def main():
        flight = asyncio.ensure_future(fly(config, segmenter=segmenter))
        done, _ = await asyncio.wait({flight}, timeout=stacks_after_s)
        if not done:
            import io

            out = io.StringIO()
            for task in asyncio.all_tasks():
                task.print_stack(file=out)
            Path(f"{config.log_dir}.stacks.txt").write_text(out.getvalue())  # noqa: ASYNC240 - a test's post-mortem
        return await asyncio.wait_for(flight, max(1.0, timeout_s - stacks_after_s))

    return asyncio.run(main())


def fly_config(field_dir, model, log_dir, *, mavlink_port, camera_port, **kw) -> FlyConfig:
    return FlyConfig(
        connect=f"udpin://127.0.0.1:{mavlink_port}",
        camera=f"tcp://127.0.0.1:{camera_port}",
        field=field_dir,
        model=model,
        log_dir=log_dir,
        auto_start=True,
        nominal=NOMINAL,
        progress=False,
        **kw,
    )


def run_flight(
    workdir, field_dir, model, name, *, segmenter=None, relay_loss=None, stall=None, speedup=None, **kw
):
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    relay = proxy = None
    bridge_target = mavlink_port
    if relay_loss is not None:
        relay = LossyUdpRelay(mavlink_port, loss=relay_loss, seed=1)
        bridge_target = relay.port
    bridge = SitlBridge(
        field_dir, mavlink_port=bridge_target, camera_port=camera_port, speedup=speedup
    ).start()
    companion_camera = camera_port
    if stall is not None:
        proxy = StallingCameraProxy(camera_port, stall_after_s=stall[0], stall_s=stall[1])
        proxy.start()
        companion_camera = proxy.port
    try:
        config = fly_config(
            field_dir, model, workdir / name, mavlink_port=mavlink_port, camera_port=companion_camera, **kw
        )
        result = fly_bounded(config, segmenter=segmenter)
    finally:
        bridge.stop()
        if relay is not None:
            relay.close()
        if proxy is not None:
            proxy.stop()
    return result, read_flight_log(workdir / name), {"relay": relay, "proxy": proxy}


@pytest.fixture(scope="module")
def overfomo_flight(workdir, field_dir, model):
    return run_flight(workdir, field_dir, model, "overfomo")


@pytest.fixture(scope="module")
def constant_flight(workdir, field_dir, model):
    return run_flight(workdir, field_dir, model, "constant", law="constant")


# --- the nominal flights --------------------------------------------------------------------------------------


def surveying(frames):
    return [f for f in frames if f.get("adapting") and f.get("speed_cmd") is not None]


def test_overfomo_mission_completes_with_one_record_per_frame(overfomo_flight):
    result, log, _ = overfomo_flight
    assert result.exit_code == EXIT_OK, result.outcome
    assert log.problems == []
    seqs = [f["seq"] for f in log.frames]
    assert len(seqs) == len(set(seqs)) == result.frames > 20
    assert seqs == sorted(seqs)
    assert all(log.image_path(f).is_file() for f in log.frames)
    # Each frame's class map is the one cr was counted on: its share of crop + weed pixels is the logged cr.
    inferred = [f for f in log.frames if f["cr"] is not None]
    assert len(inferred) > 20
    for frame in inferred:
        classes = log.load_classes(frame)
        assert classes is not None and classes.dtype == np.uint8 and set(np.unique(classes)) <= {0, 1, 2}
        assert float((classes > 0).mean()) == pytest.approx(frame["cr"], abs=1e-12), frame["seq"]
    # the blur the bridge rendered each frame with, from its camera header (the paper's law: at least 1 px)
    assert all(f["blur_px"] >= 1.0 for f in log.frames if f.get("image"))
    kinds = [e["kind"] for e in log.events]
    assert "mission_finished" in kinds and kinds[-1] == "end"
    assert len(surveying(log.frames)) >= 10
    assert log.metadata["law"]["kind"] == "overfomo" and log.metadata["home"]["lat"]


def test_geotags_are_within_10_cm_of_the_true_pose(overfomo_flight):
    _, log, _ = overfomo_flight
    frame = LocalFrame(log.metadata["home"]["lat"], log.metadata["home"]["lon"])
    errors = []
    for f in log.frames:
        if f["lat"] is None or "true_lat" not in f:
            continue
        e1, n1 = frame.to_local(f["lat"], f["lon"])
        e2, n2 = frame.to_local(f["true_lat"], f["true_lon"])
        errors.append(float(np.hypot(e1 - e2, n1 - n2)))
    assert len(errors) == len(log.frames)
    assert max(errors) < 0.1, f"worst geotag error {max(errors):.3f} m"


def test_lockstep_frames_never_wait_out_the_geotag_wait(overfomo_flight):
    """The bridge sends each frame instant's pose with the frame, stamped in whole milliseconds: no frame
    waits out GEOTAG_WAIT_S for a later sample (which, in lockstep, never comes before the frame's ack). When
    the truncated stamp was taken for an earlier instant, every other frame did: 90 s of each demo flight.
    (A wait that ends short of the bound is the sample found, however loaded the host.)"""
    from companion.flight.pipeline import GEOTAG_WAIT_S

    _, log, _ = overfomo_flight
    waits = [f["geotag_wait_ms"] for f in log.frames if f["t"] is not None]
    assert len(waits) == len(log.frames) > 20
    bound_ms = 1000 * GEOTAG_WAIT_S["vehicle"]
    assert max(waits) < 0.9 * bound_ms, f"a frame waited {max(waits):.0f} ms of {bound_ms:.0f} for its geotag"


def test_commanded_speeds_are_the_g_law_of_the_logged_metrics(overfomo_flight):
    _, log, _ = overfomo_flight
    law = OverFomoLaw(NOMINAL, 1.0)
    checked = 0
    for f in log.frames:
        if not f.get("adapting"):
            continue
        if f["fallback"] or f["cr"] is None:
            law.reset()
            continue
        assert f["G"] == pytest.approx(law.G(f["cr"], f["cl"]), abs=1e-9)
        assert f["speed_cmd"] == pytest.approx(law.step(f["cr"], f["cl"]), abs=1e-9)
        assert NOMINAL - 1.0 <= f["speed_cmd"] <= NOMINAL + 1.0
        checked += 1
    assert checked >= 10
    # and what was sent was acknowledged: the sent speeds are the commanded ones
    assert any(f["sent"] and f["ack_ms"] is not None for f in log.frames)


def zone_of(frame_record, field_meta, local: LocalFrame) -> str | None:
    """The synthetic field's zone under a frame's true position (zones run along the long axis)."""
    east, north = local.to_local(frame_record["true_lat"], frame_record["true_lon"])
    width, height = field_meta["size_m"]
    if field_meta["long_axis"] == "north-south":
        along = height / 2.0 - north  # from the north edge
    else:
        along = east + width / 2.0  # from the west edge
    for zone in field_meta["zones"]:
        if zone["start_m"] <= along < zone["end_m"]:
            return zone["kind"]
    return None


def test_overfomo_flies_slower_over_lush_zones_than_over_bare_ones(overfomo_flight, field_dir):
    _, log, _ = overfomo_flight
    meta = json.loads((field_dir / "field.json").read_text())
    local = LocalFrame(meta["origin"]["lat"], meta["origin"]["lon"])
    by_zone: dict[str, list[float]] = {}
    for f in surveying(log.frames):
        kind = zone_of(f, meta, local)
        if kind:
            by_zone.setdefault(kind, []).append(f["speed_cmd"])
    assert by_zone.get("lush") and by_zone.get("bare"), by_zone.keys()
    assert np.mean(by_zone["lush"]) < np.mean(by_zone["bare"]) - 0.3, by_zone
    cr_lush = [f["cr"] for f in surveying(log.frames) if zone_of(f, meta, local) == "lush"]
    cr_bare = [f["cr"] for f in surveying(log.frames) if zone_of(f, meta, local) == "bare"]
    assert np.mean(cr_lush) > np.mean(cr_bare)


def test_constant_law_mission_completes_at_the_nominal_speed(constant_flight, overfomo_flight):
    result, log, _ = constant_flight
    assert result.exit_code == EXIT_OK, result.outcome
    commanded = {f["speed_cmd"] for f in surveying(log.frames)}
    assert commanded == {NOMINAL}
    assert sum(f["sent"] for f in log.frames) <= 3  # once per entry into AUTO.MISSION, not per frame
    assert log.metadata["law"]["kind"] == "constant"


# --- faults --------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def faulty_flight(workdir, field_dir, model):
    from companion.perception.segmenter import Segmenter

    # Between frames the simulation runs at most 5 x real time here (50 by default): telemetry flows in
    # wall-clock time, and "back to nominal within 2 s" is 2 s of vehicle time.
    segmenter = FlakySegmenter(Segmenter.load(model), fail_calls={3, 4})
    return run_flight(workdir, field_dir, model, "faulty", segmenter=segmenter, stall=(8.0, 5.0), speedup=5.0)


def test_faulty_flight_still_finishes_and_says_what_happened(faulty_flight):
    result, log, helpers = faulty_flight
    assert result.exit_code == EXIT_OK, result.outcome
    assert helpers["proxy"].swallowed, "the camera never stalled"
    messages = [e["message"] for e in log.events]
    assert any("inference failed: RuntimeError: injected" in m for m in messages)
    assert any("no usable frame" in m for m in messages)


def test_ten_percent_mavlink_loss_still_completes_the_mission(workdir, field_dir, model):
    result, log, helpers = run_flight(workdir, field_dir, model, "lossy", relay_loss=0.10)
    assert helpers["relay"].dropped > 20  # the loss really happened
    assert result.exit_code == EXIT_OK, result.outcome
    assert len(surveying(log.frames)) >= 10
    assert any(f["sent"] for f in log.frames)
    refused = [e for e in log.events if e["kind"] == "speed_refused"]
    assert len(refused) <= 2, refused  # MAVSDK retransmits commands whose ack was lost


def test_stalled_camera_brings_the_nominal_speed_within_two_seconds(faulty_flight):
    _, log, helpers = faulty_flight
    stall_start = min(helpers["proxy"].swallowed)
    before = [f["t"] for f in log.frames if f["t"] < stall_start]
    last_frame_t = max(before)
    fallback = [
        e
        for e in log.events
        if e["kind"] == "fallback"
        and "no usable frame" in e["message"]
        and e["t"] is not None
        and e["t"] >= last_frame_t
    ]
    assert fallback, "no fallback event after the stall"
    assert fallback[0]["t"] - last_frame_t <= 2.0
    assert fallback[0]["speed"] == NOMINAL


def test_inference_failure_falls_back_to_nominal_in_the_same_frame(faulty_flight):
    _, log, _ = faulty_flight
    failed = [f for f in log.frames if f["fallback"] and "injected" in f["fallback"]]
    assert failed
    for f in failed:
        assert f["cr"] is None and f["G"] is None
        if f["adapting"]:
            assert f["speed_cmd"] == NOMINAL


def test_bridge_restart_mid_flight_resumes_and_finishes(workdir, field_dir, model):
    """The autopilot restarts mid-survey (its clock goes back, its mission is gone): the companion uploads
    the mission again, flies on from the interrupted leg and completes it; the log tells the story."""
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    bridge = SitlBridge(field_dir, mavlink_port=mavlink_port, camera_port=camera_port).start()
    log_dir = workdir / "restart"
    restarted = threading.Event()

    def restart_when_surveying():
        frames_file = log_dir / "frames.jsonl"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if frames_file.exists():
                records = [json.loads(line) for line in frames_file.read_text().splitlines() if line.strip()]
                if sum(1 for r in records if r.get("adapting")) >= 6:
                    bridge.restart()
                    restarted.set()
                    return
            time.sleep(0.05)

    watcher = threading.Thread(target=restart_when_surveying, daemon=True)
    watcher.start()
    try:
        config = fly_config(field_dir, model, log_dir, mavlink_port=mavlink_port, camera_port=camera_port)
        result = fly_bounded(config)
    finally:
        watcher.join(5)
        bridge.stop()
    assert restarted.is_set()
    log = read_flight_log(log_dir)
    kinds = [e["kind"] for e in log.events]
    assert "vehicle_rebooted" in kinds and "autopilot_restarted" in kinds
    assert kinds.count("uploaded") == 2
    assert result.exit_code == EXIT_OK, result.outcome
    # vehicle time starts again from 0: the frames after the restart follow the first one whose time went back
    times = [f["t"] for f in log.frames]
    restart = next((i for i in range(1, len(times)) if times[i] < times[i - 1]), None)
    assert restart is not None, "no frame came after the restart"
    assert any(f["adapting"] for f in log.frames[restart:]), "no frame was adapted after the restart"


# --- the command line: kill -9, bad input ---------------------------------------------------------------------


def fly_cli(*args, **popen):
    return subprocess.Popen(
        [sys.executable, "-m", "overfomo", "fly", "--no-progress", *args],
        cwd=REPO,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **popen,
    )


def test_kill_9_mid_flight_leaves_a_readable_log(workdir, field_dir, model):
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    bridge = SitlBridge(field_dir, mavlink_port=mavlink_port, camera_port=camera_port).start()
    log_dir = workdir / "killed"
    proc = fly_cli(
        "--connect",
        f"udpin://127.0.0.1:{mavlink_port}",
        "--camera",
        f"tcp://127.0.0.1:{camera_port}",
        "--field",
        str(field_dir),
        "--model",
        str(model),
        "--log",
        str(log_dir),
        "--auto-start",
    )
    try:
        deadline = time.monotonic() + 60
        frames_file = log_dir / "frames.jsonl"
        while time.monotonic() < deadline and proc.poll() is None:
            if frames_file.exists() and frames_file.read_text().count("\n") >= 8:
                break
            time.sleep(0.02)
        assert proc.poll() is None, proc.communicate()[1][-2000:]
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.communicate()
        bridge.stop()
    assert proc.returncode == -signal.SIGKILL
    log = read_flight_log(log_dir)
    assert len(log.frames) >= 8
    assert all(p.startswith("frames.jsonl: its last line is truncated") for p in log.problems)
    assert all(log.load_image(f) is not None for f in log.frames)
    assert log.metadata["law"]["kind"] == "overfomo"


def run_cli_to_end(*args, timeout=60):
    proc = fly_cli(*args)
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def test_bad_input_is_a_clear_error_before_take_off(workdir, field_dir, model, tmp_path):
    import cv2

    video = tmp_path / "clip.avi"
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 5.0, (64, 48))
    for _ in range(20):
        writer.write(np.zeros((48, 64, 3), np.uint8))
    writer.release()
    log_dir = tmp_path / "log"
    closed_tcp = f"tcp://127.0.0.1:{free_port(socket.SOCK_STREAM)}"
    silent_udp = f"udpin://127.0.0.1:{free_port()}"
    unreachable = 4  # an autopilot or camera that does not answer: not bad input, its own exit code
    cases = {
        "missing model": (
            ["--model", str(tmp_path / "nope.onnx"), "--camera", str(video)],
            "nope.onnx does not exist",
            2,
        ),
        "camera that does not open": (
            ["--model", str(model), "--camera", closed_tcp],
            "does not open",
            unreachable,
        ),
        "unreachable connection": (
            [
                "--model",
                str(model),
                "--camera",
                str(video),
                "--connect",
                silent_udp,
                "--connect-timeout",
                "1",
            ],
            "no autopilot heard",
            unreachable,
        ),
        "bad connection url": (
            ["--model", str(model), "--camera", str(video), "--connect", "bogus://x"],
            "cannot open MAVLink connection",
            2,
        ),
    }
    for name, (args, message, expected_code) in cases.items():
        code, _, err = run_cli_to_end("--field", str(field_dir), "--log", str(log_dir), *args)
        assert code == expected_code, (name, err)
        lines = err.strip().splitlines()
        assert message in lines[-1] and "Traceback" not in err, (name, err)
        assert not log_dir.exists(), name


def test_a_mission_for_another_place_is_refused_before_take_off(workdir, field_dir, model, tmp_path):
    from mission.field import load_field_dir
    from mission.formats import write_mission
    from mission.items import build_mission
    from mission.planning import plan_coverage
    from mission.synth import write_synthetic_field

    elsewhere = write_synthetic_field(
        tmp_path / "elsewhere", seed=3, size_m=FLIGHT_FIELD_SIZE, origin=(48.0, 11.0)
    )
    folder = load_field_dir(elsewhere)
    mission_file = write_mission(
        build_mission(plan_coverage(folder.field), folder.field, nominal_speed=NOMINAL),
        tmp_path / "elsewhere.plan",
    )
    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    bridge = SitlBridge(field_dir, mavlink_port=mavlink_port, camera_port=camera_port).start()
    try:
        for where in (["--field", str(elsewhere)], ["--mission", str(mission_file)]):
            code, _, err = run_cli_to_end(
                "--connect",
                f"udpin://127.0.0.1:{mavlink_port}",
                "--camera",
                f"tcp://127.0.0.1:{camera_port}",
                *where,
                "--model",
                str(model),
                "--log",
                str(tmp_path / "log"),
                "--auto-start",
            )
            assert code == 2, err
            assert "another place" in err.strip().splitlines()[-1] and "km from the vehicle's home" in err, (
                err
            )
            assert not (tmp_path / "log").exists()
    finally:
        bridge.stop()


def path_length_m(items, home) -> float:
    frame = LocalFrame(home[0], home[1])
    points = [(0.0, 0.0)] + [frame.to_local(i.x, i.y) for i in items if i.command == 16] + [(0.0, 0.0)]
    return float(sum(np.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:], strict=False)))


def test_mission_file_pilot_takeover_and_flight_time_budget(workdir, field_dir, model):
    """A .plan mission file; a pilot who pauses the survey (HOLD) and resumes it; a flight-time budget tight
    enough to raise the speed floor. The speed goes out again after the resume (autopilots reset it), no
    speed goes out while the pilot holds, and every commanded speed respects the floor."""
    from mission.formats import read_mission, write_mission

    home = bridge_home(field_dir)
    mission_file = write_mission(planned_survey(field_dir, nominal=NOMINAL), workdir / "survey.plan")
    items = read_mission(mission_file).items
    # Take-off and climb, the pilot's hold with its stop and restart, then the path at 3.4 m/s: tight
    # enough to raise the floor, loose enough to finish.
    budget_s = 14.0 + 1.1 * path_length_m(items, home) / 3.4
    mavlink_port, camera_port, gcs_port = free_port(), free_port(socket.SOCK_STREAM), free_port()
    pilot = Pilot(gcs_port, at_item=4, hold_s=3.0)
    pilot.start()
    # At most 10 x real time between frames, so that the pilot's hold (3 s of vehicle time) spans frames.
    bridge = SitlBridge(
        field_dir, mavlink_port=mavlink_port, camera_port=camera_port, gcs_port=gcs_port, speedup=10.0
    ).start()
    log_dir = workdir / "operations"
    try:
        config = FlyConfig(
            connect=f"udpin://127.0.0.1:{mavlink_port}",
            camera=f"tcp://127.0.0.1:{camera_port}",
            mission=mission_file,
            model=model,
            log_dir=log_dir,
            auto_start=True,
            nominal=NOMINAL,
            max_flight_time_s=budget_s,
            progress=False,
        )
        result = fly_bounded(config)
    finally:
        bridge.stop()
        pilot.stop()
    log = read_flight_log(log_dir)
    assert pilot.held_at is not None and pilot.resumed_at is not None
    messages = [(e["kind"], e["message"], e.get("t")) for e in log.events]
    assert any("pilot took over" in m for _, m, _ in messages)
    resent = [t for k, m, t in messages if k == "speed_sent" and "mode change" in m and t >= pilot.held_at]
    assert resent, "the speed was not sent again after the pilot resumed the mission"
    # When the pilot's HOLD lands is wall time (a pilot's); that the companion decides each frame on the
    # state of its instant is not: every frame taken in HOLD neither adapts nor sends, however loaded the host.
    held = [f for f in log.frames if f["mode"] == "HOLD"]
    assert held and all(pilot.held_at <= f["t"] <= pilot.resumed_at + 1.0 for f in held), [
        f["t"] for f in held
    ]
    assert not any(f["sent"] or f["adapting"] for f in held)
    floors = [e for e in log.events if e["kind"] == "budget_floor"]
    assert floors, [m for _, m, _ in messages]
    for f in surveying(log.frames):
        if f["floor"] is not None:
            assert f["speed_cmd"] >= f["floor"] - 1e-9
    assert log.metadata["mission"]["file"] == str(mission_file)
    # Completed, or (a longer hold than planned) sent home by the budget: both are what the budget promises.
    assert result.exit_code == EXIT_OK or "flight-time budget" in result.outcome, result.outcome
    assert not any("no usable frame" in m for _, m, _ in messages)  # a hold is not a camera failure


def test_without_auto_start_the_pilot_starts_the_mission(workdir, field_dir, model):
    """No --auto-start: the companion uploads and waits; the pilot arms and switches to AUTO.MISSION from
    the ground station; the companion adapts from then on and ends with the mission."""
    mavlink_port, camera_port, gcs_port = free_port(), free_port(socket.SOCK_STREAM), free_port()
    pilot = Pilot(gcs_port, start=True)
    pilot.start()
    bridge = SitlBridge(
        field_dir, mavlink_port=mavlink_port, camera_port=camera_port, gcs_port=gcs_port
    ).start()
    log_dir = workdir / "pilot-start"
    try:
        config = FlyConfig(
            connect=f"udpin://127.0.0.1:{mavlink_port}",
            camera=f"tcp://127.0.0.1:{camera_port}",
            field=field_dir,
            model=model,
            log_dir=log_dir,
            nominal=NOMINAL,
            progress=False,
            start_timeout_s=60.0,
        )
        result = fly_bounded(config)
    finally:
        bridge.stop()
        pilot.stop()
    log = read_flight_log(log_dir)
    kinds = [e["kind"] for e in log.events]
    assert pilot.started_at is not None
    assert "waiting" in kinds and "arm" not in kinds and "takeoff" not in kinds
    assert result.exit_code == EXIT_OK, result.outcome
    assert len(surveying(log.frames)) >= 10
