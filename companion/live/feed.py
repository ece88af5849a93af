"""What the live view's page shows, and its fan-out: `LiveFeed` holds the flight's metadata, every frame's
record and the events, and appends each update to one small bounded queue per connected page, so that
publishing never waits for a browser. It runs on the event loop only; the server is
companion.live.server, the feeders are companion.live.view's.
"""

from __future__ import annotations

import asyncio
import collections
import json
import math
from pathlib import Path
from typing import Any

from pymavlink.dialects.v20 import common as mavlink

from companion.log.flight_log import FRAME_KEYS

CLIENT_QUEUE_LENGTH = 16  # updates a page may fall behind before it loses the oldest (about 16 frames)
# Every key a logged frame has (but `image`, which page_frame turns into a flag), and the control state.
PAGE_FRAME_KEYS = tuple(key for key in FRAME_KEYS if key != "image") + ("fallback", "mode", "adapting")
PICTURES = ("image", "classes")  # a frame record's files: the frame, the model's class map of it


# --- what the page shows (pure) --------------------------------------------------------------------------------


def _finite(value: Any) -> Any:
    return None if isinstance(value, float) and not math.isfinite(value) else value


def page_frame(record: dict) -> dict:
    """The part of a frame record the page uses; `image` says whether /frame/SEQ has its picture, `classes`
    whether /overlay/SEQ has the model's class map over it."""
    out = {key: _finite(record.get(key)) for key in PAGE_FRAME_KEYS}
    for picture in PICTURES:
        out[picture] = bool(record.get(picture))
    return out


def map_layers(metadata: dict) -> dict:
    """From flight.json: the planned path (the mission's waypoints, [lat, lon]), the field outline when its
    folder can be read from here ([lon, lat] rings), the camera and the law's speeds."""
    mission = metadata.get("mission") or {}
    path = [
        [item["x"], item["y"]]
        for item in mission.get("items") or []
        if item.get("command") == mavlink.MAV_CMD_NAV_WAYPOINT and item.get("x") and item.get("y")
    ]
    field = mission.get("field")  # as given to `fly`: where the outline is, if it can be read from here
    outline = _outline_rings(Path(field)) if field else None
    law = metadata.get("law") or {}
    return {
        "path": path,
        "outline": outline,
        "field": field,
        "camera": metadata.get("camera") or {},
        "law": {"kind": law.get("kind"), "nominal": law.get("nominal_mps"), "q": law.get("q_mps")},
        "model": (metadata.get("model") or {}).get("path"),
        "started_utc": metadata.get("started_utc"),
    }


def _outline_rings(field_dir: Path) -> list[list[list[float]]] | None:
    from mission.errors import FieldError
    from mission.field import load_outline

    outline_file = field_dir / "field.geojson"
    if not outline_file.is_file():
        return None
    try:
        polygon = load_outline(outline_file).outline
    except (FieldError, OSError):
        return None
    rings = [polygon.exterior, *polygon.interiors]
    return [[[float(x), float(y)] for x, y in ring.coords] for ring in rings]


def sse_message(kind: str, payload: Any) -> bytes:
    data = json.dumps(payload, separators=(",", ":"), default=json_default, allow_nan=False)
    return f"event: {kind}\ndata: {data}\n\n".encode()


def json_default(value):
    import numpy as np

    if isinstance(value, np.generic):
        return _finite(value.item())
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def _clean(value: Any) -> Any:
    """Non-finite floats as null (JSON has none), recursively."""
    if isinstance(value, dict):
        return {key: _clean(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(item) for item in value]
    return _finite(value)


# --- the feed: state and fan-out -------------------------------------------------------------------------------


class _Page:
    """One connected page: its bounded queue of updates. Full, it drops the oldest and marks the page
    `behind`: it then gets the whole state instead of what it missed."""

    def __init__(self):
        self.updates: collections.deque[bytes] = collections.deque(maxlen=CLIENT_QUEUE_LENGTH)
        self.behind = False
        self.wake = asyncio.Event()

    def push(self, message: bytes) -> None:
        if len(self.updates) == self.updates.maxlen:
            self.behind = True
        self.updates.append(message)
        self.wake.set()


class LiveFeed:
    """The flight as the page sees it. Call from the event loop's thread only."""

    def __init__(self, *, folder: Path | None = None):
        self.folder = folder  # where the frames' images are (the log folder)
        self.layers: dict = {}
        self.frames: list[dict] = []
        self.events: list[dict] = []
        self.ended = False
        self._files: dict[tuple[int, str], str] = {}  # (seq, picture) -> its file relative to the folder
        self._pages: set[_Page] = set()
        self.dropped = 0  # updates pages lost by falling behind (for tests and the log)

    def set_metadata(self, metadata: dict) -> None:
        self.layers = _clean(map_layers(metadata))
        self._broadcast("layers", self.layers)

    def frame(self, record: dict) -> None:
        seq = record.get("seq")
        if not isinstance(seq, int):
            return
        for picture in PICTURES:
            if record.get(picture):
                self._files[(seq, picture)] = str(record[picture])
        summary = page_frame(record)
        self.frames.append(summary)
        self._broadcast("frame", summary)

    def event(self, record: dict) -> None:
        event = _clean({key: record.get(key) for key in ("t", "t_wall", "kind", "message")})
        self.events.append(event)
        if record.get("kind") == "end":
            self.ended = True
        self._broadcast("event", event)

    def image_file(self, seq: int, picture: str = "image") -> Path | None:
        """The frame's image (or with picture="classes" its class map), if it is in the log folder (never a
        path outside it)."""
        name = self._files.get((seq, picture))
        if name is None or self.folder is None:
            return None
        folder = self.folder.resolve()
        path = (folder / name).resolve()
        return path if path.is_relative_to(folder) and path.is_file() else None

    def snapshot(self) -> dict:
        return {"layers": self.layers, "frames": self.frames, "events": self.events, "ended": self.ended}

    def connect(self) -> _Page:
        page = _Page()
        self._pages.add(page)
        return page

    def disconnect(self, page: _Page) -> None:
        self._pages.discard(page)

    def wake_all(self) -> None:
        for page in self._pages:
            page.wake.set()

    def _broadcast(self, kind: str, payload: Any) -> None:
        if not self._pages:
            return
        message = sse_message(kind, payload)
        for page in self._pages:
            if len(page.updates) == page.updates.maxlen:
                self.dropped += 1
            page.push(message)
