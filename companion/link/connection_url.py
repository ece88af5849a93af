"""The forms of connection URL MAVSDK's `add_any_connection` takes, checked before anything opens: a typo is a
one-line error, not MAVSDK's own line on stderr and a timeout."""

from __future__ import annotations

from mission.errors import UserError


class LinkError(UserError):
    """No fix, a mission the vehicle will not take, a connection URL MAVSDK refuses: the flight cannot start."""


# What MAVSDK's add_any_connection takes (udp:// and tcp:// are its deprecated spellings).
CONNECTION_SCHEMES = (
    "udpin",
    "udpout",
    "udp",
    "tcpin",
    "tcpout",
    "tcp",
    "serial",
    "serial_flowcontrol",
    "raw",
)
CONNECTION_FORMS = (
    "udpin://0.0.0.0:14540, udpout://HOST:PORT, tcpout://HOST:PORT, serial:///dev/ttyACM0:921600"
)


def check_connection_url(url: str) -> None:
    """A LinkError for a URL MAVSDK would refuse by its form (it also prints its own line to stderr then):
    an unknown scheme, or a network one whose port is not a port number."""
    scheme, sep, rest = url.partition("://")
    scheme = scheme.lower()
    if not sep or scheme not in CONNECTION_SCHEMES or (not rest and scheme != "raw"):
        raise LinkError(f"cannot open MAVLink connection {url!r}: unknown form (forms: {CONNECTION_FORMS})")
    if scheme.startswith(("udp", "tcp")):
        _, colon, port = rest.rpartition(":")
        if not colon or not port.isdigit() or not 0 < int(port) < 65536:
            raise LinkError(
                f"cannot open MAVLink connection {url!r}: {port!r} is not a port (forms: {CONNECTION_FORMS})"
            )
