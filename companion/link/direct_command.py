"""A COMMAND_LONG through MAVSDK's MavlinkDirect (which retransmits it until a final ack), for the commands
MAVSDK's plugins do not offer: MAV_CMD_SET_MESSAGE_INTERVAL on ArduPilot's link, MAV_CMD_DO_SET_MODE to
GUIDED, MAV_CMD_MISSION_START. Bounded; anything but MAV_RESULT_ACCEPTED is a CommandFailed."""

from __future__ import annotations

import json

from pymavlink.dialects.v20 import common as mavlink

from companion.link.mavsdk_native import CommandFailed, NativeCalls


async def command_long(
    native: NativeCalls,
    direct,
    target: tuple[int, int] | None,
    command: int,
    *params: float,
    timeout_s: float,
) -> None:
    """`command` with up to 7 params to `target` (system, component), through the MavlinkDirect plugin."""
    from mavsdk.plugins.mavlink_direct import MavlinkMessage

    name = mavlink.enums["MAV_CMD"][command].name
    if target is None:
        raise CommandFailed(name, "no autopilot heard yet")
    values = [float(p) for p in params] + [0.0] * (7 - len(params))
    fields = {
        "target_system": target[0],
        "target_component": target[1],
        "command": int(command),
        "confirmation": 0,
        **{f"param{i + 1}": value for i, value in enumerate(values)},
    }
    message = MavlinkMessage(
        message_name="COMMAND_LONG",
        target_system_id=target[0],
        target_component_id=target[1],
        fields_json=json.dumps(fields),
    )
    try:
        ack = await native.blocking(direct.send_command, message, timeout_s=timeout_s + 1.0)
    except TimeoutError:
        raise CommandFailed(name, f"no answer within {timeout_s:.0f} s") from None
    except Exception as exc:  # noqa: BLE001 - MavlinkDirectError: no final ack
        raise CommandFailed(name, str(getattr(exc, "_result", exc))) from None
    result = int(json.loads(ack.fields_json).get("result", -1))
    if result != mavlink.MAV_RESULT_ACCEPTED:
        entry = mavlink.enums["MAV_RESULT"].get(result)
        raise CommandFailed(name, entry.name if entry is not None else str(result))
