"""Frame registration: the geotags corrected by matching the frames to each other."""
