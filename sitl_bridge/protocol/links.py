"""MAVLink links: UDP endpoints with their own parser, sequence numbers and signing state.

`udpout://HOST:PORT` sends to a fixed address (PX4 SITL's default toward 127.0.0.1:14540) and answers
whoever talks back; `udpin://HOST:PORT` (or `udp://`) listens and answers the last sender. A link hands
each good message to its owner's `handle(link, msg)`; garbage, truncated frames and (with a signing key)
unsigned or wrongly signed messages are counted and dropped.
"""

from __future__ import annotations

import asyncio
import logging
import time
from typing import Protocol
from urllib.parse import urlparse

from mission.errors import UserError
from mission.signing_key import signing_timestamp
from sitl_bridge.dialect import mavlink

log = logging.getLogger(__name__)


class LinkOwner(Protocol):
    sysid: int
    compid: int
    signing_key: bytes | None

    def handle(self, link: Link, msg) -> None: ...


def parse_link_url(url: str) -> tuple[str, str, int]:
    """'udpout://HOST:PORT' | 'udpin://HOST:PORT' | 'udp://HOST:PORT' -> (mode 'out' | 'in', host, port)."""
    parsed = urlparse(url)
    scheme = parsed.scheme.lower()
    if scheme not in ("udpout", "udpin", "udp") or parsed.port is None:
        raise UserError(f"MAVLink link {url!r} must look like udpout://HOST:PORT or udpin://HOST:PORT")
    host = parsed.hostname or "0.0.0.0"
    return ("out" if scheme == "udpout" else "in"), host, int(parsed.port)


class _Datagrams(asyncio.DatagramProtocol):
    def __init__(self, link: Link):
        self.link = link

    def datagram_received(self, data: bytes, addr) -> None:
        self.link.received(data, addr)

    def error_received(self, exc: Exception) -> None:  # e.g. ICMP port unreachable: nobody listens yet
        log.debug("link %s: %s", self.link.url, exc)


class Link:
    """One UDP MAVLink endpoint with its own parser, sequence numbers and signing state."""

    def __init__(self, url: str, index: int, owner: LinkOwner):
        self.url = url
        self.mode, self.host, self.port = parse_link_url(url)
        self.index = index
        self.owner = owner
        self.remote: tuple[str, int] | None = (self.host, self.port) if self.mode == "out" else None
        self.transport: asyncio.DatagramTransport | None = None
        self.out = self._new_mav()
        self.parser = self._new_mav()
        self.received_count = 0
        self.rejected_count = 0

    def _new_mav(self) -> mavlink.MAVLink:
        mav = mavlink.MAVLink(None, srcSystem=self.owner.sysid, srcComponent=self.owner.compid)
        mav.robust_parsing = True
        key = self.owner.signing_key
        if key is not None:
            mav.signing.secret_key = key
            mav.signing.link_id = self.index & 0xFF
            mav.signing.sign_outgoing = True
            mav.signing.timestamp = signing_timestamp(time.time())
        return mav

    async def open(self) -> None:
        loop = asyncio.get_running_loop()
        if self.mode == "out":
            self.transport, _ = await loop.create_datagram_endpoint(
                lambda: _Datagrams(self),
                local_addr=("0.0.0.0" if self.host != "127.0.0.1" else "127.0.0.1", 0),
            )
        else:
            try:
                self.transport, _ = await loop.create_datagram_endpoint(
                    lambda: _Datagrams(self), local_addr=(self.host, self.port)
                )
            except OSError as exc:
                raise UserError(f"cannot listen on {self.url}: {exc.strerror}") from None
            self.port = self.transport.get_extra_info("sockname")[1]

    @property
    def address(self) -> str:
        return f"udp{self.mode}://{self.host}:{self.port}"

    def received(self, data: bytes, addr) -> None:
        try:
            messages = self.parser.parse_buffer(data) or []
        except Exception as exc:  # noqa: BLE001 - the parser can throw on garbage; a fresh one recovers
            log.debug("link %s: unparsable datagram (%s)", self.url, exc)
            self.parser = self._new_mav()
            self.rejected_count += 1
            return
        good = [m for m in messages if m.get_type() not in ("BAD_DATA", "UNKNOWN")]
        self.rejected_count += len(messages) - len(good)
        if not good:
            return
        if self.mode == "in" or self.remote is None or addr != self.remote:
            self.remote = addr  # answer whoever talks to us (PX4 locks onto the GCS's address the same way)
        for msg in good:
            self.received_count += 1
            try:
                self.owner.handle(self, msg)
            except Exception:  # one malformed request must not take the vehicle down
                log.exception("link %s: error handling %s", self.url, msg.get_type())

    def send(self, msg) -> None:
        if self.transport is None or self.remote is None or self.transport.is_closing():
            return
        try:
            buf = msg.pack(self.out)
        except Exception:  # a value out of range for its field: log, never crash
            log.exception("cannot encode %s", msg.get_type())
            return
        self.out.seq = (self.out.seq + 1) % 256
        self.transport.sendto(buf, self.remote)

    def close(self) -> None:
        if self.transport is not None:
            self.transport.close()
