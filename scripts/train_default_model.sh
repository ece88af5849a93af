#!/usr/bin/env bash
# Rebuild companion/models/default.{onnx,json,pt,int8.xml,int8.bin} and the calibrated law as shipped
# (docs/model.md). About 2 hours on one free CPU core of the development machine (Xeon, AVX-512, no AMX).
#
# The candidate v3 is a fine-tune of v2 (commit a6ceba5's companion/models/default.pt) on fields drawn
# at 1 cm with every size in metres (mission/synth, generator 2) and seen at the camera's GSD as the camera
# emulator renders them (mission/resample): the domain every flight flies. Needs `make venv-train`.
# Not shipped yet: with this recipe the fine-tune under-calls weed (docs/model.md, "A/B runs"); compare a run
# with v2 by `scripts/compare_checkpoints.py` (with --bias-fit-data for the weed-logit offset) before exporting.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/v3}
HELD_OUT=${2:-runs/heldout-v3}
OV=.venv/bin/overfomo

[ -f runs/default-v2.pt ] || { mkdir -p runs; git show a6ceba5:companion/models/default.pt > runs/default-v2.pt; }
# Held-out fields at 1 cm (seeds >= 1900, never trained on): validation 1900-1901, temperature and int8
# calibration 1950-1951, law 1960-1962. scripts/report_model.py reports on 1920-1921, used by nothing else.
for seed in 1900 1901 1950 1951 1960 1961 1962; do
    group=$([ "$seed" -lt 1950 ] && echo val || echo calib)
    [ -d "$HELD_OUT/$group/synthetic-$seed" ] || $OV field synth --seed "$seed" --size 20x30 --gsd 0.01 --no-progress \
        --out "$HELD_OUT/$group/synthetic-$seed"
done
$OV train --synthetic 1000-1015 --synthetic-size 20x30 --val-data "$HELD_OUT/val" --lr 3e-4 --lr-schedule cosine \
    --seed 1000 --out "$OUT" --epochs 24 --steps-per-epoch 50 --batch-size 8 --weed-focus 0.3 \
    --precision fp32 --threads 1 --init-from runs/default-v2.pt
$OV train --export "$OUT/best.pt" --out companion/models/default.onnx
$OV train --fit-temperature companion/models/default.onnx --data "$HELD_OUT/calib/synthetic-1950" --data "$HELD_OUT/calib/synthetic-1951"
$OV train --quantize companion/models/default.onnx --data "$HELD_OUT/calib/synthetic-1950" --data "$HELD_OUT/calib/synthetic-1951"
$OV calibrate-law --model companion/models/default.onnx --nominal 3 --q 1 \
    --fields "$HELD_OUT"/calib/synthetic-1960 "$HELD_OUT"/calib/synthetic-1961 "$HELD_OUT"/calib/synthetic-1962 \
    --out companion/laws/default-model-calibrated.toml
.venv/bin/python scripts/report_model.py --json runs/report-model.json
