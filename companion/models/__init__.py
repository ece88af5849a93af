"""The shipped default segmentation model (ONNX + metadata + torch weights) and its calibrated law."""
