"""The flight modes the simulated PX4 reports and accepts, with PX4's custom-mode encoding."""

from __future__ import annotations

import enum

from sitl_bridge.dialect import mavutil

MAIN_AUTO = mavutil.PX4_CUSTOM_MAIN_MODE_AUTO


class FlightMode(enum.Enum):
    """PX4's (main mode, AUTO sub-mode) pairs; HEARTBEAT's custom_mode is main << 16 | sub << 24."""

    MANUAL = (mavutil.PX4_CUSTOM_MAIN_MODE_MANUAL, 0)
    ALTCTL = (mavutil.PX4_CUSTOM_MAIN_MODE_ALTCTL, 0)
    POSCTL = (mavutil.PX4_CUSTOM_MAIN_MODE_POSCTL, 0)
    TAKEOFF = (MAIN_AUTO, mavutil.PX4_CUSTOM_SUB_MODE_AUTO_TAKEOFF)
    LOITER = (MAIN_AUTO, mavutil.PX4_CUSTOM_SUB_MODE_AUTO_LOITER)
    MISSION = (MAIN_AUTO, mavutil.PX4_CUSTOM_SUB_MODE_AUTO_MISSION)
    RTL = (MAIN_AUTO, mavutil.PX4_CUSTOM_SUB_MODE_AUTO_RTL)
    LAND = (MAIN_AUTO, mavutil.PX4_CUSTOM_SUB_MODE_AUTO_LAND)

    @property
    def custom_mode(self) -> int:
        main, sub = self.value
        return (main << 16) | (sub << 24)

    @property
    def is_auto(self) -> bool:
        return self.value[0] == MAIN_AUTO

    @classmethod
    def from_px4(cls, main: int, sub: int) -> FlightMode | None:
        """The mode a SET_MODE / DO_SET_MODE asks for; AUTO.READY is PX4's name for holding (LOITER)."""
        if main == MAIN_AUTO and sub == mavutil.PX4_CUSTOM_SUB_MODE_AUTO_READY:
            return cls.LOITER
        for mode in cls:
            if mode.value == (main, sub) or (main != MAIN_AUTO and mode.value[0] == main):
                return mode
        return None
