#!/bin/sh
# Deletes from the onboard install (pip --target LIB, in the Dockerfile's install stage) what `overfomo fly`
# and `overfomo plan` never load, so that the image does not carry it (docs/companion.md, "Its size"):
#   - pymavlink's generated dialects other than the ones loaded: `all` in MAVLink 2 (mavutil's default
#     dialect, which the signing router opens; MAVLINK20=1 in the image), common (our code), ardupilotmega,
#     minimal and standard; and its .xml message definitions, which only mavgen reads. MAVLink 1's `all`
#     goes too: mavutil's import of it is optional, and without it that import is faster;
#   - OpenVINO's plugins other than the CPU's (GPU, NPU, AUTO, HETERO, BATCH), the GPU's kernel tuning
#     cache, the frontends other than ONNX and IR (paddle, tensorflow, tflite, pytorch, jax, gguf), its
#     C/C++ headers, cmake files and tools (ovc, benchmark);
#   - ONNX Runtime's Python tools (quantization, transformers, the model converters), which run offline;
#   - every package's tests and type stubs;
#   - lxml, which pymavlink needs for mavgen (code generation) and DFReader's XML only, neither run onboard.
# No `strip`: it would take 28 MB more, but it breaks the libraries that auditwheel patched (numpy's OpenBLAS:
# "ELF load command address/offset not page-aligned").
# Usage: deploy/trim-onboard-lib.sh LIB
set -eu
lib=${1:?usage: trim-onboard-lib.sh LIB}
[ -d "$lib/pymavlink" ] && [ -d "$lib/openvino" ] || { echo "trim-onboard-lib: $lib is not the onboard install" >&2; exit 2; }

for version in v10 v20; do
    dialects=$lib/pymavlink/dialects/$version
    for module in "$dialects"/*.py; do
        name=$(basename "$module" .py)
        case $version/$name in
            */__init__ | */common | */ardupilotmega | */minimal | */standard | v20/all) ;;
            *) rm -f "$module" "$dialects/__pycache__/$name".*.pyc ;;
        esac
    done
    rm -f "$dialects"/*.xml
done
rm -rf "$lib"/lxml "$lib"/lxml-*.dist-info

ov=$lib/openvino
rm -f "$ov"/libs/libopenvino_intel_gpu_plugin.so "$ov"/libs/libopenvino_intel_npu_plugin.so \
    "$ov"/libs/libopenvino_auto_plugin.so "$ov"/libs/libopenvino_auto_batch_plugin.so \
    "$ov"/libs/libopenvino_hetero_plugin.so "$ov"/libs/cache.json
for frontend in paddle tensorflow tensorflow_lite pytorch jax gguf; do
    rm -f "$ov"/libs/libopenvino_${frontend}_frontend.so*
done
rm -rf "$ov"/frontend/paddle "$ov"/frontend/tensorflow "$ov"/frontend/pytorch "$ov"/frontend/jax \
    "$ov"/torch "$ov"/include "$ov"/cmake "$ov"/tools/ovc "$ov"/tools/benchmark

ort=$lib/onnxruntime
rm -rf "$ort"/quantization "$ort"/transformers "$ort"/tools "$ort"/datasets

find "$lib" -depth -type d -name tests -exec rm -rf {} +
find "$lib" -name "*.pyi" -delete
