"""The MAVLink side: the autopilot's protocol, telemetry, the mission upload state machine, UDP links."""
