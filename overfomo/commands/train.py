"""`overfomo train`: train the crop/weed segmentation model and export it for onboard inference."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from ground_tools.training.data import CAMERA_GSD_M, ORTHOMOSAIC_GSD_M
from mission.errors import UserError


def parse_seeds(text: str) -> list[int]:
    """'1000-1003,1010' -> [1000, 1001, 1002, 1003, 1010]."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            part = part.strip()
            if "-" in part:
                lo, hi = (int(v) for v in part.split("-", 1))
                if hi < lo:
                    raise ValueError
                seeds.extend(range(lo, hi + 1))
            elif part:
                seeds.append(int(part))
    except ValueError:
        raise UserError(f"--synthetic must list seeds like 1000-1011 or 1000,1005; got {text!r}") from None
    if not seeds:
        raise UserError("--synthetic names no seed")
    if any(seed < 1000 for seed in seeds):
        raise UserError("training seeds must be >= 1000: seeds 1-99 are the demo's and the evaluation's")
    return seeds


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _class_weights(text: str) -> tuple[float, float, float]:
    try:
        weights = tuple(float(part) for part in text.split(","))
    except ValueError:
        weights = ()
    if len(weights) != 3 or not all(0 < w < float("inf") for w in weights):
        raise argparse.ArgumentTypeError(f"expected three positive numbers like 1,1,3.5, got {text!r}")
    return weights


def register(subparsers) -> None:
    from ground_tools.training.config import DEVICES
    from ground_tools.training.model import DEFAULT_ARCHITECTURE, architecture_names

    parser = subparsers.add_parser(
        "train",
        help="train the segmentation model and export it (ONNX)",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description=(
            "Train the onboard crop/weed segmentation model (UNet-EfficientNet-B1, 3 classes) with the paper's\n"
            "recipe: random 256 x 256 crops, rotation, resize, flips, brightness; Adam, lr 1e-3, batch 16; plus\n"
            "vertical motion blur on half the crops (what onboard frames look like at speed). Each epoch prints\n"
            "the validation IoU per class and writes OUT/last.pt (resume with --resume) and OUT/best.pt; at the\n"
            "end OUT/model.onnx + model.json + model.pt are exported from the best epoch.\n\n"
            "Data (--data, repeatable): field folders (orthomosaic.tif + labels.tif or labels.png), WeedMap\n"
            "orthomosaic folders (composite-png/RGB.png + groundtruth/), WeedMap tile folders (tile/RGB or\n"
            "tile/R,G,B + groundtruth/), or folders of those; --synthetic SEEDS draws synthetic fields in memory\n"
            "(about 5 s each). Validation: --val-data / --val-synthetic fields, else the last --val-fraction of\n"
            "each field's rows.\n\n"
            "On a CUDA GPU (--device auto takes one where torch sees it), bf16, with --workers processes cutting\n"
            "the crops: scripts/train_on_gpu.sh is the recipe.\n\n"
            "Export only: overfomo train --export OUT/best.pt --out model.onnx\n"
            "Temperature scaling of an exported model on held-out fields (frames blurred by 1-11 px), written\n"
            "into its NAME.json: overfomo train --fit-temperature model.onnx --synthetic 1900-1901\n"
            "Int8 model for the fast onboard route (OpenVINO), calibrated on held-out frames blurred by 1-7 px,\n"
            "written as NAME.int8.xml/.bin: overfomo train --quantize model.onnx --synthetic 1950-1951"
        ),
    )
    parser.add_argument(
        "--data",
        type=Path,
        action="append",
        default=[],
        metavar="DIR",
        help="training data folder (repeatable)",
    )
    parser.add_argument(
        "--synthetic",
        metavar="SEEDS",
        help="also train on synthetic fields with these seeds (>= 1000), e.g. 1000-1011, drawn in memory",
    )
    parser.add_argument(
        "--synthetic-size",
        default="30x40",
        metavar="WxH",
        help="synthetic field size in metres (default 30x40)",
    )
    parser.add_argument(
        "--synthetic-gsd",
        type=float,
        default=ORTHOMOSAIC_GSD_M,
        metavar="M",
        help=f"synthetic field GSD, m/px (default {ORTHOMOSAIC_GSD_M}: the orthomosaics flights "
        f"fly over); every field is seen at the camera's GSD ({CAMERA_GSD_M} m/px), as the "
        "camera emulator renders it",
    )
    parser.add_argument(
        "--out",
        type=Path,
        metavar="DIR",
        help="run folder (checkpoints, history, exported model); with --export: the .onnx file",
    )
    parser.add_argument(
        "--export",
        type=Path,
        metavar="CKPT",
        help="only export this checkpoint to --out (NAME.onnx + NAME.json + NAME.pt)",
    )
    parser.add_argument(
        "--fit-temperature",
        type=Path,
        metavar="MODEL",
        help="only fit MODEL.onnx's temperature on --data / --synthetic fields (not trained on)",
    )
    parser.add_argument(
        "--quantize",
        type=Path,
        metavar="MODEL",
        help="write an int8 OpenVINO version of this .onnx model, calibrated on held-out --data/"
        "--synthetic fields (needs the openvino extra)",
    )
    parser.add_argument("--architecture", default=DEFAULT_ARCHITECTURE, choices=architecture_names())
    parser.add_argument("--epochs", type=_positive_int, default=20)
    parser.add_argument("--steps-per-epoch", type=_positive_int, default=100)
    parser.add_argument("--batch-size", type=_positive_int, default=16)
    parser.add_argument("--crop", type=_positive_int, default=256, help="crop size in px (divisible by 32)")
    parser.add_argument("--lr", type=float, default=1e-3, help="Adam learning rate (default 1e-3)")
    parser.add_argument("--lr-schedule", choices=("constant", "cosine"), default="constant")
    parser.add_argument(
        "--loss",
        choices=("ce", "ce+dice"),
        default="ce",
        help="cross-entropy (default) or cross-entropy + Dice",
    )
    parser.add_argument(
        "--class-weights",
        type=_class_weights,
        metavar="BG,CROP,WEED",
        help="cross-entropy weight per class, e.g. 1,1,3.5 (default: unweighted)",
    )
    parser.add_argument(
        "--ema",
        type=float,
        metavar="DECAY",
        help="keep an exponential moving average of the weights (decay per step, e.g. 0.995): validated "
        "beside the raw weights, and what best.pt and the export hold (default: off)",
    )
    parser.add_argument(
        "--soft-labels",
        action="store_true",
        help="train on each camera pixel's class area fractions (a pixel 40 %% weed, 60 %% soil) rather than "
        "its majority class; validation stays on the majority labels",
    )
    parser.add_argument(
        "--teacher",
        type=Path,
        metavar="MODEL",
        help="distil from this shipped model (NAME.pt + NAME.json, e.g. companion/models/default.pt): the "
        "student learns its tempered probabilities on the same crops beside the true labels",
    )
    parser.add_argument(
        "--distill-temperature",
        type=float,
        default=2.0,
        metavar="T",
        help="with --teacher: the softmax temperature of both models' targets (default 2)",
    )
    parser.add_argument(
        "--distill-weight",
        type=float,
        default=0.7,
        metavar="W",
        help="with --teacher: the weight of the teacher's targets, 1 - W on the true labels (default 0.7)",
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--exclude-field",
        action="append",
        default=[],
        metavar="NAME",
        help="leave out the field with this folder name (repeatable)",
    )
    parser.add_argument(
        "--val-data",
        type=Path,
        action="append",
        default=[],
        metavar="DIR",
        help="validation fields (default: a held-out strip of each training field)",
    )
    parser.add_argument(
        "--val-synthetic",
        metavar="SEEDS",
        help="validate on synthetic fields with these seeds (>= 1000, not trained on), e.g. 1900-1901",
    )
    parser.add_argument("--val-fraction", type=float, default=0.15)
    parser.add_argument(
        "--blur-probability",
        type=float,
        default=0.8,
        help="share of crops blurred vertically by 1-11 px, the blur of 2-7 m/s (default 0.8)",
    )
    parser.add_argument(
        "--weed-focus", type=float, default=0.1, help="share of crops centred on a weed pixel (default 0.1)"
    )
    parser.add_argument(
        "--stop-after",
        type=_positive_int,
        metavar="EPOCH",
        help="stop after this epoch (the schedule still spans --epochs); continue with --resume",
    )
    parser.add_argument(
        "--precision",
        choices=("bf16", "fp32"),
        default="bf16",
        help="bf16 autocast (default; ~3x faster on CPUs with AMX) or fp32",
    )
    parser.add_argument("--threads", type=_positive_int, default=2, help="torch CPU threads (default 2)")
    parser.add_argument(
        "--device",
        choices=DEVICES,
        default="auto",
        help="where to train: auto (a CUDA GPU where torch sees one, else the CPU; default), cpu or cuda",
    )
    parser.add_argument(
        "--workers",
        type=int,
        default=0,
        help="processes that cut the crops ahead of the training and draw the synthetic fields (default 0: "
        "this process, enough on a CPU; a GPU needs several)",
    )
    parser.add_argument(
        "--max-minutes",
        type=float,
        metavar="MIN",
        help="stop after the last epoch that ends within MIN minutes (the schedule still spans --epochs); "
        "continue with --resume",
    )
    parser.add_argument("--resume", action="store_true", help="continue the run in --out from its last.pt")
    parser.add_argument(
        "--init-from",
        type=Path,
        metavar="WEIGHTS",
        help="start a new run from these weights (e.g. companion/models/default.pt) to fine-tune",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar (logs one line an epoch)")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ground_tools.training.augment import AugmentConfig
    from ground_tools.training.checkpoints import export_checkpoint
    from ground_tools.training.config import TrainConfig
    from ground_tools.training.train import train

    command = "overfomo " + shlex.join(sys.argv[1:]) if sys.argv and "overfomo" in sys.argv[0] else ""
    if args.fit_temperature:
        return _fit_temperature(args, command)
    if args.quantize:
        return _quantize(args, command)
    if args.out is None:
        raise UserError("--out is required: the run folder (or, with --export, the .onnx file to write)")
    if args.export:
        if args.out.suffix != ".onnx":
            raise UserError(f"with --export, --out is the model file and must end in .onnx, got {args.out}")
        result = export_checkpoint(args.export, args.out, command=command)
        for path in result["paths"].values():
            print(path)
        return 0
    from overfomo.commands.field import parse_size

    if not 0 <= args.weed_focus <= 1:
        raise UserError(f"--weed-focus must be in [0, 1], got {args.weed_focus}")
    if not 0 <= args.blur_probability <= 1:
        raise UserError(f"--blur-probability must be in [0, 1], got {args.blur_probability}")
    config = TrainConfig(
        data=tuple(args.data),
        synthetic=tuple(parse_seeds(args.synthetic)) if args.synthetic else (),
        val_synthetic=tuple(parse_seeds(args.val_synthetic)) if args.val_synthetic else (),
        synthetic_size_m=parse_size(args.synthetic_size),
        synthetic_gsd_m=args.synthetic_gsd,
        out=args.out,
        architecture=args.architecture,
        epochs=args.epochs,
        steps_per_epoch=args.steps_per_epoch,
        batch_size=args.batch_size,
        learning_rate=args.lr,
        lr_schedule=args.lr_schedule,
        loss=args.loss,
        class_weights=args.class_weights,
        ema_decay=args.ema,
        soft_labels=args.soft_labels,
        teacher=args.teacher,
        distill_temperature=args.distill_temperature,
        distill_weight=args.distill_weight,
        seed=args.seed,
        exclude_fields=tuple(args.exclude_field),
        val_data=tuple(args.val_data),
        val_fraction=args.val_fraction,
        augment=AugmentConfig(
            crop_px=args.crop, blur_probability=args.blur_probability, weed_focus_probability=args.weed_focus
        ),
        stop_after_epoch=args.stop_after,
        precision=args.precision,
        threads=args.threads,
        device=args.device,
        workers=args.workers,
        max_minutes=args.max_minutes,
        resume=args.resume,
        init_from=args.init_from,
        command=command,
    )
    from mission.progress import no_progress
    from overfomo.progress import TqdmProgress

    with TqdmProgress(unit="step", leave=False) as bars:
        result = train(config, progress=no_progress if args.no_progress else bars)
    for path in result["paths"].values():
        print(path)
    return 0


def _held_out_rasters(args, option: str) -> list:
    from ground_tools.training.data import load_sources, synthetic_camera_rasters
    from overfomo.commands.field import parse_size

    rasters = load_sources(list(args.data)) if args.data else []
    if args.synthetic:
        rasters += synthetic_camera_rasters(
            parse_seeds(args.synthetic),
            parse_size(args.synthetic_size),
            gsd_m=args.synthetic_gsd,
            workers=max(1, args.workers),
        )
    if not rasters:
        raise UserError(f"{option} needs held-out fields: --data DIR and/or --synthetic SEEDS")
    return rasters


def _quantize(args, command: str) -> int:
    from companion.perception.segmenter import Segmenter
    from ground_tools.training.quantize import quantize_model
    from ground_tools.training.temperature import cut_frames

    segmenter = Segmenter.load(args.quantize, "onnxruntime")  # checks NAME.onnx before any long work
    frames = [image for image, _ in cut_frames(_held_out_rasters(args, "--quantize"), max_frames=16)]
    result = quantize_model(segmenter, frames, source=command)
    kept = f"{' and '.join(result.fp32_scope)} kept in fp32" if result.fp32_scope else "whole network int8"
    print(
        f"wrote {result.path} (+ .bin), calibrated on {result.frames} frames x {len(result.blur_px)} blur lengths; "
        f"{kept}, labels agree with fp32 on {100 * result.label_agreement:.2f} % of the calibration pixels"
    )
    return 0


def _fit_temperature(args, command: str) -> int:
    from companion.perception.segmenter import Segmenter
    from ground_tools.training.temperature import cut_frames, fit_model_temperature, store_temperature

    # the temperature is fitted on the fp32 reference logits, whichever backend flies
    segmenter = Segmenter.load(args.fit_temperature, "onnxruntime")  # checks the model before any long work
    fit = fit_model_temperature(
        segmenter, cut_frames(_held_out_rasters(args, "--fit-temperature")), seed=args.seed
    )
    store_temperature(args.fit_temperature, fit, source=command or "fit_model_temperature")
    print(
        f"temperature {fit.temperature:.4f}: ECE {fit.ece_before:.4f} -> {fit.ece_after:.4f} "
        f"on {fit.frames} frames x {len(fit.blur_px)} blur lengths ({fit.pixels} pixels)"
    )
    return 0
