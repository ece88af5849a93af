"""The simulated vehicle: commander + navigator + dynamics + sensors (GPS fix and noise, battery), advanced in
fixed steps of simulated time. Deterministic for a seed; no sockets and no clock.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from mission.geodesy import LocalFrame
from sitl_bridge.vehicle.commander import Commander
from sitl_bridge.vehicle.dynamics import Environment, Limits, PhysicalState, step
from sitl_bridge.vehicle.events import Event
from sitl_bridge.vehicle.faults import Fault, FaultSchedule
from sitl_bridge.vehicle.navigator import Navigator
from sitl_bridge.vehicle.params import ParamStore
from sitl_bridge.vehicle.px4_profile import DEFAULT_PROFILE, Px4Profile

log = logging.getLogger(__name__)

GPS_NOISE_TIME_CONSTANT_S = 10.0  # an EKF-smoothed GPS error wanders slowly


@dataclass(frozen=True, kw_only=True)
class VehicleConfig:
    home_lat: float
    home_lon: float
    home_amsl: float = 100.0
    seed: int = 0
    step_s: float = 0.02  # 50 Hz of simulated time
    wind_speed: float = 0.0  # m/s
    wind_from_deg: float = 0.0  # where the wind comes from, clockwise from north
    gust_sigma: float | None = None  # default: 15 % of the wind speed
    gps_noise_m: float = 0.0  # standard deviation of the reported horizontal position error
    gps_fix_after_s: float = 1.0  # simulated seconds from boot until the GPS has a 3D fix
    px4: Px4Profile = DEFAULT_PROFILE
    faults: tuple[Fault, ...] = ()


class SimVehicle:
    def __init__(self, config: VehicleConfig, params: ParamStore):
        self.config = config
        self.params = params
        self.frame = LocalFrame(config.home_lat, config.home_lon)
        self.state = PhysicalState()
        self.navigator = Navigator(params, self.frame, config.home_amsl, config.px4)
        self.faults = FaultSchedule(config.faults)
        self.commander = Commander(params, self.navigator)
        self._rng = np.random.default_rng(config.seed)
        toward = math.radians(config.wind_from_deg + 180.0)
        gust = config.gust_sigma if config.gust_sigma is not None else 0.15 * config.wind_speed
        self.env = Environment(
            wind_north=config.wind_speed * math.cos(toward),
            wind_east=config.wind_speed * math.sin(toward),
            gust_sigma=gust,
        )
        self._gps_error = (0.0, 0.0)
        self._noise_buffer = np.empty((0, 4))

    # -- sensors -------------------------------------------------------------------------------------------
    @property
    def t(self) -> float:
        return self.state.t

    @property
    def has_fix(self) -> bool:
        return self.state.t >= self.config.gps_fix_after_s and self.faults.gps_present(self.state.t)

    @property
    def waiting_on_ground(self) -> bool:
        """Ready (GPS fix) and idle on the ground: what happens next depends only on the client's commands."""
        return self.has_fix and self.commander.idle_on_ground(self.state)

    @property
    def battery_fraction(self) -> float:
        return max(0.0, 1.0 - self.state.battery_used_mah / self.params["BAT1_CAPACITY"])

    @property
    def battery_voltage(self) -> float:
        cells = self.params["BAT1_N_CELLS"]
        return cells * (3.5 + 0.7 * self.battery_fraction) - 0.01 * self.state.current_a

    def limits(self) -> Limits:
        p = self.params
        return Limits(
            vel_max=p["MPC_XY_VEL_MAX"],
            acc_hor=p["MPC_ACC_HOR"],
            jerk=p["MPC_JERK_AUTO"],
            yaw_rate=math.radians(p["MPC_YAWRAUTO_MAX"]),
            battery_mah=p["BAT1_CAPACITY"],
            vel_p=p["MPC_XY_VEL_P_ACC"],
            vel_i=p["MPC_XY_VEL_I_ACC"],
            drag_per_s=p["SIH_KDV"],
        )

    def true_position(self) -> tuple[float, float, float]:
        """(lat, lon, alt above home) of the vehicle."""
        lat, lon = self.frame.ned_to_wgs84(self.state.north, self.state.east)
        return float(lat), float(lon), self.state.alt - 0.0

    def reported_ned(self) -> tuple[float, float]:
        """The position estimate a client sees: the truth plus the GPS error."""
        return self.state.north + self._gps_error[0], self.state.east + self._gps_error[1]

    def reported_position(self) -> tuple[float, float]:
        north, east = self.reported_ned()
        lat, lon = self.frame.ned_to_wgs84(north, east)
        return float(lat), float(lon)

    def home_position(self) -> tuple[float, float, float]:
        nav = self.navigator
        lat, lon = self.frame.ned_to_wgs84(nav.home_north, nav.home_east)
        return float(lat), float(lon), nav.home_amsl

    # -- time ----------------------------------------------------------------------------------------------
    def _noise(self) -> np.ndarray:
        if not len(self._noise_buffer):
            self._noise_buffer = self._rng.standard_normal((4096, 4))
        value, self._noise_buffer = self._noise_buffer[0], self._noise_buffer[1:]
        return value

    def take_events(self) -> list[Event]:
        """What the commander and the navigator reported since the last call, in order."""
        events = list(self.navigator.events)
        self.navigator.events.clear()
        return events

    def advance(self) -> PhysicalState:
        """One fixed step of simulated time."""
        dt = self.config.step_s
        for remaining in self.faults.battery_drops(self.state.t):
            capacity = self.params["BAT1_CAPACITY"]
            self.state = replace(
                self.state, battery_used_mah=max(self.state.battery_used_mah, capacity * (1.0 - remaining))
            )
        setpoint = self.commander.update(
            self.state,
            battery_fraction=self.battery_fraction,
            rc_signal=self.faults.rc_present(self.state.t),
            gps=self.faults.gps_present(self.state.t),
        )
        if not all(
            math.isfinite(v)
            for v in (
                setpoint.target_north,
                setpoint.target_east,
                setpoint.target_alt,
                setpoint.cruise_speed,
                setpoint.speed_at_target,
            )
        ):
            # A target no finite arithmetic can reach (a request validated too little): hold instead.
            log.warning("non-finite setpoint %s; holding position", setpoint)
            setpoint = replace(
                setpoint,
                target_north=self.state.north,
                target_east=self.state.east,
                target_alt=self.state.alt,
                cruise_speed=0.0,
                speed_at_target=0.0,
                line_start=None,
            )
        motors = self.commander.armed
        if motors != self.state.motors_on:
            self.state = replace(self.state, motors_on=motors)
        noise = self._noise() if (self.env.gust_sigma > 0 or self.config.gps_noise_m > 0) else None
        gust_noise = (float(noise[0]), float(noise[1])) if noise is not None else (0.0, 0.0)
        self.state = step(self.state, setpoint, self.limits(), self.env, dt, gust_noise)
        if self.config.gps_noise_m > 0 and noise is not None:
            decay = math.exp(-dt / GPS_NOISE_TIME_CONSTANT_S)
            spread = self.config.gps_noise_m * math.sqrt(1.0 - decay * decay)
            self._gps_error = (
                self._gps_error[0] * decay + spread * float(noise[2]),
                self._gps_error[1] * decay + spread * float(noise[3]),
            )
        return self.state

    def run_until(self, t: float) -> None:
        while self.state.t + 1e-9 < t:
            self.advance()
