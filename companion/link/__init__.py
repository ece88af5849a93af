"""The link to the vehicle: MAVSDK, the state its telemetry tells, signing, mission upload, geotags."""
