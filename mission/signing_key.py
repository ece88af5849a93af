"""The MAVLink 2 signing key file, one format for the vehicle side (`overfomo sitl --signing-key`) and the
companion (`overfomo fly --signing-key`): 64 hex digits (spaces, colons and a leading 0x allowed between
or before them), or a passphrase whose SHA-256 is the key, as MAVProxy's `signing setup` derives it.

A text that looks like a hex key but is not one (63 digits, one letter past f) is refused rather than
taken for a passphrase: both ends would then hold different keys, and the link would fail in silence.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from mission.errors import UserError

KEY_HEX_DIGITS = 64
_SEPARATORS = re.compile(r"[\s:]+")
# A passphrase this long and this hexadecimal is a mistyped key (a passphrase of words is not: "correct
# horse battery staple" is 39 % hex digits).
_KEY_LIKE_MIN_CHARS = 32
_KEY_LIKE_HEX_SHARE = 0.9


class SigningKeyError(UserError):
    """A signing-key file that cannot be read or holds no usable key."""


def parse_signing_key(data: bytes, source: str) -> bytes:
    """The 32-byte key in a key file's bytes (`source` names the file in messages)."""
    text = data.strip()
    if not text:
        raise SigningKeyError(
            f"{source}: the signing key file is empty (expected 64 hex digits or a passphrase)"
        )
    try:
        decoded = text.decode("utf-8")
    except UnicodeDecodeError:
        raise SigningKeyError(
            f"{source}: the signing key file is not text (expected 64 hex digits or a passphrase)"
        ) from None
    if "\n" in decoded:
        raise SigningKeyError(f"{source}: the signing key file holds more than one line (expected one key)")
    digits = _SEPARATORS.sub("", decoded)
    if digits[:2].lower() == "0x":
        digits = digits[2:]
    if re.fullmatch(r"[0-9a-fA-F]+", digits):
        if len(digits) != KEY_HEX_DIGITS:
            raise SigningKeyError(f"{source}: the signing key has {len(digits)} hex digits, expected 64")
        return bytes.fromhex(digits)
    hex_share = sum(c in "0123456789abcdefABCDEF" for c in digits) / len(digits)
    if len(digits) >= _KEY_LIKE_MIN_CHARS and hex_share >= _KEY_LIKE_HEX_SHARE:
        bad = next(c for c in digits if c not in "0123456789abcdefABCDEF")
        raise SigningKeyError(
            f"{source}: the signing key looks like hex digits but holds {bad!r} (expected 64 hex digits, "
            "or a passphrase of words)"
        )
    return hashlib.sha256(text).digest()


def load_signing_key(path: Path | str) -> bytes:
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise SigningKeyError(f"{path}: cannot read the signing key: {exc.strerror}") from None
    return parse_signing_key(data, str(path))


SIGNING_EPOCH = 1420070400  # 2015-01-01 00:00 UTC, the MAVLink signing timestamp origin


def signing_timestamp(now_s: float) -> int:
    """MAVLink signing time: 10 us units since 2015-01-01."""
    return int((now_s - SIGNING_EPOCH) * 100_000)
