"""OverFOMO: adaptive-speed drone surveys. The `overfomo` command lives in :mod:`overfomo.cli`."""

__version__ = "0.1.0"
