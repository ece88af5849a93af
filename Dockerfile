# The onboard runtime: `overfomo fly` on a companion computer (x86-64 or arm64 Linux: Jetson, Raspberry Pi,
# any board with Docker). No torch: inference is ONNX Runtime. Build and run (see docs/companion.md):
#
#   docker build -t overfomo-companion .
#   docker run --rm --network host --device /dev/ttyACM0 --device /dev/video0 -v "$PWD/flights:/data" \
#       overfomo-companion --connect serial:///dev/ttyACM0:921600 --camera /dev/video0 \
#       --mission /data/survey.plan --log /data/flight-001
#
# BASE: any Debian bookworm image with Python 3.11 as `python`, with pip or without (the install stage then
# takes Debian's); scripts/build_onboard_image.sh substitutes a local one, without pip, where Docker Hub cannot
# be reached. What the image holds, and what it leaves out to stay small: docs/companion.md, "Its size".
ARG BASE=python:3.11-slim-bookworm
FROM ${BASE} AS runtime

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    MAVLINK20=1

# libgomp1: ONNX Runtime's OpenMP; libglib2.0-0: OpenCV's video I/O; v4l-utils: to inspect cameras on a board.
RUN apt-get update \
    && apt-get install -y --no-install-recommends libgomp1 libglib2.0-0 v4l-utils \
    && apt-get clean \
    && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin

# The install happens in a stage of its own, so that the image keeps the installed package only: not the
# source, not pip's build folder (each a second copy of the 80 MB of shipped models).
FROM runtime AS install
# Debian's pip where the base has none (the local base): only this stage has it, not the image.
RUN python -m pip --version >/dev/null 2>&1 \
    || { apt-get update && apt-get install -y --no-install-recommends python3-pip; }
WORKDIR /src
COPY pyproject.toml README.md LICENSE ./
COPY overfomo ./overfomo
COPY mission ./mission
COPY companion ./companion
COPY sitl_bridge ./sitl_bridge
COPY ground_tools ./ground_tools
COPY deploy/trim-onboard-lib.sh /usr/local/bin/
# The onboard install only (no simulator, ground tools or training stack). openvino runs the shipped model (bf16
# on AMX, else fp32; an int8 twin where the model has one, `overfomo fly --backend openvino-int8`); nncf, which
# makes int8 twins, stays out. The model's .pt is for torch, which
# the image does not have. deploy/trim-onboard-lib.sh then deletes what the onboard commands never load.
ENV PYTHONPATH=/opt/overfomo/lib
RUN python -m pip install --target /opt/overfomo/lib ".[onboard]" "openvino>=2024.0" \
    && find /opt/overfomo/lib -name "*.pt" -path "*/companion/models/*" -delete \
    && trim-onboard-lib.sh /opt/overfomo/lib \
    && python -c "import mavsdk, onnxruntime, openvino, cv2; from pymavlink import mavutil; print('mavsdk', mavsdk.__version__, 'onnxruntime', onnxruntime.__version__, 'openvino on', openvino.Core().available_devices)" \
    && for heavy in torch matplotlib skimage rasterio scipy; do \
         ! python -c "import $heavy" 2>/dev/null || { echo "$heavy must not be in the onboard image" >&2; exit 1; }; \
       done

FROM runtime
COPY --from=install /opt/overfomo/lib /opt/overfomo/lib
ENV PYTHONPATH=/opt/overfomo/lib \
    PATH=/opt/overfomo/lib/bin:$PATH

# The entrypoint checks what only a container can get wrong (no log folder mounted, a --device not passed in).
COPY deploy/entrypoint.sh /usr/local/bin/overfomo-fly

# Not root: the flight log belongs to the user; video and dialout give the camera and the autopilot's serial port.
# No VOLUME: an anonymous volume would take a log that nobody mounted and lose it with `docker run --rm`, and
# under buildah's chroot isolation it hid a bind mount onto /data. The entrypoint asks for a mount instead.
RUN useradd --create-home --groups video,dialout overfomo \
    && mkdir /data && chown overfomo /data
USER overfomo
WORKDIR /data

# MAVLink from the autopilot or a telemetry router (udpin://0.0.0.0:14540).
EXPOSE 14540/udp

ENTRYPOINT ["overfomo-fly"]
CMD ["--help"]
