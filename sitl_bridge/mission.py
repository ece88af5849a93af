"""The vehicle side of the MAVLink mission protocol, as a pure state machine.

Upload (GCS -> vehicle): MISSION_COUNT -> MISSION_REQUEST_INT(seq) ... <- MISSION_ITEM_INT(seq) -> MISSION_ACK.
The vehicle drives the upload: it re-requests an item that does not arrive within `retry_s` and gives up
(MISSION_ACK OPERATION_CANCELLED) after `max_retries`. An item out of sequence aborts the upload with
INVALID_SEQUENCE, as PX4 does; a repeat of the item just stored (the GCS retrying) is answered with the
request for the one after it; a repeat of the last item after the upload finished gets the final ACK again
(the GCS missed it). The stored mission changes only when a whole upload succeeds.
Download (vehicle -> GCS): MISSION_REQUEST_LIST -> MISSION_COUNT; MISSION_REQUEST_INT(seq) -> MISSION_ITEM_INT.
Also MISSION_CLEAR_ALL and MISSION_SET_CURRENT. Mission, geofence and rally lists are kept apart.

Messages in are pymavlink message objects (or anything with the same attributes); messages out are
`Outgoing(name, fields)` for the protocol layer to encode. Time comes in as an argument.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

# MAV_MISSION_RESULT
MISSION_ACCEPTED = 0
MISSION_ERROR = 1
MISSION_UNSUPPORTED_FRAME = 2
MISSION_UNSUPPORTED = 3
MISSION_NO_SPACE = 4
MISSION_INVALID_SEQUENCE = 13
MISSION_DENIED = 14
MISSION_OPERATION_CANCELLED = 15

# MAV_MISSION_TYPE
TYPE_MISSION = 0
TYPE_FENCE = 1
TYPE_RALLY = 2
TYPE_ALL = 255
KNOWN_TYPES = (TYPE_MISSION, TYPE_FENCE, TYPE_RALLY)

MAX_ITEMS = 10_000
MISSION_INVALID_PARAM5_X = 9
MISSION_INVALID_PARAM6_Y = 10
MISSION_INVALID_PARAM7 = 11

# MAV_FRAME values whose x / y are latitude / longitude.
GLOBAL_FRAMES = (0, 3, 5, 6, 10, 11)


@dataclass(frozen=True, kw_only=True)
class MissionItem:
    """A stored MISSION_ITEM_INT (x, y: degrees * 1e7 in global frames; z: metres)."""

    seq: int
    frame: int
    command: int
    current: int = 0
    autocontinue: int = 1
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = 0.0
    x: int = 0
    y: int = 0
    z: float = 0.0
    mission_type: int = TYPE_MISSION

    @property
    def lat(self) -> float:
        return self.x / 1e7

    @property
    def lon(self) -> float:
        return self.y / 1e7

    def fields(self) -> dict:
        return {
            "seq": self.seq, "frame": self.frame, "command": self.command, "current": self.current,
            "autocontinue": self.autocontinue, "param1": self.param1, "param2": self.param2,
            "param3": self.param3, "param4": self.param4, "x": self.x, "y": self.y, "z": self.z,
            "mission_type": self.mission_type,
        }


@dataclass(frozen=True)
class Outgoing:
    name: str  # MAVLink message name, e.g. "MISSION_REQUEST_INT"
    fields: dict


@dataclass(frozen=True)
class MissionCommitted:
    """An event: a list was replaced (by an upload or a clear)."""

    mission_type: int


def _finite(value: float) -> float:
    return float(value) if math.isfinite(value) else float("nan")


def item_from_message(msg, mission_type: int) -> MissionItem:
    """A MISSION_ITEM_INT, or a legacy float MISSION_ITEM converted to the int encoding."""
    if msg.get_type() == "MISSION_ITEM":
        x, y = int(round(msg.x * 1e7)), int(round(msg.y * 1e7))
    else:
        x, y = int(msg.x), int(msg.y)
    return MissionItem(
        seq=int(msg.seq), frame=int(msg.frame), command=int(msg.command), current=int(msg.current),
        autocontinue=int(msg.autocontinue), param1=_finite(msg.param1), param2=_finite(msg.param2),
        param3=_finite(msg.param3), param4=_finite(msg.param4), x=x, y=y, z=float(msg.z),
        mission_type=mission_type,
    )


def invalid_position(item: MissionItem) -> int | None:
    """The MAV_MISSION_RESULT for a positional item with impossible coordinates, or None if usable."""
    if item.frame not in GLOBAL_FRAMES or (item.x == 0 and item.y == 0):
        return None  # not positional, or 'here'
    if not -90.0 <= item.lat <= 90.0:
        return MISSION_INVALID_PARAM5_X
    if not -180.0 <= item.lon <= 180.0:
        return MISSION_INVALID_PARAM6_Y
    if not (math.isfinite(item.z) and -1000.0 < item.z < 10_000.0):
        return MISSION_INVALID_PARAM7
    return None


@dataclass
class _Upload:
    partner: tuple[int, int]
    mission_type: int
    count: int
    items: list[MissionItem] = field(default_factory=list)
    last_request_at: float = 0.0
    retries: int = 0


class MissionTransfer:
    """The stored lists and the upload/download protocol around them."""

    def __init__(self, *, retry_s: float = 0.25, max_retries: int = 25):
        self.retry_s = retry_s
        self.max_retries = max_retries
        self.lists: dict[int, list[MissionItem]] = {t: [] for t in KNOWN_TYPES}
        self.current_seq = 0
        self._upload: _Upload | None = None
        self._finished: tuple[tuple[int, int], int, int] | None = None  # partner, type, count of last upload
        self.events: list[MissionCommitted] = []

    @property
    def mission(self) -> list[MissionItem]:
        return self.lists[TYPE_MISSION]

    @property
    def uploading(self) -> bool:
        return self._upload is not None

    @property
    def upload_partner(self) -> tuple[int, int] | None:
        return self._upload.partner if self._upload is not None else None

    # -- helpers -------------------------------------------------------------------------------------------
    @staticmethod
    def _ack(partner: tuple[int, int], result: int, mission_type: int) -> Outgoing:
        return Outgoing("MISSION_ACK", {"target_system": partner[0], "target_component": partner[1],
                                        "type": result, "mission_type": mission_type})

    def _request(self, now: float) -> Outgoing:
        up = self._upload
        assert up is not None
        up.last_request_at = now
        return Outgoing("MISSION_REQUEST_INT", {"target_system": up.partner[0], "target_component": up.partner[1],
                                                "seq": len(up.items), "mission_type": up.mission_type})

    def _commit(self, mission_type: int, items: list[MissionItem]) -> None:
        self.lists[mission_type] = items
        if mission_type == TYPE_MISSION:
            self.current_seq = 0
        self.events.append(MissionCommitted(mission_type))

    # -- the protocol --------------------------------------------------------------------------------------
    def handle(self, msg, now: float) -> list[Outgoing]:
        """React to one mission-protocol message from `msg.get_srcSystem(), msg.get_srcComponent()`."""
        partner = (msg.get_srcSystem(), msg.get_srcComponent())
        kind = msg.get_type()
        mission_type = int(getattr(msg, "mission_type", TYPE_MISSION))
        if kind != "MISSION_CLEAR_ALL" and mission_type not in KNOWN_TYPES:
            return [self._ack(partner, MISSION_UNSUPPORTED, mission_type)]
        if kind == "MISSION_COUNT":
            return self._on_count(msg, partner, mission_type, now)
        if kind in ("MISSION_ITEM_INT", "MISSION_ITEM"):
            return self._on_item(msg, partner, mission_type, now)
        if kind == "MISSION_REQUEST_LIST":
            count = len(self.lists[mission_type])
            return [Outgoing("MISSION_COUNT", {"target_system": partner[0], "target_component": partner[1],
                                               "count": count, "mission_type": mission_type})]
        if kind in ("MISSION_REQUEST_INT", "MISSION_REQUEST"):
            return self._on_request(msg, partner, mission_type, kind == "MISSION_REQUEST")
        if kind == "MISSION_CLEAR_ALL":
            if self._upload is not None and self._upload.partner != partner:
                return [self._ack(partner, MISSION_DENIED, mission_type)]
            self._upload = None
            for t in (KNOWN_TYPES if mission_type == TYPE_ALL else (mission_type,)):
                if t in KNOWN_TYPES:
                    self._commit(t, [])
            return [self._ack(partner, MISSION_ACCEPTED, mission_type)]
        if kind == "MISSION_SET_CURRENT":
            return self.set_current(int(msg.seq), partner)
        if kind == "MISSION_ACK":
            return []  # the end of a download: nothing to do
        return []

    def set_current(self, seq: int, partner: tuple[int, int]) -> list[Outgoing]:
        if not 0 <= seq < max(1, len(self.mission)):
            return [self._ack(partner, MISSION_INVALID_SEQUENCE, TYPE_MISSION)]
        self.current_seq = seq
        return []

    def _on_count(self, msg, partner, mission_type, now) -> list[Outgoing]:
        count = int(msg.count)
        up = self._upload
        if up is not None and up.partner != partner:
            return [self._ack(partner, MISSION_DENIED, mission_type)]  # busy with another GCS
        if up is not None and up.count == count and up.mission_type == mission_type and not up.items:
            return [self._request(now)]  # a repeated count: our first request was lost
        if count > MAX_ITEMS:
            self._upload = None
            return [self._ack(partner, MISSION_NO_SPACE, mission_type)]
        if count == 0:
            self._upload = None
            self._commit(mission_type, [])
            self._finished = None
            return [self._ack(partner, MISSION_ACCEPTED, mission_type)]
        self._upload = _Upload(partner=partner, mission_type=mission_type, count=count)
        self._finished = None
        return [self._request(now)]

    def _on_item(self, msg, partner, mission_type, now) -> list[Outgoing]:
        seq = int(msg.seq)
        up = self._upload
        if up is None:
            if self._finished is not None and self._finished[0] == partner and self._finished[1] == mission_type \
                    and seq == self._finished[2] - 1:
                return [self._ack(partner, MISSION_ACCEPTED, mission_type)]  # our final ACK was lost
            return []  # no upload going on: a stray item changes nothing
        if partner != up.partner or mission_type != up.mission_type:
            return [self._ack(partner, MISSION_DENIED, mission_type)]
        expected = len(up.items)
        if seq == expected - 1:
            return [self._request(now)]  # the GCS repeated the last item: ask again for the next
        if seq != expected:
            self._upload = None
            return [self._ack(partner, MISSION_INVALID_SEQUENCE, mission_type)]
        item = item_from_message(msg, mission_type)
        problem = invalid_position(item)
        if problem is not None:
            self._upload = None  # PX4 rejects the whole upload and keeps the old mission
            return [self._ack(partner, problem, mission_type)]
        up.items.append(item)
        up.retries = 0
        if len(up.items) < up.count:
            return [self._request(now)]
        self._upload = None
        self._finished = (partner, mission_type, up.count)
        self._commit(mission_type, up.items)
        return [self._ack(partner, MISSION_ACCEPTED, mission_type)]

    def _on_request(self, msg, partner, mission_type, legacy: bool) -> list[Outgoing]:
        items = self.lists[mission_type]
        seq = int(msg.seq)
        if not 0 <= seq < len(items):
            return [self._ack(partner, MISSION_INVALID_SEQUENCE, mission_type)]
        item = items[seq]
        fields = dict(item.fields(), target_system=partner[0], target_component=partner[1],
                      current=1 if (mission_type == TYPE_MISSION and seq == self.current_seq) else 0)
        if legacy:
            fields["x"], fields["y"] = item.lat, item.lon  # MISSION_ITEM: float degrees
            return [Outgoing("MISSION_ITEM", fields)]
        return [Outgoing("MISSION_ITEM_INT", fields)]

    def tick(self, now: float) -> list[Outgoing]:
        """Re-request a missing item, or give up on a stalled upload."""
        up = self._upload
        if up is None or now - up.last_request_at < self.retry_s:
            return []
        if up.retries >= self.max_retries:
            self._upload = None
            return [self._ack(up.partner, MISSION_OPERATION_CANCELLED, up.mission_type)]
        up.retries += 1
        return [self._request(now)]

    def take_events(self) -> list[MissionCommitted]:
        events, self.events = self.events, []
        return events
