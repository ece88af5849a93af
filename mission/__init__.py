"""Plan: what every other package shares (geodesy, camera model, fields) and the coverage planners."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
