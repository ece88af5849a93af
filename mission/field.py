"""The field model: an outline (a polygon with optional holes) and, in a field folder, the orthomosaic and
ground-truth labels that go with it; loaded from an outline file (`mission.outline` reads the formats) or a
field folder (the contract below, `load_field_dir`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import Polygon

from mission.errors import FieldError
from mission.geodesy import LocalFrame
from mission.outline import parse_json, read_outline, read_text


@dataclass(frozen=True, kw_only=True)
class Field:
    """A field: its outline in WGS84 (x = lon, y = lat), holes being obstacles or no-fly areas."""

    name: str
    outline: Polygon

    @cached_property
    def local_frame(self) -> LocalFrame:
        """The local east/north frame centred on the outline's centroid."""
        centroid = self.outline.centroid
        # longitudes past 180 belong to a field across the antimeridian
        return LocalFrame(float(centroid.y), (float(centroid.x) + 180.0) % 360.0 - 180.0)

    def local_polygon(self) -> Polygon:
        """The outline (with holes) in local east/north metres."""
        frame = self.local_frame

        def to_local(coords: np.ndarray) -> np.ndarray:
            east, north = frame.to_local(coords[:, 1], coords[:, 0])
            return np.column_stack([east, north])

        return shapely.transform(self.outline, to_local)

    @property
    def area_m2(self) -> float:
        return float(self.local_polygon().area)

    @property
    def default_home(self) -> tuple[float, float]:
        """(lat, lon) where a simulated vehicle takes off unless told otherwise: the outline's first vertex,
        on the field's edge, where a pilot would stand."""
        lon, lat = self.outline.exterior.coords[0][:2]
        return float(lat), float(lon)


@dataclass(frozen=True, kw_only=True)
class FieldFolder:
    """A field folder: `field.geojson`, optional `orthomosaic.tif`, `labels.tif`/`labels.png`, `field.json`."""

    path: Path
    field: Field
    orthomosaic: Path | None = None
    labels: Path | None = None
    metadata: dict = field(default_factory=dict)


def load_outline(path: str | Path) -> Field:
    """Load a field outline from .geojson/.json, .kml or a QGC .plan file."""
    path = Path(path)
    name = path.parent.name if path.stem == "field" else path.stem
    return Field(name=name, outline=read_outline(path))


def load_field_dir(path: str | Path) -> FieldFolder:
    """Load a field folder (see the module docstring of `mission.synth` for how one is written)."""
    path = Path(path)
    if not path.is_dir():
        raise FieldError(f"{path}: not a field folder")
    outline_path = path / "field.geojson"
    if not outline_path.exists():
        raise FieldError(f"{path}: no field.geojson in the folder")
    metadata: dict = {}
    meta_path = path / "field.json"
    if meta_path.exists():
        metadata = parse_json(read_text(meta_path), meta_path)
        if not isinstance(metadata, dict):
            raise FieldError(f"{meta_path}: expected a JSON object")
    loaded = load_outline(outline_path)
    name = str(metadata.get("name") or path.name)
    orthomosaic = path / "orthomosaic.tif"
    labels = next((p for p in (path / "labels.tif", path / "labels.png") if p.exists()), None)
    return FieldFolder(
        path=path,
        field=Field(name=name, outline=loaded.outline),
        orthomosaic=orthomosaic if orthomosaic.exists() else None,
        labels=labels,
        metadata=metadata,
    )


def footprint_check(field_: Field, *, width_m: float, length_m: float) -> None:
    """FieldError when the whole field fits inside one camera footprint (nothing to plan)."""
    local = field_.local_polygon()
    rect = local.minimum_rotated_rectangle
    xy = np.asarray(rect.exterior.coords)
    sides = sorted(np.hypot(*np.diff(xy[:3], axis=0).T)) if len(xy) >= 3 else [0.0, 0.0]
    if sides[1] <= max(width_m, length_m) and sides[0] <= min(width_m, length_m):
        raise FieldError(
            f"field {field_.name!r} is {sides[1]:.1f} x {sides[0]:.1f} m ({local.area:.1f} m2), smaller than one "
            f"camera footprint ({width_m:.2f} x {length_m:.2f} m): one photo covers it; nothing to plan"
        )
