"""ArduCopter SITL (ArduPilot's own flight code with its built-in multicopter physics) as `overfomo sitl`'s
vehicle.

ArduCopter runs as `./waf copter` builds it (a folder with `arducopter` and `copter.parm`, ArduPilot's SITL
defaults) in a work folder of its own, started as ArduPilot's sim_vehicle.py starts it. Its home is the
field's; `speedup` is its --speedup. Its MAVLink is on TCP: SERIAL0 on 5760 + 10 i, where it waits for a
client before it simulates anything, and SERIAL1 on 5762 + 10 i. As sim_vehicle.py does with MAVProxy,
`overfomo sitl` is SERIAL0's client and routes it to UDP 14540 + i (where `overfomo fly` listens by default)
and 14550 (a ground station): sitl_bridge.autopilots.router. The camera has SERIAL1 to itself: it asks for
SIM_STATE (the physics' true pose, not the EKF's) with SYSTEM_TIME, and rides on it
(sitl_bridge.autopilots.camera).
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from mission.errors import UserError
from sitl_bridge.autopilots.process import SitlProcess, check_ports_free
from sitl_bridge.autopilots.px4 import DEFAULT_BATTERY_MINUTES, MAX_INSTANCE  # the same for both autopilots
from sitl_bridge.dialect import ardupilotmega, mavlink

BINARY = "arducopter"
DEFAULTS_FILE = "copter.parm"
OVERRIDES_FILE = "overfomo.parm"  # written in the work folder: ours, read after copter.parm
# SERIAL0 is waiting for its client: the process is up (its EKF and GPS are ready some 40 simulated s later)
LISTENING_LINE = r"Waiting for connection"
DEFAULT_READY_TIMEOUT_S = 120.0  # GPS, EKF and pre-arm checks: 41 simulated s after start
# ArduCopter SITL's battery (SIM_BATT_*, BATT_MONITOR 4 in copter.parm) draws what its motors draw: 26.8-27.1
# A with its default quad, hovering and surveying at 3-6 m/s (BATTERY_STATUS.current_battery, 2026-12-24):
# BATT_CAPACITY follows from the battery's minutes.
HOVER_CURRENT_A = 27.0


@dataclass(frozen=True)
class ArduPilotPorts:
    """ArduCopter SITL's ports for instance i (-I i moves them all by 10 i: libraries/AP_HAL_SITL)."""

    instance: int = 0

    @property
    def serial0(self) -> int:  # TCP: the router's; it blocks the simulation until a client connects
        return 5760 + 10 * self.instance

    @property
    def serial1(self) -> int:  # TCP: the camera's pose link
        return 5762 + 10 * self.instance

    @property
    def serial2(self) -> int:  # TCP: unused, but ArduCopter binds it
        return 5763 + 10 * self.instance

    @property
    def rc_in(self) -> int:  # UDP: SITL's simulated RC input
        return 5501 + 10 * self.instance

    @property
    def api_remote(self) -> int:  # where the router sends SERIAL0: the companion listens (as for PX4)
        return 14540 + self.instance

    @property
    def gcs_remote(self) -> int:  # the ground station's (QGroundControl, MAVProxy)
        return 14550

    @property
    def tcp(self) -> tuple[int, ...]:
        return (self.serial0, self.serial1, self.serial2)


@dataclass(frozen=True, kw_only=True)
class ArduCopterConfig:
    sitl_dir: Path  # holds arducopter and copter.parm (ArduPilot's build/sitl/bin and default_params)
    workdir: Path  # ArduCopter writes eeprom.bin, logs/ and terrain/ here
    home: tuple[float, float, float]  # lat, lon, metres above mean sea level
    instance: int = 0
    speedup: float = 1.0
    battery_minutes: float = DEFAULT_BATTERY_MINUTES
    params: dict[str, float] = field(default_factory=dict)
    ready_timeout_s: float = DEFAULT_READY_TIMEOUT_S

    @property
    def ports(self) -> ArduPilotPorts:
        return ArduPilotPorts(self.instance)


def check_sitl_dir(path: str | Path | None) -> Path:
    """The ArduCopter SITL folder, or a UserError saying what is missing and how to build it."""
    if path is None or str(path) == "":
        raise UserError(
            "no ArduCopter SITL: pass --ardupilot-sitl DIR (a folder with arducopter and copter.parm, from "
            "ArduPilot's `./waf configure --board sitl && ./waf copter`) or set OVERFOMO_ARDUPILOT_SITL"
        )
    folder = Path(path)
    binary = folder / BINARY
    if not binary.is_file() or not os.access(binary, os.X_OK):
        raise UserError(
            f"--ardupilot-sitl {folder}: no executable {BINARY} there (ArduPilot's build/sitl/bin/arducopter "
            "after `./waf configure --board sitl && ./waf copter`)"
        )
    if not (folder / DEFAULTS_FILE).is_file():
        raise UserError(
            f"--ardupilot-sitl {folder}: no {DEFAULTS_FILE} there (ArduPilot's "
            "Tools/autotest/default_params/copter.parm, beside the binary)"
        )
    return folder


def instance_free(instance: int) -> bool:
    """Whether every local port of ArduCopter instance `instance` is free, the companion's end of its link
    included."""
    ports = ArduPilotPorts(instance)
    try:
        check_ports_free(udp=(ports.rc_in, ports.api_remote), tcp=ports.tcp)
    except UserError:
        return False
    return True


def overrides(config: ArduCopterConfig) -> dict[str, float]:
    """The parameters ArduCopter boots with on top of copter.parm: a battery of `battery_minutes` in a hover,
    then the user's."""
    return {
        "BATT_CAPACITY": round(HOVER_CURRENT_A * config.battery_minutes / 60.0 * 1000.0),
        "SIM_BATT_CAP_AH": HOVER_CURRENT_A * config.battery_minutes / 60.0,
        **config.params,
    }


def arducopter_argv(config: ArduCopterConfig, defaults: list[Path]) -> list[str]:
    lat, lon, amsl = config.home
    sitl_dir = Path(config.sitl_dir).resolve()
    return [
        str(sitl_dir / BINARY),
        "-S",  # synthetic clock
        "--model",
        "quad",
        "--speedup",
        f"{config.speedup:g}",
        "--slave",
        "0",
        "--defaults",
        ",".join(str(path) for path in defaults),
        "--sim-address=127.0.0.1",
        "-I",
        str(config.instance),
        "--home",
        f"{lat:.8f},{lon:.8f},{amsl:.2f},0",
    ]


def start_arducopter(config: ArduCopterConfig, *, tcp_ports: tuple[int, ...] = ()) -> SitlProcess:
    """ArduCopter started and waiting for its SERIAL0 client, or a UserError (and nothing left running): a
    folder without it, ports taken (its own, and `tcp_ports` of the caller's), an arducopter that exits at
    start, or one not listening within its timeout."""
    check_sitl_dir(config.sitl_dir)
    if not 0 <= config.instance <= MAX_INSTANCE:
        raise UserError(f"--instance must be 0-{MAX_INSTANCE}, got {config.instance}")
    if not (config.speedup > 0 and config.battery_minutes > 0):
        raise UserError("--speedup and --battery-minutes must be positive")
    ports = config.ports
    check_ports_free(udp=(ports.rc_in,), tcp=(*ports.tcp, *tcp_ports))
    workdir = Path(config.workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    parm = workdir / OVERRIDES_FILE
    parm.write_text("".join(f"{name} {value:g}\n" for name, value in overrides(config).items()))
    process = SitlProcess(
        arducopter_argv(config, [Path(config.sitl_dir).resolve() / DEFAULTS_FILE, parm.resolve()]),
        workdir,
        env={},
        log_name="arducopter.log",
        name="ArduCopter SITL",
    ).start()
    process.wait_for_line(LISTENING_LINE, min(config.ready_timeout_s, 30.0))  # stopped if it fails
    return process


# What the camera's link asks for on SERIAL1: the physics' pose with the clock it is taken at (both in one
# of ArduPilot's message-interval buckets, so each SIM_STATE follows its SYSTEM_TIME in the same loop), and
# what says whether the vehicle is ready to arm.
POSE_RATE_HZ = 25.0
POSE_STREAMS = (
    (mavlink.MAVLINK_MSG_ID_SYSTEM_TIME, POSE_RATE_HZ),
    (mavlink.MAVLINK_MSG_ID_SIM_STATE, POSE_RATE_HZ),
    (mavlink.MAVLINK_MSG_ID_SYS_STATUS, 2.0),
    (mavlink.MAVLINK_MSG_ID_GPS_RAW_INT, 2.0),
    (mavlink.MAVLINK_MSG_ID_HOME_POSITION, 1.0),
    (ardupilotmega.MAVLINK_MSG_ID_EKF_STATUS_REPORT, 2.0),
)


class Readiness:
    """Whether ArduCopter is ready to arm in GUIDED, from its messages: pre-arm checks passed (SYS_STATUS), a
    3D GPS fix, a home position, and the EKF's absolute horizontal position (EKF_STATUS_REPORT: without it
    arming is refused, "Need Position Estimate", a few seconds after the rest is there). `missing()` names
    what is not there yet."""

    def __init__(self) -> None:
        self.prearm_ok = False
        self.gps_fix = False
        self.home = False
        self.ekf_position = False

    def observe(self, msg) -> None:
        kind = msg.get_type()
        if kind == "SYS_STATUS":
            self.prearm_ok = bool(msg.onboard_control_sensors_health & mavlink.MAV_SYS_STATUS_PREARM_CHECK)
        elif kind == "GPS_RAW_INT":
            self.gps_fix = msg.fix_type >= mavlink.GPS_FIX_TYPE_3D_FIX
        elif kind == "HOME_POSITION":
            self.home = True
        elif kind == "EKF_STATUS_REPORT":
            self.ekf_position = bool(msg.flags & ardupilotmega.EKF_POS_HORIZ_ABS)

    @property
    def ready(self) -> bool:
        return self.prearm_ok and self.gps_fix and self.home and self.ekf_position

    def missing(self) -> str:
        return ", ".join(
            what
            for what, ok in (
                ("pre-arm checks", self.prearm_ok),
                ("a 3D GPS fix", self.gps_fix),
                ("a home position", self.home),
                ("an EKF position", self.ekf_position),
            )
            if not ok
        )
