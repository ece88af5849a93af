"""Labelled rasters for training: our field folders and WeedMap's layouts.

Accepted sources (each `--data` argument is one of these, or a folder whose sub-folders are):
- a field folder: `orthomosaic.tif` (RGB) + `labels.tif` (0 background, 1 crop, 2 weed) or a colour
  `labels.png` (black / green / red), as `mission.synth.write_synthetic_field` writes it;
- a WeedMap orthomosaic folder (`Orthomosaic/RedEdge/000`): `composite-png/RGB.png` + `groundtruth/*.png`
  (`*_GroundTruth_iMap.png` index map preferred, else `*_GroundTruth_color.png`);
- a WeedMap tile folder (`Tiles/RedEdge/000`): `tile/RGB/*.png` (or `tile/R`, `tile/G`, `tile/B` channels)
  + `groundtruth/<field>_<frame>_GroundTruth_{iMap,color}.png`.

The field's name is its folder's name: that is what `--exclude-field` matches.

Measure in the domain of use: a field folder finer than the camera's GSD (the 1 cm orthomosaics that
flights fly over) is reduced to the camera's GSD the way the camera emulator reduces it, and its labels
follow the camera's resolution rule (`mission.resample`), so the model learns and is scored on the pixels
the drone sees.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mission.camera import CameraModel
from mission.errors import UserError
from mission.resample import camera_view_with_fractions

logger = logging.getLogger(__name__)

WEEDMAP_RGB_CHANNELS = ("R", "G", "B")
CAMERA_GSD_M = CameraModel().gsd_m  # the survey camera's default GSD (1.39 cm at 10 m)
ORTHOMOSAIC_GSD_M = 0.01  # what `overfomo field synth` writes and flights fly over
SYNTHESIS_TIMEOUT_S = 120.0  # per field, when drawn in worker processes (about 5 s each)


@dataclass(frozen=True, kw_only=True)
class LabelledRaster:
    field: str  # the source field's name (its folder)
    name: str  # the raster's own name, e.g. the tile's frame
    image: np.ndarray  # H x W x 3 uint8 RGB
    labels: np.ndarray  # H x W uint8: 0 background, 1 crop, 2 weed
    # H x W x 3 uint8: each class's share of the pixel's footprint x 255, where the raster was reduced to the
    # camera's GSD (the labels are their largest); None where each pixel is wholly its label's class.
    fractions: np.ndarray | None = None


def colour_labels_to_classes(rgb: np.ndarray) -> np.ndarray:
    """WeedMap-style colour ground truth (black background, green crop, red weed) to class indices."""
    rgb = rgb.astype(np.int16)
    red, green = rgb[..., 0], rgb[..., 1]
    classes = np.zeros(rgb.shape[:2], dtype=np.uint8)
    classes[(green > 127) & (green > red)] = 1
    classes[(red > 127) & (red >= green)] = 2
    return classes


def _read_png_rgb(path: Path) -> np.ndarray:
    import cv2

    data = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if data is None:
        raise UserError(f"cannot read image {path}: not a readable PNG/TIFF file")
    if data.ndim == 2:
        return np.repeat(data[..., None], 3, axis=2)
    if data.dtype != np.uint8:
        data = (data.astype(np.float32) * 255.0 / max(1.0, float(data.max()))).astype(np.uint8)
    return cv2.cvtColor(data[..., :3], cv2.COLOR_BGR2RGB)


def _read_png_gray(path: Path) -> np.ndarray:
    import cv2

    data = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if data is None:
        raise UserError(f"cannot read image {path}: not a readable PNG file")
    if data.ndim == 3:
        data = data[..., 0]
    return data


def read_label_file(path: Path) -> np.ndarray:
    """Class indices from an index map (tif/png with values 0..2) or a colour label image."""
    if path.suffix.lower() in (".tif", ".tiff"):
        import rasterio

        try:
            with rasterio.open(path) as src:
                data = src.read()
        except rasterio.errors.RasterioIOError as exc:
            raise UserError(f"cannot read label raster {path}: {exc}") from None
        labels = data[0] if data.shape[0] == 1 else None
        if labels is None:
            return colour_labels_to_classes(np.moveaxis(data[:3], 0, -1))
    else:
        import cv2

        raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
        if raw is None:
            raise UserError(f"cannot read label image {path}: not a readable image file")
        if raw.ndim == 3:
            return colour_labels_to_classes(cv2.cvtColor(raw[..., :3], cv2.COLOR_BGR2RGB))
        labels = raw
    if labels.max(initial=0) > 2:
        raise UserError(f"label image {path} has class values up to {labels.max()}; expected 0, 1, 2")
    return labels.astype(np.uint8)


def read_rgb_raster(path: Path) -> np.ndarray:
    if path.suffix.lower() in (".tif", ".tiff"):
        import rasterio

        try:
            with rasterio.open(path) as src:
                if src.count < 3:
                    raise UserError(f"{path} has {src.count} band(s); an RGB orthomosaic needs 3")
                data = src.read([1, 2, 3])
        except rasterio.errors.RasterioIOError as exc:
            raise UserError(f"cannot read orthomosaic {path}: {exc}") from None
        return np.ascontiguousarray(np.moveaxis(data, 0, -1)).astype(np.uint8)
    return _read_png_rgb(path)


def _check_same_size(image: np.ndarray, labels: np.ndarray, image_path: Path, label_path: Path) -> None:
    if image.shape[:2] != labels.shape[:2]:
        raise UserError(
            f"label image {label_path} is {labels.shape[1]} x {labels.shape[0]} px but its image {image_path} "
            f"is {image.shape[1]} x {image.shape[0]} px; they must be the same grid"
        )


def _pick_groundtruth(folder: Path, stem: str | None = None) -> Path | None:
    """A WeedMap ground-truth file: the index map when present, else the colour one."""
    for suffix in ("_GroundTruth_iMap.png", "_GroundTruth_color.png"):
        pattern = f"*{stem}{suffix}" if stem else f"*{suffix}"
        matches = sorted(folder.glob(pattern))
        if matches:
            return matches[0]
    return None


def raster_gsd_m(path: Path) -> float | None:
    """The pixel size of a georeferenced raster in metres, None when it has no georeference."""
    import math

    import rasterio

    try:
        with rasterio.open(path) as src:
            if src.crs is None or not src.crs.is_projected:
                return None
            return float(math.hypot(src.transform.a, src.transform.d))
    except rasterio.errors.RasterioIOError as exc:
        raise UserError(f"cannot read orthomosaic {path}: {exc}") from None


def synthetic_camera_raster(
    seed: int,
    size_m: tuple[float, float],
    *,
    gsd_m: float = ORTHOMOSAIC_GSD_M,
    camera_gsd_m: float = CAMERA_GSD_M,
) -> LabelledRaster:
    """A synthetic field drawn at `gsd_m` (as flights fly it) and seen at the camera's GSD."""
    from mission.synth import synthesize

    image, labels, _ = synthesize(seed, round(size_m[0] / gsd_m), round(size_m[1] / gsd_m), gsd_m)
    image, labels, fractions = camera_view_with_fractions(
        image, labels, raster_gsd_m=gsd_m, camera_gsd_m=camera_gsd_m
    )
    return LabelledRaster(
        field=f"synthetic-{seed}", name="orthomosaic", image=image, labels=labels, fractions=fractions
    )


def synthetic_camera_rasters(
    seeds: Sequence[int],
    size_m: tuple[float, float],
    *,
    gsd_m: float = ORTHOMOSAIC_GSD_M,
    workers: int = 1,
) -> list[LabelledRaster]:
    """`synthetic_camera_raster` for each seed, in order; drawn in `workers` processes when more than one
    (a 20 x 30 m field takes about 5 s on one core)."""
    if workers <= 1 or len(seeds) <= 1:
        return [synthetic_camera_raster(seed, size_m, gsd_m=gsd_m) for seed in seeds]
    from concurrent.futures import ProcessPoolExecutor
    from functools import partial

    draw = partial(synthetic_camera_raster, size_m=size_m, gsd_m=gsd_m)
    with ProcessPoolExecutor(max_workers=min(workers, len(seeds))) as pool:
        # bounds a hung worker only: a field takes seconds
        return list(pool.map(draw, seeds, timeout=SYNTHESIS_TIMEOUT_S * len(seeds)))


def _load_field_folder(folder: Path, camera_gsd_m: float | None) -> list[LabelledRaster]:
    image_path = folder / "orthomosaic.tif"
    label_path = next((p for p in (folder / "labels.tif", folder / "labels.png") if p.exists()), None)
    if label_path is None:
        raise UserError(
            f"field folder {folder} has an orthomosaic but no labels.tif or labels.png; training needs the "
            "ground truth (0 background, 1 crop, 2 weed)"
        )
    image, labels = read_rgb_raster(image_path), read_label_file(label_path)
    _check_same_size(image, labels, image_path, label_path)
    gsd = raster_gsd_m(image_path) if camera_gsd_m is not None else None
    fractions = None
    if gsd is not None:
        image, labels, fractions = camera_view_with_fractions(
            image, labels, raster_gsd_m=gsd, camera_gsd_m=camera_gsd_m
        )
    return [
        LabelledRaster(field=folder.name, name="orthomosaic", image=image, labels=labels, fractions=fractions)
    ]


def _load_weedmap_orthomosaic(folder: Path, camera_gsd_m: float | None) -> list[LabelledRaster]:
    image_path = folder / "composite-png" / "RGB.png"
    label_path = _pick_groundtruth(folder / "groundtruth")
    if label_path is None:
        raise UserError(f"WeedMap folder {folder} has no groundtruth/*_GroundTruth_iMap.png or _color.png")
    image, labels = _read_png_rgb(image_path), read_label_file(label_path)
    _check_same_size(image, labels, image_path, label_path)
    return [LabelledRaster(field=folder.name, name="orthomosaic", image=image, labels=labels)]


def _load_weedmap_tiles(folder: Path, camera_gsd_m: float | None) -> list[LabelledRaster]:
    tile_dir, truth_dir = folder / "tile", folder / "groundtruth"
    rgb_dir = tile_dir / "RGB"
    frames = sorted(p.stem for p in (rgb_dir if rgb_dir.is_dir() else tile_dir / "R").glob("*.png"))
    rasters = []
    for frame in frames:
        label_path = _pick_groundtruth(truth_dir, f"_{frame}")
        if label_path is None:
            continue  # WeedMap leaves some tiles unannotated
        if rgb_dir.is_dir():
            image_path = rgb_dir / f"{frame}.png"
            image = _read_png_rgb(image_path)
        else:
            image_path = tile_dir / "R" / f"{frame}.png"
            image = np.stack(
                [_read_png_gray(tile_dir / ch / f"{frame}.png") for ch in WEEDMAP_RGB_CHANNELS], -1
            )
        labels = read_label_file(label_path)
        _check_same_size(image, labels, image_path, label_path)
        rasters.append(LabelledRaster(field=folder.name, name=frame, image=image, labels=labels))
    if not rasters:
        raise UserError(
            f"WeedMap tile folder {folder} has no tile with a matching groundtruth/*_{{frame}}_GroundTruth_*.png"
        )
    return rasters


def _layout_of(folder: Path) -> str | None:
    if (folder / "orthomosaic.tif").exists():
        return "field"
    if (folder / "composite-png" / "RGB.png").exists() and (folder / "groundtruth").is_dir():
        return "weedmap-orthomosaic"
    if (folder / "tile").is_dir() and (folder / "groundtruth").is_dir():
        return "weedmap-tiles"
    return None


_LOADERS = {
    "field": _load_field_folder,
    "weedmap-orthomosaic": _load_weedmap_orthomosaic,
    "weedmap-tiles": _load_weedmap_tiles,
}


def find_field_folders(source: Path) -> list[Path]:
    """The field folders a --data argument names: itself, or its immediate sub-folders."""
    source = Path(source)
    if not source.is_dir():
        raise UserError(f"training data folder {source} does not exist")
    if _layout_of(source):
        return [source]
    children = sorted(p for p in source.iterdir() if p.is_dir() and _layout_of(p))
    if not children:
        raise UserError(
            f"{source} holds no training field: expected orthomosaic.tif + labels.tif (a field folder), "
            "WeedMap composite-png/RGB.png + groundtruth/, or WeedMap tile/ + groundtruth/, in it or its sub-folders"
        )
    return children


def load_sources(
    sources: list[Path], *, exclude_fields: tuple[str, ...] = (), camera_gsd_m: float | None = CAMERA_GSD_M
) -> list[LabelledRaster]:
    """Every labelled raster under the sources, leaving out the fields named in exclude_fields. Georeferenced
    field folders finer than `camera_gsd_m` come as the camera sees them (None: as stored). WeedMap's PNGs
    carry no georeference and come as stored (RedEdge's own GSD is close to the camera's)."""
    rasters: list[LabelledRaster] = []
    seen: set[str] = set()
    folders = [folder for source in sources for folder in find_field_folders(Path(source))]
    unknown = set(exclude_fields) - {f.name for f in folders}
    if unknown:
        raise UserError(
            f"--exclude-field names no field in the data: {', '.join(sorted(unknown))}; "
            f"fields found: {', '.join(sorted(f.name for f in folders))}"
        )
    for folder in folders:
        if folder.name in exclude_fields:
            logger.info("leaving out field %s", folder.name)
            continue
        if folder.name in seen:
            raise UserError(f"two training fields share the name {folder.name!r}; field names must be unique")
        seen.add(folder.name)
        loaded = _LOADERS[_layout_of(folder)](folder, camera_gsd_m)
        logger.info("loaded field %s: %d raster(s)", folder.name, len(loaded))
        rasters.extend(loaded)
    if not rasters:
        raise UserError("no training data left after --exclude-field")
    return rasters
