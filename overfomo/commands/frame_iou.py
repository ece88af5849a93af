"""`overfomo frame-iou`: score simulated flights frame by frame against the truth under each frame, and bin
the scores by motion-blur length (ground_tools.scoring.frame_scores)."""

from __future__ import annotations

import argparse
import contextlib
import io
import logging
import math
from dataclasses import dataclass
from pathlib import Path

from mission.errors import UserError

logger = logging.getLogger(__name__)

SITL_LOG = "sitl.log"  # beside an evaluation flight's log: the bridge's command line, then its output


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "frame-iou",
        help="per-frame IoU of simulated flights against the truth under each frame, binned by motion blur",
        description=(
            "Segment each survey frame of simulated flights with the scoring model and score it against the "
            "field's labels rendered at the frame's true pose, as the camera emulator saw the ground. Given "
            "an `overfomo evaluate` output folder, scores every flight under OUT/flights against its field "
            "in OUT/fields; given flight log folders, needs --field. Each frame's blur length is the "
            "bridge's (0 for a flight flown with --no-blur, read from sitl.log beside the log). Writes "
            "OUT/frame_iou.csv (one row per frame), frame_iou.md (vegetated frames binned by blur: mean and "
            "pooled IoU per class) and frame_iou.png."
        ),
    )
    parser.add_argument(
        "sources",
        type=Path,
        nargs="+",
        metavar="OUT_OR_LOG",
        help="evaluation output folder(s) or flight logs",
    )
    parser.add_argument("--field", type=Path, metavar="DIR", help="the field folder the flight logs flew")
    parser.add_argument(
        "--every", type=int, default=1, metavar="N", help="score every Nth survey frame (default 1: all)"
    )
    parser.add_argument(
        "--min-cr",
        type=float,
        default=None,
        metavar="CR",
        help="a frame counts as vegetated from this true crop + weed share on (default 0.1)",
    )
    parser.add_argument(
        "--model", type=Path, default=None, help="segmentation model (default: the shipped one)"
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="DIR",
        help="results folder (default: the evaluation folder, or LOG/frame_iou for one log)",
    )
    parser.set_defaults(handler=run)


@dataclass(frozen=True, kw_only=True)
class FlightSource:
    log: Path
    field_dir: Path
    name: str


def flights_of(source: Path, field: Path | None) -> list[FlightSource]:
    """The flight logs a source names: every OUT/flights/FIELD/FLIGHT/log of an evaluation folder, or the
    log folder itself."""
    if not source.is_dir():
        raise UserError(f"{source} does not exist" if not source.exists() else f"{source} is not a folder")
    if (source / "flights").is_dir():
        if field is not None:
            raise UserError(f"--field is for flight logs; {source}'s fields are in {source / 'fields'}")
        logs = sorted(p for p in (source / "flights").glob("*/*/log") if (p / "frames.jsonl").is_file())
        if not logs:
            raise UserError(f"{source / 'flights'} holds no finished flight logs (FIELD/FLIGHT/log)")
        found = []
        for log in logs:
            field_dir = source / "fields" / log.parent.parent.name
            if not field_dir.is_dir():
                raise UserError(f"{log}: its field folder {field_dir} does not exist")
            found.append(FlightSource(log=log, field_dir=field_dir, name=log.parent.name))
        return found
    if not (source / "frames.jsonl").is_file():
        raise UserError(
            f"{source} is neither an evaluation folder (OUT/flights) nor a flight log (frames.jsonl)"
        )
    if field is None:
        raise UserError(f"{source} is a flight log: give the field folder it flew with --field")
    return [
        FlightSource(
            log=source, field_dir=field, name=source.parent.name if source.name == "log" else source.name
        )
    ]


def bridge_blur(log: Path):
    """How the bridge blurred a log's frames, from the `overfomo sitl` command line that starts sitl.log
    beside the log (an evaluation flight); the bridge's default (blurred, the paper's law) without one."""
    from ground_tools.scoring.frame_scores import BlurSetting
    from overfomo.cli import build_parser

    path = log.parent / SITL_LOG
    if not path.is_file():
        logger.warning("%s: no %s beside it; taking the bridge's default blur", log, SITL_LOG)
        return BlurSetting(source=f"no {SITL_LOG}: the bridge's default")
    with open(path, encoding="utf-8", errors="replace") as fh:
        tokens = fh.readline().split()
    start = next(
        (i for i in range(1, len(tokens)) if tokens[i] == "sitl" and tokens[i - 1].endswith("overfomo")), None
    )
    if start is None:
        logger.warning(
            "%s does not start with an `overfomo sitl` command line; taking the default blur", path
        )
        return BlurSetting(source=f"{path}: no command line, the bridge's default")
    try:
        with contextlib.redirect_stderr(io.StringIO()):  # the parser's own message would be a second line
            options, _ = build_parser().parse_known_args(tokens[start:])
    except SystemExit:
        raise UserError(f"{path}: cannot read the bridge's command line on its first line") from None
    exposure = None
    if options.exposure:
        from overfomo.commands._args import positive_number

        exposure = positive_number(options.exposure, f"{path}: --exposure")
    return BlurSetting(blur=not options.no_blur, exposure_s=exposure, source=str(path))


def blur_note(name: str, setting) -> str:
    if not setting.blur:
        how = "rendered without blur (0 px)"
    elif setting.exposure_s is not None:
        how = f"blur v t_exp / GSD with t_exp {setting.exposure_s:g} s"
    else:
        how = "blur max(1, 2 v - 3) px (the paper's law)"
    return f"{name}: {how}, from {setting.source}"


def run(args: argparse.Namespace) -> int:
    from companion.log.flight_log import read_flight_log
    from companion.perception.segmenter import load_segmenter
    from ground_tools.frames import camera_of_log
    from ground_tools.report.document import fmt
    from ground_tools.scoring.frame_scores import FieldTruth, score_flight, survey_frames
    from ground_tools.scoring.frame_summary import DEFAULT_MIN_CR, bin_by_blur, write_outputs
    from ground_tools.scoring.score import check_model_exists, scoring_backend
    from overfomo.progress import TqdmProgress

    if args.every < 1:
        raise UserError(f"--every must be a whole number of at least 1, got {args.every}")
    min_cr = DEFAULT_MIN_CR if args.min_cr is None else args.min_cr
    if not (math.isfinite(min_cr) and 0.0 <= min_cr <= 1.0):
        raise UserError(f"--min-cr must be a share between 0 and 1, got {args.min_cr}")
    if args.field is not None and not args.field.is_dir():
        raise UserError(f"--field {args.field} is not a folder")
    sources = [flight for source in args.sources for flight in flights_of(source, args.field)]
    out = args.out
    if out is None:
        if len(args.sources) > 1:
            raise UserError("several sources: say where the results go with --out DIR")
        only = args.sources[0]
        out = only if (only / "flights").is_dir() else only / "frame_iou"
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {out} exists and is not a folder")
    check_model_exists(args.model)

    # Everything is read and checked before the first frame is segmented: a bad input writes nothing.
    truths: dict[tuple[Path, object], FieldTruth] = {}
    jobs = []
    for source in sources:
        flight = read_flight_log(source.log)
        camera = camera_of_log(flight.metadata)
        frames = survey_frames(flight, camera, every=args.every)
        if not frames:
            raise UserError(
                f"{source.log} has no survey frames with an image and a true pose (true_lat, true_lon, "
                "true_alt, true_yaw: only simulated flights have them)"
            )
        key = (source.field_dir.resolve(), camera)
        if key not in truths:
            truths[key] = FieldTruth.from_field_dir(source.field_dir, camera)
        jobs.append((source, flight, frames, truths[key], bridge_blur(source.log)))

    segmenter = load_segmenter(args.model, scoring_backend())
    scores = []
    with TqdmProgress(unit="frame") as progress:
        for source, flight, frames, truth, blur in jobs:
            scores += score_flight(
                flight, frames, truth, segmenter, flight_name=source.name, blur=blur, progress=progress
            )
    if not scores:
        raise UserError("none of the frames' images could be read; nothing to score")
    notes = [blur_note(f"{truth.name} {source.name}", blur) for source, _, _, truth, blur in jobs]
    paths = write_outputs(
        out,
        scores,
        min_cr=min_cr,
        every=args.every,
        sources=[str(s) for s in args.sources],
        blur_notes=notes,
    )
    print(f"{len(scores)} frames scored; vegetated ones (true cr >= {min_cr:g}) by blur length:")
    print("blur px   frames  mean crop  mean weed  pooled crop  pooled weed")
    for row in bin_by_blur(scores, min_cr=min_cr):
        print(
            f"{row.label:>8}  {row.frames:6d}  {fmt(row.mean_iou_crop):>9}  {fmt(row.mean_iou_weed):>9}  "
            f"{fmt(row.pooled_iou_crop):>11}  {fmt(row.pooled_iou_weed):>11}"
        )
    for path in paths:
        print(f"wrote {path}")
    return 0
