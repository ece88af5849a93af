#!/usr/bin/env bash
# Train the segmentation model on a lent CUDA GPU (the device tool's machine: PyTorch, timm and OpenCV
# installed, nothing reachable) and bring the weights back. Three steps, each a subcommand:
#
#   scripts/train_on_gpu.sh prepare           # here: the wheels the GPU machine lacks, into .whl/ (git-ignored)
#   device run, carry [".whl"], timeout_s 540:
#       bash scripts/train_on_gpu.sh train    # there: train from the shipped model, pack the best weights
#                                             # (fp16, in parts under the size limit of what comes back) into $OUT
#   scripts/train_on_gpu.sh collect FILES_AT  # here: join them into runs/gpu/best.pt and export runs/gpu/model.onnx
#
# Then compare with the shipped model on the report fields before shipping it (docs/model.md):
#   .venv/bin/python scripts/compare_checkpoints.py companion/models/default.pt runs/gpu/best.pt --blur 1 5 9
#
# The recipe is the CPU one (weighted cross-entropy, weed x3; 30 % blurred and 30 % weed-centred crops; an EMA of
# the weights) with batch 32 in bf16 and fields drawn in memory (no rasterio there). TRAIN_MINUTES bounds the
# training (default 5.5: the device time of a session is 15 minutes, a machine's start 1-2 of them); the
# schedule spans EPOCHS x STEPS (12 x 500) steps. A dry run on this machine's CPU checks the script before
# device time is spent:  DEVICE=cpu PYTHON=.venv/bin/python EPOCHS=1 STEPS=2 BATCH=2 SEEDS=1000-1001 SIZE=4x4 \
#             OUT=/tmp/gpu-dry bash scripts/train_on_gpu.sh train
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
WHEELS=.whl
PARTS=best-fp16.pt.part-

prepare() {
    grep -qx "/$WHEELS/" .git/info/exclude 2>/dev/null || echo "/$WHEELS/" >> .git/info/exclude
    # The GPU machine's Python is 3.12; segmentation_models_pytorch is pure Python, pyproj and affine are
    # what mission/ imports (geodesy, resampling). Its own torch, timm, numpy and OpenCV are used as they are.
    python3 -m pip download --no-deps --only-binary=:all: --python-version 3.12 --implementation cp \
        --platform manylinux_2_28_x86_64 --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 \
        -d "$WHEELS" segmentation_models_pytorch==0.6.0 pyproj affine
    du -sh "$WHEELS"
}

train() {
    : "${OUT:?OUT is the folder whose files come back (the device tool sets it)}"
    if [ -d "$WHEELS" ]; then
        "$PYTHON" -m pip install -q --no-index --no-deps --no-compile --no-cache-dir --upgrade \
            --target /tmp/site "$WHEELS"/*.whl
        export PYTHONPATH=/tmp/site
    fi
    export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}" PYTHONUNBUFFERED=1
    local run=${RUN:-/tmp/gpu-run} status=0
    rm -rf "$run"
    nvidia-smi --query-gpu=name,memory.total --format=csv,noheader > "$OUT/gpu.txt" 2>&1 || true
    "$PYTHON" -m overfomo train --synthetic "${SEEDS:-1000-1063}" --synthetic-size "${SIZE:-20x30}" \
        --val-synthetic 1900-1901 --device "${DEVICE:-cuda}" --workers "${WORKERS:-14}" --precision bf16 \
        --batch-size "${BATCH:-32}" --epochs "${EPOCHS:-12}" --steps-per-epoch "${STEPS:-500}" \
        --lr "${LR:-5e-4}" --lr-schedule cosine --class-weights 1,1,3 --blur-probability 0.3 --weed-focus 0.3 \
        --ema "${EMA:-0.998}" --seed 1008 --init-from companion/models/default.pt \
        --max-minutes "${TRAIN_MINUTES:-5.5}" --out "$run" --no-progress 2>&1 | tee "$OUT/train.log" \
        || status=$?
    cp "$run/history.jsonl" "$OUT/" 2>/dev/null || true
    # best.pt's weights in fp16 (export casts them back), cut into parts under the 16 MiB limit per file
    "$PYTHON" - "$run/best.pt" "$OUT/best-fp16.pt" <<'EOF'
import sys

import torch

checkpoint = torch.load(sys.argv[1], map_location="cpu", weights_only=False)
checkpoint["model"] = {k: v.half() if v.is_floating_point() else v for k, v in checkpoint["model"].items()}
torch.save(checkpoint, sys.argv[2])
EOF
    split -b 12M "$OUT/best-fp16.pt" "$OUT/$PARTS" && rm "$OUT/best-fp16.pt"
    ls -l "$OUT"
    return "$status"
}

collect() {
    local files_at=${1:?usage: scripts/train_on_gpu.sh collect FILES_AT, the folder the device reply names files_at}
    local target=runs/gpu
    mkdir -p "$target"
    [ -e "$target/best.pt" ] && { echo "$target/best.pt exists; move it away first" >&2; exit 2; }
    cat "$files_at/$PARTS"* > "$target/best.pt"
    cp "$files_at"/history.jsonl "$files_at"/train.log "$target/" 2>/dev/null || true
    .venv/bin/overfomo train --export "$target/best.pt" --out "$target/model.onnx"
}

case "${1:-}" in
    prepare) prepare ;;
    train) train ;;
    collect) collect "${2:-}" ;;
    *) echo "usage: scripts/train_on_gpu.sh prepare | train | collect FILES_AT" >&2; exit 2 ;;
esac
