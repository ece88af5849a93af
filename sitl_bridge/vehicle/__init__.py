"""The simulated vehicle as PX4's modules: commander, navigator, modes, dynamics, params. No sockets."""
