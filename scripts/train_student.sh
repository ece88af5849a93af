#!/usr/bin/env bash
# The CPU student (issue #27, docs/model.md "A CPU student distilled from v4"): unet-mobilenet-v2 from random
# weights, distilled from v4 (companion/models/default.pt) on synthetic fields drawn in memory, on one thread
# at nice 19, so that the rest of the machine keeps its cores. About 75 s an epoch beside other work on an AMD
# EPYC of family 26; --max-minutes stops it after the last epoch that fits, and `scripts/train_student.sh OUT
# --resume` goes on from OUT/last.pt. Then its temperature, its int8 twin and its numbers:
#     .venv/bin/overfomo train --export OUT/best.pt --out student.onnx
#     .venv/bin/overfomo train --fit-temperature student.onnx --synthetic 1900-1901
#     .venv/bin/overfomo train --quantize student.onnx --synthetic 1950-1951
#     .venv/bin/python scripts/report_model.py --model student.onnx
#     .venv/bin/python benchmarks/bench_inference.py --model student.onnx --against companion/models/default.onnx
# Needs `make venv-train`.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-runs/student}
shift || true
exec nice -n 19 .venv/bin/overfomo train --synthetic 1000-1011 --val-synthetic 1900-1901 \
    --architecture unet-mobilenet-v2 --teacher companion/models/default.pt \
    --distill-temperature 2 --distill-weight 0.7 --class-weights 1,1,3 --ema 0.995 \
    --lr 1e-3 --lr-schedule cosine --blur-probability 0.5 --weed-focus 0.3 \
    --epochs 60 --steps-per-epoch 100 --batch-size 8 --crop 256 --precision bf16 --threads 1 \
    --max-minutes "${MAX_MINUTES:-130}" --out "$OUT" --no-progress "$@"
