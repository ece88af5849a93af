"""Stitch a flight log's frames into a georeferenced orthomosaic.

Each frame is placed from its geotag (nadir camera; ground_tools/frames.py): its centre at the geotag,
rotated by the heading, scaled by the altitude; by default the geotags are first corrected by registering the
frames to each other (ground_tools/register/registration.py: features, matches between overlapping frames, one
least-squares solve with the geotags as priors), because a GNSS position without RTK is off by 1 to 3 m. The
frames are then composited onto one canvas (ground_tools/stitching/mosaic.py), frame by frame, so memory is bounded
by the canvas (registration keeps only each frame's features); ground_tools/stitching/geotiff.py writes and reads the
result.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ground_tools.frames import FramePose, camera_of_log, has_geotag, mission_frames, pose_of
from ground_tools.stitching.mosaic import MosaicCanvas, MosaicGrid, plan_grid
from mission.camera import CameraModel
from mission.errors import UserError
from mission.geodesy import WGS84, raster_crs_for, transformer
from mission.progress import ProgressCallback, no_progress

if TYPE_CHECKING:
    from ground_tools.register.registration import GroundAnchor, Registration
    from ground_tools.stitching.gcp import GcpList

log = logging.getLogger(__name__)

ALTITUDE_TOLERANCE = (
    0.2  # frames more than 20 % off the survey altitude (take-off, landing, RTL) are left out
)


@dataclass(kw_only=True)
class StitchResult:
    canvas: MosaicCanvas
    frames_used: int
    frames_total: int
    problems: list[str] = field(default_factory=list)
    registration: Registration | None = None  # None with register=False
    placements: list[tuple[dict, FramePose]] = field(default_factory=list)  # each frame record, where it went

    @property
    def grid(self) -> MosaicGrid:
        return self.canvas.grid


def stitch_log(
    folder: str | Path,
    *,
    grid: MosaicGrid | None = None,
    camera: CameraModel | None = None,
    altitude_tolerance: float = ALTITUDE_TOLERANCE,
    survey_only: bool = True,
    register: bool = True,
    gnss_sigma_m: float | None = None,
    gcps: GcpList | None = None,
    true_poses: bool = False,
    progress: ProgressCallback = no_progress,
) -> StitchResult:
    """Stitch a flight log folder. Frames with a missing image or geotag, or taken more than
    `altitude_tolerance` (a fraction) above or below the survey altitude, are left out and listed in
    `problems`. With `survey_only`, only the frames between the companion's mission_start and
    mission_finished events are used (not the transit home at cruise speed). The grid is trimmed to the
    pixels the frames covered. With `register`, the geotags are corrected first (ground_tools.register), taking
    them as good to `gnss_sigma_m` (default: the log's metadata `gnss.sigma_m`, else 2 m), and tied to the
    ground by the ground control points `gcps` where given (ground_tools/stitching/gcp.py). With
    `true_poses`, a simulated flight's frames are placed at the true poses the simulator's camera header
    gave them (`true_lat`, ...; the exact geotags of the paper's AirSim), unregistered: what the flight
    itself gave the map, without the vehicle's estimate between (PX4's EKF is decimetres and degrees off,
    and a 2 px placement error alone costs a quarter of the IoU crop)."""
    from companion.log.flight_log import read_flight_log

    flight = read_flight_log(folder)
    problems = list(flight.problems)
    camera = camera or camera_of_log(flight.metadata)
    frames = mission_frames(flight) if survey_only else list(flight.frames)
    if len(frames) < len(flight.frames):
        problems.append(
            f"{len(flight.frames) - len(frames)} frame(s) before the survey started or after it "
            f"finished (take-off, return); left them out"
        )
    records = [r for r in frames if r.get("image")]
    if not records:
        raise UserError(f"{folder} holds no frames with images; was the camera stream connected?")
    first = next((r for r in records if has_geotag(r)), None)
    if first is None:
        raise UserError(f"no frame in {folder} has a geotag (lat, lon); nothing to stitch")
    crs = grid.crs if grid is not None else raster_crs_for(float(first["lat"]), float(first["lon"]))
    to_crs = transformer(WGS84, crs)
    usable: list[tuple[dict, FramePose]] = []
    no_geotag = low = 0
    place = _true_pose_of if true_poses else pose_of
    for record in records:
        pose = place(record, camera, to_crs)
        if pose is None:
            no_geotag += 1
        elif abs(pose.gsd_m / camera.gsd_m - 1.0) > altitude_tolerance:
            low += 1
        else:
            usable.append((record, pose))
    if no_geotag:
        problems.append(f"{no_geotag} frame(s) without a geotag; left them out")
    if low:
        problems.append(
            f"{low} frame(s) more than {altitude_tolerance:.0%} off the survey altitude of "
            f"{camera.altitude_m:g} m (take-off, landing, return); left them out"
        )
    if not usable:
        raise UserError(f"no frame in {folder} was taken at survey altitude; nothing to stitch")
    if not any(flight.image_path(record).is_file() for record, _ in usable):
        raise UserError(
            f"none of the {len(usable)} frame images of {folder} is on disk (was {folder}/frames "
            f"moved or deleted?)"
        )
    if gcps is not None and not register:
        raise UserError("ground control points are used by registration: drop --no-register to use them")
    if true_poses and gcps is not None:
        raise UserError("ground control points correct the geotags; the true poses need no correction")
    registration = None
    register = register and not true_poses
    anchors = _anchors(gcps, usable, crs, camera, problems) if gcps is not None else []
    if (
        register
        and gnss_sigma_m is None
        and not anchors
        and geotags_exact_in_log(flight.metadata, camera.gsd_m)
    ):
        # Exact geotags (a simulator without GNSS noise) need no correction, and registering them only adds
        # the matches' own error.
        log.info(
            "%s: the log states the geotags exact (gnss.sigma_m %s m); not registering",
            folder,
            flight.metadata["gnss"]["sigma_m"],
        )
        register = False
    if register:
        registration = _register(
            flight, usable, camera, gnss_sigma_m or gnss_sigma_of_log(flight.metadata), anchors, progress
        )
        usable = [(record, pose) for (record, _), pose in zip(usable, registration.poses, strict=True)]
        if registration.skipped:
            problems.append(registration.summary())
        elif registration.fallback:
            problems.append(
                f"{len(registration.fallback)} frame(s) with too few matches to the others (bare "
                f"soil, blur?); placed them at their geotags"
            )
    if grid is None:
        grid = plan_grid(
            ((p, camera.width_px, camera.height_px) for _, p in usable), gsd_m=camera.gsd_m, crs=crs
        )
    canvas = MosaicCanvas(grid)
    used = unreadable = 0
    progress("compositing", 0, len(usable))
    for done, (record, pose) in enumerate(usable, start=1):
        image = flight.load_image(record)
        progress("compositing", done, len(usable))
        if image is None:
            path = flight.image_path(record)
            unreadable += bool(path is not None and path.is_file())  # missing files: read_flight_log said so
            continue
        canvas.add(image, pose)
        used += 1
    if unreadable:
        problems.append(f"{unreadable} frame image(s) unreadable (damaged files?); left them out")
    if used == 0:
        raise UserError(f"none of the {len(records)} frame images in {folder} could be read")
    for problem in problems:
        expected = "survey altitude" in problem or "survey started" in problem  # every flight has a climb
        log.log(logging.DEBUG if expected else logging.WARNING, "%s: %s", folder, problem)
    canvas = canvas.trimmed()
    return StitchResult(
        canvas=canvas,
        frames_used=used,
        frames_total=len(flight.frames),
        problems=problems,
        registration=registration,
        placements=usable,
    )


def _true_pose_of(record: dict, camera: CameraModel, to_crs) -> FramePose | None:
    from ground_tools.register.registration import true_pose

    if record.get("true_lat") is None:
        raise UserError(
            "a frame has no true pose (true_lat, ...): only a simulated flight's log has them; "
            "stitch a real flight from its geotags"
        )
    return true_pose(record, camera, to_crs)


def geotags_exact_in_log(metadata: dict, gsd_m: float) -> bool:
    """True when the log's metadata states the geotags good to under half a ground pixel (`gnss.sigma_m`; 0
    or the simulator's 1 mm without GNSS noise): registration could not improve on them."""
    gnss = metadata.get("gnss")
    sigma = gnss.get("sigma_m") if isinstance(gnss, dict) else None
    return (
        isinstance(sigma, int | float)
        and not isinstance(sigma, bool)
        and math.isfinite(sigma)
        and 0 <= sigma < gsd_m / 2
    )


def gnss_sigma_of_log(metadata: dict) -> float:
    """The geotags' stated accuracy: the log's `gnss.sigma_m` when it has a positive one, else 2 m."""
    from ground_tools.register.registration import DEFAULT_GNSS_SIGMA_M

    gnss = metadata.get("gnss")
    sigma = gnss.get("sigma_m") if isinstance(gnss, dict) else None
    if isinstance(sigma, int | float) and math.isfinite(sigma) and sigma > 0:
        return float(sigma)
    return DEFAULT_GNSS_SIGMA_M


def _register(
    flight,
    usable: list[tuple[dict, FramePose]],
    camera: CameraModel,
    gnss_sigma_m: float,
    anchors: list[GroundAnchor],
    progress: ProgressCallback,
) -> Registration:
    from ground_tools.register.registration import RegistrationConfig, read_grey, register_frames

    registration = register_frames(
        [pose for _, pose in usable],
        lambda k: read_grey(flight.image_path(usable[k][0])),  # features need grey only
        camera.width_px,
        camera.height_px,
        RegistrationConfig(gnss_sigma_m=gnss_sigma_m),
        anchors=anchors,
        progress=progress,
    )
    log.debug("%s: %s", flight.folder, registration.summary())
    return registration


def _anchors(
    gcps: GcpList, usable: list[tuple[dict, FramePose]], crs, camera: CameraModel, problems: list[str]
) -> list[GroundAnchor]:
    """The ground control points' observations in the frames being stitched, as registration's anchors;
    those in no such frame (or off its image) go to `problems`, and none at all is a UserError."""
    from ground_tools.register.registration import GroundAnchor

    frame_of = {Path(record["image"]).name: k for k, (record, _) in enumerate(usable)}
    anchors, elsewhere, off_image = [], [], 0
    for observation, east, north in gcps.in_crs(crs):
        k = frame_of.get(observation.image)
        if k is None:
            elsewhere.append(observation.image)
        elif not (
            -0.5 <= observation.x_px <= camera.width_px - 0.5
            and -0.5 <= observation.y_px <= camera.height_px - 0.5
        ):
            off_image += 1
        else:
            anchors.append(GroundAnchor(k, observation.x_px, observation.y_px, east, north))
    if not anchors:
        first = f" (first: {elsewhere[0]})" if elsewhere else ""
        raise UserError(
            f"none of the {len(gcps.observations)} ground control point observations is in a frame of this "
            f"survey{first}: image_name must be a frame's file name in the log's frames/ folder"
        )
    if elsewhere:
        problems.append(
            f"{len(elsewhere)} ground control point observation(s) name frames this survey does not use "
            f"(first: {elsewhere[0]}); left them out"
        )
    if off_image:
        problems.append(f"{off_image} ground control point observation(s) lie off their image; left them out")
    return anchors
