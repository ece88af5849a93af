"""Simulate: a pure-Python MAVLink multicopter over UDP with a camera emulated from an orthomosaic."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
