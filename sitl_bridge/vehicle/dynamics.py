"""Multicopter point-mass dynamics with a PX4-like position controller, as one pure step function.

The vehicle tracks a horizontal setpoint (a target point, optionally on a line from a previous waypoint)
at a commanded cruise speed. The ground velocity follows its target vector through a jerk- and
acceleration-limited profile that does not overshoot (like PX4's trajectory smoothing). It brakes on PX4's
jerk-limited braking curve (`max_speed_from_distance`), so that it leaves a waypoint with the speed the turn
into the next leg allows.
Altitude tracks its target within climb and descent limits. Roll and pitch follow from the acceleration
and the aerodynamic drag of the air-relative velocity (so wind tilts the vehicle), heading turns at a
bounded yaw rate toward the course or a fixed yaw, and the battery drains with the thrust.

Units: metres, seconds, radians; north/east/alt with alt positive up above home; yaw clockwise from north.
Everything here is pure (no clock, no I/O, no global random state): noise comes in as an argument.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

GRAVITY = 9.80665
DRAG_PER_M = 0.02  # a_drag = DRAG_PER_M * v_air^2: ~3 deg of tilt at 5 m/s airspeed
GUST_TIME_CONSTANT_S = 2.0
GUST_REJECTION = 0.1  # fraction of a gust's velocity the position controller lets through
ALT_GAIN = 1.0  # 1/s: climb-rate setpoint per metre of altitude error
POSITION_GAIN = 0.8  # 1/s: horizontal speed setpoint per metre near a hold point
VERTICAL_ACCEL = 3.0  # m/s^2
HOVER_CURRENT_A = 18.0
CLIMB_CURRENT_A_PER_MPS = 3.0


def battery_capacity_mah(hover_minutes: float) -> float:
    """The BAT1_CAPACITY that lasts `hover_minutes` of hover (forward flight tilts and draws a little more)."""
    return hover_minutes / 60.0 * HOVER_CURRENT_A * 1000.0


@dataclass(frozen=True, kw_only=True)
class Limits:
    """The position controller's limits, from the PX4 parameters of the same meaning."""

    vel_max: float = 12.0  # MPC_XY_VEL_MAX
    acc_hor: float = 3.0  # MPC_ACC_HOR
    jerk: float = 4.0  # MPC_JERK_AUTO
    yaw_rate: float = math.radians(45.0)  # MPC_YAWRAUTO_MAX
    battery_mah: float = 5000.0  # BAT1_CAPACITY
    # PX4's horizontal velocity loop against the airframe's linear drag (SIH_KDV / SIH_MASS, 1/s): with no
    # drag the vehicle flies its trajectory exactly; with drag it lags it, and the loop's integral takes
    # the lag back over seconds, as PX4 on SIH does on a survey leg.
    vel_p: float = 1.8  # MPC_XY_VEL_P_ACC
    vel_i: float = 0.4  # MPC_XY_VEL_I_ACC
    drag_per_s: float = 0.0


@dataclass(frozen=True, kw_only=True)
class Setpoint:
    """What the navigator asks for this step."""

    target_north: float
    target_east: float
    target_alt: float
    cruise_speed: float
    speed_at_target: float = 0.0  # the speed the next leg allows at the target (0: stop there)
    acceptance_radius: float = 0.0  # where the navigator switches to the next leg when passing at speed
    line_start: tuple[float, float] | None = None  # (north, east) of the previous waypoint: track the line
    climb_rate_max: float = 3.0
    descent_rate_max: float = 1.5
    yaw: float | None = None  # fixed heading; None: point along the course
    horizontal: bool = True  # False: hold the horizontal position (vertical take-off, landing)


@dataclass(frozen=True, kw_only=True)
class Environment:
    wind_north: float = 0.0  # m/s, the air's velocity (blowing toward), not where it comes from
    wind_east: float = 0.0
    gust_sigma: float = 0.0  # m/s, standard deviation of the gust velocity


@dataclass(frozen=True, kw_only=True)
class PhysicalState:
    """The simulated airframe's true physical state (what the sensors and the camera measure, before any
    noise). Not the companion's `VehicleState`, which is its telemetry view of an autopilot."""

    t: float = 0.0
    north: float = 0.0
    east: float = 0.0
    alt: float = 0.0
    vel_north_cmd: float = 0.0  # the position controller's ground velocity (the gusts come on top)
    vel_east_cmd: float = 0.0
    lag_north: float = 0.0  # the velocity loop's tracking error (command - flown), m/s (Limits.drag_per_s)
    lag_east: float = 0.0
    lag_int_north: float = 0.0  # and its integral, m
    lag_int_east: float = 0.0
    acc_north: float = 0.0
    acc_east: float = 0.0
    course: float = 0.0  # direction of the ground velocity
    climb: float = 0.0  # vertical speed, up positive
    yaw: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    gust_north: float = 0.0
    gust_east: float = 0.0
    battery_used_mah: float = 0.0
    current_a: float = 0.0
    motors_on: bool = False

    @property
    def on_ground(self) -> bool:
        return self.alt <= 0.0 and self.climb <= 0.0

    @property
    def vel_north(self) -> float:
        return self.vel_north_cmd - self.lag_north + GUST_REJECTION * self.gust_north

    @property
    def vel_east(self) -> float:
        return self.vel_east_cmd - self.lag_east + GUST_REJECTION * self.gust_east

    @property
    def speed(self) -> float:
        return math.hypot(self.vel_north_cmd - self.lag_north, self.vel_east_cmd - self.lag_east)

    @property
    def ground_speed(self) -> float:
        return math.hypot(self.vel_north, self.vel_east)


def wrap_pi(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def corner_speed(turn_angle: float, *, acc_hor: float, acceptance_radius: float, cruise: float) -> float:
    """The speed at a waypoint that turns the track by `turn_angle` (rad): an arc tangent to both legs
    within the acceptance radius has radius r cot(angle / 2); its centripetal acceleration stays <= acc_hor."""
    angle = abs(wrap_pi(turn_angle))
    if angle < 1e-3:
        return cruise
    if angle > math.pi - 1e-3:
        return 0.0
    radius = acceptance_radius / math.tan(angle / 2.0)
    return min(cruise, math.sqrt(acc_hor * radius))


def max_speed_from_distance(jerk: float, accel: float, distance: float, final_speed: float) -> float:
    """The fastest speed from which a jerk- and acceleration-limited stop still reaches `final_speed` within
    `distance`: PX4's math::trajectory::computeMaxSpeedFromDistance (src/lib/mathlib/math/TrajMath.hpp, used
    by lib/motion_planning PositionSmoothing). It allows 2 a / j for the deceleration to ramp up:
    v^2 + (4 a^2 / j) v = 2 a d + v_final^2. From 5 m/s with a = 3, j = 4 braking starts 11.7 m out."""
    b = 4.0 * accel * accel / jerk
    c = -2.0 * accel * max(0.0, distance) - final_speed * final_speed
    return max(0.5 * (-b + math.sqrt(b * b - 4.0 * c)), final_speed)


def _track_velocity(
    state: PhysicalState, target_n: float, target_e: float, limits: Limits, dt: float
) -> tuple[float, float, float, float]:
    """One step of a jerk- and acceleration-limited velocity profile toward a target velocity vector.

    Along the velocity error the acceleration ramps at the jerk limit and starts ramping down early
    enough not to overshoot (time-optimal for a speed change on a straight leg); across it the
    acceleration left over from before decays at the jerk limit.
    """
    vn, ve = state.vel_north_cmd, state.vel_east_cmd
    an, ae = state.acc_north, state.acc_east
    en, ee = target_n - vn, target_e - ve
    error = math.hypot(en, ee)
    jerk_step = limits.jerk * dt
    if error < 1e-9:
        return target_n, target_e, 0.0, 0.0
    un, ue = en / error, ee / error
    along = an * un + ae * ue
    across = -an * ue + ae * un
    # The most acceleration from which the jerk limit can still bring it to zero as the error closes:
    # a = sqrt(2 j e). Follow that curve down, ramp up to it (or to the limit) at the jerk limit.
    # (Planned with 80 % of the jerk and one step ahead, so the discrete ramp keeps up with the curve.)
    ceiling = math.sqrt(2.0 * 0.8 * limits.jerk * max(0.0, error - max(0.0, along) * dt))
    along = max(along - jerk_step, min(limits.acc_hor, along + jerk_step, ceiling))
    across = math.copysign(max(0.0, abs(across) - jerk_step), across)
    new_an, new_ae = along * un - across * ue, along * ue + across * un
    norm = math.hypot(new_an, new_ae)
    if norm > limits.acc_hor:
        new_an, new_ae = new_an * limits.acc_hor / norm, new_ae * limits.acc_hor / norm
    new_vn = vn + 0.5 * (an + new_an) * dt
    new_ve = ve + 0.5 * (ae + new_ae) * dt
    if (target_n - new_vn) * un + (target_e - new_ve) * ue <= 0.0:
        return target_n, target_e, 0.0, 0.0  # reached: settle exactly instead of chattering
    # Never faster than both the target and the speed before (acceleration left over from an earlier
    # direction must not push the speed past what was asked for), nor than the limit.
    speed = math.hypot(new_vn, new_ve)
    cap = min(limits.vel_max, max(math.hypot(target_n, target_e), math.hypot(vn, ve)))
    if speed > cap:
        new_vn, new_ve = new_vn * cap / speed, new_ve * cap / speed
    return new_vn, new_ve, new_an, new_ae


def _desired_course_and_distance(state: PhysicalState, sp: Setpoint) -> tuple[float, float]:
    """Course toward a carrot on the track line (cross-track correction), and the distance left."""
    to_n, to_e = sp.target_north - state.north, sp.target_east - state.east
    distance = math.hypot(to_n, to_e)
    if sp.line_start is None or distance < 1e-6:
        return math.atan2(to_e, to_n), distance
    start_n, start_e = sp.line_start
    leg_n, leg_e = sp.target_north - start_n, sp.target_east - start_e
    leg_len = math.hypot(leg_n, leg_e)
    if leg_len < 1e-6:
        return math.atan2(to_e, to_n), distance
    un, ue = leg_n / leg_len, leg_e / leg_len
    along = (state.north - start_n) * un + (state.east - start_e) * ue
    remaining = leg_len - along
    lookahead = max(2.0, state.speed * 1.0)
    carrot = min(leg_len, along + lookahead)
    carrot_n, carrot_e = start_n + un * carrot, start_e + ue * carrot
    course = math.atan2(carrot_e - state.east, carrot_n - state.north)
    return course, (remaining if remaining > 0 else distance)


def step(
    state: PhysicalState,
    sp: Setpoint,
    limits: Limits,
    env: Environment,
    dt: float,
    noise: tuple[float, float] = (0.0, 0.0),
) -> PhysicalState:
    """Advance the vehicle by dt seconds. `noise` holds two standard normal draws for the gust process."""
    t = state.t + dt
    if not state.motors_on:
        if state.alt > 0.0:  # disarmed in the air (a kill): it falls
            climb = state.climb - GRAVITY * dt
            alt = max(0.0, state.alt + climb * dt)
            return replace(state, t=t, alt=alt, climb=climb if alt > 0 else 0.0, current_a=0.0)
        return replace(
            state,
            t=t,
            vel_north_cmd=0.0,
            vel_east_cmd=0.0,
            acc_north=0.0,
            acc_east=0.0,
            climb=0.0,
            roll=0.0,
            pitch=0.0,
            current_a=0.0,
        )

    # Vertical: a climb-rate setpoint from the altitude error, bounded, reached at a bounded acceleration.
    climb_sp = max(-sp.descent_rate_max, min(sp.climb_rate_max, ALT_GAIN * (sp.target_alt - state.alt)))
    dv = max(-VERTICAL_ACCEL * dt, min(VERTICAL_ACCEL * dt, climb_sp - state.climb))
    climb = state.climb + dv
    alt = state.alt + climb * dt
    grounded = alt <= 0.0
    if grounded:
        alt, climb = 0.0, 0.0

    # Horizontal: nothing moves on the ground.
    if grounded or not sp.horizontal:
        target_n = target_e = 0.0
    else:
        desired_course, distance = _desired_course_and_distance(state, sp)
        # A waypoint passed at speed is left at its acceptance radius: reach the corner speed there.
        braking_distance = max(0.0, distance - sp.acceptance_radius) if sp.speed_at_target > 0 else distance
        arrival = max_speed_from_distance(limits.jerk, limits.acc_hor, braking_distance, sp.speed_at_target)
        if sp.speed_at_target <= 0.0:
            arrival = min(arrival, POSITION_GAIN * distance)  # a linear zone: no limit cycle at a hold point
        speed_target = min(sp.cruise_speed, limits.vel_max, arrival)
        if distance < 0.02 and sp.speed_at_target <= 0.0:
            speed_target = 0.0
        target_n, target_e = speed_target * math.cos(desired_course), speed_target * math.sin(desired_course)
    vel_n, vel_e, acc_n, acc_e = _track_velocity(state, target_n, target_e, limits, dt)
    if grounded:
        vel_n = vel_e = acc_n = acc_e = 0.0

    # Gusts: a first-order Gauss-Markov velocity, mostly rejected by the position controller.
    if env.gust_sigma > 0.0 and not grounded:
        decay = math.exp(-dt / GUST_TIME_CONSTANT_S)
        spread = env.gust_sigma * math.sqrt(1.0 - decay * decay)
        gust_n = state.gust_north * decay + spread * noise[0]
        gust_e = state.gust_east * decay + spread * noise[1]
    else:
        gust_n = gust_e = 0.0

    # The velocity loop: e' = -P e - I z + k v, z' = e (the trajectory's acceleration is fed forward).
    lag_n, lag_e, int_n, int_e = state.lag_north, state.lag_east, state.lag_int_north, state.lag_int_east
    if limits.drag_per_s > 0.0 and not grounded:
        k, gain_p, gain_i = limits.drag_per_s, limits.vel_p, limits.vel_i
        lag_n += (-gain_p * lag_n - gain_i * int_n + k * (vel_n - lag_n)) * dt
        lag_e += (-gain_p * lag_e - gain_i * int_e + k * (vel_e - lag_e)) * dt
        int_n += lag_n * dt
        int_e += lag_e * dt
    elif grounded:
        lag_n = lag_e = int_n = int_e = 0.0
    flown_n, flown_e = vel_n - lag_n, vel_e - lag_e
    vn = flown_n + GUST_REJECTION * gust_n
    ve = flown_e + GUST_REJECTION * gust_e
    north = state.north + vn * dt
    east = state.east + ve * dt
    speed = math.hypot(flown_n, flown_e)
    course = math.atan2(flown_e, flown_n) if speed > 1e-6 else state.course

    # Heading: toward the course (or the fixed yaw) at the auto yaw rate; hold it when hovering.
    if sp.yaw is not None:
        yaw_target = sp.yaw
    elif speed > 1.0 and sp.horizontal:
        yaw_target = course
    else:
        yaw_target = state.yaw
    max_yaw = limits.yaw_rate * dt
    yaw = wrap_pi(state.yaw + max(-max_yaw, min(max_yaw, wrap_pi(yaw_target - state.yaw))))

    # Attitude from the specific force: acceleration plus drag of the air-relative velocity.
    an, ae = acc_n, acc_e
    air_n, air_e = vn - env.wind_north - gust_n, ve - env.wind_east - gust_e
    air_speed = math.hypot(air_n, air_e)
    fn = an + DRAG_PER_M * air_speed * air_n
    fe = ae + DRAG_PER_M * air_speed * air_e
    forward = fn * math.cos(yaw) + fe * math.sin(yaw)
    right = -fn * math.sin(yaw) + fe * math.cos(yaw)
    pitch = -math.atan2(forward, GRAVITY)
    roll = math.atan2(right, GRAVITY)

    tilt_cos = max(0.3, math.cos(pitch) * math.cos(roll))
    current = HOVER_CURRENT_A / tilt_cos**1.5 + CLIMB_CURRENT_A_PER_MPS * max(0.0, climb)
    if grounded and sp.target_alt <= 0.0:
        current = 1.0  # idling on the ground
    used = state.battery_used_mah + current * dt / 3.6

    return PhysicalState(
        t=t,
        north=north,
        east=east,
        alt=alt,
        vel_north_cmd=vel_n,
        vel_east_cmd=vel_e,
        lag_north=lag_n,
        lag_east=lag_e,
        lag_int_north=int_n,
        lag_int_east=int_e,
        acc_north=acc_n,
        acc_east=acc_e,
        course=course,
        climb=climb,
        yaw=yaw,
        roll=roll,
        pitch=pitch,
        gust_north=gust_n,
        gust_east=gust_e,
        battery_used_mah=used,
        current_a=current,
        motors_on=True,
    )
