"""Real autopilots in the loop: a SITL build's process (PX4 with SIH), its ports, and the camera emulated at
the pose its own simulator reports."""
