"""Small field folders and helpers for the SITL bridge tests (imported by tests/test_sitl_*.py and the
companion's flights against the bridge)."""

from __future__ import annotations

import json
import random
import select
import socket
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from companion.flight.app import FlyConfig
    from sitl_bridge.bridge import Bridge

ORIGIN = (50.6146, 9.0)  # on UTM zone 32's central meridian: grid north = true north there

# The companion's flights (conftest.py's `field_dir`): a mission.synth field. Seed 15: a lush band at the
# north end (0-5.5 m) beside a 5.8 m bare band that every survey line crosses in full, so the law (a
# per-frame integrator of G) has frames enough in each to fall and to rise again. With 12 x 16 m, each band
# is 3.7-6.9 m, one to three frames per line: seed 7's bare band (11.5-16 m) lies where the lines turn and
# got two frames, and its sparse band already holds the law at its floor.
FLIGHT_FIELD_SIZE = (12.0, 16.0)
FLIGHT_FIELD_SEED = 15


def free_port(kind: int = socket.SOCK_DGRAM) -> int:
    with socket.socket(socket.AF_INET, kind) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


class LossyUdpRelay:
    """A UDP relay between the bridge (which sends to `port`) and its peer, a GCS or the companion listening on
    `peer_port`, dropping `loss` of the datagrams each way, deterministically for a seed."""

    def __init__(self, peer_port: int, *, loss: float, seed: int = 1):
        self.bridge_side = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.bridge_side.bind(("127.0.0.1", 0))
        self.port = self.bridge_side.getsockname()[1]
        self.peer_side = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.peer_side.bind(("127.0.0.1", 0))
        self.peer_address = ("127.0.0.1", peer_port)
        self.bridge_address = None  # known once the bridge has sent
        self.loss = loss
        self.rng = random.Random(seed)
        self.passed = self.dropped = 0
        self._halt = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        sockets = [self.bridge_side, self.peer_side]
        while not self._halt.is_set():
            ready, _, _ = select.select(sockets, [], [], 0.05)
            for sock in ready:
                data, addr = sock.recvfrom(65536)
                if sock is self.bridge_side:
                    self.bridge_address = addr
                    target, out = self.peer_address, self.peer_side
                else:
                    target, out = self.bridge_address, self.bridge_side
                if target is None:
                    continue  # nowhere to send it yet: not a loss
                if self.rng.random() < self.loss:
                    self.dropped += 1
                    continue
                self.passed += 1
                out.sendto(data, target)

    def close(self) -> None:
        self._halt.set()
        self._thread.join(2)
        self.bridge_side.close()
        self.peer_side.close()


def write_field(
    folder: Path, *, size_m=(12.0, 16.0), gsd_m=0.02, origin=ORIGIN, seed=0, image: np.ndarray | None = None
) -> Path:
    """A field folder: a rectangle outline centred on `origin` and an RGB GeoTIFF of smooth random
    texture (or `image`) at `gsd_m`, north-up in the origin's UTM zone."""
    import cv2
    import rasterio
    from affine import Affine

    from mission.geodesy import WGS84, raster_crs_for, transformer

    folder.mkdir(parents=True, exist_ok=True)
    crs = raster_crs_for(*origin)
    to_utm = transformer(WGS84, crs)
    cx, cy = to_utm.transform(origin[1], origin[0])
    width_px, height_px = int(round(size_m[0] / gsd_m)), int(round(size_m[1] / gsd_m))
    if image is None:
        rng = np.random.default_rng(seed)
        small = rng.integers(0, 256, (height_px // 8 + 2, width_px // 8 + 2, 3), dtype=np.uint8)
        image = cv2.resize(small, (width_px, height_px), interpolation=cv2.INTER_CUBIC)
    height_px, width_px = image.shape[:2]
    left, top = cx - width_px * gsd_m / 2, cy + height_px * gsd_m / 2
    transform = Affine(gsd_m, 0, left, 0, -gsd_m, top)
    with rasterio.open(
        folder / "orthomosaic.tif",
        "w",
        driver="GTiff",
        width=width_px,
        height=height_px,
        count=3,
        dtype="uint8",
        crs=crs.to_wkt(),
        transform=transform,
    ) as dst:
        dst.write(np.moveaxis(image, -1, 0))
    to_wgs = transformer(crs, WGS84)
    corners = [
        (left, top),
        (left + width_px * gsd_m, top),
        (left + width_px * gsd_m, top - height_px * gsd_m),
        (left, top - height_px * gsd_m),
    ]
    ring = [list(to_wgs.transform(x, y)) for x, y in corners]
    ring.append(ring[0])
    outline = {
        "type": "FeatureCollection",
        "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}}
        ],
    }
    (folder / "field.geojson").write_text(json.dumps(outline))
    return folder


# ------------------------------------------------------------------------- a lockstep bridge and its companion


@dataclass(frozen=True)
class LockstepSitl:
    """A started lockstep bridge on free local ports: the companion's MAVLink and camera links and, where
    asked for, a GCS link."""

    bridge: Bridge
    mavlink_port: int
    camera_port: int
    gcs_port: int | None

    @property
    def connect_url(self) -> str:
        return f"udpin://127.0.0.1:{self.mavlink_port}"

    @property
    def camera_url(self) -> str:
        return f"tcp://127.0.0.1:{self.camera_port}"

    def fly_config(self, **fields) -> FlyConfig:
        """The companion's configuration for a flight against this bridge: it starts at once, no progress."""
        from companion.flight.app import FlyConfig

        return FlyConfig(
            connect=self.connect_url, camera=self.camera_url, auto_start=True, progress=False, **fields
        )


@contextmanager
def lockstep_sitl(
    field_dir: Path,
    *,
    gcs: bool = False,
    signing_key_file: Path | None = None,
    px4: str = "main",
    faults: tuple[str, ...] = (),
    params: dict[str, float] | None = None,
) -> Iterator[LockstepSitl]:
    """A lockstep bridge over `field_dir` (with a GCS link if `gcs`; PX4 profile `px4`, `--fault` specs and
    parameter overrides as the sitl command takes them), stopped on the way out."""
    from sitl_bridge.bridge import Bridge, BridgeConfig
    from sitl_bridge.clock import ClockMode
    from sitl_bridge.vehicle.faults import parse_fault
    from sitl_bridge.vehicle.px4_profile import parse_px4_version

    mavlink_port, camera_port = free_port(), free_port(socket.SOCK_STREAM)
    gcs_port = free_port() if gcs else None
    bridge = Bridge(
        BridgeConfig(
            field_dir=field_dir,
            mavlink_url=f"udpout://127.0.0.1:{mavlink_port}",
            camera_url=f"tcp://127.0.0.1:{camera_port}",
            gcs_url=f"udpout://127.0.0.1:{gcs_port}" if gcs_port else None,
            clock=ClockMode.LOCKSTEP,
            lockstep_timeout_s=10.0,
            signing_key_file=signing_key_file,
            px4=parse_px4_version(px4),
            faults=tuple(parse_fault(f) for f in faults),
            params=params or {},
        )
    )
    bridge.start()
    try:
        yield LockstepSitl(bridge, mavlink_port, camera_port, gcs_port)
    finally:
        bridge.stop()


def bridge_home(field_dir: Path) -> tuple[float, float]:
    """(lat, lon) of the bridge's default home: the first vertex of the field's outline."""
    from mission.field import load_field_dir

    return load_field_dir(field_dir).field.default_home


def planned_survey(field_dir: Path, *, nominal: float):
    """The survey as the companion plans it from the bridge's home, as a mission.items.Mission."""
    from mission.field import load_field_dir
    from mission.items import build_mission
    from mission.planning import plan_coverage

    field = load_field_dir(field_dir).field
    home = bridge_home(field_dir)
    return build_mission(plan_coverage(field, start=home), field, nominal_speed=nominal, home=home)


# ------------------------------------------------------------------------------------------- a pymavlink GCS


class Gcs:
    """A minimal ground station on pymavlink: listens on udpin://127.0.0.1:PORT (where the bridge sends)."""

    def __init__(self, port: int, *, source_system: int = 255, source_component: int = 190, signing_key=None):
        import os

        os.environ["MAVLINK20"] = "1"
        from pymavlink import mavutil

        self.conn = mavutil.mavlink_connection(
            f"udpin:127.0.0.1:{port}",
            source_system=source_system,
            source_component=source_component,
            dialect="common",
        )
        self.mav = self.conn.mav
        if signing_key is not None:
            self.conn.setup_signing(signing_key, sign_outgoing=True)

    def close(self) -> None:
        self.conn.close()

    def wait(self, kind, timeout: float = 5.0, condition=None):
        """The next message of `kind` (a name or a list) that meets `condition`, or None after `timeout`."""
        import time

        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            msg = self.conn.recv_match(type=kind, blocking=True, timeout=min(left, 0.2))
            if msg is not None and (condition is None or condition(msg)):
                return msg

    def wait_heartbeat(self, timeout: float = 10.0):
        msg = self.wait("HEARTBEAT", timeout)
        assert msg is not None, "no heartbeat from the bridge"
        return msg

    def command(self, command: int, *params: float, timeout: float = 3.0):
        """COMMAND_LONG, retried until its COMMAND_ACK; returns the ack."""
        import time

        values = list(params) + [0.0] * (7 - len(params))
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.mav.command_long_send(1, 1, command, 0, *values)
            ack = self.wait("COMMAND_ACK", 0.5, lambda m: m.command == command)
            if ack is not None:
                return ack
        raise AssertionError(f"no COMMAND_ACK for command {command}")

    def set_mode(self, main: int, sub: int = 0):
        return self.command(176, 1, main, sub)

    def upload(self, items: list[dict], *, timeout: float = 60.0, mission_type: int = 0) -> int:
        """Upload MISSION_ITEM_INT field dicts; answers the vehicle's requests; returns the ACK's type."""
        import time

        deadline = time.monotonic() + timeout
        self.mav.mission_count_send(1, 1, len(items), mission_type)
        last_count_sent = time.monotonic()
        while time.monotonic() < deadline:
            msg = self.wait(["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"], 0.5)
            if msg is None:
                if time.monotonic() - last_count_sent > 1.0:  # nothing heard: maybe the count got lost
                    self.mav.mission_count_send(1, 1, len(items), mission_type)
                    last_count_sent = time.monotonic()
                continue
            if msg.get_type() == "MISSION_ACK":
                return msg.type
            last_count_sent = time.monotonic()
            item = items[msg.seq]
            self.mav.mission_item_int_send(
                1,
                1,
                msg.seq,
                item["frame"],
                item["command"],
                0,
                item.get("autocontinue", 1),
                item.get("param1", 0.0),
                item.get("param2", 0.0),
                item.get("param3", 0.0),
                item.get("param4", 0.0),
                item["x"],
                item["y"],
                item["z"],
                mission_type,
            )
        raise AssertionError("mission upload timed out")

    def download(self, *, timeout: float = 60.0, retry_s: float = 0.1, mission_type: int = 0) -> list:
        """Download the mission, re-requesting what does not arrive; returns MISSION_ITEM_INT messages."""
        import time

        deadline = time.monotonic() + timeout
        count = None
        while count is None and time.monotonic() < deadline:
            self.mav.mission_request_list_send(1, 1, mission_type)
            msg = self.wait("MISSION_COUNT", retry_s * 3)
            count = msg.count if msg is not None else None
        items: dict[int, object] = {}
        while count is not None and len(items) < count and time.monotonic() < deadline:
            seq = len(items)
            self.mav.mission_request_int_send(1, 1, seq, mission_type)
            msg = self.wait("MISSION_ITEM_INT", retry_s, lambda m, seq=seq: m.seq == seq)
            if msg is not None:
                items[seq] = msg
        assert count is not None and len(items) == count, "mission download timed out"
        self.mav.mission_ack_send(1, 1, 0, mission_type)
        return [items[i] for i in range(count)]


def waypoint(frame_lat_lon, seq: int, *, command: int = 16, alt: float = 10.0, **params) -> dict:
    lat, lon = frame_lat_lon
    return {
        "seq": seq,
        "frame": 6,
        "command": command,
        "x": int(round(lat * 1e7)),
        "y": int(round(lon * 1e7)),
        "z": alt,
        "param4": float("nan"),
        **params,
    }


class CameraClient:
    """A blocking camera-stream client in a thread: collects frames and acks each (after `ack_delay_s`)."""

    def __init__(self, url: str, *, ack: bool = True, ack_delay_s: float = 0.0, keep_images: bool = False):
        import threading

        from mission.frame_stream import parse_tcp_url

        host, port = parse_tcp_url(url)
        self.sock = socket.create_connection((host, port), timeout=10)
        self.ack, self.ack_delay_s, self.keep_images = ack, ack_delay_s, keep_images
        self.headers: list[dict] = []
        self.images: list[np.ndarray] = []
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _read(self, n: int) -> bytes:
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                raise EOFError
            data += chunk
        return data

    def _run(self) -> None:
        import struct
        import time

        from mission.frame_stream import FRAME_MAGIC, decode_header, decode_image, encode_ack

        try:
            while True:
                assert self._read(4) == FRAME_MAGIC
                header = decode_header(self._read(struct.unpack("<I", self._read(4))[0]))
                payload = self._read(struct.unpack("<I", self._read(4))[0])
                if self.keep_images:
                    self.images.append(decode_image(header, payload))
                self.headers.append(header)
                if self.ack:
                    if self.ack_delay_s:
                        time.sleep(self.ack_delay_s)
                    self.sock.sendall(encode_ack(header["seq"]))
        except (EOFError, OSError):
            pass

    def close(self) -> None:
        try:
            self.sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self.sock.close()
        self._thread.join(5)


def assert_every_speed_is_the_law(log, nominal: float, q: float = 1.0) -> int:
    """Replay the default law on a flight log's metrics and check every commanded speed against it; the number
    of frames checked. A real autopilot does not wait for the companion: a frame that comes late in vehicle
    time trips the frame watchdog (1.3 s without a usable frame), which sends the nominal and starts the law
    afresh (a `fallback` event); the replay does the same before the late frame, the first one captured less
    than a frame before it."""
    import pytest

    from companion.law.speed_law import OverFomoLaw

    law = OverFomoLaw(nominal, q)
    resets = sorted(e["t"] for e in log.events if e["kind"] == "fallback" and e["t"] is not None)
    checked = 0
    for f in log.frames:
        while resets and f["t"] > resets[0] - 1.0:
            resets.pop(0)
            law.reset()
        if not f.get("adapting"):
            continue
        if f["fallback"] or f["cr"] is None:
            law.reset()
            continue
        assert f["speed_cmd"] == pytest.approx(law.step(f["cr"], f["cl"]), abs=1e-9), f["t"]
        checked += 1
    assert any(f["sent"] and f["ack_ms"] is not None for f in log.frames)
    return checked
