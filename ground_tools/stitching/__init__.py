"""Stitching: a flight log's frames into a georeferenced orthomosaic (GeoTIFF, ground control points)."""
