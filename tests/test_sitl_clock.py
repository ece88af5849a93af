"""Simulated time against wall time (pure: wall instants come in as numbers)."""

from __future__ import annotations

import pytest

from sitl_bridge.clock import MAX_CATCH_UP_WALL_S, ClockMode, SimClock
from sitl_bridge.vehicle.params import (
    PARAM_INT32,
    PARAM_REAL32,
    ParamError,
    ParamStore,
    param_from_wire,
    param_to_wire,
)


def test_speedup_runs_x_times_wall_time_and_realtime_ignores_a_factor():
    clock = SimClock(mode=ClockMode.SPEEDUP, speedup=20.0)
    clock.start(100.0, 0.0)
    assert clock.due(100.1, 0.0) == pytest.approx(2.0)
    assert SimClock(mode=ClockMode.REALTIME, speedup=20.0).rate == 1.0
    with pytest.raises(ValueError):
        SimClock(mode=ClockMode.SPEEDUP, speedup=0.0)


def test_pause_holds_time_and_resume_does_not_jump():
    clock = SimClock(mode=ClockMode.LOCKSTEP, speedup=50.0)
    clock.start(0.0, 0.0)
    assert clock.due(0.02, 0.0) == pytest.approx(1.0)
    clock.pause()
    assert clock.due(5.0, 1.0) == 1.0  # five wall seconds waiting for an ack: no simulated time passes
    clock.resume(5.0, 1.0)
    assert clock.due(5.02, 1.0) == pytest.approx(2.0)


def test_a_host_that_falls_behind_lets_simulated_time_slip_instead_of_bursting():
    clock = SimClock(mode=ClockMode.SPEEDUP, speedup=10.0)
    clock.start(0.0, 0.0)
    due = clock.due(30.0, 0.0)  # the loop was starved for 30 s
    assert due == pytest.approx(MAX_CATCH_UP_WALL_S * 10.0)
    assert clock.due(30.1, due) == pytest.approx(due + 1.0)  # and then carries on at the normal rate


def test_parameters_are_clamped_typed_and_sent_bytewise():
    params = ParamStore(overrides={"MPC_XY_VEL_MAX": 8.0})
    assert params["MPC_XY_VEL_MAX"] == 8.0
    assert params.set("NAV_ACC_RAD", -3.0) == params.spec("NAV_ACC_RAD").minimum
    assert params.set("BAT1_N_CELLS", 6.4) == 6.0
    with pytest.raises(ParamError):
        params.set("NO_SUCH", 1.0)
    with pytest.raises(ParamError):
        params.set("MPC_XY_CRUISE", float("nan"))
    assert params.names() == sorted(params.names())
    import struct

    assert struct.unpack("<i", struct.pack("<f", param_to_wire(4001, PARAM_INT32)))[0] == 4001
    assert param_from_wire(param_to_wire(4001, PARAM_INT32), PARAM_INT32) == 4001.0
    assert param_from_wire(param_to_wire(2.5, PARAM_REAL32), PARAM_REAL32) == 2.5
