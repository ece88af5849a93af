"""Scoring: a mosaic (or each frame) against its field: grid, metrics, tiled segmentation."""
