"""After the flight: stitch, segment, score, evaluate; and training and export of the model."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
