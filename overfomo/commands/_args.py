"""Option values the commands share (coordinates, sizes, positive numbers): parsed one way, with one wording
for their errors. Each raises a UserError naming the option, which the CLI prints as one line, exit 2."""

from __future__ import annotations

import math

from mission.errors import UserError

EXAMPLE_LAT_LON = "50.6146,6.9898"


def split_numbers(text: str, separator: str = ",") -> list[float] | None:
    """'1,2.5,-3' -> [1.0, 2.5, -3.0]; None unless every part is a finite number."""
    try:
        values = [float(part) for part in text.split(separator)]
    except ValueError:
        return None
    return values if all(math.isfinite(v) for v in values) else None


def parse_lat_lon(text: str, option: str) -> tuple[float, float]:
    """'LAT,LON' in WGS84 degrees."""
    from mission.geodesy import check_lat_lon

    values = split_numbers(text)
    if values is None or len(values) != 2:
        raise UserError(f"{option} must look like LAT,LON in degrees (e.g. {EXAMPLE_LAT_LON}), got {text!r}")
    check_lat_lon(values[0], values[1])
    return values[0], values[1]


def parse_size(
    text: str, option: str, *, unit: str, example: str, integer: bool = False
) -> tuple[float, float]:
    """'WxH' (an 'x' or '×' between two positive numbers; whole numbers if `integer`)."""
    values = split_numbers(text.lower().replace("×", "x"), "x")
    if values is None or len(values) != 2 or (integer and not all(v.is_integer() for v in values)):
        raise UserError(f"{option} must look like WIDTHxHEIGHT in {unit} (e.g. {example}), got {text!r}")
    if not (values[0] > 0 and values[1] > 0):
        raise UserError(f"{option} must be positive {unit}, got {text!r}")
    if integer:
        return int(values[0]), int(values[1])
    return values[0], values[1]


def positive_number(text: str, option: str) -> float:
    values = split_numbers(text)
    if values is None or len(values) != 1 or not values[0] > 0:
        raise UserError(f"{option} must be a positive number, got {text!r}")
    return values[0]


def non_negative_number(text: str, option: str) -> float:
    values = split_numbers(text)
    if values is None or len(values) != 1 or not values[0] >= 0:
        raise UserError(f"{option} must be a number of at least 0, got {text!r}")
    return values[0]
