#!/usr/bin/env bash
# Rebuild companion/models/default.{onnx,json,pt} and companion/laws/default-model-all-frames.toml exactly as shipped (docs/model.md).
# The shipped run was resumed four times (its schedule and loss were changed between segments); each line
# below is one segment, ending at the epoch where that segment ended. About 50 minutes on 2 free CPU cores.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/default}
HELD_OUT=${2:-runs/heldout}
train() { .venv/bin/overfomo train --synthetic 1000-1011 --synthetic-size 30x40 --lr-schedule cosine \
    --seed 1000 --out "$OUT" "$@"; }

train --epochs 18 --steps-per-epoch 60 --loss ce+dice --weed-focus 0.3 --stop-after 1
train --epochs 6 --steps-per-epoch 40 --loss ce+dice --weed-focus 0.3 --stop-after 3 --resume
train --epochs 6 --steps-per-epoch 40 --loss ce --weed-focus 0.1 --stop-after 4 --resume
train --epochs 12 --steps-per-epoch 40 --loss ce --weed-focus 0.1 --stop-after 6 --resume
train --epochs 9 --steps-per-epoch 40 --loss ce --weed-focus 0.1 --resume
.venv/bin/overfomo train --export "$OUT/best.pt" --out companion/models/default.onnx

# Held-out fields (seeds >= 1000, never trained on): temperature 1950-1951, law 1960-1962.
for seed in 1950 1951; do
    [ -d "$HELD_OUT/temperature/synthetic-$seed" ] || .venv/bin/overfomo field synth --seed "$seed" --size 30x40 \
        --gsd 0.0139 --no-progress --out "$HELD_OUT/temperature/synthetic-$seed"
done
for seed in 1960 1961 1962; do
    [ -d "$HELD_OUT/law/synthetic-$seed" ] || .venv/bin/overfomo field synth --seed "$seed" --size 30x40 \
        --gsd 0.0139 --no-progress --out "$HELD_OUT/law/synthetic-$seed"
done
.venv/bin/overfomo train --fit-temperature companion/models/default.onnx --data "$HELD_OUT/temperature"
.venv/bin/overfomo calibrate-law --model companion/models/default.onnx --nominal 3 --q 1 \
    --fields "$HELD_OUT"/law/synthetic-1960 "$HELD_OUT"/law/synthetic-1961 "$HELD_OUT"/law/synthetic-1962 \
    --out companion/laws/default-model-all-frames.toml
.venv/bin/python scripts/report_model.py
