#!/usr/bin/env bash
# Rebuild companion/models/default.{onnx,json,pt,int8.xml,int8.bin} and companion/models/default-law.toml as
# shipped (docs/model.md). About 80 minutes on 2 free CPU cores.
#
# The shipped model is a fine-tune: it starts from the first default model (commit 03e6f5d, trained on the
# first synthetic generator, whose 1-px grass blades no model could find) and was trained for 24 epochs of
# 60 steps on fields drawn by the current generator. Needs `make venv-train` (torch, smp, openvino, nncf).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/v2}
HELD_OUT=${2:-runs/heldout-v2}
OV=.venv/bin/overfomo

[ -f runs/first-default.pt ] || { mkdir -p runs; git show 03e6f5d:companion/models/default.pt > runs/first-default.pt; }
$OV train --synthetic 1000-1011 --synthetic-size 30x40 --lr-schedule cosine --seed 1000 --out "$OUT" \
    --epochs 24 --steps-per-epoch 60 --weed-focus 0.2 --init-from runs/first-default.pt
$OV train --export "$OUT/best.pt" --out companion/models/default.onnx

# Held-out fields (seeds >= 1000, never trained on): temperature and int8 calibration 1950-1951, law 1960-1962.
for seed in 1950 1951 1960 1961 1962; do
    [ -d "$HELD_OUT/synthetic-$seed" ] || $OV field synth --seed "$seed" --size 30x40 --gsd 0.0139 --no-progress \
        --out "$HELD_OUT/synthetic-$seed"
done
$OV train --fit-temperature companion/models/default.onnx --data "$HELD_OUT/synthetic-1950" --data "$HELD_OUT/synthetic-1951"
$OV train --quantize companion/models/default.onnx --data "$HELD_OUT/synthetic-1950" --data "$HELD_OUT/synthetic-1951"
$OV calibrate-law --model companion/models/default.onnx --nominal 3 --q 1 \
    --fields "$HELD_OUT"/synthetic-1960 "$HELD_OUT"/synthetic-1961 "$HELD_OUT"/synthetic-1962 \
    --out companion/models/default-law.toml
.venv/bin/python scripts/report_model.py --json runs/report-model.json
