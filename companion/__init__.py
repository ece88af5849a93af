"""Fly: the onboard app. Talks MAVLink through MAVSDK and never knows whether the vehicle is simulated."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
