"""What a flight log's flight.json says about the flight: mission, law, limits, camera, model, versions."""

from __future__ import annotations

import contextlib
import math
import platform
import time
from dataclasses import asdict
from pathlib import Path

from companion.law.file import LoadedLaw


def versions() -> dict[str, str]:
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for name in ("overfomo", "mavsdk", "onnxruntime", "numpy", "opencv-python-headless"):
        with contextlib.suppress(md.PackageNotFoundError):
            out[name] = md.version(name)
    return out


def flight_metadata(
    *,
    plan,
    law: LoadedLaw,
    camera_url: str,
    camera_description: str,
    segmenter,
    model_path: Path | None,
    connection: str,
    auto_start: bool,
    gnss_accuracy_m: float | None = None,
) -> dict:
    """`plan`: companion.flight.preflight.FlightPlan. `gnss_accuracy_m`: the geotags' accuracy as the vehicle states
    it (GPS_RAW_INT.h_acc), written as `gnss.sigma_m` for the stitcher's registration; None: not stated."""
    from mission.camera import CameraModel

    home = plan.home
    return {
        "kind": "overfomo-flight",
        "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "mission": {**plan.mission.description, "items": [_item_dict(i) for i in plan.mission.items]},
        "law": _law_metadata(law),
        "limits": asdict(plan.limits),
        "camera": {"url": camera_url, "description": camera_description, **CameraModel().as_dict()},
        "model": _describe_segmenter(segmenter, model_path),
        "connection": connection,
        "home": {"lat": home[0], "lon": home[1], "alt_amsl": home[2]},
        "auto_start": auto_start,
        "versions": versions(),
        **gnss_metadata(gnss_accuracy_m),
    }


def gnss_metadata(accuracy_m: float | None) -> dict:
    """flight.json's `gnss` entry: the geotags' stated accuracy, which `overfomo stitch` takes as the
    registration's sigma (and, under half a ground pixel, as exact); nothing when the vehicle states none."""
    if accuracy_m is None or not math.isfinite(accuracy_m) or accuracy_m < 0:
        return {}
    return {"gnss": {"sigma_m": accuracy_m, "source": "GPS_RAW_INT.h_acc"}}


def _num(value: float) -> float | None:
    return value if value is not None and math.isfinite(value) else None


def _item_dict(item) -> dict:
    return {
        name: _num(float(getattr(item, name)))
        for name in (
            "seq",
            "frame",
            "command",
            "current",
            "autocontinue",
            "param1",
            "param2",
            "param3",
            "param4",
            "x",
            "y",
            "z",
        )
    }


def _law_metadata(loaded: LoadedLaw) -> dict:
    data = loaded.law.as_dict()
    out = {**data.get("law", {}), "source": loaded.source}
    for key in ("key_points", "calibration", "format_version"):
        if key in data:
            out[key] = data[key]
    return out


def _describe_segmenter(segmenter, model_path) -> dict:
    described = {"path": str(model_path) if model_path else "default", "class": type(segmenter).__name__}
    info = getattr(segmenter, "info", None)
    if getattr(info, "architecture", None):
        described["architecture"] = info.architecture
    for attr in ("path", "backend", "temperature"):
        value = getattr(segmenter, attr, None)
        if value is not None and isinstance(value, str | int | float | Path):
            described[attr] = str(value) if isinstance(value, Path) else value
    return described
