"""Real autopilots in the loop: a SITL build's process (PX4 with SIH), its ports, and the camera emulated at
the pose its own simulator reports."""

# The vehicles `overfomo sitl --autopilot` (and `overfomo evaluate --autopilot`) fly: the built-in PX4-like
# multicopter (sitl_bridge.bridge), or real PX4 SITL with its SIH simulator (sitl_bridge.autopilots.px4).
AUTOPILOTS = ("builtin", "px4-sih", "ardupilot-sitl")
