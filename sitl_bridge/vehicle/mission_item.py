"""A stored mission item as the vehicle keeps and flies it (the MISSION_ITEM_INT encoding), and the rule for a
command or item parameter that must be an int. The mission protocol (sitl_bridge.protocol.mission) fills the
lists; the navigator, its modes, the feasibility check and the geofence read them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mission.items import wire_fields
from sitl_bridge.dialect import mavlink


@dataclass(frozen=True, kw_only=True)
class MissionItem:
    """A stored MISSION_ITEM_INT (x, y: degrees * 1e7 in global frames; z: metres)."""

    seq: int
    frame: int
    command: int
    current: int = 0
    autocontinue: int = 1
    param1: float = 0.0
    param2: float = 0.0
    param3: float = 0.0
    param4: float = 0.0
    x: int = 0
    y: int = 0
    z: float = 0.0
    mission_type: int = mavlink.MAV_MISSION_TYPE_MISSION

    @property
    def lat(self) -> float:
        return self.x / 1e7

    @property
    def lon(self) -> float:
        return self.y / 1e7

    def fields(self) -> dict:
        return dict(wire_fields(self), mission_type=self.mission_type)


def int_param(value: float, default: int) -> int:
    """A command or item parameter as an int (NaN, which MAVSDK sends for 'unused', gives the default)."""
    return int(value) if math.isfinite(value) else default
