"""`overfomo fly`'s command line and terminal display, without a vehicle."""

import io
import subprocess
import sys

from companion.progress import Progress, format_status
from mission.frame_stream import DEFAULT_CAMERA_URL
from overfomo.cli import build_parser


def test_defaults_find_the_simulator_with_no_flag():
    from sitl_bridge.bridge import DEFAULT_MAVLINK_URL

    args = build_parser().parse_args(["fly", "--field", "F"])
    assert args.camera == DEFAULT_CAMERA_URL
    # the bridge sends to 127.0.0.1:PORT, the companion listens on PORT
    assert DEFAULT_MAVLINK_URL.rsplit(":", 1)[1] == args.connect.rsplit(":", 1)[1]
    assert args.connect.startswith("udpin://") and DEFAULT_MAVLINK_URL.startswith("udpout://127.0.0.1")
    assert args.law == "overfomo" and args.nominal is None and not args.auto_start


def test_mission_or_field_is_required_and_exclusive():
    run = [sys.executable, "-m", "overfomo", "fly"]
    none = subprocess.run(run, capture_output=True, text=True, timeout=60)
    both = subprocess.run([*run, "--mission", "a.plan", "--field", "F"], capture_output=True, text=True, timeout=60)
    for result in (none, both):
        assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1


def test_status_line_and_events_go_to_the_stream():
    record = {"speed": 3.04, "speed_cmd": 3.5, "cr": 0.21, "cl": 0.874, "G": 0.4, "mode": "MISSION"}
    line = format_status(record, frames=12, dropped=1)
    assert line == "3.0 m/s | cmd 3.50 | cr 0.21 | cl 0.87 | G +0.40 | 12 frames (1 dropped) | MISSION"
    assert "cr -" in format_status({"cr": None}, frames=0)
    assert "FALLBACK" in format_status({"fallback": "inference failed"}, frames=1)
    stream = io.StringIO()
    progress = Progress(stream=stream)
    progress.start(total=9)
    progress.mission(4, 9)
    progress.frame(record)
    progress.event("fallback", "no usable frame for 1.6 s")
    progress.close()
    text = stream.getvalue()
    assert "mission 4/9" in text and "[fallback] no usable frame" in text and "cmd 3.50" in text


def test_which_law_flies(tmp_path):
    import pytest

    from companion.app import FlyConfig, build_law
    from companion.speed_law import KeyPoints, LawConfig, save_law_config
    from mission.errors import UserError

    model = tmp_path / "net.onnx"
    law, source = build_law(FlyConfig(model=model))
    assert law.kind == "overfomo" and law.key_points == KeyPoints.paper() and "paper" in source
    assert (law.nominal, law.q) == (3.0, 1.0)
    calibrated = KeyPoints(cl_points=(0.8, 0.93, 1.0))
    save_law_config(tmp_path / "net-law.toml", LawConfig(nominal=4.0, q=0.5, key_points=calibrated,
                                                          calibration={"method": "blur sweep"}))
    law, source = build_law(FlyConfig(model=model))
    assert law.key_points == calibrated and "net-law.toml" in source and (law.nominal, law.q) == (4.0, 0.5)
    law, _ = build_law(FlyConfig(model=model, nominal=5.0))
    assert (law.nominal, law.q) == (5.0, 0.5)  # the command line beats the file
    law, source = build_law(FlyConfig(model=model, law="constant"))
    assert law.kind == "constant" and law.nominal == 3.0 and "constant" in source
    save_law_config(tmp_path / "stc.toml", LawConfig(kind="constant", nominal=4.0, q=0.0, key_points=None))
    with pytest.raises(UserError, match="constant law"):
        build_law(FlyConfig(model=model, law_config=tmp_path / "stc.toml"))
    with pytest.raises(UserError, match="does not exist"):
        build_law(FlyConfig(model=model, law_config=tmp_path / "missing.toml"))
