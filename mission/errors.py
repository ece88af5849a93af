"""The two kinds of failure every command distinguishes.

`UserError` is bad input or an impossible request: the CLI prints its message as one line and exits 2.
Anything else is a bug: the CLI prints one line pointing at `--debug` and exits 1.
"""


class UserError(Exception):
    """A problem the user can fix; the message says what and, where possible, how."""


class FieldError(UserError):
    """A field outline, raster or label file that cannot be used."""


class MissionError(UserError):
    """A mission file or planning request that cannot be used."""
