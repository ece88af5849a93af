"""PX4 SITL with SIH (PX4's own rigid-body simulator, airframe 10040) as `overfomo sitl`'s vehicle.

PX4 runs as it is built (`make px4_sitl_default`: a folder with `bin/px4` and `etc/`) in a work folder of its
own. Its home is the field's; its simulated battery lasts `battery_minutes` (SIM_BAT_DRAIN); `speed_factor`
is PX4_SIM_SPEED_FACTOR. Its MAVLink is PX4's own: the API link sends to UDP 14540 + i (where `overfomo fly`
listens by default), the ground-station link to 14550. The camera rides on PX4's simulated true pose: SIH's
display link sends HIL_STATE_QUATERNION (PX4's ground truth, 25 Hz of simulated time) to 19410 + i, which
`TruePoseCamera` (sitl_bridge.autopilots.camera) turns into one frame a simulated second.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from mission.errors import UserError
from sitl_bridge.autopilots.process import SitlProcess, check_ports_free

SIH_MODEL = "sihsim_quadx"  # airframe 10040, chosen by PX4_SIM_MODEL
READY_LINE = r"Ready for takeoff!"
MAX_INSTANCE = 9  # PX4's rc script moves the ports by the instance up to 9; beyond, they overlap
DEFAULT_BATTERY_MINUTES = 25.0  # a survey multicopter's endurance: `overfomo sitl`'s for both vehicles
DEFAULT_READY_TIMEOUT_S = 60.0  # boot, GPS and EKF: about 6 s of wall time at speed factor 1


@dataclass(frozen=True)
class Px4Ports:
    """PX4 SITL's UDP ports for instance i (PX4's ROMFS/px4fmu_common/init.d-posix/px4-rc.mavlink)."""

    instance: int = 0

    @property
    def api_remote(self) -> int:  # PX4 sends its API/offboard link here: the companion listens
        return 14540 + self.instance

    @property
    def gcs_remote(self) -> int:  # the ground-station link (QGroundControl, MAVProxy)
        return 14550

    @property
    def truth_remote(self) -> int:  # SIH's display link: HIL_STATE_QUATERNION
        return 19410 + self.instance

    @property
    def bound_by_px4(self) -> tuple[int, ...]:  # PX4's own ends of its links
        i = self.instance
        return (18570 + i, 14580 + i, 14280 + i, 13030 + i, 19450 + i)


@dataclass(frozen=True, kw_only=True)
class Px4SihConfig:
    sitl_dir: Path  # holds bin/px4 and etc/ (a PX4 build folder such as build/px4_sitl_default)
    workdir: Path  # PX4 writes its parameters, logs and dataman here
    home: tuple[float, float, float]  # lat, lon, metres above mean sea level
    instance: int = 0
    speed_factor: float = 1.0
    battery_minutes: float = DEFAULT_BATTERY_MINUTES
    params: dict[str, float] = field(default_factory=dict)
    ready_timeout_s: float = DEFAULT_READY_TIMEOUT_S
    signing_key: bytes | None = None  # MAVLink 2 signing: installed before boot, enforced on every link

    @property
    def ports(self) -> Px4Ports:
        return Px4Ports(self.instance)

    @property
    def binary(self) -> Path:
        return Path(self.sitl_dir) / "bin" / "px4"


def instance_free(instance: int) -> bool:
    """Whether every local port of PX4 instance `instance` is free, the companion's end of its API link
    included: an evaluation flies its flights side by side on instances nothing else on the machine uses."""
    ports = Px4Ports(instance)
    try:
        check_ports_free(udp=(*ports.bound_by_px4, ports.truth_remote, ports.api_remote))
    except UserError:
        return False
    return True


def check_sitl_dir(path: str | Path | None) -> Path:
    """The PX4 SITL folder, or a UserError saying what is missing and how to get PX4."""
    if path is None or str(path) == "":
        raise UserError(
            "no PX4 SITL: pass --px4-sitl DIR (a folder with bin/px4 and etc/, such as PX4-Autopilot's "
            "build/px4_sitl_default after `make px4_sitl_default`) or set OVERFOMO_PX4_SITL"
        )
    folder = Path(path)
    binary = folder / "bin" / "px4"
    if not binary.is_file() or not os.access(binary, os.X_OK):
        raise UserError(
            f"--px4-sitl {folder}: no executable bin/px4 there (expected a PX4 SITL build folder such as "
            "PX4-Autopilot/build/px4_sitl_default)"
        )
    if not (folder / "etc" / "init.d-posix" / "rcS").is_file():
        raise UserError(
            f"--px4-sitl {folder}: no etc/init.d-posix/rcS there (PX4's ROMFS, built beside bin/)"
        )
    return folder


def px4_environment(config: Px4SihConfig) -> dict[str, str]:
    """PX4's environment: the SIH model, the home, the speed factor, and the parameters it boots with
    (PX4_PARAM_NAME=VALUE, applied by its rcS)."""
    lat, lon, amsl = config.home
    params = {
        "SIM_BAT_DRAIN": config.battery_minutes * 60.0,  # simulated seconds from full to empty, armed
        "SIM_BAT_MIN_PCT": 0.0,  # PX4's default floor, 50 %, is reached within minutes: no real battery is
        **config.params,
    }
    env = {
        "PX4_SIM_MODEL": SIH_MODEL,
        "PX4_SIMULATOR": "sihsim",
        "PX4_HOME_LAT": f"{lat:.8f}",
        "PX4_HOME_LON": f"{lon:.8f}",
        "PX4_HOME_ALT": f"{amsl:.2f}",
        "PX4_SIM_SPEED_FACTOR": f"{config.speed_factor:g}",
    }
    env.update({f"PX4_PARAM_{name}": f"{value:g}" for name, value in params.items()})
    return env


SIGNING_KEY_FILE = Path("mavlink") / "mavlink-signing-key.bin"  # in PX4's storage folder, its working folder


def install_signing_key(workdir: Path, key: bytes, now_s: float) -> Path:
    """Give PX4 its MAVLink 2 signing key as SETUP_SIGNING would store it: the 32-byte secret, then the
    8-byte initial timestamp (little-endian, 10 us since 2015). With a key PX4 signs everything it sends
    and accepts only signed messages, but HEARTBEAT, RADIO_STATUS, ADSB_VEHICLE and COLLISION, on every link
    (PX4's mavlink_sign_control.cpp; docs.px4.io "Message Signing")."""
    import struct

    from mission.signing_key import signing_timestamp

    if len(key) != 32:
        raise UserError(f"a MAVLink signing key has 32 bytes, got {len(key)}")
    path = Path(workdir) / SIGNING_KEY_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(key + struct.pack("<Q", signing_timestamp(now_s)))
    path.chmod(0o600)
    return path


def start_px4(config: Px4SihConfig, *, tcp_ports: tuple[int, ...] = ()) -> SitlProcess:
    """PX4 started and ready for take-off, or a UserError (and nothing left running): a folder without PX4,
    ports taken (PX4's, and `tcp_ports` of the caller's), a px4 that exits at start, or one not ready within
    its timeout."""
    check_sitl_dir(config.sitl_dir)
    if not 0 <= config.instance <= MAX_INSTANCE:
        raise UserError(
            f"--instance must be 0-{MAX_INSTANCE} (PX4's ports overlap beyond), got {config.instance}"
        )
    if not (config.speed_factor > 0 and config.battery_minutes > 0):
        raise UserError("--speedup and --battery-minutes must be positive")
    ports = config.ports
    check_ports_free(udp=(*ports.bound_by_px4, ports.truth_remote), tcp=tcp_ports)
    sitl_dir = Path(config.sitl_dir).resolve()
    if config.signing_key is not None:
        import time

        install_signing_key(config.workdir, config.signing_key, time.time())
    process = SitlProcess(
        [str(sitl_dir / "bin" / "px4"), "-d", "-i", str(config.instance), str(sitl_dir / "etc")],
        config.workdir,
        env=px4_environment(config),
        log_name="px4.log",
        name="PX4 SITL",
    ).start()
    process.wait_for_line(READY_LINE, config.ready_timeout_s)  # stopped if it fails or is interrupted
    return process


class Px4Sih:
    """PX4 SITL with SIH for `overfomo sitl` (sitl_bridge.autopilots.run.RealAutopilot): the camera listens on
    SIH's display link."""

    source = "px4-sih"

    def __init__(self, config: Px4SihConfig):
        self.config = config
        self.home_amsl = config.home[2]

    def start(self, tcp_ports: tuple[int, ...]) -> SitlProcess:
        return start_px4(self.config, tcp_ports=tcp_ports)

    async def connect(self, camera, process: SitlProcess):
        import asyncio

        transport, _ = await asyncio.get_running_loop().create_datagram_endpoint(
            lambda: camera, local_addr=("127.0.0.1", self.config.ports.truth_remote)
        )

        async def close() -> None:
            transport.close()

        return close

    def ready_line(self, camera_url: str) -> str:
        ports = self.config.ports
        return (
            f"sitl ready: mavlink -> udpout://127.0.0.1:{ports.api_remote}, "
            f"udpout://127.0.0.1:{ports.gcs_remote}, camera on {camera_url} (PX4 SITL, SIH, instance "
            f"{self.config.instance}; log {self.config.workdir / 'px4.log'}); fly with --connect "
            f"udpin://0.0.0.0:{ports.api_remote}"
        )
