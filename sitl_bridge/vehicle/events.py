"""What the autopilot logic (commander, navigator, modes) tells the protocol layer, in the order it happened:
the protocol turns each into MISSION_ITEM_REACHED, MISSION_CURRENT, STATUSTEXT or a HEARTBEAT burst."""

from __future__ import annotations

from dataclasses import dataclass

from sitl_bridge.dialect import mavlink
from sitl_bridge.vehicle.flight_mode import FlightMode


@dataclass(frozen=True)
class ItemReached:
    seq: int


@dataclass(frozen=True)
class CurrentChanged:
    seq: int


@dataclass(frozen=True)
class Text:
    severity: int  # MAV_SEVERITY
    text: str

    @classmethod
    def info(cls, text: str) -> Text:
        return cls(mavlink.MAV_SEVERITY_INFO, text)

    @classmethod
    def warning(cls, text: str) -> Text:
        return cls(mavlink.MAV_SEVERITY_WARNING, text)

    @classmethod
    def critical(cls, text: str) -> Text:
        return cls(mavlink.MAV_SEVERITY_CRITICAL, text)


@dataclass(frozen=True)
class Landed:
    pass


@dataclass(frozen=True)
class Disarmed:
    reason: str


@dataclass(frozen=True)
class ModeChanged:
    mode: FlightMode


Event = ItemReached | CurrentChanged | Text | Landed | Disarmed | ModeChanged
