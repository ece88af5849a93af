"""`overfomo fly`'s command line and terminal display, without a vehicle."""

import io
import subprocess
import sys

from companion.log.display import FlightDisplay, format_status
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
    both = subprocess.run(
        [*run, "--mission", "a.plan", "--field", "F"], capture_output=True, text=True, timeout=60
    )
    for result in (none, both):
        assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1


def test_status_line_and_events_go_to_the_stream():
    record = {"speed": 3.04, "speed_cmd": 3.5, "cr": 0.21, "cl": 0.874, "G": 0.4, "mode": "MISSION"}
    line = format_status(record, frames=12, dropped=1)
    assert line == "3.0 m/s | cmd 3.50 | cr 0.21 | cl 0.87 | G +0.40 | 12 frames (1 dropped) | MISSION"
    assert "cr -" in format_status({"cr": None}, frames=0)
    assert "FALLBACK" in format_status({"fallback": "inference failed"}, frames=1)
    stream = io.StringIO()
    progress = FlightDisplay(stream=stream)
    progress.start(total=9)
    progress.mission(4, 9)
    progress.frame(record)
    progress.event("fallback", "no usable frame for 1.6 s")
    progress.close()
    text = stream.getvalue()
    assert "mission 4/9" in text and "[fallback] no usable frame" in text and "cmd 3.50" in text


def test_which_law_flies(tmp_path, caplog):
    import pytest

    from companion.flight.fly_config import law_file_for_model
    from companion.law.config import LawConfig
    from companion.law.file import load_law, save_law_config
    from companion.law.g_law import KeyPoints
    from mission.errors import UserError

    model = tmp_path / "net.onnx"
    calibrated_file = law_file_for_model(model)

    def flies(path=None, *, kind="overfomo", nominal=None, q=None):
        loaded = load_law(path, kind=kind, nominal=nominal, q=q, calibrated=calibrated_file)
        return loaded.law, loaded.source

    law, source = flies()
    assert law.kind == "overfomo" and law.key_points == KeyPoints.paper() and "paper" in source
    assert (law.nominal, law.q) == (3.0, 1.0)
    calibrated = KeyPoints(cl_points=(0.8, 0.93, 1.0))
    save_law_config(
        tmp_path / "net-law.toml",
        LawConfig(nominal=4.0, q=0.5, key_points=calibrated, calibration={"method": "measured"}),
    )
    law, source = flies()
    assert law.key_points == calibrated and "net-law.toml" in source and (law.nominal, law.q) == (4.0, 0.5)
    assert "calibrate-law" not in caplog.text
    law, _ = flies(nominal=5.0)
    assert (law.nominal, law.q) == (5.0, 0.5)  # the command line beats the file
    # ... and the calibrated default warns then: its cl points were measured at another speed
    assert "calibrated for 4 +/- 0.5 m/s, flown at 5 +/- 0.5 m/s" in caplog.text
    law, source = flies(kind="constant")
    assert law.kind == "constant" and law.nominal == 3.0 and "constant" in source
    save_law_config(tmp_path / "stc.toml", LawConfig(kind="constant", nominal=4.0, q=0.0, key_points=None))
    with pytest.raises(UserError, match="constant law"):
        flies(tmp_path / "stc.toml")
    with pytest.raises(UserError, match="does not exist"):
        flies(tmp_path / "missing.toml")
    with pytest.raises(ValueError, match="unknown law kind"):
        flies(kind="fast")  # argparse offers only the two: anything else is a caller's bug


def test_a_flight_warns_when_its_law_was_calibrated_for_another_speed(tmp_path, caplog):
    """The app's preflight goes through the one law loader, so the warning reaches a real flight."""
    from companion.flight.fly_config import law_file_for_model
    from companion.flight.preflight import check_inputs
    from companion.law.config import LawConfig
    from companion.law.file import save_law_config
    from companion.law.g_law import KeyPoints
    from mission.field import load_field_dir
    from mission.formats import write_mission
    from mission.items import build_mission
    from mission.planning import plan_coverage
    from mission.synth import write_synthetic_field

    folder = load_field_dir(write_synthetic_field(tmp_path / "field", seed=1, size_m=(12.0, 16.0)))
    mission = write_mission(
        build_mission(plan_coverage(folder.field), folder.field, nominal_speed=3.0), tmp_path / "m.plan"
    )
    model = tmp_path / "net.onnx"
    save_law_config(
        law_file_for_model(model),
        LawConfig(
            nominal=4.0,
            q=1.0,
            key_points=KeyPoints(cl_points=(0.8, 0.93, 1.0)),
            calibration={"method": "measured"},
        ),
    )
    inputs = check_inputs(
        mission=mission,
        field=None,
        law_kind="overfomo",
        law_file=None,
        calibrated_law_file=law_file_for_model(model),
        nominal=3.0,
        q=None,
        max_speed_mps=None,
        max_flight_time_s=None,
        frame_rate_hz=1.0,
    )
    assert inputs.law.law.nominal == 3.0 and "the model's law" in inputs.law.source
    assert "calibrated for 4 +/- 1 m/s, flown at 3 +/- 1 m/s" in caplog.text
    assert inputs.limits.nominal == 3.0 and len(inputs.mission.items) > 3


def test_every_flag_is_checked_before_the_model_camera_or_link(tmp_path):
    """Each bad value is a one-line error with exit 2 before anything loads or opens: the model's own line
    ("model ... runs on ...") never comes, no camera or autopilot is waited for, and nothing is written."""
    from companion.log.flight_log import METADATA_FILE

    a_file = tmp_path / "a-file"
    a_file.write_text("not a folder\n")
    earlier = tmp_path / "earlier-flight"
    earlier.mkdir()
    (earlier / METADATA_FILE).write_text("{}\n")
    cases = {
        "camera scheme": (["--camera", "ftp://x"], "unknown scheme"),
        "camera port": (["--camera", "tcp://nohostport"], "tcp://HOST:PORT"),
        "connect port": (["--connect", "udpin://0.0.0.0:x"], "is not a port"),
        "connect port range": (["--connect", "tcpout://10.0.0.2:70000"], "is not a port"),
        "log is a file": (["--log", str(a_file)], "is a file, not a folder"),
        "log holds a flight": (["--log", str(earlier)], "already holds a flight log"),
        "token alone": (["--live-view-token", "t0ken"], "needs --live-view"),
    }
    for name, (flags, message) in cases.items():
        done = subprocess.run(
            [sys.executable, "-m", "overfomo", "fly", "--mission-from-vehicle", "--no-progress", *flags],
            capture_output=True,
            text=True,
            timeout=120,
        )
        lines = done.stderr.strip().splitlines()
        assert done.returncode == 2 and len(lines) == 1 and message in lines[0], (name, done.stderr)
    assert a_file.read_text() == "not a folder\n" and sorted(p.name for p in earlier.iterdir()) == [
        METADATA_FILE
    ]
