"""Ground control points: surveyed markers seen in the frames, which tie the registered mosaic to the ground.

Registration makes the frames agree with each other, but without RTK the whole block still sits off by the
flight's mean GNSS error (docs/ground_tools.md). A crew that needs the map in place lays a few markers,
surveys them (RTK, a few cm) and marks where each shows in a few frames. The file is OpenDroneMap's
`gcp_list.txt`, so one file serves ODM / WebODM and this tool:

    EPSG:32632                                  the coordinates' CRS: EPSG:N, a PROJ string, or WGS84 UTM 32N
    geo_x geo_y geo_z im_x im_y image_name [gcp_name]
    524571.20 5606934.77 0.0 312.4 188.0 000123.png gcp1

im_x / im_y are the marker's pixel in the image (column, row; the top-left pixel's centre is 0, 0, as
OpenSfM and OpenCV count); image_name is the frame's file name in the log's frames/ folder. Each observation
becomes one more residual in registration's least-squares solve, weighted by the markers' accuracy.

`observations_from_truth` makes such a file for a simulated flight, from the true poses the bridge's camera
header gives every frame: where a marker at a known ground point shows in each frame that sees it, plus the
error of a person clicking it. That is the simulator's stand-in for a survey; a real flight's file comes
from its crew.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ground_tools.frames import FramePose, frame_to_ground
from mission.errors import UserError

GCP_SIGMA_M = 0.03  # a marker surveyed by RTK, and where it is in the image: a few cm
_UTM = re.compile(r"^WGS84 UTM (\d{1,2})([NS])$", re.IGNORECASE)


@dataclass(frozen=True, kw_only=True)
class GcpObservation:
    """One marker seen in one frame."""

    name: str
    image: str  # the frame's image file name (no folder)
    x_px: float  # column of the marker's centre
    y_px: float  # row
    geo_x: float  # the marker's surveyed position, in the file's CRS
    geo_y: float
    geo_z: float = 0.0


@dataclass(frozen=True, kw_only=True)
class GcpList:
    crs: str  # as the file's header names it
    observations: tuple[GcpObservation, ...]

    def in_crs(self, crs) -> list[tuple[GcpObservation, float, float]]:
        """Each observation with its marker's (east, north) in `crs` (a pyproj CRS)."""
        from pyproj import CRS

        from mission.geodesy import transformer

        transform = transformer(file_crs(self.crs), CRS.from_user_input(crs))
        return [(o, *transform.transform(o.geo_x, o.geo_y)) for o in self.observations]


def file_crs(header: str):
    """The pyproj CRS of a gcp_list.txt header line; UserError when it names none."""
    from pyproj import CRS
    from pyproj.exceptions import CRSError

    text = header.strip()
    utm = _UTM.match(text)
    if utm:
        zone, hemisphere = int(utm.group(1)), utm.group(2).upper()
        if not 1 <= zone <= 60:
            raise UserError(f"GCP file: UTM zone {zone} is not 1 to 60")
        return CRS.from_epsg((32600 if hemisphere == "N" else 32700) + zone)
    try:
        return CRS.from_user_input(text)
    except CRSError:
        raise UserError(
            f"GCP file: its first line {text[:60]!r} names no coordinate system "
            "(EPSG:32632, a PROJ string, or WGS84 UTM 32N)"
        ) from None


def parse_gcp_list(text: str, *, source: str = "GCP file") -> GcpList:
    """A gcp_list.txt's content; UserError naming the first bad line."""
    lines = [(number, line.strip()) for number, line in enumerate(text.splitlines(), start=1)]
    lines = [(number, line) for number, line in lines if line and not line.startswith("#")]
    if not lines:
        raise UserError(f"{source} is empty: it needs a coordinate system line and one line per observation")
    header = lines[0][1]
    file_crs(header)  # checked now, used when the observations are placed
    observations = []
    for number, line in lines[1:]:
        words = line.split()
        if len(words) < 6:
            raise UserError(
                f"{source} line {number}: expected geo_x geo_y geo_z im_x im_y image_name [gcp_name], "
                f"got {len(words)} field(s)"
            )
        try:
            geo_x, geo_y, geo_z, x_px, y_px = (float(w) for w in words[:5])
        except ValueError:
            raise UserError(f"{source} line {number}: the first five fields must be numbers") from None
        if not all(math.isfinite(v) for v in (geo_x, geo_y, geo_z, x_px, y_px)):
            raise UserError(f"{source} line {number}: coordinates must be finite numbers")
        name = words[6] if len(words) > 6 else f"{geo_x:.3f},{geo_y:.3f}"
        observations.append(
            GcpObservation(
                name=name,
                image=Path(words[5]).name,
                x_px=x_px,
                y_px=y_px,
                geo_x=geo_x,
                geo_y=geo_y,
                geo_z=geo_z,
            )
        )
    if not observations:
        raise UserError(
            f"{source} holds no observations: one line per marker seen in a frame, after the first"
        )
    return GcpList(crs=header, observations=tuple(observations))


def read_gcp_list(path: str | Path) -> GcpList:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise UserError(f"GCP file {path} does not exist") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"GCP file {path} cannot be read: {exc}") from None
    return parse_gcp_list(text, source=f"GCP file {path}")


def format_gcp_list(gcps: GcpList) -> str:
    lines = [gcps.crs]
    for o in gcps.observations:
        lines.append(
            f"{o.geo_x:.3f} {o.geo_y:.3f} {o.geo_z:.3f} {o.x_px:.2f} {o.y_px:.2f} {o.image} {o.name}"
        )
    return "\n".join(lines) + "\n"


# -- the simulator's stand-in for a survey ---------------------------------------------------------------


def marker_points(centres: np.ndarray, count: int) -> np.ndarray:
    """Where to lay `count` markers over a survey whose frame centres are `centres` (n x 2): the corners of
    the centres' bounding box pulled a fifth of the way in, then its centre, then the edges' middles, as
    crews spread them (corners first, one in the middle)."""
    low, high = centres.min(axis=0), centres.max(axis=0)
    inset = (high - low) * 0.2
    a, b = low + inset, high - inset
    mid = (a + b) / 2
    candidates = [
        (a[0], a[1]),
        (b[0], b[1]),
        (a[0], b[1]),
        (b[0], a[1]),
        (mid[0], mid[1]),
        (mid[0], a[1]),
        (mid[0], b[1]),
        (a[0], mid[1]),
        (b[0], mid[1]),
    ]
    return np.array(candidates[: max(1, min(count, len(candidates)))], dtype=float)


def observations_from_truth(
    truths: Sequence[tuple[str, FramePose]],
    markers: np.ndarray,
    width: int,
    height: int,
    *,
    frames_per_marker: int = 6,
    border_px: float = 20.0,
    click_sigma_px: float = 0.5,
    seed: int = 0,
) -> list[tuple[int, str, float, float]]:
    """For each marker (east, north in the poses' CRS), the frames (image name, true pose) that see it most
    centrally, at most `frames_per_marker`, and its pixel there plus a click's error: (marker index, image,
    x, y)."""
    rng = np.random.default_rng(seed)
    to_pixel = [(image, np.linalg.inv(frame_to_ground(pose, width, height))) for image, pose in truths]
    out = []
    for index, (east, north) in enumerate(markers):
        seen = []
        for image, ground_to_pixel in to_pixel:
            x, y, _ = ground_to_pixel @ np.array([east, north, 1.0])
            if border_px <= x <= width - 1 - border_px and border_px <= y <= height - 1 - border_px:
                seen.append((math.hypot(x - (width - 1) / 2, y - (height - 1) / 2), image, x, y))
        for _, image, x, y in sorted(seen)[:frames_per_marker]:
            dx, dy = rng.normal(0.0, click_sigma_px, 2)
            out.append((index, image, float(x + dx), float(y + dy)))
    return out


def gcps_from_truth(
    folder: str | Path,
    *,
    markers: int = 5,
    frames_per_marker: int = 6,
    click_sigma_px: float = 0.5,
    seed: int = 0,
) -> GcpList:
    """A simulated flight's gcp_list: `markers` markers spread over its survey, each seen in the frames
    that show it most centrally, from the true poses the companion logged (`true_lat` ...); UserError for
    a log without them (a real flight's markers come from its crew's survey)."""
    from companion.log.flight_log import read_flight_log
    from ground_tools.frames import camera_of_log, mission_frames
    from ground_tools.register.registration import true_pose
    from mission.geodesy import WGS84, raster_crs_for, transformer

    flight = read_flight_log(folder)
    camera = camera_of_log(flight.metadata)
    records = [r for r in mission_frames(flight) if r.get("image") and r.get("true_lat") is not None]
    if not records:
        raise UserError(
            f"{folder} has no survey frames with true poses (true_lat, true_lon): ground control points can "
            "be made only from a simulated flight's truth; a real flight's come from its crew's survey"
        )
    crs = raster_crs_for(float(records[0]["true_lat"]), float(records[0]["true_lon"]))
    to_crs = transformer(WGS84, crs)
    truths = [(Path(r["image"]).name, true_pose(r, camera, to_crs)) for r in records]
    truths = [(image, pose) for image, pose in truths if pose is not None]
    points = marker_points(np.array([(p.east, p.north) for _, p in truths]), markers)
    seen = observations_from_truth(
        truths,
        points,
        camera.width_px,
        camera.height_px,
        frames_per_marker=frames_per_marker,
        click_sigma_px=click_sigma_px,
        seed=seed,
    )
    if not seen:
        raise UserError(f"no frame of {folder} sees any of the {len(points)} markers")
    observations = tuple(
        GcpObservation(
            name=f"gcp{index + 1}",
            image=image,
            x_px=x,
            y_px=y,
            geo_x=float(points[index][0]),
            geo_y=float(points[index][1]),
        )
        for index, image, x, y in seen
    )
    return GcpList(crs=crs.to_string(), observations=observations)
