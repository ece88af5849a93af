"""MAVLink 2 signing end to end: `overfomo fly --signing-key FILE` against `overfomo sitl --signing-key FILE`.

MAVSDK cannot sign, so the companion puts its signing router (companion.link.signing) in front of it. The flight
is signed and works; a third party on the bridge's GCS link (pymavlink) sends DO_CHANGE_SPEED unsigned and
signed with a wrong key all through the flight, and the bridge ignores every one of them, while a command
signed with the right key is answered. A key file that is not a key: a one-line error, exit 2, no log.
"""

from __future__ import annotations

import asyncio
import hashlib
import socket
import threading
import time

import pytest
from cli_fixtures import run_cli
from sitl_fixtures import Gcs, free_port, lockstep_sitl

from companion.flight.app import EXIT_OK, fly
from companion.link.signing import mavutil_address
from companion.log.flight_log import read_flight_log
from mission.errors import UserError
from mission.signing_key import SigningKeyError, load_signing_key, parse_signing_key

NOMINAL = 3.0
SPOOFED_SPEED = 0.7  # m/s: far below the law's floor, unmistakable if it ever took effect


# --- the key file: the bridge's format --------------------------------------------------------------------


def test_one_key_file_format_for_the_bridge_and_the_companion(tmp_path):
    """Both ends read the key with mission.signing_key: a file the bridge takes gives the companion the same
    key (before, each had a reader of its own, and spaced hex digits were a key to one and a passphrase to
    the other)."""
    import sitl_bridge.bridge
    from companion.flight import app

    assert sitl_bridge.bridge.load_signing_key is app.load_signing_key is load_signing_key
    words = tmp_path / "words.key"
    words.write_text("correct horse battery staple\n")
    assert load_signing_key(words) == hashlib.sha256(b"correct horse battery staple").digest()
    key = bytes.fromhex("00112233445566778899aabbccddeeff" * 2)
    for spelling in (
        "00112233445566778899aabbccddeeff" * 2 + "\n",
        "0x" + "00112233445566778899AABBCCDDEEFF" * 2,
        " ".join(f"{b:02x}" for b in key),
        ":".join(f"{b:02x}" for b in key) + "\r\n",
    ):
        spelt = tmp_path / "hex.key"
        spelt.write_text(spelling)
        assert load_signing_key(spelt) == key, spelling


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"", "empty"),
        (b"  \n", "empty"),
        (b"0123456789abcdef" * 3 + b"0123456789abcde", "63 hex digits, expected 64"),
        (b"0x" + b"ab" * 33, "66 hex digits, expected 64"),
        (b"\xff\xfe\x00binary", "not text"),
        (b"0123456789abcdef" * 3 + b"0123456789abcdeg", "looks like hex digits but holds 'g'"),
        (b"ab" * 16 + b"\n" + b"ab" * 16, "more than one line"),
    ],
)
def test_a_key_file_that_holds_no_key_is_refused(data, message):
    with pytest.raises(SigningKeyError, match=message):
        parse_signing_key(data, "k")


def test_mavsdk_urls_become_mavutil_addresses():
    assert mavutil_address("udpin://0.0.0.0:14540") == ("udpin:0.0.0.0:14540", None)
    assert mavutil_address("udpout://10.0.0.2:14550") == ("udpout:10.0.0.2:14550", None)
    assert mavutil_address("tcpout://127.0.0.1:5760") == ("tcp:127.0.0.1:5760", None)
    assert mavutil_address("serial:///dev/ttyACM0:921600") == ("/dev/ttyACM0", 921600)
    with pytest.raises(UserError, match="cannot sign a raw:// link"):
        mavutil_address("raw://")


def test_bad_key_files_are_a_one_line_error_with_exit_2(tmp_path):
    short = tmp_path / "short.key"
    short.write_text("ab" * 31)
    mistyped = tmp_path / "mistyped.key"
    mistyped.write_text("ab" * 31 + "zz")
    cases = {
        "missing": (tmp_path / "nope.key", "cannot read the signing key"),
        "a folder": (tmp_path, "cannot read the signing key"),
        "63 hex digits": (short, "hex digits, expected 64"),
        "a mistyped hex key": (mistyped, "looks like hex digits but holds 'z'"),
    }
    log_dir = tmp_path / "log"
    for name, (key, message) in cases.items():
        done = run_cli(
            "fly", "--mission-from-vehicle", "--signing-key", str(key), "--log", str(log_dir), "--no-progress"
        )
        assert done.returncode == 2, (name, done.stderr)
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and message in lines[0] and "Traceback" not in done.stderr, (name, done.stderr)
        assert not log_dir.exists(), name


# --- a signed flight and a spoofer (workdir, model, field_dir: conftest.py) -------------------------------


class Spoofer(threading.Thread):
    """A third party on the GCS link: DO_CHANGE_SPEED to SPOOFED_SPEED once every simulated second of the
    flight (`sim_time`, the bridge's clock), alternately unsigned and signed with a wrong key, so the count
    is the flight's length and not this host's speed. It keeps every ack the bridge might send it and, after
    each command, the speed the bridge's navigator holds."""

    def __init__(self, port: int, navigator, sim_time):
        super().__init__(daemon=True)
        from pymavlink.dialects.v20 import common as mavlink

        self.mavlink = mavlink
        self.gcs = Gcs(port, source_system=66, source_component=190)
        self.gcs.conn.setup_signing(
            b"\x42" * 32, sign_outgoing=True, allow_unsigned_callback=lambda mav, msgid: True
        )
        self.navigator = navigator
        self.sim_time = sim_time
        self.sent = {"unsigned": 0, "wrong key": 0}
        self.acks: list = []
        self.speeds_seen: list[float | None] = []
        self.halt = threading.Event()

    def run(self) -> None:
        self.gcs.wait_heartbeat()  # until the bridge has been heard, pymavlink has nowhere to send to
        kinds = ["unsigned", "wrong key"]
        n, last_second = 0, None
        while not self.halt.is_set():
            second = int(self.sim_time())
            if second != last_second:  # a new simulated second (lockstep: at most one a frame)
                last_second = second
                kind = kinds[n % 2]
                self.gcs.mav.signing.sign_outgoing = kind == "wrong key"
                self.gcs.mav.command_long_send(
                    1, 1, self.mavlink.MAV_CMD_DO_CHANGE_SPEED, 0, 1, SPOOFED_SPEED, -1, 0, 0, 0, 0
                )
                self.sent[kind] += 1
                n += 1
                self.speeds_seen.append(self.navigator.speed_override)
            if (ack := self.gcs.wait("COMMAND_ACK", 0.002)) is not None:
                self.acks.append(ack)

    def stop(self) -> None:
        self.halt.set()
        self.join(5)
        self.gcs.close()


@pytest.fixture(scope="module")
def signed_flight(workdir, field_dir, model):
    from pymavlink.dialects.v20 import common as mavlink

    key_file = workdir / "link.key"
    key_file.write_text("a5" * 32 + "\n")
    with lockstep_sitl(field_dir, gcs=True, signing_key_file=key_file) as sitl:
        bridge = sitl.bridge
        # the control: the same command, signed with the right key, is answered; unsigned, it is not
        trusted = Gcs(sitl.gcs_port, source_system=77, signing_key=load_signing_key(key_file))
        trusted.wait_heartbeat()
        trusted_ack = trusted.command(
            mavlink.MAV_CMD_REQUEST_MESSAGE, mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION
        )
        trusted.close()
        gcs_link = bridge.protocol.links[1]
        rejected_before = gcs_link.rejected_count
        spoofer = Spoofer(sitl.gcs_port, bridge.protocol.navigator, lambda: bridge.vehicle.t)
        spoofer.start()
        config = sitl.fly_config(
            field=field_dir, model=model, log_dir=workdir / "flight", nominal=NOMINAL, signing_key=key_file
        )
        try:
            result = asyncio.run(asyncio.wait_for(fly(config), 240))
        finally:
            spoofer.stop()
        # the spoofer's last datagrams may still be on their way: wait (bounded) until the bridge has them
        deadline = time.monotonic() + 10
        while gcs_link.rejected_count - rejected_before < sum(spoofer.sent.values()):
            if time.monotonic() > deadline:
                break
            time.sleep(0.05)
        return {
            "result": result,
            "log": read_flight_log(workdir / "flight"),
            "spoofer": spoofer,
            "trusted_ack": trusted_ack,
            "rejected": gcs_link.rejected_count - rejected_before,
            "companion_link": bridge.protocol.links[0],
        }


@pytest.mark.slow
def test_the_signed_companion_flies_and_its_commands_work(signed_flight):
    result, log = signed_flight["result"], signed_flight["log"]
    assert result.exit_code == EXIT_OK, result.outcome
    assert log.problems == []
    kinds = [e["kind"] for e in log.events]
    assert "mission_finished" in kinds and "speed_refused" not in kinds
    assert result.commands > 0
    # the companion's link carried nothing the bridge had to throw away: every frame it sent was signed
    assert signed_flight["companion_link"].rejected_count == 0
    assert signed_flight["companion_link"].received_count > 20  # heartbeats, telemetry requests, commands
    commanded = {round(f["speed_cmd"], 2) for f in log.frames if f.get("adapting") and f.get("speed_cmd")}
    assert commanded and all(NOMINAL - 1.0 - 1e-6 <= s <= NOMINAL + 1.0 + 1e-6 for s in commanded)
    # the vehicle flew the companion's speeds (the navigator held them), never the spoofer's
    held = {round(s, 2) for s in signed_flight["spoofer"].speeds_seen if s is not None}
    assert len(held) >= 2 and all(NOMINAL - 1.0 - 1e-6 <= s <= NOMINAL + 1.0 + 1e-6 for s in held), held


@pytest.mark.slow
def test_unsigned_and_wrongly_signed_commands_reach_nothing(signed_flight):
    from pymavlink.dialects.v20 import common as mavlink

    assert signed_flight["trusted_ack"].result == mavlink.MAV_RESULT_ACCEPTED  # the GCS link itself works
    spoofer = signed_flight["spoofer"]
    assert spoofer.sent["unsigned"] >= 10 and spoofer.sent["wrong key"] >= 10, spoofer.sent
    assert spoofer.acks == []  # not even a refusal: the bridge never heard them
    assert signed_flight["rejected"] >= sum(spoofer.sent.values())
    held = [s for s in spoofer.speeds_seen if s is not None]
    assert held and SPOOFED_SPEED not in held


def test_the_router_passes_only_good_signatures_and_signs_what_mavsdk_sends():
    """The router alone, with plain sockets on both sides: MAVSDK's side gets only the frame signed with the
    key, and the vehicle's side gets MAVSDK's plain frame signed with it."""
    from pymavlink.dialects.v20 import common as mavlink

    from companion.link.signing import SigningRouter
    from mission.signing_key import signing_timestamp

    key = bytes(range(32))
    vehicle_port = free_port()
    router = SigningRouter(f"udpin://127.0.0.1:{vehicle_port}", key).start()
    vehicle = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    vehicle.bind(("127.0.0.1", 0))
    vehicle.settimeout(2.0)
    mavsdk = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    mavsdk.bind(("127.0.0.1", 0))
    mavsdk.settimeout(2.0)

    def heartbeat(signing_key: bytes | None, system: int) -> bytes:
        mav = mavlink.MAVLink(None, srcSystem=system, srcComponent=1)
        if signing_key is not None:
            mav.signing.secret_key, mav.signing.sign_outgoing = signing_key, True
            mav.signing.timestamp = signing_timestamp(time.time())
        return mav.heartbeat_encode(mavlink.MAV_TYPE_QUADROTOR, mavlink.MAV_AUTOPILOT_PX4, 0, 0, 0).pack(mav)

    router_address = ("127.0.0.1", int(router.mavsdk_url.rsplit(":", 1)[1]))
    try:
        mavsdk.sendto(heartbeat(None, 245), router_address)
        deadline = time.monotonic() + 5
        while router.mavsdk_address is None and time.monotonic() < deadline:
            time.sleep(0.05)
        for data in (
            heartbeat(None, 11),
            heartbeat(b"\x01" * 32, 12),
            heartbeat(key, 13),
        ):  # unsigned, wrong, right
            vehicle.sendto(data, ("127.0.0.1", vehicle_port))
        frame = mavsdk.recv(65536)
        parsed = mavlink.MAVLink(None).parse_buffer(frame)
        assert [m.get_srcSystem() for m in parsed] == [13]  # only the one signed with the key
        mavsdk.sendto(heartbeat(None, 245), router_address)
        signed_out = vehicle.recv(65536)
        checker = mavlink.MAVLink(None)
        checker.signing.secret_key = key
        checker.signing.timestamp = signing_timestamp(time.time())
        (msg,) = checker.parse_buffer(signed_out)
        assert msg.get_type() == "HEARTBEAT" and msg.get_signed() and msg.get_srcSystem() == 245
        with pytest.raises(TimeoutError):
            mavsdk.recv(65536)  # nothing else came through
        assert router.counts.rejected >= 2
    finally:
        router.close()
        vehicle.close()
        mavsdk.close()
