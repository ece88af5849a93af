"""Calibration: the law's key points for a model (speed sweep, fit) and the model's probabilities."""
