"""A PX4-like parameter set: names, defaults, types, and the store the protocol lists, reads and sets.

Values are what PX4 v1.14 ships for a generic quadrotor, except where noted: the simulator flies only what
these parameters describe, so each one here changes the flight (or, for identity ones, what a client reads).
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

from sitl_bridge.dialect import mavlink

PARAM_INT32 = mavlink.MAV_PARAM_TYPE_INT32
PARAM_REAL32 = mavlink.MAV_PARAM_TYPE_REAL32


@dataclass(frozen=True, kw_only=True)
class ParamSpec:
    name: str
    default: float
    param_type: int = PARAM_REAL32
    minimum: float = -math.inf
    maximum: float = math.inf
    doc: str = ""


PX4_PARAMS: tuple[ParamSpec, ...] = (
    ParamSpec(name="MPC_XY_CRUISE", default=5.0, minimum=0.5, maximum=20.0, doc="mission cruise speed, m/s"),
    ParamSpec(
        name="MPC_XY_VEL_MAX", default=12.0, minimum=0.5, maximum=20.0, doc="horizontal speed limit, m/s"
    ),
    ParamSpec(
        name="MPC_ACC_HOR", default=3.0, minimum=0.5, maximum=15.0, doc="horizontal acceleration, m/s^2"
    ),
    ParamSpec(
        name="MPC_XY_TRAJ_P",
        default=0.5,
        minimum=0.1,
        maximum=1.0,
        doc="share of MPC_ACC_HOR used as centripetal acceleration in corners",
    ),
    ParamSpec(
        name="MPC_JERK_AUTO", default=4.0, minimum=0.5, maximum=80.0, doc="jerk limit in auto modes, m/s^3"
    ),
    ParamSpec(name="MPC_Z_VEL_MAX_UP", default=3.0, minimum=0.5, maximum=8.0, doc="climb rate limit, m/s"),
    ParamSpec(name="MPC_Z_VEL_MAX_DN", default=1.5, minimum=0.5, maximum=4.0, doc="descent rate limit, m/s"),
    ParamSpec(name="MPC_TKO_SPEED", default=1.5, minimum=0.5, maximum=5.0, doc="take-off climb rate, m/s"),
    ParamSpec(
        name="MPC_LAND_SPEED", default=0.7, minimum=0.3, maximum=2.0, doc="final landing descent rate, m/s"
    ),
    ParamSpec(
        name="MPC_LAND_ALT1", default=10.0, minimum=0.0, maximum=122.0, doc="landing slow-down starts, m"
    ),
    ParamSpec(name="MPC_LAND_ALT2", default=5.0, minimum=0.0, maximum=122.0, doc="landing speed reached, m"),
    ParamSpec(name="MPC_YAWRAUTO_MAX", default=45.0, minimum=5.0, maximum=360.0, doc="auto yaw rate, deg/s"),
    ParamSpec(name="MIS_TAKEOFF_ALT", default=2.5, minimum=0.0, maximum=80.0, doc="take-off altitude, m"),
    ParamSpec(name="NAV_ACC_RAD", default=2.0, minimum=0.05, maximum=200.0, doc="acceptance radius, m"),
    ParamSpec(name="NAV_MC_ALT_RAD", default=0.8, minimum=0.05, maximum=10.0, doc="altitude acceptance, m"),
    ParamSpec(name="RTL_RETURN_ALT", default=30.0, minimum=0.0, maximum=150.0, doc="return altitude, m"),
    ParamSpec(name="RTL_DESCEND_ALT", default=10.0, minimum=2.0, maximum=100.0, doc="RTL loiter altitude, m"),
    ParamSpec(
        name="RTL_MIN_DIST",
        default=10.0,
        minimum=0.5,
        maximum=100.0,
        doc="within this of home, RTL returns at the current altitude, m",
    ),
    ParamSpec(
        name="COM_DISARM_LAND", default=2.0, minimum=-1.0, maximum=20.0, doc="auto-disarm after landing, s"
    ),
    # PX4 ships 10 s; 0 (off) here because with --speedup a client's next command can take many simulated
    # seconds to arrive, and a vehicle that disarms between arm and take-off helps nobody.
    ParamSpec(
        name="COM_DISARM_PRFLT",
        default=0.0,
        minimum=-1.0,
        maximum=20.0,
        doc="auto-disarm if no take-off after arming, s (<= 0: off)",
    ),
    ParamSpec(
        name="BAT_CRIT_THR",
        default=0.07,
        minimum=0.05,
        maximum=0.5,
        doc="critical battery fraction (COM_LOW_BAT_ACT 1 or 3: return)",
    ),
    ParamSpec(
        name="BAT_EMERGEN_THR",
        default=0.05,
        minimum=0.03,
        maximum=0.5,
        doc="emergency battery fraction (COM_LOW_BAT_ACT 2 or 3: land)",
    ),
    ParamSpec(name="BAT_LOW_THR", default=0.15, minimum=0.12, maximum=0.5, doc="battery fraction that warns"),
    ParamSpec(
        name="COM_LOW_BAT_ACT",
        default=0,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=3,
        doc="battery failsafe: 0 warn, 1 return at critical, 2 land at emergency, 3 both",
    ),
    ParamSpec(
        name="COM_FAIL_ACT_T",
        default=5.0,
        minimum=0.0,
        maximum=25.0,
        doc="failsafe: hold this long before the action, s",
    ),
    ParamSpec(
        name="NAV_RCL_ACT",
        default=2,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=6,
        doc="RC loss action: 1 hold, 2 return, 3 land (0 and others: warn only here)",
    ),
    ParamSpec(name="COM_RC_LOSS_T", default=0.5, minimum=0.0, maximum=35.0, doc="RC loss timeout, s"),
    ParamSpec(
        name="COM_RCL_EXCEPT",
        default=0,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=31,
        doc="RC loss ignored in: bit 0 mission",
    ),
    ParamSpec(
        name="GF_ACTION",
        default=2,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=5,
        doc="geofence breach: 1 warn, 2 hold, 3 return, 5 land",
    ),
    ParamSpec(
        name="EKF2_NOAID_TOUT",
        default=5000000,
        param_type=PARAM_INT32,
        minimum=500000,
        maximum=10000000,
        doc="dead reckoning without GPS before the position is invalid, us",
    ),
    ParamSpec(
        name="MIS_TKO_LAND_REQ",
        default=0,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=5,
        doc="mission feasibility: 1 takeoff, 2 land, 3 both, 4 both or neither, 5 land in air",
    ),
    ParamSpec(
        name="BAT1_CAPACITY", default=5000.0, minimum=100.0, maximum=100000.0, doc="battery capacity, mAh"
    ),
    ParamSpec(
        name="SIH_KDV",
        # 0.95 flies within 5 % of PX4 SITL's survey time and 0.1 m/s of its mean speed at 3 and 6 m/s
        # (benchmarks/bench_px4_vs_bridge.py, docs/sitl_bridge.md); 0 was 16-17 % faster than PX4
        default=0.95,
        minimum=0.0,
        maximum=10.0,
        doc="linear drag per unit mass, 1/s, against which PX4's velocity loop (MPC_XY_VEL_P_ACC, "
        "MPC_XY_VEL_I_ACC) tracks: PX4 SIH's SIH_KDV / SIH_MASS; 0 flies the trajectory exactly",
    ),
    ParamSpec(name="MPC_XY_VEL_P_ACC", default=1.8, minimum=1.2, maximum=5.0, doc="velocity loop P, 1/s"),
    ParamSpec(name="MPC_XY_VEL_I_ACC", default=0.4, minimum=0.0, maximum=60.0, doc="velocity loop I, 1/s^2"),
    ParamSpec(name="BAT1_N_CELLS", default=4, param_type=PARAM_INT32, minimum=1, maximum=14, doc="cells"),
    ParamSpec(name="MAV_SYS_ID", default=1, param_type=PARAM_INT32, minimum=1, maximum=250, doc="system id"),
    ParamSpec(
        name="MAV_TYPE",
        default=mavlink.MAV_TYPE_QUADROTOR,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=30,
        doc="quadrotor",
    ),
    ParamSpec(
        name="SYS_AUTOSTART",
        default=4001,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=9999999,
        doc="airframe (x500-like generic quad)",
    ),
    ParamSpec(
        name="COM_RC_IN_MODE",
        default=4,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=4,
        doc="4: no RC needed (the companion flies)",
    ),
    ParamSpec(
        name="NAV_DLL_ACT",
        default=0,
        param_type=PARAM_INT32,
        minimum=0,
        maximum=6,
        doc="data-link loss action (0: none)",
    ),
)


class ParamError(ValueError):
    """An unknown parameter name or a value PX4 would refuse."""


class ParamStore:
    """Name -> value with PX4's index order (alphabetical), types and bounds."""

    def __init__(self, specs: tuple[ParamSpec, ...] = PX4_PARAMS, overrides: dict[str, float] | None = None):
        self._specs = {spec.name: spec for spec in sorted(specs, key=lambda s: s.name)}
        self._names = list(self._specs)
        self._values = {name: float(spec.default) for name, spec in self._specs.items()}
        for name, value in (overrides or {}).items():
            self.set(name, value)

    def __len__(self) -> int:
        return len(self._names)

    def __getitem__(self, name: str) -> float:
        return self._values[name]

    def __contains__(self, name: str) -> bool:
        return name in self._values

    def names(self) -> list[str]:
        return list(self._names)

    def index(self, name: str) -> int:
        return self._names.index(name)

    def name_at(self, index: int) -> str | None:
        return self._names[index] if 0 <= index < len(self._names) else None

    def spec(self, name: str) -> ParamSpec:
        return self._specs[name]

    def set(self, name: str, value: float) -> float:
        """Set a value (clamped to the parameter's bounds, rounded for integers); returns what was stored."""
        spec = self._specs.get(name)
        if spec is None:
            raise ParamError(f"unknown parameter {name!r}")
        if not math.isfinite(value):
            raise ParamError(f"parameter {name} must be a finite number, got {value}")
        value = min(max(float(value), spec.minimum), spec.maximum)
        if spec.param_type == PARAM_INT32:
            value = float(round(value))
        self._values[name] = value
        return value


def param_to_wire(value: float, param_type: int) -> float:
    """PARAM_VALUE's float field: PX4 sends integer parameters bytewise (the int32's bytes in the float)."""
    if param_type == PARAM_INT32:
        return struct.unpack("<f", struct.pack("<i", int(value)))[0]
    return float(value)


def param_from_wire(value: float, param_type: int) -> float:
    """PARAM_SET's float field back to the value (the inverse of `param_to_wire`)."""
    if param_type == PARAM_INT32:
        return float(struct.unpack("<i", struct.pack("<f", value))[0])
    return float(value)
