"""Taking off into the mission (`--auto-start`), each autopilot its own way (companion.link.autopilot):

- PX4: arm, its take-off command, airborne, then AUTO.MISSION. PX4 disarms by itself when the take-off does
  not follow the arming soon enough (COM_DISARM_PRFLT); on a lossy link the take-off can come late, so the
  pair is tried up to three times.
- ArduPilot: arm in GUIDED, then MAV_CMD_MISSION_START, which switches to AUTO and flies the mission's
  NAV_TAKEOFF (item 1). It refuses to arm until its EKF has a position ("Arm: Need Position Estimate"), a
  few seconds after its GPS and home are there: asked again, saying why, for up to ARDUPILOT_ARM_WAIT_S.

Each returns the vehicle time it was airborne at; a refusal is the link's CommandFailed, a vehicle that
does not leave the ground a StartFailed.
"""

from __future__ import annotations

import asyncio

from companion.link.autopilot import ARDUPILOT
from companion.link.mavsdk_native import CommandFailed

AIRBORNE_WAIT_S = 60.0
ARDUPILOT_ARM_WAIT_S = 60.0


class StartFailed(Exception):
    """The vehicle took every command but did not take off."""


async def _airborne(link, pipeline) -> float | None:
    if not await pipeline.wait_until(lambda s: s.in_air, AIRBORNE_WAIT_S):
        raise StartFailed(f"the vehicle did not take off within {AIRBORNE_WAIT_S:.0f} s")
    return link.vehicle_time


async def take_off_px4(link, pipeline, events) -> float | None:
    for attempt in range(1, 4):
        events("arm", "arming")
        await pipeline.while_awaiting(link.arm())
        events("takeoff", "taking off")
        try:
            await pipeline.while_awaiting(link.takeoff())
            break
        except CommandFailed as exc:
            if attempt == 3 or link.state.in_air:
                raise
            events("takeoff_retry", f"take-off refused ({exc.result}); arming again")
    airborne_t = await _airborne(link, pipeline)
    events("mission_start", "starting the mission (AUTO.MISSION)")
    await pipeline.while_awaiting(link.start_mission())
    return airborne_t


async def take_off_ardupilot(link, pipeline, events) -> float | None:
    loop = asyncio.get_running_loop()
    deadline = loop.time() + ARDUPILOT_ARM_WAIT_S
    while True:
        try:
            events("arm", "arming in GUIDED")
            await pipeline.while_awaiting(link.arm_into_mission())
            break
        except CommandFailed as exc:
            if link.state.armed or loop.time() > deadline:
                raise
            said = link.state.status_texts[-1] if link.state.status_texts else "nothing"
            events("arm_retry", f"arming refused ({exc.result}; the vehicle said: {said}); trying again")
            await pipeline.while_awaiting(asyncio.sleep(2.0))
    events("mission_start", "mission started (MAV_CMD_MISSION_START: AUTO, taking off)")
    return await _airborne(link, pipeline)


def take_off_for(autopilot: str | None):
    return take_off_ardupilot if autopilot == ARDUPILOT else take_off_px4
