"""Training and export of the onboard crop/weed segmentation model (needs the `train` extra: torch, smp).

`model` builds architectures by name, `data` reads field folders (ours and WeedMap's), `augment` holds the
paper's augmentation recipe plus motion blur, `train` is the resumable loop (its `config`, the `batches` it
draws, the `tensors` it feeds, its `validation` and `checkpoints`), `export` writes ONNX plus the metadata
the onboard `companion.perception.segmenter.Segmenter` reads; `temperature` and `quantize` work on an
exported model.
"""
