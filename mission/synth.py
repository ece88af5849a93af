"""Synthetic sugar-beet fields: a georeferenced RGB orthomosaic, its crop/weed labels and the outline.

A field is drawn in three layers, all deterministic per seed (one `numpy.random.Generator`, OpenCV
drawing, no threads whose order matters):

1. soil: a brown base shaded by multi-scale value noise, moisture patches, clods lit from one side, faint
   drill ridges along the rows, green-ish algae tints, and stones;
2. vegetation, painted into an integer canvas whose values index a palette of (colour, class): crop
   rosettes in rows 0.45-0.5 m apart, weeds (grass clumps, broadleaf clumps, narrow-leaved rosettes)
   scattered and in patches; the label raster is the palette's class column, so labels and pixels agree
   exactly;
3. light: cast shadows, cloud shading, leaf texture, lens blur and sensor noise.

A smooth density map along the field's long axis makes bands of bare, sparse and lush vegetation (blended,
with wavy borders) so that a survey that adapts its speed has something to adapt to. Weed and crop
colours overlap on purpose: shape, texture and position, not one colour threshold, tell them apart.

`write_synthetic_field` writes the field folder that the planner, the SITL bridge and the ground tools read
(`mission.field.load_field_dir`):

    field.geojson     the outline, a WGS84 Polygon in a FeatureCollection (the raster's edges)
    orthomosaic.tif   RGB uint8, 3 bands, north-up in the UTM zone of the centre (`raster_crs_for`),
                      pixel size = the GSD, deflate-compressed 512 px tiles
    labels.tif        uint8, the same grid: 0 background, 1 crop, 2 weed
    field.json        seed, size, GSD, origin, raster CRS and bounds, rows, zones, class fractions

The grid is in UTM metres: ground distances differ from grid distances by the UTM scale factor (within
0.04 % inside a zone), far below a pixel over a field.
"""

from __future__ import annotations

import json
import logging
import math
import os
import shutil
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mission.errors import UserError
from mission.geodesy import WGS84, check_lat_lon, raster_crs_for, transformer

log = logging.getLogger(__name__)

GENERATOR_VERSION = "overfomo-synth 1"
BACKGROUND, CROP, WEED = 0, 1, 2
ZONE_KINDS = ("bare", "sparse", "lush")
MAX_PIXELS = 150_000_000  # ~ 6 GB of working memory; beyond this ask for a coarser GSD
_DENSITY_CELL_M = 0.1  # resolution of the density and patch maps
_SHIFT = 4  # OpenCV fixed-point bits: sub-pixel drawing
_ONE = 1 << _SHIFT


@dataclass(frozen=True, kw_only=True)
class Zone:
    """A band across the field: `start_m`..`end_m` along the long axis, from the north edge (long axis
    north-south) or the west edge (long axis east-west). Neighbouring bands blend over a few metres."""

    kind: str
    density: float
    start_m: float
    end_m: float


@dataclass(frozen=True, kw_only=True)
class Tramlines:
    """Tractor wheel tracks along the rows: pairs `gauge_m` apart, one pair every `spacing_m` across the
    rows, one pair centred `offset_m` from the field centre, measured across the rows (towards the east
    for north-south rows, the north for east-west rows). Unsown, compacted."""

    spacing_m: float
    offset_m: float
    gauge_m: float = 1.8
    tyre_m: float = 0.45


def tram_weight(across_m: np.ndarray, tram: Tramlines) -> np.ndarray:
    """1 on a wheel track, 0 off it, soft over a few centimetres; `across_m` is the distance across the
    rows from the field centre."""
    r = np.mod(np.asarray(across_m, np.float32) - np.float32(tram.offset_m) + np.float32(tram.spacing_m / 2),
               np.float32(tram.spacing_m)) - np.float32(tram.spacing_m / 2)
    to_track = np.abs(np.abs(r) - np.float32(tram.gauge_m / 2))
    return np.float32(1.0) - _smoothstep(to_track, tram.tyre_m / 2 - 0.04, tram.tyre_m / 2 + 0.04)


@dataclass(frozen=True, kw_only=True)
class FieldLayout:
    """What `synthesize` decided beyond the pixels: rows and zones."""

    long_axis: str  # "north-south" or "east-west": the rows and the zone sequence run along it
    row_spacing_m: float
    row_angle_deg: float  # the rows' angle from the long axis, clockwise seen from above
    row_bearing_deg: float  # the rows' compass bearing in the raster grid, [0, 180)
    tramlines: Tramlines
    zones: tuple[Zone, ...]

    def to_json(self) -> dict:
        return asdict(self)

    def zone_at(self, along_m: float) -> Zone:
        """The zone at a distance along the long axis (from the north or west edge); borders blend, so
        within a metre or so of one this names the nearer side."""
        for zone in self.zones:
            if along_m < zone.end_m:
                return zone
        return self.zones[-1]


# ---------------------------------------------------------------------------------------------------- noise


def _value_noise(rng: np.random.Generator, height: int, width: int, scale_px: float) -> np.ndarray:
    """Smooth noise with features about `scale_px` wide, roughly zero mean, unit-ish amplitude (float32).

    Random values on a grid `scale_px` apart, upsampled bicubically; large scales go through an
    intermediate grid so that the work stays proportional to the output, however small it is."""
    import cv2

    if scale_px <= 1.0:
        return rng.standard_normal((height, width), dtype=np.float32)
    if scale_px > 16.0:
        step = scale_px / 8.0
        small = _value_noise(rng, int(math.ceil(height / step)) + 2, int(math.ceil(width / step)) + 2, 8.0)
        big = cv2.resize(small, (int(round(small.shape[1] * step)), int(round(small.shape[0] * step))),
                         interpolation=cv2.INTER_LINEAR)
        return big[:height, :width]
    grid_h = int(math.ceil(height / scale_px)) + 3
    grid_w = int(math.ceil(width / scale_px)) + 3
    grid = rng.standard_normal((grid_h, grid_w), dtype=np.float32)
    big = cv2.resize(grid, (int(round(grid_w * scale_px)), int(round(grid_h * scale_px))),
                     interpolation=cv2.INTER_CUBIC)
    offset = int(scale_px)
    return big[offset:offset + height, offset:offset + width]


def _smoothstep(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    t = np.clip((x - np.float32(lo)) * np.float32(1.0 / (hi - lo)), 0.0, 1.0)
    return t * t * (np.float32(3.0) - np.float32(2.0) * t)


def _hsv_to_rgb(hue_deg, sat, val) -> np.ndarray:
    """Vectorised HSV (degrees, 0-1, 0-1) -> RGB floats 0-255, shape (N, 3)."""
    import cv2

    hsv = np.stack([np.asarray(hue_deg, np.float32) % 360.0, np.clip(sat, 0, 1), np.clip(val, 0, 1)],
                   axis=-1).astype(np.float32).reshape(-1, 1, 3)
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB).reshape(-1, 3) * 255.0


# ---------------------------------------------------------------------------------------------------- zones


def plan_zones(rng: np.random.Generator, length_m: float) -> tuple[Zone, ...]:
    """Bands of bare, sparse and lush vegetation along the long axis: each kind at least once, in a random
    order, more bands on longer fields, never two of a kind side by side."""
    n_bands = 3 if length_m < 45 else int(rng.integers(3, 6))
    kinds = list(rng.permutation(ZONE_KINDS))
    while len(kinds) < n_bands:
        choices = [k for k in ZONE_KINDS if k != kinds[-1]]
        kinds.append(choices[int(rng.integers(len(choices)))])
    weights = rng.uniform(0.7, 1.3, n_bands)
    edges = np.concatenate([[0.0], np.cumsum(weights) / weights.sum() * length_m])
    levels = {"bare": (0.01, 0.06), "sparse": (0.25, 0.42), "lush": (0.82, 1.0)}  # density ranges
    zones = []
    for i, kind in enumerate(kinds):
        low, high = levels[kind]
        zones.append(Zone(kind=str(kind), density=float(rng.uniform(low, high)),
                          start_m=float(edges[i]), end_m=float(edges[i + 1])))
    return tuple(zones)


def density_map(rng: np.random.Generator, zones: tuple[Zone, ...], along_m: np.ndarray,
                across_m: np.ndarray) -> np.ndarray:
    """Vegetation density in [0, 1] on a grid (rows: along the long axis, columns: across it): the zone
    levels blended with sigmoids over ~1.5 m, borders made wavy, and a gentle patchiness on top."""
    n_along, n_across = along_m.size, across_m.size
    length = float(along_m[-1] - along_m[0]) if n_along > 1 else 1.0
    blend_m = min(1.5, 0.08 * length)
    wobble = _value_noise(rng, 1, n_across, 40.0)[0] * min(1.2, 0.05 * length)  # wavy borders
    s = along_m[:, None] + wobble[None, :]
    dens = np.full((n_along, n_across), zones[0].density, np.float32)
    for left, right in zip(zones[:-1], zones[1:], strict=True):
        step = 1.0 / (1.0 + np.exp(-(s - left.end_m) / blend_m))
        dens += (right.density - left.density) * step.astype(np.float32)
    patchy = 1.0 + 0.22 * _value_noise(rng, n_along, n_across, 30.0)
    return np.clip(dens * patchy, 0.0, 1.0).astype(np.float32)


# ---------------------------------------------------------------------------------------------------- drawing


class _Painter:
    """An int32 canvas of palette indices (0 = bare soil) and the palette: RGB, class and height (m) per
    index. Heights make the shadows: taller leaves shade the soil and the leaves below them."""

    def __init__(self, height: int, width: int) -> None:
        self.canvas = np.zeros((height, width), np.int32)
        self._rgb = [np.zeros((1, 3), np.float32)]
        self._cls = [np.zeros(1, np.uint8)]
        self._height = [np.zeros(1, np.float32)]
        self._size = 1

    def add_colours(self, rgb: np.ndarray, cls: int, height_m) -> list[int]:
        """Add colours (N, 3) of one class at heights (N,) or one height; return their palette indices."""
        n = len(rgb)
        self._rgb.append(np.asarray(rgb, np.float32).reshape(n, 3))
        self._cls.append(np.full(n, cls, np.uint8))
        self._height.append(np.broadcast_to(np.asarray(height_m, np.float32), (n,)))
        first = self._size
        self._size += n
        return list(range(first, first + n))

    def palette(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.concatenate(self._rgb), np.concatenate(self._cls), np.concatenate(self._height)


def _fx(v: float) -> int:
    return int(round(v * _ONE))


def _draw_rosettes(p: _Painter, rng: np.random.Generator, cx, cy, radius_px, hue, sat, val, *, cls: int,
                   n_leaves, width_ratio, height_m, gsd_m: float, spiral: bool,
                   min_half_width_px: float = 0.3) -> None:
    """Rosettes: leaves as ellipses radiating from a centre, oldest (longest, darkest) first, each with a
    pale petiole, a light midrib and a darker rim where it is big enough to show them."""
    import cv2

    n_plants = len(cx)
    if n_plants == 0:
        return
    counts = np.asarray(n_leaves, np.int64)
    plant_of = np.repeat(np.arange(n_plants), counts)
    order = np.concatenate([np.arange(c) for c in counts]) if counts.sum() else np.zeros(0, np.int64)
    rel = order / np.maximum(counts[plant_of], 1)  # 0 oldest .. <1 youngest
    n = plant_of.size
    phase = rng.uniform(0, 360, n_plants)[plant_of]
    step = 137.5 if spiral else 360.0
    ang = phase + (order * step if spiral else order * step / np.maximum(counts[plant_of], 1))
    ang = np.radians(ang + rng.normal(0, 12, n))
    length = radius_px[plant_of] * (1.0 - 0.45 * rel) * rng.uniform(0.8, 1.05, n)
    ratio = np.asarray(width_ratio)[plant_of] * rng.uniform(0.85, 1.15, n)
    leaf_hue = hue[plant_of] + rng.normal(0, 3, n)
    leaf_sat = sat[plant_of] * rng.uniform(0.9, 1.1, n)
    leaf_val = val[plant_of] * (0.82 + 0.32 * rel) * rng.uniform(0.9, 1.1, n)
    leaf_h = np.asarray(height_m)[plant_of] * (0.35 + 0.65 * rel)  # young leaves stand up in the centre
    blade = p.add_colours(_hsv_to_rgb(leaf_hue, leaf_sat, leaf_val), cls, leaf_h)
    rim = p.add_colours(_hsv_to_rgb(leaf_hue, leaf_sat * 1.05, leaf_val * 0.72), cls, leaf_h)
    vein = p.add_colours(_hsv_to_rgb(leaf_hue - 8, leaf_sat * 0.6, leaf_val * 1.2), cls, leaf_h)
    cos_a, sin_a = np.cos(ang), np.sin(ang)
    base_d = 0.28 * length
    blade_c = 0.64 * length
    semi_a = 0.36 * length
    semi_b = np.maximum(semi_a * ratio, min_half_width_px)
    px = cx[plant_of]
    py = cy[plant_of]
    petiole_w = max(1, int(round(0.008 / gsd_m)))
    tip = blade_c + 0.8 * semi_a

    def fixed(v):
        return np.rint(v * _ONE).astype(np.int64).tolist()

    rows = zip(fixed(px), fixed(py), fixed(px + cos_a * base_d), fixed(py + sin_a * base_d),
               fixed(px + cos_a * blade_c), fixed(py + sin_a * blade_c), fixed(px + cos_a * tip),
               fixed(py + sin_a * tip), np.maximum(fixed(semi_a), 1).tolist(), np.maximum(fixed(semi_b), 1).tolist(),
               (base_d >= 1.5).tolist(), (semi_b >= 3.0).tolist(), (semi_a >= 4.0).tolist(),
               np.degrees(ang).tolist(), blade, rim, vein, strict=True)
    canvas = p.canvas
    line, ellipse, line8 = cv2.line, cv2.ellipse, cv2.LINE_8
    for x, y, bx, by, cx_, cy_, tx, ty, a, b, petiole, edged, veined, deg, i_blade, i_rim, i_vein in rows:
        if petiole:
            line(canvas, (x, y), (bx, by), i_vein, petiole_w, line8, _SHIFT)
        ellipse(canvas, (cx_, cy_), (a, b), deg, 0, 360, i_blade, -1, line8, _SHIFT)
        if edged:
            ellipse(canvas, (cx_, cy_), (a, b), deg, 0, 360, i_rim, 1, line8, _SHIFT)
        if veined:
            line(canvas, (bx, by), (tx, ty), i_vein, 1, line8, _SHIFT)


def _draw_grass(p: _Painter, rng: np.random.Generator, cx, cy, size_px, hue, sat, val, *,
                gsd_m: float) -> None:
    """Grass clumps: thin, slightly curved blades fanning out from a base."""
    import cv2

    n_clumps = len(cx)
    if n_clumps == 0:
        return
    counts = rng.integers(3, 13, n_clumps)
    clump_of = np.repeat(np.arange(n_clumps), counts)
    n = clump_of.size
    ang = rng.uniform(0, 2 * np.pi, n)
    bend = rng.normal(0, 0.35, n)
    length = size_px[clump_of] * rng.uniform(0.4, 1.0, n)
    x0 = cx[clump_of] + rng.normal(0, 0.08, n) * size_px[clump_of]
    y0 = cy[clump_of] + rng.normal(0, 0.08, n) * size_px[clump_of]
    x1 = x0 + np.cos(ang) * length * 0.5
    y1 = y0 + np.sin(ang) * length * 0.5
    x2 = x1 + np.cos(ang + bend) * length * 0.5
    y2 = y1 + np.sin(ang + bend) * length * 0.5
    colours = p.add_colours(_hsv_to_rgb(hue[clump_of] + rng.normal(0, 4, n), sat[clump_of],
                                        val[clump_of] * rng.uniform(0.8, 1.2, n)), WEED,
                          0.5 * length * gsd_m)
    # at least 2 px: a 1-px blade drowns in the lens blur and the sensor noise, so its label would mark
    # pixels that no annotator (and no model) can see; such blades capped the default model's weed IoU at 0.15
    width = max(2, int(round(0.005 / gsd_m)))
    pts = np.round(np.stack([x0, y0, x1, y1, x2, y2], axis=1) * _ONE).astype(np.int32).reshape(n, 3, 2)
    canvas = p.canvas
    for blade, colour in zip(pts, colours, strict=True):
        cv2.polylines(canvas, [blade], False, colour, width, cv2.LINE_8, _SHIFT)


def _draw_broadleaf(p: _Painter, rng: np.random.Generator, cx, cy, size_px, hue, sat, val) -> None:
    """Broadleaf clumps: a few small round leaves crowded together (chickweed, fat hen seedlings)."""
    import cv2

    n_clumps = len(cx)
    if n_clumps == 0:
        return
    counts = rng.integers(3, 10, n_clumps)
    clump_of = np.repeat(np.arange(n_clumps), counts)
    n = clump_of.size
    r = size_px[clump_of] * rng.uniform(0.25, 0.5, n)
    dist = rng.uniform(0, 1.0, n) * size_px[clump_of] * 0.7
    ang = rng.uniform(0, 2 * np.pi, n)
    x = cx[clump_of] + np.cos(ang) * dist
    y = cy[clump_of] + np.sin(ang) * dist
    ratio = rng.uniform(0.6, 1.0, n)
    deg = rng.uniform(0, 180, n)
    lv = val[clump_of] * rng.uniform(0.85, 1.15, n)
    lh = hue[clump_of] + rng.normal(0, 3, n)
    low = rng.uniform(0.005, 0.03, n)
    fill = p.add_colours(_hsv_to_rgb(lh, sat[clump_of], lv), WEED, low)
    rim = p.add_colours(_hsv_to_rgb(lh, sat[clump_of], lv * 0.75), WEED, low)
    canvas = p.canvas
    for xi, yi, ri, qi, di, f, e in zip(x.tolist(), y.tolist(), r.tolist(), ratio.tolist(), deg.tolist(),
                                        fill, rim, strict=True):
        axes = (max(_fx(ri), 1), max(_fx(ri * qi), 1))
        cv2.ellipse(canvas, (_fx(xi), _fx(yi)), axes, di, 0, 360, f, -1, cv2.LINE_8, _SHIFT)
        if ri * qi >= 3.0:
            cv2.ellipse(canvas, (_fx(xi), _fx(yi)), axes, di, 0, 360, e, 1, cv2.LINE_8, _SHIFT)


def _draw_stones(p: _Painter, rng: np.random.Generator, n: int, height: int, width: int, gsd_m: float) -> None:
    import cv2

    if n == 0:
        return
    x = rng.uniform(0, width, n)
    y = rng.uniform(0, height, n)
    r = np.clip(rng.lognormal(np.log(0.012), 0.5, n), 0.004, 0.06) / gsd_m
    ratio = rng.uniform(0.5, 1.0, n)
    deg = rng.uniform(0, 180, n)
    rgb = _hsv_to_rgb(rng.uniform(15, 45, n), rng.uniform(0.08, 0.3, n), rng.uniform(0.4, 0.75, n))
    fill = p.add_colours(rgb, BACKGROUND, 0.5 * r * gsd_m)
    canvas = p.canvas
    for xi, yi, ri, qi, di, f in zip(x.tolist(), y.tolist(), r.tolist(), ratio.tolist(), deg.tolist(), fill,
                                     strict=True):
        cv2.ellipse(canvas, (_fx(xi), _fx(yi)), (max(_fx(ri), 1), max(_fx(ri * qi), 1)), di, 0, 360, f, -1,
                    cv2.LINE_8, _SHIFT)


def _draw_straw(p: _Painter, rng: np.random.Generator, n: int, height: int, width: int, gsd_m: float) -> None:
    """Last year's straw and stalks: thin straight pieces shaped like grass blades but beige or grey
    (background), so that 'thin and long' alone does not mean weed."""
    import cv2

    if n == 0:
        return
    x = rng.uniform(0, width, n)
    y = rng.uniform(0, height, n)
    length = rng.uniform(0.02, 0.10, n) / gsd_m
    ang = rng.uniform(0, 2 * np.pi, n)
    decayed = rng.random(n) < 0.4
    rgb = _hsv_to_rgb(rng.uniform(32, 50, n), np.where(decayed, rng.uniform(0.05, 0.2, n), rng.uniform(0.25, 0.5, n)),
                      np.where(decayed, rng.uniform(0.3, 0.45, n), rng.uniform(0.5, 0.8, n)))
    colours = p.add_colours(rgb, BACKGROUND, 0.003)
    thickness = max(1, int(round(0.003 / gsd_m)))
    x2 = x + np.cos(ang) * length
    y2 = y + np.sin(ang) * length
    canvas = p.canvas
    for a, b, c, d, colour in zip(x.tolist(), y.tolist(), x2.tolist(), y2.tolist(), colours, strict=True):
        cv2.line(canvas, (_fx(a), _fx(b)), (_fx(c), _fx(d)), colour, thickness, cv2.LINE_8, _SHIFT)


# ---------------------------------------------------------------------------------------------------- field



def _soil(rng: np.random.Generator, h: int, w: int, gsd_m: float, row_dir, row_normal, row_spacing_m: float,
          tram: Tramlines, shadow_dir: float):
    """Soil colour = soil_rgb * A + tint_rgb * B, per pixel: multi-scale shading, hoed ridges between the
    rows, compacted wheel tracks with tread marks, clods lit from one side, wet patches, and a green-ish
    algae tint where the noise says so."""
    import cv2

    m = 1.0 / gsd_m
    soil_rgb = _hsv_to_rgb(rng.uniform(22, 34), rng.uniform(0.32, 0.5), rng.uniform(0.38, 0.55))[0]
    shade = np.ones((h, w), np.float32)
    for scale_m, amp in ((3.0, 0.10), (0.6, 0.06), (0.12, 0.06), (0.03, 0.05), (0.006, 0.05)):
        shade += np.float32(amp) * _value_noise(rng, h, w, scale_m * m)
    xs = (np.arange(w, dtype=np.float32) - np.float32(w / 2)) * np.float32(gsd_m)
    ys = (np.arange(h, dtype=np.float32) - np.float32(h / 2)) * np.float32(gsd_m)
    across = xs[None, :] * np.float32(row_normal[0]) + ys[:, None] * np.float32(row_normal[1])
    ridges = np.cos(across * np.float32(2 * np.pi / row_spacing_m) + np.float32(rng.uniform(0, 2 * np.pi)))
    shade += np.float32(0.035) * ridges
    del ridges
    track = tram_weight(across, tram)
    del across
    along = xs[None, :] * np.float32(row_dir[0]) + ys[:, None] * np.float32(row_dir[1])
    compacted = np.float32(0.97) + np.float32(0.05) * np.cos(along * np.float32(2 * np.pi / 0.22))
    del along
    compacted -= shade
    compacted *= track
    shade += np.float32(0.6) * compacted  # smoother, slightly darker, with tyre-lug stripes
    del compacted, track
    n_clods = int(rng.poisson(rng.uniform(10, 35) * w * h * gsd_m**2))
    cx = rng.uniform(0, w, n_clods)
    cy = rng.uniform(0, h, n_clods)
    radius = np.clip(rng.lognormal(np.log(0.015), 0.45, n_clods), 0.005, 0.07) * m
    ratio = rng.uniform(0.5, 1.0, n_clods)
    angle = rng.uniform(0, 180, n_clods)
    dx, dy = math.cos(shadow_dir), math.sin(shadow_dir)
    clod = np.zeros((h, w), np.float32)
    for x, y, r, q, a in zip(cx.tolist(), cy.tolist(), radius.tolist(), ratio.tolist(), angle.tolist(),
                             strict=True):
        axes = (max(_fx(r), 1), max(_fx(r * q), 1))
        off = 0.35 * r
        cv2.ellipse(clod, (_fx(x + dx * off), _fx(y + dy * off)), axes, a, 0, 360, -0.22, -1, cv2.LINE_8,
                    _SHIFT)
        cv2.ellipse(clod, (_fx(x), _fx(y)), axes, a, 0, 360, 0.12, -1, cv2.LINE_8, _SHIFT)
    shade += cv2.GaussianBlur(clod, (0, 0), max(0.6, 0.004 * m))
    del clod
    wet = _value_noise(rng, h, w, 5.0 * m)
    wet += np.float32(0.5) * _value_noise(rng, h, w, 1.5 * m)
    wet = _smoothstep(wet, -0.3, 1.3)  # soft-edged damp patches
    shade -= np.float32(0.2) * wet
    del wet
    tint = _value_noise(rng, h, w, 1.2 * m)
    tint -= np.float32(rng.uniform(0.6, 1.2))
    tint *= np.float32(0.9) * (1.0 + 0.6 * _value_noise(rng, h, w, 0.05 * m))  # mottled, not flat
    np.clip(tint, 0, 0.55, out=tint)
    tint_rgb = _hsv_to_rgb(rng.uniform(70, 95), rng.uniform(0.3, 0.5), rng.uniform(0.3, 0.42))[0]
    soil_b = tint * (np.float32(0.8) + np.float32(0.4) * shade)
    shade *= 1 - tint
    return shade, soil_b, soil_rgb, tint_rgb


def _cast_shadow(rng: np.random.Generator, palette_height: np.ndarray, idx: np.ndarray, gsd_m: float,
                 shadow_dir: float) -> np.ndarray:
    """Light factor per pixel from a height field: a pixel is in shadow when something between it and the
    sun (a few samples along the sun's direction) stands above the sun's ray. Plants shade the soil, stones
    and the lower leaves of their neighbours."""
    import cv2

    h, w = idx.shape
    height_mm = np.rint(np.clip(palette_height, 0, 2.0) * 1000.0).astype(np.int16)[idx]
    tan_zenith = float(rng.uniform(0.5, 1.2))
    max_reach_px = float(height_mm.max()) / 1000.0 * tan_zenith / gsd_m
    dx, dy = math.cos(shadow_dir), math.sin(shadow_dir)
    shadow = np.zeros((h, w), bool)
    k = 1.0
    while k <= max_reach_px + 1:
        sx, sy = int(round(dx * k)), int(round(dy * k))
        rise_mm = int(round(k * gsd_m * 1000.0 / tan_zenith))  # how far the sun's ray rises over k px
        # the caster at p - (sx, sy) shades p when it is taller than p by more than the ray rises
        src = height_mm[max(-sy, 0):h - max(sy, 0), max(-sx, 0):w - max(sx, 0)]
        dst = height_mm[max(sy, 0):h - max(-sy, 0), max(sx, 0):w - max(-sx, 0)]
        view = shadow[max(sy, 0):h - max(-sy, 0), max(sx, 0):w - max(-sx, 0)]
        view |= src > dst + np.int16(rise_mm)
        k = k * 1.4 + 0.5
    del height_mm
    light = cv2.GaussianBlur(shadow.astype(np.float32), (0, 0), max(0.7, 0.005 / gsd_m))
    del shadow
    light *= np.float32(-float(rng.uniform(0.3, 0.45)))
    light += 1.0
    return light


def _compose(rng: np.random.Generator, idx, drawn, palette_rgb, soil_a, soil_b, soil_rgb, tint_rgb, light,
             gsd_m: float) -> np.ndarray:
    """Paint soil and palette colours, add leaf texture, light, lens blur and sensor noise; uint8 RGB.
    One channel at a time, to keep the working memory near six single-channel float maps."""
    import cv2

    h, w = idx.shape
    leaf_tex = _value_noise(rng, h, w, max(1.0, 0.006 / gsd_m))
    leaf_tex *= np.float32(0.10)
    leaf_tex += 1.0
    out = np.empty((h, w, 3), np.uint8)
    for c in range(3):
        channel = soil_a * np.float32(soil_rgb[c])
        channel += soil_b * np.float32(tint_rgb[c])
        plant = palette_rgb[:, c][idx]
        plant *= leaf_tex
        np.copyto(channel, plant, where=drawn)
        del plant
        channel *= light
        channel = cv2.GaussianBlur(channel, (0, 0), 0.6)
        channel += rng.standard_normal((h, w), dtype=np.float32) * np.float32(1.5)
        np.rint(channel, out=channel)
        np.clip(channel, 0, 255, out=channel)
        out[..., c] = channel
    return out


def _lookup(grid: np.ndarray, x_px: np.ndarray, y_px: np.ndarray, gsd_m: float, vertical: bool) -> np.ndarray:
    """Sample a density-cell grid (rows along the long axis) at pixel positions."""
    cells_per_px = gsd_m / _DENSITY_CELL_M
    along = y_px if vertical else x_px
    across = x_px if vertical else y_px
    i = np.clip((along * cells_per_px).astype(np.int64), 0, grid.shape[0] - 1)
    j = np.clip((across * cells_per_px).astype(np.int64), 0, grid.shape[1] - 1)
    return grid[i, j]


def _poisson_points(rng, rate_per_m2: float, width: int, height: int, gsd_m: float):
    area = width * height * gsd_m * gsd_m
    n = int(rng.poisson(max(rate_per_m2, 0.0) * area))
    return rng.uniform(0, width, n), rng.uniform(0, height, n)


def synthesize(seed: int, width_px: int, height_px: int, gsd_m: float
               ) -> tuple[np.ndarray, np.ndarray, FieldLayout]:
    """Generate a field in memory: (RGB H x W x 3 uint8, labels H x W uint8 0/1/2, layout).

    Row 0 is the north edge, column 0 the west edge. Deterministic per seed (byte-identical output)."""
    if width_px < 1 or height_px < 1:
        raise UserError(f"field raster must be at least 1 x 1 px, got {width_px} x {height_px}")
    if width_px * height_px > MAX_PIXELS:
        raise UserError(f"{width_px} x {height_px} px is too big to generate ({MAX_PIXELS / 1e6:.0f} Mpx at "
                        "most); use a coarser GSD or a smaller field")
    if not (math.isfinite(gsd_m) and gsd_m > 0):
        raise UserError(f"GSD must be a positive number of metres, got {gsd_m}")
    rng = np.random.default_rng(seed)
    h, w = int(height_px), int(width_px)
    m = 1.0 / gsd_m  # px per metre
    vertical = h >= w
    length_m = (h if vertical else w) * gsd_m
    breadth_m = (w if vertical else h) * gsd_m

    # --- layout: rows and zones
    row_spacing_m = float(rng.uniform(0.45, 0.50))
    row_angle = float(np.clip(rng.normal(0, 1.5), -4, 4))
    tram_spacing = float(rng.uniform(18.0, 24.0))
    tram = Tramlines(spacing_m=tram_spacing, offset_m=float(rng.uniform(-tram_spacing / 2, tram_spacing / 2)))
    zones = plan_zones(rng, length_m)
    along_cells = np.arange(int(math.ceil(length_m / _DENSITY_CELL_M))) * _DENSITY_CELL_M + _DENSITY_CELL_M / 2
    across_cells = np.arange(int(math.ceil(breadth_m / _DENSITY_CELL_M))) * _DENSITY_CELL_M + _DENSITY_CELL_M / 2
    dens = density_map(rng, zones, along_cells, across_cells)
    patch_noise = _value_noise(rng, along_cells.size, across_cells.size, 2.5 / _DENSITY_CELL_M)
    patch_cut = float(np.quantile(patch_noise, 1.0 - rng.uniform(0.08, 0.18))) if patch_noise.size else 0.0
    patches = np.clip((patch_noise - patch_cut) * 2.0, 0.0, 1.0)

    painter = _Painter(h, w)
    area_m2 = w * h * gsd_m**2
    _draw_stones(painter, rng, int(rng.poisson(rng.uniform(1.0, 5.0) * area_m2)), h, w, gsd_m)
    _draw_straw(painter, rng, int(rng.poisson(rng.uniform(1.0, 8.0) * area_m2)), h, w, gsd_m)

    # --- crop plant positions: along rows at ~19 cm, jittered, with misses and zone-dependent emergence
    alpha = math.radians(row_angle)
    if vertical:  # d points along the rows in image coordinates (x east, y south)
        d = np.array([-math.sin(alpha), math.cos(alpha)])
    else:
        d = np.array([math.cos(alpha), math.sin(alpha)])
    nrm = np.array([d[1], -d[0]])
    half_diag = 0.5 * math.hypot(w, h)
    spacing_px = row_spacing_m * m
    offsets = (np.arange(-half_diag, half_diag, spacing_px) + rng.uniform(0, spacing_px))
    plant_step_m = float(rng.uniform(0.17, 0.22))
    t = np.arange(-half_diag, half_diag, plant_step_m * m)
    oo, tt = np.meshgrid(offsets, t, indexing="ij")
    tt = tt + rng.uniform(-0.25, 0.25, tt.shape) * plant_step_m * m
    oo = oo + rng.normal(0, 0.012 * m, oo.shape)
    px = (w / 2 + nrm[0] * oo + d[0] * tt).ravel()
    py = (h / 2 + nrm[1] * oo + d[1] * tt).ravel()
    margin = 0.3 * m
    keep = (px > -margin) & (px < w + margin) & (py > -margin) & (py < h + margin)
    px, py, oo = px[keep], py[keep], oo.ravel()[keep]
    local = _lookup(dens, px, py, gsd_m, vertical)
    miss = float(rng.uniform(0.05, 0.15))
    present = rng.random(px.size) < (1.0 - miss) * (0.25 + 0.75 * local)
    present &= tram_weight(oo * gsd_m, tram) < 0.3  # tramlines are not sown
    px, py, local = px[present], py[present], local[present]
    radius_m = np.clip((0.025 + 0.26 * local) * rng.lognormal(0.0, 0.22, px.size), 0.015, 0.32)
    n_leaves = np.clip(np.round(4 + 10 * (radius_m - 0.02) / 0.22 + rng.normal(0, 1.5, px.size)), 2, 16)
    n_leaves = np.where(radius_m < 0.035, 2, n_leaves).astype(np.int64)
    crop_hue = rng.normal(100, 5, px.size)
    crop_sat = rng.uniform(0.45, 0.78, px.size)
    crop_val = rng.uniform(0.30, 0.62, px.size) * (0.9 + 0.15 * local)
    ratio = np.where(radius_m < 0.035, 0.35, rng.uniform(0.55, 0.8, px.size))

    # --- weeds: scattered everywhere (more where the crop grows well) and dense in patches
    scatter_rate = float(rng.uniform(4.0, 10.0))
    patch_rate = float(rng.uniform(40.0, 100.0))
    sx, sy = _poisson_points(rng, scatter_rate, w, h, gsd_m)
    keep = rng.random(sx.size) < 0.15 + 0.85 * _lookup(dens, sx, sy, gsd_m, vertical)
    sx, sy = sx[keep], sy[keep]
    qx, qy = _poisson_points(rng, patch_rate, w, h, gsd_m)
    keep = rng.random(qx.size) < _lookup(patches, qx, qy, gsd_m, vertical) * (
        0.25 + 0.75 * _lookup(dens, qx, qy, gsd_m, vertical))
    wx = np.concatenate([sx, qx[keep]])
    wy = np.concatenate([sy, qy[keep]])
    on_track = tram_weight(((wx - w / 2) * nrm[0] + (wy - h / 2) * nrm[1]) * gsd_m, tram)
    keep = rng.random(wx.size) >= 0.7 * on_track  # few weeds survive the wheels
    wx, wy = wx[keep], wy[keep]
    weed_local = _lookup(dens, wx, wy, gsd_m, vertical)
    mix = rng.dirichlet([2.0, 2.0, 1.5])
    kind = rng.choice(3, size=wx.size, p=mix)  # 0 grass, 1 broadleaf, 2 narrow rosette
    grow = 0.7 + 0.5 * weed_local

    def weeds(k):
        sel = kind == k
        return wx[sel], wy[sel], grow[sel]

    # broadleaf first (low, under the crop), then the crop, then the taller grass and narrow rosettes
    bx, by, bg = weeds(1)
    n_b = bx.size
    yellowish = rng.random(n_b) < 0.5
    b_hue = np.where(yellowish, rng.normal(80, 6, n_b), rng.normal(122, 7, n_b))
    b_sat = np.where(yellowish, rng.uniform(0.45, 0.8, n_b), rng.uniform(0.25, 0.6, n_b))
    clump_m = np.clip(rng.lognormal(np.log(0.035), 0.45, n_b), 0.015, 0.15) * bg  # now and then a big one
    _draw_broadleaf(painter, rng, bx, by, clump_m * m, b_hue, b_sat, rng.uniform(0.30, 0.66, n_b))

    _draw_rosettes(painter, rng, px, py, radius_m * m, crop_hue, crop_sat, crop_val, cls=CROP,
                   n_leaves=n_leaves, width_ratio=ratio, height_m=0.9 * radius_m, gsd_m=gsd_m, spiral=True)

    gx, gy, gg = weeds(0)
    n_g = gx.size
    _draw_grass(painter, rng, gx, gy, rng.uniform(0.05, 0.2, n_g) * gg * m, rng.normal(88, 9, n_g),
                rng.uniform(0.35, 0.75, n_g), rng.uniform(0.30, 0.66, n_g), gsd_m=gsd_m)

    nx, ny, ng = weeds(2)
    n_n = nx.size
    narrow_m = rng.uniform(0.03, 0.10, n_n) * ng
    _draw_rosettes(painter, rng, nx, ny, narrow_m * m, rng.normal(96, 10, n_n), rng.uniform(0.4, 0.75, n_n),
                   rng.uniform(0.30, 0.62, n_n), cls=WEED, n_leaves=rng.integers(5, 12, n_n),
                   width_ratio=rng.uniform(0.12, 0.28, n_n), height_m=0.4 * narrow_m, gsd_m=gsd_m, spiral=False,
                   min_half_width_px=1.0)  # leaves >= 2 px wide, visible like the grass blades

    idx = painter.canvas
    palette_rgb, palette_cls, palette_height = painter.palette()
    labels = palette_cls[idx]

    shadow_dir = rng.uniform(0, 2 * np.pi)  # where shadows fall, seen from above
    soil_a, soil_b, soil_rgb, tint_rgb = _soil(rng, h, w, gsd_m, d, nrm, row_spacing_m, tram, shadow_dir)
    drawn = idx > 0
    light = _cast_shadow(rng, palette_height, idx, gsd_m, shadow_dir)
    light *= 1.0 + 0.07 * _value_noise(rng, h, w, 10.0 * m)  # cloud shade
    out = _compose(rng, idx, drawn, palette_rgb, soil_a, soil_b, soil_rgb, tint_rgb, light, gsd_m)
    layout = FieldLayout(long_axis="north-south" if vertical else "east-west", row_spacing_m=row_spacing_m,
                         row_angle_deg=row_angle, row_bearing_deg=(row_angle + (0.0 if vertical else 90.0)) % 180.0,
                         tramlines=tram, zones=zones)
    return out, labels, layout


# ---------------------------------------------------------------------------------------------------- files


def _check_size(size_m) -> tuple[float, float]:
    try:
        width, height = (float(v) for v in size_m)
    except (TypeError, ValueError):
        raise UserError(f"field size must be two numbers (width, height) in metres, got {size_m!r}") from None
    if not (math.isfinite(width) and math.isfinite(height) and width > 0 and height > 0):
        raise UserError(f"field size must be positive metres, got {width} x {height}")
    return width, height


def _prepare_out_dir(out_dir: Path) -> Path:
    """Check that `out_dir` can receive a field; return the existing folder to create the temp folder in."""
    if out_dir.exists() and not out_dir.is_dir():
        raise UserError(f"{out_dir} exists and is not a folder")
    if out_dir.is_dir() and any(out_dir.iterdir()):
        raise UserError(f"{out_dir} is not empty; choose a new folder or empty it first")
    parent = out_dir.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        raise UserError(f"cannot write to {parent}: permission denied")
    return parent


def field_outline_geojson(corners_lonlat: list[tuple[float, float]], *, name: str, seed: int) -> dict:
    ring = [[lon, lat] for lon, lat in corners_lonlat] + [list(corners_lonlat[0])]
    return {
        "type": "FeatureCollection",
        "features": [{
            "type": "Feature",
            "properties": {"name": name, "seed": seed, "source": GENERATOR_VERSION},
            "geometry": {"type": "Polygon", "coordinates": [ring]},
        }],
    }


def write_synthetic_field(out_dir, *, seed: int, size_m=(40.0, 60.0), origin=(50.6146, 6.9898),
                          gsd_m: float = 0.01, progress: bool = False) -> Path:
    """Write a synthetic field folder (field.geojson, orthomosaic.tif, labels.tif, field.json) and return it.

    `size_m` = (width east-west, height north-south) in metres; `origin` = (lat, lon) of the field centre.
    The rasters are north-up in the origin's UTM zone; a failure leaves nothing behind."""
    import rasterio
    from affine import Affine
    from tqdm import tqdm

    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise UserError(f"seed must be a non-negative integer, got {seed!r}")
    width_m, height_m = _check_size(size_m)
    if not (isinstance(gsd_m, (int, float)) and math.isfinite(gsd_m) and 0.001 <= gsd_m <= 1.0):
        raise UserError(f"GSD must be between 0.001 and 1 m/px, got {gsd_m!r}")
    try:
        lat, lon = (float(v) for v in origin)
    except (TypeError, ValueError):
        raise UserError(f"origin must be (lat, lon) in degrees, got {origin!r}") from None
    check_lat_lon(lat, lon)
    width_px = int(round(width_m / gsd_m))
    height_px = int(round(height_m / gsd_m))
    if width_px < 8 or height_px < 8:
        raise UserError(f"a {width_m} x {height_m} m field at {gsd_m} m/px is under 8 px a side; "
                        "make it bigger or the GSD finer")
    if width_px * height_px > MAX_PIXELS:
        raise UserError(f"a {width_m} x {height_m} m field at {gsd_m} m/px is {width_px * height_px / 1e6:.0f} "
                        f"Mpx, over the {MAX_PIXELS / 1e6:.0f} Mpx limit; use a coarser GSD")
    out_dir = Path(out_dir)
    base = _prepare_out_dir(out_dir)

    crs = raster_crs_for(lat, lon)
    to_utm = transformer(WGS84, crs)
    to_wgs = transformer(crs, WGS84)
    east0, north0 = to_utm.transform(lon, lat)
    real_w, real_h = width_px * gsd_m, height_px * gsd_m
    west, north = east0 - real_w / 2, north0 + real_h / 2
    east, south = west + real_w, north - real_h
    corners = [to_wgs.transform(x, y) for x, y in ((west, south), (east, south), (east, north), (west, north))]

    name = f"synthetic-{seed}"
    try:  # fail before the work, not after it
        tmp = Path(tempfile.mkdtemp(prefix=f".{out_dir.name}.", suffix=".tmp", dir=base))
    except OSError as exc:
        raise UserError(f"cannot write to {base}: {exc.strerror}") from None
    tmp.chmod(0o755)  # mkdtemp makes it private; a field folder is for sharing
    created_parent = None
    steps = tqdm(total=3, desc=f"field seed {seed}", unit="step", disable=not progress)
    try:
        steps.set_postfix_str("generating")
        rgb, labels, layout = synthesize(int(seed), width_px, height_px, gsd_m)
        steps.update()
        profile = dict(driver="GTiff", width=width_px, height=height_px, crs=crs,
                       transform=Affine(gsd_m, 0.0, west, 0.0, -gsd_m, north), dtype="uint8", tiled=True,
                       blockxsize=512, blockysize=512, compress="deflate", predictor=2, zlevel=6)
        steps.set_postfix_str("writing rasters")
        with rasterio.open(tmp / "orthomosaic.tif", "w", count=3, photometric="RGB", **profile) as dst:
            dst.write(np.moveaxis(rgb, 2, 0))
        del rgb
        with rasterio.open(tmp / "labels.tif", "w", count=1, **profile) as dst:
            dst.write(labels[None])
            dst.update_tags(classes="0 background, 1 crop, 2 weed")
        steps.update()
        counts = np.bincount(labels.ravel(), minlength=3)[:3]
        fractions = {k: float(v) / labels.size for k, v in zip(("background", "crop", "weed"), counts,
                                                                 strict=True)}
        (tmp / "field.geojson").write_text(json.dumps(field_outline_geojson(corners, name=name, seed=int(seed)),
                                                      indent=1))
        meta = {
            "name": name,
            "generator": GENERATOR_VERSION,
            "seed": int(seed),
            "size_m": [real_w, real_h],
            "requested_size_m": [width_m, height_m],
            "gsd_m": gsd_m,
            "origin": {"lat": lat, "lon": lon},
            "raster_crs": crs.to_string(),
            "raster_bounds": [west, south, east, north],
            "raster_size_px": [width_px, height_px],
            "class_fractions": fractions,
            "zones_note": "zones run along the long axis, metres from the north (or west) edge",
            **layout.to_json(),
        }
        (tmp / "field.json").write_text(json.dumps(meta, indent=1))
        steps.set_postfix_str("finishing")
        if not out_dir.parent.exists():
            created_parent = base / out_dir.parent.relative_to(base).parts[0]
            out_dir.parent.mkdir(parents=True)
        if out_dir.is_dir():
            out_dir.rmdir()  # empty, checked above
        os.replace(tmp, out_dir)
        steps.update()
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if created_parent is not None:
            shutil.rmtree(created_parent, ignore_errors=True)
        raise
    finally:
        steps.close()
    log.debug("wrote %s: %.0f x %.0f m at %.3g m/px, crop %.1f %%, weed %.1f %%", out_dir, real_w, real_h, gsd_m,
             100 * fractions["crop"], 100 * fractions["weed"])
    return out_dir
