"""How a flight ends (companion.flight.outcome): the state machine on its own, no sockets, explicit times."""

from dataclasses import replace

import pytest

from companion.flight.outcome import (
    CAMERA_ENDED,
    EXIT_ABORTED,
    EXIT_OK,
    FINISH,
    FLY_ON,
    RESUME,
    RETURN,
    FlightOutcome,
    OutcomeRules,
    VehicleView,
)

SURVEYING = VehicleView(
    connected=True,
    in_air=True,
    armed=True,
    mode="MISSION",
    reboot_pending=False,
    mission_started=True,
    mission_finished=False,
)


def machine(**rules) -> FlightOutcome:
    return FlightOutcome(OutcomeRules(**{"auto_start": True, **rules}))


def test_surveying_flies_on():
    outcome = machine()
    assert [outcome.step(SURVEYING, t).action for t in (0.0, 1.0, 500.0)] == [FLY_ON] * 3


def test_mission_end_sends_a_loitering_vehicle_home_then_completes_when_it_lands():
    outcome = machine()
    loitering = replace(SURVEYING, mission_finished=True, mode="HOLD")
    verdict = outcome.step(loitering, 10.0)
    assert (verdict.action, verdict.reason) == (RETURN, "mission finished")
    assert outcome.step(replace(loitering, mode="RETURN_TO_LAUNCH"), 11.0).action == FLY_ON
    landed = outcome.step(replace(loitering, mode="RETURN_TO_LAUNCH", in_air=False), 40.0)
    assert (landed.action, landed.outcome, landed.exit_code) == (FINISH, "mission complete", EXIT_OK)


def test_a_landing_never_seen_still_completes_after_the_end_timeout():
    outcome = machine(end_timeout_s=30.0)
    returning = replace(SURVEYING, mission_finished=True, mode="RETURN_TO_LAUNCH")
    assert outcome.step(returning, 0.0).action == FLY_ON
    assert outcome.step(returning, 29.0).action == FLY_ON
    verdict = outcome.step(returning, 31.0)
    assert (verdict.outcome, verdict.exit_code) == ("mission complete; the landing was not seen", EXIT_OK)


def test_without_auto_start_the_mission_end_is_the_end():
    verdict = machine(auto_start=False).step(replace(SURVEYING, mission_finished=True, mode="HOLD"), 0.0)
    assert (verdict.action, verdict.exit_code) == (FINISH, EXIT_OK)


def test_a_return_before_the_mission_end_is_an_abort_that_names_why():
    outcome = machine()
    returning = replace(SURVEYING, mode="RETURN_TO_LAUNCH", return_reason="flight-time budget")
    assert outcome.step(returning, 0.0).action == FLY_ON
    verdict = outcome.step(replace(returning, in_air=False), 5.0)
    assert verdict.exit_code == EXIT_ABORTED
    assert verdict.outcome == "the vehicle returned and landed before the mission's end (flight-time budget)"


def test_landed_and_disarmed_mid_mission_is_debounced():
    outcome = machine(landed_debounce_s=2.0)
    down = replace(SURVEYING, in_air=False, armed=False, mode="HOLD")
    assert outcome.step(down, 10.0).action == FLY_ON
    assert outcome.step(down, 11.5).action == FLY_ON
    assert (
        outcome.step(SURVEYING, 11.8).action == FLY_ON
    )  # it was an autopilot restart: the count starts over
    assert outcome.step(down, 12.0).action == FLY_ON
    verdict = outcome.step(down, 14.5)
    assert (verdict.outcome, verdict.exit_code) == (
        "the vehicle landed and disarmed before the mission's end",
        EXIT_ABORTED,
    )


def test_link_loss_is_given_up_on_only_after_its_timeout_and_a_return_resets_it():
    outcome = machine(link_loss_timeout_s=120.0)
    silent = replace(SURVEYING, connected=False)
    assert outcome.step(silent, 0.0).action == FLY_ON
    assert outcome.step(silent, 119.0).action == FLY_ON
    assert outcome.step(SURVEYING, 119.5).action == FLY_ON  # back: the count starts over
    assert outcome.step(silent, 200.0).action == FLY_ON
    verdict = outcome.step(silent, 320.5)
    assert (verdict.outcome, verdict.exit_code) == ("the vehicle was silent for 120 s", EXIT_ABORTED)


def test_a_restart_asks_for_a_resume_until_it_is_done():
    outcome = machine()
    rebooted = replace(SURVEYING, reboot_pending=True, mission_started=False, in_air=True)
    assert outcome.step(rebooted, 0.0).action == RESUME
    outcome.resumed()
    assert outcome.step(replace(rebooted, reboot_pending=False), 1.0).action == FLY_ON


@pytest.mark.parametrize(
    "after,expected",
    [
        (replace(SURVEYING, mission_finished=True), "mission complete (without the camera)"),
        (replace(SURVEYING, in_air=False), "the vehicle landed"),
    ],
)
def test_after_the_camera_ends_the_flight_ends_with_the_mission_or_the_landing(after, expected):
    outcome = machine()
    assert outcome.step(replace(SURVEYING, camera_ended=True), 0.0).action == CAMERA_ENDED
    assert outcome.step(replace(SURVEYING, camera_ended=True, connected=False), 1.0).action == FLY_ON
    verdict = outcome.step(after, 2.0)
    assert (verdict.outcome, verdict.exit_code) == (expected, EXIT_ABORTED)


def test_after_the_camera_ends_a_mission_that_drags_on_is_given_up():
    outcome = machine(end_timeout_s=60.0)
    outcome.step(replace(SURVEYING, camera_ended=True), 0.0)
    assert outcome.step(SURVEYING, 59.0).action == FLY_ON
    verdict = outcome.step(SURVEYING, 61.0)
    assert verdict.outcome == "the camera stopped and the mission did not end in time"
