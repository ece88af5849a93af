"""The flight log: one folder per flight, append-only, readable after a crash at any instant.

    LOG/flight.json     metadata (mission, law and its parameters, camera, versions), written once, atomically
    LOG/frames.jsonl    one JSON object per frame (keys below), flushed and fsynced line by line
    LOG/frames/NNNNNN.png  the frames, lossless, each written to a temporary name and renamed
    LOG/frames/NNNNNN.classes.png  the model's class map of the frame in WeedMap's label colours (black
                        background, green crop, red weed), at the resolution cr and cl were counted on
    LOG/events.jsonl    mode changes, failsafes, errors: {"t_wall", "t", "kind", "message", ...}

Per-frame keys (DESIGN.md, "Flight log"): seq, t, lat, lon, alt, yaw, speed, speed_cmd, cr, cl, G,
infer_ms, image. Extra keys are welcome; these keep their names and meanings (`classes` names the class map
where the model made one). A frame's image files are complete before its line is written, so every line
names readable images.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mission.errors import FieldError, UserError
from mission.files import write_bytes_atomic
from mission.labels import LABEL_COLOURS, labels_from_colour

METADATA_FILE = "flight.json"
FRAMES_FILE = "frames.jsonl"
EVENTS_FILE = "events.jsonl"
FRAMES_DIR = "frames"
FRAME_KEYS = (
    "seq",
    "t",
    "lat",
    "lon",
    "alt",
    "yaw",
    "speed",
    "speed_cmd",
    "cr",
    "cl",
    "G",
    "infer_ms",
    "image",
)


def check_log_folder(folder: str | Path) -> None:
    """A UserError for a --log folder a flight cannot write: a file, or a folder that holds a flight log
    (no flight is ever written over)."""
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise UserError(f"--log {folder} is a file, not a folder; choose another --log folder")
    if (folder / FRAMES_FILE).exists() or (folder / METADATA_FILE).exists():
        raise UserError(f"{folder} already holds a flight log; choose another --log folder")


class FlightLogWriter:
    """Writes one flight's log. Refuses a folder that already holds a log, so no flight is overwritten."""

    def __init__(self, folder: str | Path, metadata: dict):
        self.folder = Path(folder)
        check_log_folder(self.folder)
        try:
            (self.folder / FRAMES_DIR).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UserError(f"cannot create log folder {self.folder}: {exc.strerror}") from None
        write_bytes_atomic(self.folder / METADATA_FILE, json.dumps(metadata, indent=1, default=str).encode())
        self._frames = open(self.folder / FRAMES_FILE, "a", encoding="utf-8")
        self._events = open(self.folder / EVENTS_FILE, "a", encoding="utf-8")

    @staticmethod
    def _append(fh, record: dict) -> None:
        fh.write(json.dumps(record, separators=(",", ":"), default=_json_default) + "\n")
        fh.flush()
        os.fsync(fh.fileno())

    def write_frame(self, record: dict, image: np.ndarray | None, classes: np.ndarray | None = None) -> dict:
        """Store the frame's image and the model's class map of it (either may be None) and append its record;
        returns the record as written."""
        record = dict(record)
        stem = f"{FRAMES_DIR}/{int(record['seq']):06d}"
        if image is not None:
            record["image"] = self._write_png(f"{stem}.png", image)
        if classes is not None:
            record["classes"] = self._write_png(f"{stem}.classes.png", _CLASS_COLOURS[classes])
        for key in FRAME_KEYS:
            record.setdefault(key, None)
        self._append(self._frames, record)
        return record

    def _write_png(self, name: str, rgb: np.ndarray) -> str:
        import cv2

        ok, buf = cv2.imencode(".png", np.ascontiguousarray(rgb[:, :, ::-1]))
        if not ok:
            raise OSError(f"PNG encoding of {name} failed")
        write_bytes_atomic(self.folder / name, buf.tobytes())
        return name

    def event(self, kind: str, message: str, *, t: float | None = None, **extra) -> None:
        self._append(self._events, {"t_wall": time.time(), "t": t, "kind": kind, "message": message, **extra})

    def close(self) -> None:
        for fh in (self._frames, self._events):
            if not fh.closed:
                fh.close()

    def __enter__(self) -> FlightLogWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


_CLASS_COLOURS = LABEL_COLOURS.astype(np.uint8)  # class id -> RGB, so that a class map reads as labels do


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


@dataclass
class FlightLog:
    folder: Path
    metadata: dict
    frames: list[dict]
    events: list[dict]
    problems: list[str] = field(default_factory=list)  # what was wrong but could be read around

    def image_path(self, frame: dict) -> Path | None:
        return self.folder / frame["image"] if frame.get("image") else None

    def load_image(self, frame: dict) -> np.ndarray | None:
        """The frame's RGB image, or None when its file is missing or unreadable."""
        path = self.image_path(frame)
        return read_frame_image(path) if path is not None else None

    def load_classes(self, frame: dict) -> np.ndarray | None:
        """The model's class map of the frame (uint8: 0 background, 1 crop, 2 weed), or None when the log has
        none for it or its file is missing or unreadable."""
        return read_class_map(self.folder / frame["classes"]) if frame.get("classes") else None


def read_frame_image(path: Path) -> np.ndarray | None:
    """A logged frame's RGB image, or None when the file is missing or unreadable."""
    import cv2

    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR) if path.is_file() else None
    return None if bgr is None else bgr[:, :, ::-1].copy()


def read_class_map(path: Path) -> np.ndarray | None:
    """A logged class map (0 background, 1 crop, 2 weed), or None when the file is missing or unreadable."""
    rgb = read_frame_image(path)
    if rgb is None:
        return None
    try:
        return labels_from_colour(rgb, source=path.name)
    except FieldError:
        return None


def _read_jsonl(path: Path, problems: list[str]) -> list[dict]:
    if not path.exists():
        return []
    records = []
    lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError:
            where = "its last line is truncated" if number == len(lines) else f"line {number} is not JSON"
            problems.append(f"{path.name}: {where}; skipped it")
            continue
        if isinstance(record, dict):
            records.append(record)
    return records


def read_flight_log(folder: str | Path) -> FlightLog:
    """Read a flight log, tolerating a crash's damage: a truncated last line, missing frame images."""
    folder = Path(folder)
    if not folder.is_dir():
        raise UserError(f"flight log {folder} is not a folder")
    if not (folder / FRAMES_FILE).exists():
        raise UserError(f"{folder} is not a flight log: it has no {FRAMES_FILE}")
    problems: list[str] = []
    metadata: dict = {}
    meta_path = folder / METADATA_FILE
    if meta_path.exists():
        try:
            metadata = json.loads(meta_path.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            problems.append(f"{METADATA_FILE} is not JSON; using defaults")
    else:
        problems.append(f"{METADATA_FILE} is missing; using defaults")
    frames = _read_jsonl(folder / FRAMES_FILE, problems)
    missing = [f["seq"] for f in frames if f.get("image") and not (folder / f["image"]).is_file()]
    if missing:
        problems.append(f"{len(missing)} frame image(s) missing (first: seq {missing[0]}); left them out")
    events = _read_jsonl(folder / EVENTS_FILE, problems)
    return FlightLog(folder=folder, metadata=metadata, frames=frames, events=events, problems=problems)
