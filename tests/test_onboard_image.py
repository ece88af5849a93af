"""The onboard image (Dockerfile, built by scripts/build_onboard_image.sh) flies a small field from inside
the container (`buildah run`) against the SITL bridge on the host, and writes its log through a mounted
folder; bad input to its entrypoint is a one-line error, exit 2, with nothing written.

Where buildah or the image is absent the tests skip and say what to install or run; under CI (CI=true),
where .ci/run builds the image first, they fail instead."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from ci_mode import missing
from sitl_fixtures import free_port, write_field
from test_onboard_install import start_bridge

IMAGE = "overfomo-companion"
# Where the docs mount the board's log folder. (While the image declared VOLUME /data, a bind mount there
# came up empty under buildah's chroot isolation; it declares none now.)
MOUNT = "/data"
# What `buildah run` itself adds to stderr when the command fails.
BUILDAH_LINE = re.compile(r"(subprocess exited with status \d+|Error: exit status \d+)$")


@pytest.fixture(scope="module")
def container():
    """A working container of the image; removed after the module."""
    if shutil.which("buildah") is None:
        missing("the onboard image test needs buildah: apt-get install buildah mmdebstrap (Debian), as root")
    if (
        subprocess.run(
            ["buildah", "inspect", "--type", "image", IMAGE], capture_output=True, timeout=60
        ).returncode
        != 0
    ):
        missing(f"no {IMAGE} image: build it with scripts/build_onboard_image.sh")
    name = subprocess.run(
        ["buildah", "from", "--pull-never", IMAGE], capture_output=True, text=True, timeout=120, check=True
    ).stdout.strip()
    yield name
    subprocess.run(["buildah", "rm", name], capture_output=True, timeout=120, check=False)


def run_in(
    container: str, *command: str, mount: Path | None = None, timeout: float = 60
) -> subprocess.CompletedProcess:
    volumes = ["--volume", f"{mount}:{MOUNT}"] if mount else []
    return subprocess.run(
        ["buildah", "run", "--isolation", "chroot", "--network", "host", *volumes, container, "--", *command],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def shared_folder(path: Path) -> Path:
    """A host folder the image's unprivileged user can write into."""
    path.mkdir(parents=True, exist_ok=True)
    path.chmod(0o777)
    return path


def assert_nothing_in_the_container(container: str) -> None:
    listing = run_in(container, "find", "/data", "-mindepth", "1")
    assert listing.returncode == 0 and listing.stdout == "", listing.stdout


@pytest.mark.slow
def test_a_flight_from_inside_the_image_writes_its_log_through_the_mount(container, tiny_model, tmp_path):
    flights = shared_folder(tmp_path / "flights")
    field = write_field(flights / "field", size_m=(10.0, 12.0))
    for part in tiny_model.parent.glob(f"{tiny_model.stem}.*"):
        shutil.copy2(part, flights / part.name)
    port = free_port()
    bridge, camera_port = start_bridge(field, port, tmp_path / "bridge.err")
    try:
        flight = run_in(
            container,
            "overfomo-fly",
            "--field",
            f"{MOUNT}/field",
            "--auto-start",
            "--no-progress",
            "--connect",
            f"udpin://0.0.0.0:{port}",
            "--camera",
            f"tcp://127.0.0.1:{camera_port}",
            "--model",
            f"{MOUNT}/{tiny_model.name}",
            "--log",
            f"{MOUNT}/flight",
            mount=flights,
            timeout=400,
        )
        assert flight.returncode == 0, flight.stderr[-3000:]
        assert flight.stdout.startswith("mission complete"), flight.stdout
        assert bridge.wait(timeout=60) == 0
    finally:
        if bridge.poll() is None:
            bridge.kill()
            bridge.wait()
    log = flights / "flight"
    assert len((log / "frames.jsonl").read_text().splitlines()) >= 5
    assert json.loads((log / "flight.json").read_text())["kind"] == "overfomo-flight"
    assert_nothing_in_the_container(container)


def test_the_image_has_the_onboard_install_only(container):
    for module in ("torch", "matplotlib", "skimage", "rasterio", "scipy"):
        assert run_in(container, "python", "-c", f"import {module}").returncode != 0, module
    assert run_in(container, "python", "-c", "import openvino, onnxruntime, mavsdk").returncode == 0
    assert run_in(container, "overfomo-fly", "--help").returncode == 0


# What deploy/trim-onboard-lib.sh leaves must still run: every backend on the shipped model, OpenVINO's CPU
# plugin (the only one kept), and pymavlink's default dialect, which the signing router's mavutil loads.
BACKENDS_IN_THE_IMAGE = """
import json
import numpy as np
import openvino
from pymavlink import mavutil
from companion.perception.model_info import DEFAULT_MODEL, read_model_info
from companion.perception.segmenter import Segmenter

link = mavutil.mavlink_connection("udpin:127.0.0.1:0")
link.close()
frame = np.random.default_rng(0).integers(0, 256, (240, 320, 3), dtype=np.uint8)
# the int8 route where the shipped model has an int8 twin (v4 has none: docs/model.md)
backends = ("onnxruntime", "openvino") + (("openvino-int8",) if read_model_info(DEFAULT_MODEL).raw.get("int8") else ())
metrics = {b: Segmenter.load(DEFAULT_MODEL, b).metrics(frame) for b in backends}
print(json.dumps({"devices": openvino.Core().available_devices, "dialect": mavutil.current_dialect, **metrics}))
"""


@pytest.mark.slow
def test_every_backend_runs_the_shipped_model_in_the_trimmed_image(container):
    result = run_in(container, "python", "-c", BACKENDS_IN_THE_IMAGE, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    found = json.loads(result.stdout.strip().splitlines()[-1])
    assert found["devices"] == ["CPU"] and found["dialect"] == "all", found
    reference = found["onnxruntime"]
    assert all(0.0 <= value <= 1.0 for value in reference), reference
    # bf16 (on AMX) or fp32 agrees with ONNX Runtime closely; int8 within what quantization costs.
    assert found["openvino"] == pytest.approx(reference, abs=0.02), found
    if "openvino-int8" in found:
        assert found["openvino-int8"] == pytest.approx(reference, abs=0.1), found


@pytest.mark.parametrize(
    "args, mounted, message",
    [
        (["--field", "/data/field"], False, "no log folder mounted"),
        (["--field", f"{MOUNT}/field", "--log", "/tmp/flight"], True, "no log folder mounted"),
        (
            [
                "--field",
                f"{MOUNT}/field",
                "--log",
                f"{MOUNT}/flight",
                "--connect",
                "serial:///dev/ttyACM7:921600",
            ],
            True,
            "no serial device /dev/ttyACM7 in the container",
        ),
        (
            ["--field", f"{MOUNT}/field", "--log", f"{MOUNT}/flight", "--camera", "/dev/video7"],
            True,
            "no camera /dev/video7 in the container",
        ),
    ],
)
def test_bad_input_to_the_entrypoint_is_one_line_and_writes_nothing(
    container, tmp_path, args, mounted, message
):
    flights = shared_folder(tmp_path / "flights")
    write_field(flights / "field", size_m=(6.0, 6.0))
    result = run_in(container, "overfomo-fly", *args, mount=flights if mounted else None)
    lines = [line for line in result.stderr.strip().splitlines() if not BUILDAH_LINE.match(line)]
    assert result.returncode == 2, result.stderr
    assert len(lines) == 1 and lines[0].startswith("overfomo fly: error: ") and message in lines[0], lines
    assert sorted(p.name for p in flights.iterdir()) == ["field"]
    assert_nothing_in_the_container(container)
