"""The vehicle side of the MAVLink mission protocol, as a pure state machine.

Upload (GCS -> vehicle): MISSION_COUNT -> MISSION_REQUEST_INT(seq) ... <- MISSION_ITEM_INT(seq) -> MISSION_ACK.
As PX4's MavlinkMissionManager (src/modules/mavlink/mavlink_mission.cpp): the vehicle drives the upload,
re-requests an item that does not arrive within `retry_s` with no limit on the retries, and gives up after
`timeout_s` without hearing from the GCS (STATUSTEXT "Operation timeout", no ACK). An item out of sequence is
ignored and the expected one requested again; a MISSION_COUNT or item from a second GCS during an upload is
answered MAV_MISSION_ERROR (busy); an item with a command PX4 does not know rejects the whole upload
(MAV_MISSION_UNSUPPORTED, or UNSUPPORTED_FRAME); a repeat of the last item after the upload finished gets the
final ACK again (the GCS missed it). The stored mission changes only when a whole upload succeeds.
Download (vehicle -> GCS): MISSION_REQUEST_LIST -> MISSION_COUNT; MISSION_REQUEST_INT(seq) -> MISSION_ITEM_INT.
Also MISSION_CLEAR_ALL and MISSION_SET_CURRENT. Mission, geofence and rally lists are kept apart.

Messages in are pymavlink message objects (or anything with the same attributes); messages out are
`Outgoing(name, fields)` for the protocol layer to encode. Time comes in as an argument. The items stored are
the vehicle's `MissionItem`s (sitl_bridge.vehicle.mission_item), which the navigator flies.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from mission.items import GLOBAL_FRAMES, wire_fields
from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.mission_item import MissionItem

KNOWN_TYPES = (
    mavlink.MAV_MISSION_TYPE_MISSION,
    mavlink.MAV_MISSION_TYPE_FENCE,
    mavlink.MAV_MISSION_TYPE_RALLY,
)
MAX_ITEMS = 10_000
PROTOCOL_TIMEOUT_S = 5.0  # MAVLINK_MISSION_PROTOCOL_TIMEOUT_DEFAULT

# The commands PX4 stores in a mission (mavlink_mission.cpp, parse_mavlink_mission_item); any other one
# rejects the upload. Items with coordinates (global frames) and without (MAV_FRAME_MISSION):
_C = mavlink
POSITIONAL_COMMANDS = frozenset(
    {
        _C.MAV_CMD_NAV_WAYPOINT,
        _C.MAV_CMD_NAV_LOITER_UNLIM,
        _C.MAV_CMD_NAV_LOITER_TIME,
        _C.MAV_CMD_NAV_LAND,
        _C.MAV_CMD_NAV_TAKEOFF,
        _C.MAV_CMD_NAV_LOITER_TO_ALT,
        _C.MAV_CMD_NAV_ROI,
        _C.MAV_CMD_DO_SET_ROI,
        _C.MAV_CMD_DO_SET_ROI_LOCATION,
        _C.MAV_CMD_NAV_VTOL_TAKEOFF,
        _C.MAV_CMD_NAV_VTOL_LAND,
        _C.MAV_CMD_CONDITION_GATE,
        _C.MAV_CMD_NAV_FENCE_RETURN_POINT,
        _C.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION,
        _C.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION,
        _C.MAV_CMD_NAV_FENCE_CIRCLE_INCLUSION,
        _C.MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION,
        _C.MAV_CMD_NAV_RALLY_POINT,
    }
)
MISSION_FRAME_COMMANDS = frozenset(
    {
        _C.MAV_CMD_DO_JUMP,
        _C.MAV_CMD_NAV_ROI,
        _C.MAV_CMD_DO_SET_ROI,
        _C.MAV_CMD_DO_WINCH,
        _C.MAV_CMD_DO_GRIPPER,
        _C.MAV_CMD_DO_CHANGE_SPEED,
        _C.MAV_CMD_DO_SET_HOME,
        _C.MAV_CMD_DO_LAND_START,
        _C.MAV_CMD_DO_TRIGGER_CONTROL,
        _C.MAV_CMD_DO_DIGICAM_CONTROL,
        _C.MAV_CMD_DO_MOUNT_CONFIGURE,
        _C.MAV_CMD_DO_MOUNT_CONTROL,
        _C.MAV_CMD_DO_GIMBAL_MANAGER_PITCHYAW,
        _C.MAV_CMD_SET_CAMERA_FOCUS,
        _C.MAV_CMD_DO_GIMBAL_MANAGER_CONFIGURE,
        _C.MAV_CMD_IMAGE_START_CAPTURE,
        _C.MAV_CMD_IMAGE_STOP_CAPTURE,
        _C.MAV_CMD_VIDEO_START_CAPTURE,
        _C.MAV_CMD_VIDEO_STOP_CAPTURE,
        _C.MAV_CMD_DO_CONTROL_VIDEO,
        _C.MAV_CMD_DO_SET_CAM_TRIGG_DIST,
        _C.MAV_CMD_OBLIQUE_SURVEY,
        _C.MAV_CMD_DO_SET_CAM_TRIGG_INTERVAL,
        _C.MAV_CMD_SET_CAMERA_MODE,
        _C.MAV_CMD_DO_VTOL_TRANSITION,
        _C.MAV_CMD_NAV_DELAY,
        _C.MAV_CMD_NAV_RETURN_TO_LAUNCH,
        _C.MAV_CMD_DO_SET_ROI_WPNEXT_OFFSET,
        _C.MAV_CMD_DO_SET_ROI_NONE,
        _C.MAV_CMD_CONDITION_DELAY,
        _C.MAV_CMD_CONDITION_DISTANCE,
        _C.MAV_CMD_DO_SET_ACTUATOR,
    }
)

TERRAIN_FRAMES = (mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT, mavlink.MAV_FRAME_GLOBAL_TERRAIN_ALT_INT)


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
    fields = wire_fields(msg)
    if msg.get_type() == "MISSION_ITEM":
        fields["x"], fields["y"] = round(msg.x * 1e7), round(msg.y * 1e7)
    params = {name: _finite(fields[name]) for name in ("param1", "param2", "param3", "param4")}
    return MissionItem(**(fields | params), mission_type=mission_type)


def unsupported(item: MissionItem) -> int | None:
    """MAV_MISSION_UNSUPPORTED(_FRAME) for an item PX4 would not store, or None."""
    if item.frame in GLOBAL_FRAMES and item.frame not in TERRAIN_FRAMES:
        return None if item.command in POSITIONAL_COMMANDS else mavlink.MAV_MISSION_UNSUPPORTED
    if item.frame == mavlink.MAV_FRAME_MISSION:
        # PX4 wants a global frame for NAV_LAND / NAV_TAKEOFF / loiters; the bridge also takes them without a
        # position ("where the vehicle is"), as its own tests and older clients send them.
        known = item.command in MISSION_FRAME_COMMANDS or item.command in POSITIONAL_COMMANDS
        return None if known else mavlink.MAV_MISSION_UNSUPPORTED
    return mavlink.MAV_MISSION_UNSUPPORTED_FRAME


def invalid_position(item: MissionItem) -> int | None:
    """The MAV_MISSION_RESULT for a positional item with impossible coordinates, or None if usable."""
    if item.frame not in GLOBAL_FRAMES or (item.x == 0 and item.y == 0):
        return None  # not positional, or 'here'
    if not -90.0 <= item.lat <= 90.0:
        return mavlink.MAV_MISSION_INVALID_PARAM5_X
    if not -180.0 <= item.lon <= 180.0:
        return mavlink.MAV_MISSION_INVALID_PARAM6_Y
    if not (math.isfinite(item.z) and -1000.0 < item.z < 10_000.0):
        return mavlink.MAV_MISSION_INVALID_PARAM7
    return None


@dataclass
class _Upload:
    partner: tuple[int, int]
    mission_type: int
    count: int
    items: list[MissionItem] = field(default_factory=list)
    last_request_at: float = 0.0
    last_heard_at: float = 0.0


class MissionTransfer:
    """The stored lists and the upload/download protocol around them."""

    def __init__(self, *, retry_s: float = 0.25, timeout_s: float = PROTOCOL_TIMEOUT_S):
        self.retry_s = retry_s
        self.timeout_s = timeout_s
        self.lists: dict[int, list[MissionItem]] = {t: [] for t in KNOWN_TYPES}
        self.current_seq = 0
        self._upload: _Upload | None = None
        self._finished: tuple[tuple[int, int], int, int] | None = None  # partner, type, count of last upload
        self.events: list[MissionCommitted] = []

    @property
    def mission(self) -> list[MissionItem]:
        return self.lists[mavlink.MAV_MISSION_TYPE_MISSION]

    @property
    def uploading(self) -> bool:
        return self._upload is not None

    @property
    def upload_partner(self) -> tuple[int, int] | None:
        return self._upload.partner if self._upload is not None else None

    # -- helpers -------------------------------------------------------------------------------------------
    @staticmethod
    def _ack(partner: tuple[int, int], result: int, mission_type: int) -> Outgoing:
        return Outgoing(
            "MISSION_ACK",
            {
                "target_system": partner[0],
                "target_component": partner[1],
                "type": result,
                "mission_type": mission_type,
            },
        )

    @staticmethod
    def _request(up: _Upload, now: float) -> Outgoing:
        """Ask for the next item of the upload."""
        up.last_request_at = now
        return Outgoing(
            "MISSION_REQUEST_INT",
            {
                "target_system": up.partner[0],
                "target_component": up.partner[1],
                "seq": len(up.items),
                "mission_type": up.mission_type,
            },
        )

    def _commit(self, mission_type: int, items: list[MissionItem]) -> None:
        self.lists[mission_type] = items
        if mission_type == mavlink.MAV_MISSION_TYPE_MISSION:
            self.current_seq = 0
        self.events.append(MissionCommitted(mission_type))

    # -- the protocol --------------------------------------------------------------------------------------
    def handle(self, msg, now: float) -> list[Outgoing]:
        """React to one mission-protocol message from `msg.get_srcSystem(), msg.get_srcComponent()`."""
        partner = (msg.get_srcSystem(), msg.get_srcComponent())
        kind = msg.get_type()
        mission_type = int(getattr(msg, "mission_type", mavlink.MAV_MISSION_TYPE_MISSION))
        if kind != "MISSION_CLEAR_ALL" and mission_type not in KNOWN_TYPES:
            return [self._ack(partner, mavlink.MAV_MISSION_UNSUPPORTED, mission_type)]
        if kind == "MISSION_COUNT":
            return self._on_count(msg, partner, mission_type, now)
        if kind in ("MISSION_ITEM_INT", "MISSION_ITEM"):
            return self._on_item(msg, partner, mission_type, now)
        if kind == "MISSION_REQUEST_LIST":
            count = len(self.lists[mission_type])
            return [
                Outgoing(
                    "MISSION_COUNT",
                    {
                        "target_system": partner[0],
                        "target_component": partner[1],
                        "count": count,
                        "mission_type": mission_type,
                    },
                )
            ]
        if kind in ("MISSION_REQUEST_INT", "MISSION_REQUEST"):
            return self._on_request(msg, partner, mission_type, kind == "MISSION_REQUEST")
        if kind == "MISSION_CLEAR_ALL":
            if self._upload is not None and self._upload.partner != partner:
                return [self._ack(partner, mavlink.MAV_MISSION_ERROR, mission_type)]  # busy
            self._upload = None
            for t in KNOWN_TYPES if mission_type == mavlink.MAV_MISSION_TYPE_ALL else (mission_type,):
                if t in KNOWN_TYPES:
                    self._commit(t, [])
            return [self._ack(partner, mavlink.MAV_MISSION_ACCEPTED, mission_type)]
        if kind == "MISSION_SET_CURRENT":
            return self.set_current(int(msg.seq), partner)
        if kind == "MISSION_ACK":
            return []  # the end of a download: nothing to do
        return []

    def set_current(self, seq: int, partner: tuple[int, int]) -> list[Outgoing]:
        if not 0 <= seq < max(1, len(self.mission)):
            return [
                self._ack(partner, mavlink.MAV_MISSION_INVALID_SEQUENCE, mavlink.MAV_MISSION_TYPE_MISSION)
            ]
        self.current_seq = seq
        return []

    def _on_count(self, msg, partner, mission_type, now) -> list[Outgoing]:
        count = int(msg.count)
        up = self._upload
        if up is not None and up.partner != partner:
            return [self._ack(partner, mavlink.MAV_MISSION_ERROR, mission_type)]  # busy with another GCS
        if up is not None and up.count == count and up.mission_type == mission_type and not up.items:
            up.last_heard_at = now
            return [self._request(up, now)]  # a repeated count: our first request was lost
        if count > MAX_ITEMS:
            self._upload = None
            return [self._ack(partner, mavlink.MAV_MISSION_NO_SPACE, mission_type)]
        if count == 0:
            self._upload = None
            self._commit(mission_type, [])
            self._finished = None
            return [self._ack(partner, mavlink.MAV_MISSION_ACCEPTED, mission_type)]
        up = self._upload = _Upload(
            partner=partner, mission_type=mission_type, count=count, last_heard_at=now
        )
        self._finished = None
        return [self._request(up, now)]

    def _on_item(self, msg, partner, mission_type, now) -> list[Outgoing]:
        seq = int(msg.seq)
        up = self._upload
        if up is None:
            if (
                self._finished is not None
                and self._finished[0] == partner
                and self._finished[1] == mission_type
                and seq == self._finished[2] - 1
            ):
                return [
                    self._ack(partner, mavlink.MAV_MISSION_ACCEPTED, mission_type)
                ]  # our final ACK was lost
            return []  # no upload going on: a stray item changes nothing
        if partner != up.partner or mission_type != up.mission_type:
            return [self._ack(partner, mavlink.MAV_MISSION_ERROR, mission_type)]
        up.last_heard_at = now
        if seq != len(up.items):
            return [self._request(up, now)]  # out of sequence: ignored; ask again for the one expected
        item = item_from_message(msg, mission_type)
        problem = invalid_position(item)
        if problem is None and mission_type == mavlink.MAV_MISSION_TYPE_MISSION:
            problem = unsupported(item)
        if problem is not None:
            self._upload = None  # PX4 rejects the whole upload and keeps the old mission
            return [self._ack(partner, problem, mission_type)]
        up.items.append(item)
        if len(up.items) < up.count:
            return [self._request(up, now)]
        self._upload = None
        self._finished = (partner, mission_type, up.count)
        self._commit(mission_type, up.items)
        return [self._ack(partner, mavlink.MAV_MISSION_ACCEPTED, mission_type)]

    def _on_request(self, msg, partner, mission_type, legacy: bool) -> list[Outgoing]:
        items = self.lists[mission_type]
        seq = int(msg.seq)
        if not 0 <= seq < len(items):
            return [self._ack(partner, mavlink.MAV_MISSION_INVALID_SEQUENCE, mission_type)]
        item = items[seq]
        is_current = mission_type == mavlink.MAV_MISSION_TYPE_MISSION and seq == self.current_seq
        fields = dict(
            item.fields(),
            target_system=partner[0],
            target_component=partner[1],
            current=1 if is_current else 0,
        )
        if legacy:
            fields["x"], fields["y"] = item.lat, item.lon  # MISSION_ITEM: float degrees
            return [Outgoing("MISSION_ITEM", fields)]
        return [Outgoing("MISSION_ITEM_INT", fields)]

    def tick(self, now: float) -> list[Outgoing]:
        """Re-request a missing item, or give up on an upload whose GCS went silent."""
        up = self._upload
        if up is None:
            return []
        if now - up.last_heard_at > self.timeout_s:
            self._upload = None
            return [
                Outgoing(
                    "STATUSTEXT", {"severity": mavlink.MAV_SEVERITY_CRITICAL, "text": b"Operation timeout"}
                )
            ]
        if now - up.last_request_at < self.retry_s:
            return []
        return [self._request(up, now)]

    def take_events(self) -> list[MissionCommitted]:
        events, self.events = self.events, []
        return events
