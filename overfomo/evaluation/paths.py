"""Every file an evaluation reads or writes, named in one place.

OUT/fields/NAME/                     synthetic fields (generated once, for `synth:SEED` field specs)
OUT/plans/NAME/survey-S.plan         the coverage path, one per field and nominal speed
OUT/laws/calibrated-S.toml           law files from `overfomo calibrate-law`, one per nominal speed
OUT/flights/NAME/METHOD-S/log/       the flight log (written through log.partial/)
OUT/flights/NAME/METHOD-S/score/     mosaic.tif, score.json (the flight's result), figures/, and for the
                                     flights the SSIM comparison shows, display_maps.npz (its inputs)
OUT/flights/NAME/METHOD-S/failed.json  why the last try failed (removed on success)
OUT/setup.json                       the vehicle the flights fly and how they are scored (a resumed run
                                     must keep them)
OUT/flights/NAME/METHOD-S/px4/       PX4's own folder for that flight (--autopilot px4-sih)
OUT/results.csv, results.json        every flight's row
OUT/figures/, report.md, report.html the evaluation's figures and report
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ground_tools.scoring.score import RESULT_FILE
from overfomo.evaluation.specs import FlightSpec


@dataclass(frozen=True)
class EvalPaths:
    out: Path

    def field(self, name: str) -> Path:
        return self.out / "fields" / name

    def plan(self, field_name: str, speed: float) -> Path:
        return self.out / "plans" / field_name / f"survey-{speed:g}.plan"

    def law(self, speed: float) -> Path:
        return self.out / "laws" / f"calibrated-{speed:g}.toml"

    def flight(self, spec: FlightSpec) -> Path:
        return self.out / "flights" / spec.field / spec.key

    def log(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "log"

    def score(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "score"

    def result(self, spec: FlightSpec) -> Path:
        return self.score(spec) / RESULT_FILE

    def failed(self, spec: FlightSpec) -> Path:
        return self.flight(spec) / "failed.json"

    @property
    def setup(self) -> Path:
        return self.out / "setup.json"

    @property
    def results_csv(self) -> Path:
        return self.out / "results.csv"

    @property
    def results_json(self) -> Path:
        return self.out / "results.json"

    @property
    def figures(self) -> Path:
        return self.out / "figures"
