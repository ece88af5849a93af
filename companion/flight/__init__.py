"""The flight: the app's flow, preflight, cameras, the frame pipeline, the speed adaptation, guards."""
