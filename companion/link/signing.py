"""MAVLink 2 signing for the companion's link: the key file, and a signing router in front of MAVSDK.

MAVSDK (C++ core and every binding, MAVSDK-Python included) cannot sign: it neither signs what it sends
nor checks what it receives (mavlink/MAVSDK#1060, "not planned"). So `overfomo fly --signing-key FILE`
puts this router between MAVSDK and the vehicle:

    MAVSDK  --plain-->  udp 127.0.0.1:PORT  [SigningRouter]  --signed-->  the vehicle (--connect URL)
            <-plain--                                        <-signed---

Toward the vehicle every frame is signed again with the key, keeping its sender, sequence number and
payload; from the vehicle only frames with a good signature (and a timestamp that moves on) come through.
Unsigned or wrongly signed frames are counted and dropped. The key file is the bridge's format
(mission.signing_key, which both read, and MAVProxy's `signing setup`): 64 hex digits, or a passphrase
whose SHA-256 is the key.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
from dataclasses import dataclass

from mission.errors import UnreachableError, UserError
from mission.signing_key import signing_timestamp

log = logging.getLogger(__name__)

COMPANION_LINK_ID = 1  # the signing link id of our frames (the vehicle tracks timestamps per link id)


def mavutil_address(url: str) -> tuple[str, int | None]:
    """A MAVSDK connection URL as pymavlink's mavutil takes it: (device, baud or None)."""
    scheme, _, rest = url.partition("://")
    scheme = scheme.lower()
    if scheme in ("udpin", "udp"):
        return f"udpin:{rest}", None
    if scheme == "udpout":
        return f"udpout:{rest}", None
    if scheme in ("tcpout", "tcp"):
        return f"tcp:{rest}", None
    if scheme == "tcpin":
        return f"tcpin:{rest}", None
    if scheme in ("serial", "serial_flowcontrol"):
        device, sep, baud = rest.rpartition(":")
        if sep and baud.isdigit():
            return device, int(baud)
        return rest, 57600
    raise UserError(
        f"--signing-key cannot sign a {scheme}:// link; use udpin://, udpout://, tcpout:// or serial://"
    )


@dataclass
class RouterCounts:
    to_vehicle: int = 0  # frames from MAVSDK, signed and sent
    from_vehicle: int = 0  # frames with a good signature, passed to MAVSDK
    rejected: int = 0  # frames from the vehicle side dropped: unsigned, wrong key, replayed, garbage
    unsendable: int = 0  # frames from MAVSDK this dialect cannot re-pack (dropped)


class SigningRouter:
    """Signs MAVSDK's frames toward the vehicle and verifies the vehicle's. `mavsdk_url` is what MAVSDK
    connects with (udpout to the router's local port: the router answers where MAVSDK sends from).
    `start()` opens the vehicle's side and two threads, every wait bounded; `close()` ends them."""

    def __init__(self, vehicle_url: str, key: bytes):
        from pymavlink.dialects.v20 import common as mavlink

        self.vehicle_url, self.key = vehicle_url, key
        self.device, self.baud = mavutil_address(vehicle_url)
        self.counts = RouterCounts()
        self._halt = threading.Event()
        self.vehicle = None
        self.packer = mavlink.MAVLink(None)
        self.packer.signing.secret_key = key
        self.packer.signing.link_id = COMPANION_LINK_ID
        self.packer.signing.sign_outgoing = True
        self.packer.signing.timestamp = signing_timestamp(time.time())
        self.plain_parser = mavlink.MAVLink(None)
        self.plain_parser.robust_parsing = True
        self.local = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.local.bind(("127.0.0.1", 0))
        self.local.settimeout(0.2)
        self.mavsdk_address: tuple[str, int] | None = None
        self.mavsdk_url = f"udpout://127.0.0.1:{self.local.getsockname()[1]}"
        self._threads = [
            threading.Thread(target=self._from_vehicle, name="signing-from-vehicle", daemon=True),
            threading.Thread(target=self._to_vehicle, name="signing-to-vehicle", daemon=True),
        ]

    def start(self) -> SigningRouter:
        os.environ.setdefault("MAVLINK20", "1")  # before pymavlink's mavutil picks its dialect
        from pymavlink import mavutil

        try:
            self.vehicle = mavutil.mavlink_connection(
                self.device, baud=self.baud or 115200, dialect="common", autoreconnect=True
            )
        except (OSError, ValueError) as exc:
            raise UnreachableError(
                f"cannot open MAVLink connection {self.vehicle_url!r} for signing: {exc}"
            ) from None
        # verify only on the vehicle side's parser; sign with a packer of our own (two threads, two objects)
        self.vehicle.mav.signing.secret_key = self.key
        self.vehicle.mav.signing.sign_outgoing = False
        self.vehicle.mav.signing.timestamp = signing_timestamp(time.time())
        for thread in self._threads:
            thread.start()
        return self

    def _from_vehicle(self) -> None:
        while not self._halt.is_set():
            try:
                msg = self.vehicle.recv_match(blocking=True, timeout=0.2)
            except Exception as exc:  # noqa: BLE001 - a garbled frame or a serial hiccup: go on listening
                log.debug("signing router: vehicle side: %s", exc)
                self.counts.rejected += 1
                continue
            if msg is None:
                continue
            if msg.get_type() in ("BAD_DATA", "UNKNOWN") or not msg.get_signed():
                self.counts.rejected += 1
                continue
            if self.mavsdk_address is not None:
                self.local.sendto(bytes(msg.get_msgbuf()), self.mavsdk_address)
                self.counts.from_vehicle += 1

    def _to_vehicle(self) -> None:
        while not self._halt.is_set():
            try:
                data, address = self.local.recvfrom(65536)
            except TimeoutError:
                continue
            except OSError:
                return
            self.mavsdk_address = address
            if self.vehicle is None:
                continue
            for msg in self.plain_parser.parse_buffer(data) or []:
                if msg.get_type() in ("BAD_DATA", "UNKNOWN"):
                    self.counts.unsendable += 1
                    continue
                self.packer.srcSystem, self.packer.srcComponent = msg.get_srcSystem(), msg.get_srcComponent()
                self.packer.seq = msg.get_seq()
                try:
                    frame = msg.pack(self.packer, force_mavlink1=False)
                except Exception as exc:  # noqa: BLE001 - a value this dialect cannot encode: drop, log
                    log.debug("signing router: cannot re-pack %s: %s", msg.get_type(), exc)
                    self.counts.unsendable += 1
                    continue
                self.vehicle.write(frame)
                self.counts.to_vehicle += 1

    def close(self) -> None:
        self._halt.set()
        for thread in self._threads:
            if thread.is_alive():
                thread.join(2.0)
        self.local.close()
        if self.vehicle is not None:
            self.vehicle.close()
        log.info("signing router: %s", self.counts)
