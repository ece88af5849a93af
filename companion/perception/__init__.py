"""Perception: the segmentation model, its runtimes and architectures, and a frame's cr and cl."""
