"""Fixtures that several test modules share. Helpers the tests import by name live beside it:
cli_fixtures.py (the `overfomo` command in a subprocess), sitl_fixtures.py (field folders, a pymavlink GCS,
a lossy UDP relay) and ground_fixtures.py (synthetic fields, simulated flight logs).

End-to-end flights carry the `slow` mark: `make test` runs them; `pytest -m "not slow"` is the quick pass.
"""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def tiny_model(tmp_path_factory) -> Path:
    """A randomly initialised unet-tiny (torch seed 0) as NAME.onnx, NAME.json and NAME.pt: inference stays
    cheap. Its metadata's temperature is 1.5, not the default, so that a test can see it applied."""
    torch = pytest.importorskip("torch")  # the training extra; `make test` installs it
    from ground_tools.training.export import base_metadata, export_model_files
    from ground_tools.training.model import build_model

    torch.manual_seed(0)
    path = tmp_path_factory.mktemp("tiny-model") / "tiny.onnx"
    metadata = base_metadata("unet-tiny")
    metadata["temperature"] = 1.5
    export_model_files(build_model("unet-tiny"), path, metadata)
    return path


@pytest.fixture(scope="session")
def field(tmp_path_factory):
    """A 12 x 16 m synthetic field folder (seed 1) with labels, as a ground_fixtures.FieldInfo. Shared by
    the whole session, so read it only: `ground_fixtures.copy_field` gives a copy to change."""
    from ground_fixtures import synthetic_field

    return synthetic_field(tmp_path_factory.mktemp("field") / "synthetic-1", seed=1, size_m=(12.0, 16.0))


# --- the companion's flights against the lockstep bridge (test_companion_*.py) --------------------------------


@pytest.fixture(scope="module")
def workdir(tmp_path_factory, request) -> Path:
    """A test module's own folder for its flights' logs and mission files: its tests share it, and two
    modules on one worker never meet in it."""
    return tmp_path_factory.mktemp(request.path.stem)


@pytest.fixture(scope="session")
def model(tmp_path_factory) -> Path:
    """The flights' segmentation model: the excess-green ONNX graph (a 1 x 1 convolution), so that flights
    need neither the trained default model nor torch, and cr / cl still respond to the vegetation: the
    fastest stand-in there is. OVERFOMO_TEST_FLIGHT_MODEL=shipped flies the shipped model instead (its
    graph and metadata, not its calibrated law, so the flights' laws stay the tests'): the slowest
    inference a flight test meets, for a run that proves the suite does not depend on the host's speed."""
    import os
    import shutil

    from companion.perception.model_info import DEFAULT_MODEL
    from ground_tools.training.export import write_excess_green_model

    folder = tmp_path_factory.mktemp("flight-model")
    choice = os.environ.get("OVERFOMO_TEST_FLIGHT_MODEL", "excess-green")
    if choice == "shipped":
        shutil.copy(DEFAULT_MODEL, folder / "shipped.onnx")
        shutil.copy(DEFAULT_MODEL.with_suffix(".json"), folder / "shipped.json")
        return folder / "shipped.onnx"
    if choice != "excess-green":
        pytest.fail(f"OVERFOMO_TEST_FLIGHT_MODEL={choice!r}: use 'excess-green' (the default) or 'shipped'")
    return write_excess_green_model(folder / "exg.onnx")


@pytest.fixture(scope="session")
def field_dir(tmp_path_factory) -> Path:
    """The flights' field folder, mission.synth's FLIGHT_FIELD_SEED at FLIGHT_FIELD_SIZE (sitl_fixtures says
    why). Shared by the session (per xdist worker), so read it only."""
    from sitl_fixtures import FLIGHT_FIELD_SEED, FLIGHT_FIELD_SIZE

    from mission.synth import write_synthetic_field

    return write_synthetic_field(
        tmp_path_factory.mktemp("flight-field") / "field", seed=FLIGHT_FIELD_SEED, size_m=FLIGHT_FIELD_SIZE
    )
