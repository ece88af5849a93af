#!/usr/bin/env bash
# Rebuild companion/models/default.{onnx,json,pt} (v4) and the calibrated law as shipped (docs/model.md). About
# 1.5 hours on one free CPU core of the development machine (Xeon, AVX-512, no AMX).
#
# v4 is a fine-tune of v2 (commit a6ceba5's companion/models/default.pt) on fields drawn at 1 cm with every size
# in metres (mission/synth, generator 2) and seen at the camera's GSD as the camera emulator renders them
# (mission/resample): the domain every flight flies. Needs `make venv-train`. Compare a candidate with the shipped
# model by `scripts/compare_checkpoints.py` on the report fields before exporting.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/v4}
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
# v4 (shipped 2026-12-16): stage 1 = v2 + 5 x 50 unweighted steps with blur on 30 % of the crops (runs/ab/blur03),
# stage 2 = class-weighted cross-entropy (weed x3) from there; epoch 1 of stage 2 is v4 (docs/model.md).
$OV train --synthetic 1000-1015 --synthetic-size 20x30 --val-data "$HELD_OUT/val" --lr 3e-4 --lr-schedule cosine \
    --blur-probability 0.3 --seed 1000 --out "$OUT/stage1" --epochs 24 --stop-after 5 --steps-per-epoch 50 \
    --batch-size 8 --weed-focus 0.3 --precision fp32 --threads 1 --init-from runs/default-v2.pt
$OV train --synthetic 1000-1015 --synthetic-size 20x30 --val-data "$HELD_OUT/val" --lr 2e-4 --lr-schedule cosine --blur-probability 0.3 \
    --weed-focus 0.3 --class-weights 1,1,3 --seed 1001 --out "$OUT/stage2" --epochs 20 --stop-after 1 \
    --steps-per-epoch 50 --batch-size 8 --precision fp32 --threads 1 --init-from "$OUT/stage1/last.pt"
$OV train --export "$OUT/stage2/best.pt" --out companion/models/default.onnx
$OV train --fit-temperature companion/models/default.onnx --data "$HELD_OUT/calib/synthetic-1950" --data "$HELD_OUT/calib/synthetic-1951"
# No int8 twin for v4: NNCF's int8 breaks its decoder (64-89 % label agreement with fp32; docs/model.md). For a
# model it does not break: $OV train --quantize companion/models/default.onnx --data "$HELD_OUT/calib/synthetic-1950" ...
$OV calibrate-law --model companion/models/default.onnx --nominal 3 --q 1 \
    --fields "$HELD_OUT"/calib/synthetic-1960 "$HELD_OUT"/calib/synthetic-1961 "$HELD_OUT"/calib/synthetic-1962 \
    --out companion/laws/default-model-calibrated.toml
.venv/bin/python scripts/report_model.py --json runs/report-model.json
