"""The field model and its loaders: an outline (a polygon with optional holes) and, in a field folder, the
orthomosaic and ground-truth labels that go with it.

Outlines come from GeoJSON (Polygon, MultiPolygon, and the QGIS-style LineString / MultiLineString rings,
closed or not), KML, and QGroundControl `.plan` files (the survey polygon or the geofence). Real outlines
carry digitising glitches: a sliver self-intersection that changes the area by under 1 % is repaired with a
warning; a substantial one (a bow-tie) is an error, because no repair can guess what the user meant.
"""

from __future__ import annotations

import json
import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from mission.errors import FieldError
from mission.geodesy import LocalFrame

log = logging.getLogger(__name__)

# A self-intersection whose repair changes the area by less than this is a digitising sliver.
MAX_REPAIR_AREA_CHANGE = 0.01
OUTLINE_SUFFIXES = (".geojson", ".json", ".kml", ".plan")
WGS84_NAMES = ("crs84", "epsg::4326", "epsg:4326", "wgs84", "wgs 84")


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


@dataclass(frozen=True, kw_only=True)
class FieldFolder:
    """A field folder: `field.geojson`, optional `orthomosaic.tif`, `labels.tif`/`labels.png`, `field.json`."""

    path: Path
    field: Field
    orthomosaic: Path | None = None
    labels: Path | None = None
    metadata: dict = field(default_factory=dict)


# ---------------------------------------------------------------- outline loading


def load_outline(path: str | Path) -> Field:
    """Load a field outline from .geojson/.json, .kml or a QGC .plan file."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in OUTLINE_SUFFIXES:
        if not path.exists():  # a typo in the name: say so, not that the (missing) type is unknown
            raise FieldError(f"{path}: no such file")
        raise FieldError(
            f"{path}: unknown outline file type {suffix or '(none)'!r}; use one of {', '.join(OUTLINE_SUFFIXES)}"
        )
    text = _read_text(path)
    if suffix == ".kml":
        exterior, holes = _rings_from_kml(text, path)
    else:
        data = _parse_json(text, path)
        if suffix == ".plan":
            exterior, holes = _rings_from_plan(data, path)
        else:
            exterior, holes = _rings_from_geojson(data, path)
    outline = polygon_from_rings(exterior, holes, source=str(path))
    name = path.parent.name if path.stem == "field" else path.stem
    return Field(name=name, outline=outline)


def _read_text(path: Path) -> str:
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise FieldError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise FieldError(f"{path}: is a folder without field.geojson") from None
    except OSError as exc:
        raise FieldError(f"{path}: cannot read: {exc.strerror}") from None
    if not raw.strip():
        raise FieldError(f"{path}: the file is empty")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise FieldError(f"{path}: not a text file (expected GeoJSON, KML or a QGC .plan)") from None


def _parse_json(text: str, path: Path):
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise FieldError(f"{path}: not valid JSON (line {exc.lineno}: {exc.msg})") from None


def _check_crs(data: dict, path: Path) -> None:
    crs = data.get("crs")
    if not isinstance(crs, dict):
        return
    name = str((crs.get("properties") or {}).get("name", "")).lower()
    if name and not any(w in name for w in WGS84_NAMES):
        raise FieldError(f"{path}: the outline is in CRS {name!r}; export it in WGS84 (EPSG:4326) lon/lat")


def _rings_from_geojson(data, path: Path) -> tuple[np.ndarray, list[np.ndarray]]:
    if not isinstance(data, dict) or "type" not in data:
        raise FieldError(f"{path}: not a GeoJSON object (no 'type')")
    _check_crs(data, path)
    features: list[list[dict]] = []
    _collect_features(data, features, path)
    features = [f for f in features if any(g.get("type") not in ("Point", "MultiPoint") for g in f)]
    if not features:
        raise FieldError(f"{path}: no polygon or line ring in the file")
    if len(features) > 1:
        # A QGIS layer of several outlines (WeedMap's 003 also holds a second, wider ring): the first is
        # the field; only rings inside one feature are its holes.
        log.warning("%s: %d features; using the first as the field outline", path, len(features))
    geometries = features[0]
    polygons: list[list[np.ndarray]] = []  # each: [exterior, *holes]
    lines: list[np.ndarray] = []
    for geom in geometries:
        kind, coords = geom.get("type"), geom.get("coordinates")
        if coords is None:
            raise FieldError(f"{path}: a {kind} without coordinates")
        try:
            if kind == "Polygon":
                polygons.append([_ring_array(r, path) for r in coords])
            elif kind == "MultiPolygon":
                polygons.extend([_ring_array(r, path) for r in poly] for poly in coords)
            elif kind == "LineString":
                lines.append(_ring_array(coords, path))
            elif kind == "MultiLineString":
                lines.extend(_ring_array(r, path) for r in coords)
            elif kind in ("Point", "MultiPoint"):
                continue
            else:
                raise FieldError(f"{path}: unsupported geometry type {kind!r}; use a Polygon or a closed line")
        except (TypeError, ValueError, IndexError):
            raise FieldError(f"{path}: malformed {kind} coordinates") from None
    polygons = [p for p in polygons if p]
    if polygons:
        if len(polygons) > 1:
            areas = [_ring_area(p[0]) for p in polygons]
            keep = int(np.argmax(areas))
            log.warning("%s: %d polygons; using the largest (%.0f %% of the total area)", path, len(polygons),
                        100 * areas[keep] / max(sum(areas), 1e-300))
            polygons = [polygons[keep]]
        return polygons[0][0], polygons[0][1:]
    if lines:
        return _exterior_and_holes_from_rings(lines, path)
    raise FieldError(f"{path}: no polygon or line ring in the file (only points?)")


def _collect_features(obj, out: list[list[dict]], path: Path) -> None:
    """Each feature (or bare geometry) as its list of geometries."""
    kind = obj.get("type") if isinstance(obj, dict) else None
    if kind == "FeatureCollection":
        for feature in obj.get("features") or []:
            _collect_features(feature, out, path)
    elif kind == "Feature":
        if obj.get("geometry"):
            geometries: list[dict] = []
            _collect_geometries(obj["geometry"], geometries, path)
            out.append(geometries)
    else:
        geometries = []
        _collect_geometries(obj, geometries, path)
        out.append(geometries)


def _collect_geometries(obj, out: list[dict], path: Path) -> None:
    kind = obj.get("type") if isinstance(obj, dict) else None
    if kind == "GeometryCollection":
        for geom in obj.get("geometries") or []:
            _collect_geometries(geom, out, path)
    elif kind in ("Polygon", "MultiPolygon", "LineString", "MultiLineString", "Point", "MultiPoint"):
        out.append(obj)
    else:
        raise FieldError(f"{path}: unknown GeoJSON type {kind!r}")


def _ring_array(coords, path: Path) -> np.ndarray:
    """A ring as an (n, 2) lon/lat array, checked, consecutive duplicates dropped, not closed."""
    arr = np.asarray([(float(c[0]), float(c[1])) for c in coords], dtype=float)
    if arr.ndim != 2 or len(arr) == 0:
        raise ValueError("empty ring")
    check_lon_lat(arr, path)
    keep = np.ones(len(arr), dtype=bool)
    keep[1:] = np.any(np.diff(arr, axis=0) != 0, axis=1)
    arr = arr[keep]
    if len(arr) > 1 and np.array_equal(arr[0], arr[-1]):
        arr = arr[:-1]
    return arr


def check_lon_lat(arr: np.ndarray, path: Path | str) -> None:
    """FieldError when an (n, 2) lon/lat array is not WGS84 degrees."""
    if not np.all(np.isfinite(arr)):
        raise FieldError(f"{path}: a coordinate is not a number")
    bad_lon = np.abs(arr[:, 0]) > 180
    bad_lat = np.abs(arr[:, 1]) > 90
    if bad_lon.any() or bad_lat.any():
        i = int(np.argmax(bad_lon | bad_lat))
        raise FieldError(
            f"{path}: coordinate ({arr[i, 0]:g}, {arr[i, 1]:g}) is out of range for WGS84 lon/lat "
            "(is the file in a projected CRS, or lat and lon swapped?)"
        )


def _ring_area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _exterior_and_holes_from_rings(rings: list[np.ndarray], path: Path) -> tuple[np.ndarray, list[np.ndarray]]:
    """QGIS-style outlines: the largest ring is the exterior, rings inside it are holes."""
    rings = [r for r in rings if len(r) >= 3]
    if not rings:
        raise FieldError(f"{path}: the outline has fewer than 3 distinct points")
    areas = [_ring_area(r) for r in rings]
    order = np.argsort(areas)[::-1]
    exterior = rings[order[0]]
    outer = Polygon(exterior).buffer(0)
    holes = []
    for i in order[1:]:
        if outer.contains(Polygon(rings[i]).representative_point()):
            holes.append(rings[i])
        else:
            log.warning("%s: ignoring a ring outside the field outline", path)
    return exterior, holes


def _rings_from_kml(text: str, path: Path) -> tuple[np.ndarray, list[np.ndarray]]:
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise FieldError(f"{path}: not valid KML/XML ({exc})") from None

    def local(tag: str) -> str:
        return tag.rsplit("}", 1)[-1]

    def parse_coords(elem) -> np.ndarray:
        values = []
        for token in (elem.text or "").split():
            parts = token.split(",")
            try:
                values.append((float(parts[0]), float(parts[1])))
            except (ValueError, IndexError):
                raise FieldError(f"{path}: malformed KML coordinate {token!r}") from None
        if not values:
            raise FieldError(f"{path}: empty KML coordinates")
        return _ring_array(values, path)

    polygons = []
    lines = []
    for elem in root.iter():
        if local(elem.tag) == "Polygon":
            outer, inner = None, []
            for boundary in elem:
                kind = local(boundary.tag)
                coords = [c for c in boundary.iter() if local(c.tag) == "coordinates"]
                if not coords:
                    continue
                if kind == "outerBoundaryIs":
                    outer = parse_coords(coords[0])
                elif kind == "innerBoundaryIs":
                    inner.extend(parse_coords(c) for c in coords)
            if outer is not None:
                polygons.append([outer, *inner])
        elif local(elem.tag) in ("LineString", "LinearRing"):
            coords = [c for c in elem if local(c.tag) == "coordinates"]
            if coords:
                lines.append(parse_coords(coords[0]))
    if polygons:
        if len(polygons) > 1:
            log.warning("%s: %d polygons; using the largest", path, len(polygons))
        best = max(polygons, key=lambda p: _ring_area(p[0]))
        return best[0], best[1:]
    if lines:
        return _exterior_and_holes_from_rings(lines, path)
    if local(root.tag) != "kml":
        raise FieldError(f"{path}: not a KML document")
    raise FieldError(f"{path}: no Polygon or LineString in the KML")


def _rings_from_plan(data, path: Path) -> tuple[np.ndarray, list[np.ndarray]]:
    """A QGC .plan: the first survey's polygon, else the inclusion geofence (exclusion fences are holes)."""
    if not isinstance(data, dict) or data.get("fileType") != "Plan":
        raise FieldError(f"{path}: not a QGroundControl plan (fileType is not 'Plan')")

    def latlon_ring(points) -> np.ndarray:
        try:
            return _ring_array([(p[1], p[0]) for p in points], path)
        except (TypeError, ValueError, IndexError):
            raise FieldError(f"{path}: malformed polygon in the plan") from None

    fence = (data.get("geoFence") or {}).get("polygons") or []
    exclusions = [latlon_ring(f["polygon"]) for f in fence if not f.get("inclusion", True) and f.get("polygon")]
    for item in (data.get("mission") or {}).get("items") or []:
        if item.get("type") == "ComplexItem" and item.get("polygon"):
            return latlon_ring(item["polygon"]), exclusions
    inclusions = [latlon_ring(f["polygon"]) for f in fence if f.get("inclusion", True) and f.get("polygon")]
    if not inclusions:
        raise FieldError(f"{path}: the plan has neither a survey polygon nor an inclusion geofence")
    if len(inclusions) > 1:
        log.warning("%s: %d inclusion fences; using the largest", path, len(inclusions))
    return max(inclusions, key=_ring_area), exclusions


# ---------------------------------------------------------------- polygon repair


def polygon_from_rings(exterior: np.ndarray, holes: list[np.ndarray], *, source: str = "outline") -> Polygon:
    """A valid polygon from lon/lat rings, repairing sliver self-intersections (with a warning)."""
    if len(exterior) < 3:
        raise FieldError(f"{source}: the outline has fewer than 3 distinct points")
    holes = [h for h in holes if len(h) >= 3]
    if np.ptp(exterior[:, 0]) > 180:  # a field across the antimeridian: make its longitudes contiguous
        exterior, holes = _unwrap_lon(exterior), [_unwrap_lon(h) for h in holes]
    raw = Polygon(exterior, holes)
    if raw.is_valid and raw.area > 0:
        return shapely.normalize(raw)
    # Repair each ring on its own: a sliver loop on the exterior must not swallow a hole.
    outer = _repair_ring(exterior, source, "outline")
    repaired = outer
    for hole in holes:
        repaired = repaired.difference(_repair_ring(hole, source, "hole"))
    repaired = _largest_polygon(shapely.make_valid(repaired), source, original_area=outer.area)
    return shapely.normalize(repaired)


def _unwrap_lon(ring: np.ndarray) -> np.ndarray:
    out = ring.copy()
    out[out[:, 0] < 0, 0] += 360.0
    return out


def _repair_ring(ring: np.ndarray, source: str, what: str) -> Polygon:
    polygon = Polygon(ring)
    if polygon.is_valid and polygon.area > 0:
        return polygon
    reason = shapely.is_valid_reason(polygon)
    fixed = shapely.make_valid(polygon)
    parts = _polygonal_parts(fixed)
    total = sum(p.area for p in parts)
    if total <= 0:
        raise FieldError(f"{source}: the {what} encloses no area")
    largest = max(parts, key=lambda p: p.area)
    # Both the parts dropped and the difference to the ring's own (shoelace) area count.
    change = max(1.0 - largest.area / total, abs(largest.area - _ring_area(ring)) / largest.area)
    if change >= MAX_REPAIR_AREA_CHANGE:
        raise FieldError(
            f"{source}: the {what} crosses itself ({reason}); repairing it would change the area by "
            f"{100 * change:.0f} %, so fix the outline (a bow-tie? points out of order?)"
        )
    log.warning("%s: repaired a self-intersection of the %s (%s); area changed by %.4f %%", source, what,
                reason, 100 * change)
    return largest


def _polygonal_parts(geom) -> list[Polygon]:
    if isinstance(geom, Polygon):
        return [geom] if geom.area > 0 else []
    if isinstance(geom, MultiPolygon) or hasattr(geom, "geoms"):
        parts = []
        for g in geom.geoms:
            parts.extend(_polygonal_parts(g))
        return parts
    return []


def _largest_polygon(geom, source: str, *, original_area: float) -> Polygon:
    parts = _polygonal_parts(geom)
    if not parts:
        raise FieldError(f"{source}: the holes cover the whole field")
    largest = max(parts, key=lambda p: p.area)
    if len(parts) > 1:
        log.warning("%s: the holes split the field in %d parts; using the largest (%.0f %%)", source,
                    len(parts), 100 * largest.area / max(original_area, 1e-300))
    return largest


# ---------------------------------------------------------------- field folders and labels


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
        metadata = _parse_json(_read_text(meta_path), meta_path)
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


# WeedMap's colour labels: black background, green crop, red weed.
LABEL_COLOURS = np.array([(0, 0, 0), (0, 255, 0), (255, 0, 0)], dtype=float)


def labels_from_colour(rgb: np.ndarray, *, source: str = "labels") -> np.ndarray:
    """Class ids (0 background, 1 crop, 2 weed) from a WeedMap colour image (H, W, 3)."""
    dist = np.linalg.norm(rgb[..., None, :3].astype(float) - LABEL_COLOURS, axis=-1)
    labels = np.argmin(dist, axis=-1).astype(np.uint8)
    far = np.min(dist, axis=-1) > 128
    if far.any():
        y, x = np.argwhere(far)[0]
        raise FieldError(f"{source}: pixel ({x}, {y}) has colour {tuple(int(v) for v in rgb[y, x, :3])}, "
                         "not black / green / red")
    return labels


def read_labels(path: str | Path, shape: tuple[int, int] | None = None) -> np.ndarray:
    """A label raster as uint8 (0 background, 1 crop, 2 weed); `shape` (rows, cols) is checked if given."""
    path = Path(path)
    if not path.exists():
        raise FieldError(f"{path}: no such label file")
    suffix = path.suffix.lower()
    if suffix in (".tif", ".tiff"):
        import rasterio

        try:
            with rasterio.open(path) as src:
                data = src.read()
        except rasterio.errors.RasterioError as exc:
            raise FieldError(f"{path}: cannot read the label raster: {exc}") from None
        labels = data[0] if data.shape[0] == 1 else None
        if labels is None:
            labels = labels_from_colour(np.moveaxis(data[:3], 0, -1), source=str(path))
    elif suffix == ".png":
        from PIL import Image, UnidentifiedImageError

        try:
            with Image.open(path) as img:
                # grey levels are class ids; palette and colour images are WeedMap colours
                arr = np.asarray(img if img.mode in ("L", "I", "I;16") else img.convert("RGB"))
        except (UnidentifiedImageError, OSError) as exc:
            raise FieldError(f"{path}: cannot read the label image: {exc}") from None
        labels = arr if arr.ndim == 2 else labels_from_colour(arr, source=str(path))
    else:
        raise FieldError(f"{path}: unknown label file type {suffix!r}; use .tif or .png")
    labels = np.asarray(labels)
    if labels.size and int(labels.max()) > 2:
        raise FieldError(f"{path}: label values must be 0 (background), 1 (crop) or 2 (weed); found "
                         f"{int(labels.max())}")
    labels = labels.astype(np.uint8)
    if shape is not None and tuple(labels.shape) != tuple(shape[:2]):
        raise FieldError(f"{path}: labels are {labels.shape[0]} x {labels.shape[1]} px but the orthomosaic is "
                         f"{shape[0]} x {shape[1]} px; they must be on the same grid")
    return labels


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

