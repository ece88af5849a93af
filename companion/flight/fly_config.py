"""What `overfomo fly` is asked to do (`FlyConfig`), and where its inputs and log are found by default.

companion.flight.app flies it; the CLI (overfomo.commands.fly) builds it from the command line.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from pathlib import Path

from companion.flight.cameras import DEFAULT_CAMERA_URL
from companion.flight.guards import GuardConfig
from companion.perception.model_info import DEFAULT_MODEL


def law_file_for_model(model: Path | None) -> Path:
    """Where a model's own law lives: NAME-law.toml beside NAME.onnx. The shipped model's
    (companion/models/default-law.toml) was chosen by flights on the WeedMap twins (README, "The paper's
    evaluation"); a model without one flies the paper's key points."""
    model = Path(model) if model is not None else DEFAULT_MODEL
    return model.with_name(f"{model.stem}-law.toml")


@dataclass(frozen=True, kw_only=True)
class FlyConfig:
    connect: str = "udpin://0.0.0.0:14540"
    camera: str = DEFAULT_CAMERA_URL
    mission: Path | None = None
    field: Path | None = None
    mission_from_vehicle: bool = False  # fly the mission the vehicle holds: plan nothing, upload nothing
    signing_key: Path | None = None  # MAVLink 2 signing, through companion.link.signing's router
    law: str = "overfomo"
    law_config: Path | None = None
    oracle_field: Path | None = (
        None  # --law oracle only (evaluation): the simulated field whose labels it reads
    )
    nominal: float | None = None  # None: the law file's, else 3 m/s
    q: float | None = None  # None: the law file's, else 1 m/s
    model: Path | None = None
    backend: str | None = None  # perception.segmenter.BACKENDS; None: the fastest installed (AUTO_ORDER)
    log_dir: Path | None = None
    auto_start: bool = False
    max_flight_time_s: float | None = None
    max_speed_mps: float | None = None  # the vehicle's limit when it does not report one
    max_home_distance_m: float = 1000.0  # a mission further than this from home is for another place
    connect_timeout_s: float = 10.0
    ready_timeout_s: float = 30.0
    camera_timeout_s: float = 5.0
    start_timeout_s: float = 600.0  # how long to wait for the pilot (or the take-off)
    end_timeout_s: float = 180.0  # after the mission: how long to wait for the landing
    link_loss_timeout_s: float = 120.0  # give up on a vehicle silent this long
    frame_rate_hz: float = 1.0
    progress: bool = True
    live_view: str | None = None  # HOST:PORT: serve the live view (companion.live.view) from the flight
    live_view_token: str | None = None  # the token its pages must present
    # the guards for real vehicles (companion.flight.guards): a stalled mission, its end, the battery
    guards: GuardConfig = dataclasses.field(default_factory=GuardConfig)  # (`field` is a field's name here)


def default_log_dir() -> Path:
    return Path("runs") / time.strftime("flight-%Y%m%d-%H%M%S")
