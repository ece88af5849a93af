# The onboard runtime: `overfomo fly` on a companion computer (x86-64 or arm64 Linux: Jetson, Raspberry Pi,
# any board with Docker). No torch: inference is ONNX Runtime. Build and run (see docs/companion.md):
#
#   docker build -t overfomo-companion .
#   docker run --rm --network host --device /dev/ttyACM0 --device /dev/video0 -v "$PWD/flights:/data" \
#       overfomo-companion --connect serial:///dev/ttyACM0:921600 --camera /dev/video0 \
#       --mission /data/survey.plan --log /data/flight-001
#
FROM python:3.11-slim-bookworm

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    MAVLINK20=1

# libgomp1: ONNX Runtime's OpenMP; libglib2.0-0: OpenCV's video I/O; v4l-utils: to inspect cameras on a board.
RUN apt-get update \
    && apt-get install -y --no-install-recommends libgomp1 libglib2.0-0 v4l-utils \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/overfomo
# Dependencies first, so that a code change does not reinstall them.
COPY pyproject.toml README.md LICENSE ./
COPY overfomo ./overfomo
COPY mission ./mission
COPY companion ./companion
COPY sitl_bridge ./sitl_bridge
COPY ground_tools ./ground_tools
# openvino runs the shipped int8 model (`overfomo fly --backend openvino-int8`); nncf, which makes it, stays out.
RUN pip install . "openvino>=2024.0" \
    && python -c "import mavsdk, onnxruntime, openvino, cv2; print('mavsdk', mavsdk.__version__, 'onnxruntime', onnxruntime.__version__)" \
    && ! python -c "import torch" 2>/dev/null

# Not root: the flight log belongs to the user; video and dialout give the camera and the autopilot's serial port.
RUN useradd --create-home --groups video,dialout overfomo \
    && mkdir /data && chown overfomo /data
USER overfomo
WORKDIR /data
VOLUME /data

# MAVLink from the autopilot or a telemetry router (udpin://0.0.0.0:14540).
EXPOSE 14540/udp

ENTRYPOINT ["overfomo", "fly"]
CMD ["--help"]
