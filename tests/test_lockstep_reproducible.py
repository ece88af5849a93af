"""Lockstep flights are reproducible: the same field, mission, law, model and seed, flown twice against the real
SITL bridge in lockstep by the real companion, give the same frames: capture times, geotags, cr, cl, G and
commanded speeds, and the same images, whatever the wall clock did, and the same events at the same vehicle times, hence the same flight time. The
second flight's inference is made
slower than the inference budget on some frames (as on a loaded host, or with `--jobs 2`): in lockstep the
simulator waits for it, so nothing may change but the wall-clock timings the log keeps beside the results.
And the part of it that needs no flight: the bridge holds simulated time while the vehicle waits on the
ground, so the take-off starts at the same instant however long the client took.
"""

from __future__ import annotations

import hashlib
import math
import re
import time

import pytest
from sitl_fixtures import FLIGHT_FIELD_SEED, FLIGHT_FIELD_SIZE, ORIGIN, Gcs, free_port, write_field
from test_companion_flight import run_flight

from companion.flight.app import EXIT_OK
from companion.law.control import SafetyLimits
from ground_tools.scoring.mosaic_score import flight_summary
from ground_tools.training.export import write_excess_green_model

# What the wall clock decides: how long things took here. Everything else in a frame record must repeat.
WALL_CLOCK_KEYS = frozenset({"infer_ms", "ack_ms", "latency_ms", "command_latency_ms", "geotag_wait_ms"})
# Notes whose words say which of two simultaneous changes the companion heard first (see the events' check).
ORDER_WORDED_KINDS = frozenset({"mode", "mission_finished"})
OVERRUN_S = SafetyLimits(nominal=3.0, q=1.0).inference_budget_s + 0.3


class SlowSegmenter:
    """The real segmenter, taking longer than the inference budget (in wall time) on every `every`-th call."""

    def __init__(self, inner, every: int, delay_s: float):
        self.inner, self.every, self.delay_s, self.calls, self.slowed = inner, every, delay_s, 0, 0

    def analyse(self, rgb):
        self.calls += 1
        if self.calls % self.every == 0:
            self.slowed += 1
            time.sleep(self.delay_s)
        return self.inner.analyse(rgb)


def wait_until(condition, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


def image_digest(log, frame) -> str:
    return hashlib.sha256(log.load_image(frame).tobytes()).hexdigest()


def test_lockstep_holds_simulated_time_on_the_ground_until_the_take_off(tmp_path):
    from pymavlink.dialects.v20 import common as mavlink

    from sitl_bridge.bridge import Bridge, BridgeConfig
    from sitl_bridge.clock import ClockMode

    port = free_port()
    bridge = Bridge(
        BridgeConfig(
            field_dir=write_field(tmp_path / "field"),
            home=ORIGIN,
            clock=ClockMode.LOCKSTEP,
            mavlink_url=f"udpout://127.0.0.1:{port}",
            camera_url="tcp://127.0.0.1:0",
        )
    ).start()
    gcs = Gcs(port)
    try:
        gcs.wait_heartbeat()
        wait_until(lambda: bridge.vehicle.has_fix)
        booted = bridge.vehicle.t
        time.sleep(0.5)  # 25 s of simulated time at the lockstep's 50 x, were it running
        assert bridge.vehicle.t == booted < 1.1  # it ran until the GPS fix, then stopped
        assert gcs.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1).result == 0
        time.sleep(0.3)
        assert bridge.vehicle.t == booted  # armed and idle: still waiting for the client
        assert (
            gcs.command(mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, math.nan, math.nan, math.nan).result
            == 0
        )
        wait_until(lambda: bridge.vehicle.state.alt >= 1.0)
        assert bridge.vehicle.t > booted  # time runs once it flies
    finally:
        gcs.close()
        bridge.stop()


@pytest.mark.slow  # two flights
def test_the_same_lockstep_flight_flown_twice_gives_the_same_frames(tmp_path):
    from companion.perception.segmenter import Segmenter
    from mission.synth import write_synthetic_field

    field = write_synthetic_field(tmp_path / "field", seed=FLIGHT_FIELD_SEED, size_m=FLIGHT_FIELD_SIZE)
    model = write_excess_green_model(tmp_path / "exg.onnx")
    slow = SlowSegmenter(Segmenter.load(model), every=4, delay_s=OVERRUN_S)
    first = run_flight(tmp_path, field, model, "first")
    second = run_flight(tmp_path, field, model, "second", segmenter=slow)
    (result_a, log_a, _), (result_b, log_b, _) = first, second
    assert result_a.exit_code == result_b.exit_code == EXIT_OK, (result_a.outcome, result_b.outcome)
    assert slow.slowed >= 5  # the second flight's inference really overran the budget in wall time
    assert max(f["infer_ms"] for f in log_b.frames) > 1000 * OVERRUN_S - 50

    frames_a, frames_b = log_a.frames, log_b.frames
    assert len(frames_a) == len(frames_b) > 20
    surveyed = [f for f in frames_a if f["adapting"] and f["speed_cmd"] is not None]
    assert len(surveyed) >= 10 and len({f["speed_cmd"] for f in surveyed}) > 3  # the law really adapted
    assert not any(f["fallback"] for f in frames_b)  # an overrun in wall time is no overrun in lockstep
    for a, b in zip(frames_a, frames_b, strict=True):
        assert set(a) == set(b)
        for key in sorted(set(a) - WALL_CLOCK_KEYS):
            assert a[key] == b[key], f"frame {a['seq']}: {key} {a[key]!r} != {b[key]!r}"
        assert image_digest(log_a, a) == image_digest(log_b, b), f"frame {a['seq']}: the images differ"

    # The events: the same ones, stamped at the same vehicle instants (the bridge lets clients see only sync
    # instants' states), so the survey's window and flight time are the same too. What stays open, and why
    # (docs/sitl_bridge.md, "Reproducible flights"): events of one instant that reach the companion through
    # different MAVSDK streams (a STATUSTEXT, the mode from HEARTBEAT, the progress from MISSION_CURRENT)
    # have no order among themselves, so each instant is compared as a set; and where the mission's return
    # leg begins, the wording of the mode and mission_finished notes says which of the two it heard first,
    # so for those two kinds the kind, stamp and fields are compared, not the words.
    assert event_instants(log_a) == event_instants(log_b)
    stamps = [e["t"] for e in log_a.events if e["t"] is not None]
    assert stamps == sorted(stamps)  # never back in time
    assert {"mission_start", "mission_finished", "end"} <= {e["kind"] for e in log_a.events}
    assert flight_summary(log_a)["flight_time_s"] == flight_summary(log_b)["flight_time_s"] > 10


def event_instants(log) -> list[tuple]:
    """Each vehicle instant with the events stamped at it, as a sorted tuple of (kind, message, extra); the
    wall-clock parts (t_wall, an ack's milliseconds in a message), the log's own folder and the words of
    ORDER_WORDED_KINDS left out."""
    by_t: dict[float, list] = {}
    for event in log.events:
        message = re.sub(r"acknowledged in [0-9.]+ ms", "acknowledged", event["message"])
        message = re.sub(r"; log \S+$", "; log", message)
        if event["kind"] in ORDER_WORDED_KINDS:
            message = ""
        extra = sorted((k, repr(v)) for k, v in event.items() if k not in ("t", "t_wall", "message"))
        by_t.setdefault(event["t"], []).append((event["kind"], message, tuple(extra)))
    return [(t, tuple(sorted(events))) for t, events in by_t.items()]
