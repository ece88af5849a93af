"""The stored geofence (the MISSION_TYPE_FENCE list) as shapes in the vehicle's local frame, as PX4's
navigator reads it (src/modules/navigator/geofence.cpp): polygons and circles, each inclusion or exclusion.
A point is inside the fence when it is inside every inclusion and outside every exclusion. Pure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from mission.geodesy import LocalFrame
from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.mission_item import MissionItem, int_param

POLYGON_INCLUSION = mavlink.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION
POLYGON_EXCLUSION = mavlink.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_EXCLUSION
CIRCLE_INCLUSION = mavlink.MAV_CMD_NAV_FENCE_CIRCLE_INCLUSION
CIRCLE_EXCLUSION = mavlink.MAV_CMD_NAV_FENCE_CIRCLE_EXCLUSION


def _in_polygon(north: float, east: float, ring: list[tuple[float, float]]) -> bool:
    """Even-odd rule on (north, east) vertices."""
    inside = False
    for (n1, e1), (n2, e2) in zip(ring, ring[1:] + ring[:1], strict=True):
        if (e1 > east) != (e2 > east):
            crossing = n1 + (east - e1) * (n2 - n1) / (e2 - e1)
            if north < crossing:
                inside = not inside
    return inside


@dataclass
class Geofence:
    inclusion_polygons: list[list[tuple[float, float]]] = field(default_factory=list)
    exclusion_polygons: list[list[tuple[float, float]]] = field(default_factory=list)
    inclusion_circles: list[tuple[float, float, float]] = field(default_factory=list)  # north, east, radius
    exclusion_circles: list[tuple[float, float, float]] = field(default_factory=list)

    @classmethod
    def from_items(cls, items: list[MissionItem], frame: LocalFrame) -> Geofence | None:
        """The fence an uploaded fence list describes (None: no fence). Polygon vertices come in runs of
        param1 items; a short run is dropped."""
        fence = cls()
        index = 0
        while index < len(items):
            item = items[index]
            north, east = (float(v) for v in frame.wgs84_to_ned(item.lat, item.lon))
            if item.command in (CIRCLE_INCLUSION, CIRCLE_EXCLUSION) and math.isfinite(item.param1):
                target = (
                    fence.inclusion_circles if item.command == CIRCLE_INCLUSION else fence.exclusion_circles
                )
                target.append((north, east, abs(item.param1)))
                index += 1
            elif item.command in (POLYGON_INCLUSION, POLYGON_EXCLUSION):
                count = max(1, int_param(item.param1, 0))
                run = [i for i in items[index : index + count] if i.command == item.command]
                if len(run) >= 3:
                    ring = [tuple(float(v) for v in frame.wgs84_to_ned(i.lat, i.lon)) for i in run]
                    target = (
                        fence.inclusion_polygons
                        if item.command == POLYGON_INCLUSION
                        else fence.exclusion_polygons
                    )
                    target.append(ring)
                index += max(1, len(run))
            else:
                index += 1  # a return point: not used here
        empty = not (
            fence.inclusion_polygons
            or fence.exclusion_polygons
            or fence.inclusion_circles
            or fence.exclusion_circles
        )
        return None if empty else fence

    def contains(self, north: float, east: float) -> bool:
        if any(not _in_polygon(north, east, ring) for ring in self.inclusion_polygons):
            return False
        if any(_in_polygon(north, east, ring) for ring in self.exclusion_polygons):
            return False
        if any(math.hypot(north - n, east - e) > r for n, e, r in self.inclusion_circles):
            return False
        return not any(math.hypot(north - n, east - e) < r for n, e, r in self.exclusion_circles)
