"""The `overfomo` command: one entry point, one module per subcommand under `overfomo/commands/`.

Each command module defines `register(subparsers)`, which adds its parser and sets `handler` to a function
`handler(args) -> int`. Command modules import their heavy dependencies inside the handler so that
`overfomo --help` and light commands start fast.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import logging
import sys

from mission.errors import UnreachableError, UserError
from overfomo import __version__

# The order the data flows in: plan -> fly (bridge <-> companion) -> stitch -> score.
COMMAND_MODULES = (
    "overfomo.commands.field",
    "overfomo.commands.plan",
    "overfomo.commands.sitl",
    "overfomo.commands.fly",
    "overfomo.commands.stitch",
    "overfomo.commands.gcp",
    "overfomo.commands.score",
    "overfomo.commands.frame_iou",
    "overfomo.commands.watch",
    "overfomo.commands.evaluate",
    "overfomo.commands.train",
    "overfomo.commands.calibrate_law",
    "overfomo.commands.demo",
)

EXIT_USER_ERROR = 2
EXIT_UNREACHABLE = 4  # an autopilot or camera that does not answer
EXIT_INTERNAL_ERROR = 1
EXIT_INTERRUPTED = 130

# The extras (pyproject.toml's [project.optional-dependencies]) for what the base install, the onboard one,
# leaves out. A command that belongs to an extra checks its modules before it starts work; a module missing
# later (train's torch, an openvino backend) is named by the extra that brings it.
EXTRA_MODULES = {"sim": ("rasterio",), "ground": ("rasterio", "skimage", "scipy", "matplotlib")}
COMMAND_EXTRAS = {
    "field": "sim",
    "sitl": "sim",
    "stitch": "ground",
    "score": "ground",
    "frame-iou": "ground",
    "calibrate-law": "ground",
    "evaluate": "sim,ground",
    "demo": "sim,ground",
}
OPTIONAL_MODULES = {
    "rasterio": "ground",
    "skimage": "ground",
    "scipy": "ground",
    "matplotlib": "ground",
    "torch": "train",
    "torchvision": "train",
    "segmentation_models_pytorch": "train",
    "onnx": "train",
    "openvino": "openvino",
    "nncf": "openvino",
}


def unmet_extras(command: str) -> str | None:
    """The command's extras that are not installed, comma-separated, or None."""
    unmet = [
        extra
        for extra in COMMAND_EXTRAS.get(command, "").split(",")
        if extra and any(importlib.util.find_spec(module) is None for module in EXTRA_MODULES[extra])
    ]
    return ",".join(unmet) or None


def missing_extra(command: str, module: str | None) -> str | None:
    """The extra to install for a missing module, or None where no extra brings it (a broken install)."""
    extra = OPTIONAL_MODULES.get((module or "").split(".")[0])
    if extra == "ground" and command in COMMAND_EXTRAS:
        return COMMAND_EXTRAS[command]
    return extra


def needs_extra(prog: str, extra: str) -> int:
    noun = "extras" if "," in extra else "extra"
    print(f"{prog}: error: needs the {extra} {noun}: pip install 'overfomo[{extra}]'", file=sys.stderr)
    return EXIT_USER_ERROR


class _Parser(argparse.ArgumentParser):
    """argparse that reports errors as one line and exit 2, like every other user error."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USER_ERROR, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="overfomo",
        description=(
            "Adaptive-speed drone surveys for precision agriculture. Plan a Spanning-Tree-Coverage survey, "
            "fly it (a real autopilot or the built-in SITL bridge) while an onboard segmentation model "
            "adapts the speed once a second, then stitch, segment and score the images."
        ),
        epilog="Run `overfomo COMMAND --help` for each command. Start with `overfomo demo`.",
    )
    parser.add_argument("--version", action="version", version=f"overfomo {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    parser.add_argument("--debug", action="store_true", help="show the traceback of an internal error")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module_name in COMMAND_MODULES:
        importlib.import_module(module_name).register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="%(levelname)s %(name)s: %(message)s" if args.verbose else "%(message)s",
    )
    if not getattr(args, "handler", None):
        parser.print_help(sys.stderr)
        return EXIT_USER_ERROR
    prog = f"overfomo {args.command}"
    unmet = unmet_extras(args.command)
    if unmet:
        return needs_extra(prog, unmet)
    try:
        return int(args.handler(args) or 0)
    except UserError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except UnreachableError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_UNREACHABLE
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except MemoryError:
        print(f"{prog}: error: out of memory; try a smaller field or tile size", file=sys.stderr)
        return EXIT_INTERNAL_ERROR
    except Exception as exc:  # the one place that turns bugs into a line, not a traceback
        extra = missing_extra(args.command, exc.name) if isinstance(exc, ModuleNotFoundError) else None
        if extra:
            return needs_extra(prog, extra)
        if args.debug:
            raise
        print(
            f"{prog}: internal error: {type(exc).__name__}: {exc} (rerun with --debug for the traceback)",
            file=sys.stderr,
        )
        return EXIT_INTERNAL_ERROR


if __name__ == "__main__":
    raise SystemExit(main())
