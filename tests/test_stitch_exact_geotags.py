"""A log that states its geotags exact (`gnss.sigma_m` 0, or under half a ground pixel as the simulator
without GNSS noise states them) is stitched without registration; a coarser stated accuracy, or an explicit
--gnss-sigma, registers. The companion writes what the vehicle states."""

import shutil

import pytest
from ground_fixtures import degrade_geotags, write_flight

from ground_tools.stitching.stitch import geotags_exact_in_log, stitch_log


@pytest.fixture(scope="module")
def exact_log(field, tmp_path_factory):
    return write_flight(
        tmp_path_factory.mktemp("flight") / "log",
        field,
        speed=2.0,
        blur=False,
        metadata={"gnss": {"sigma_m": 0.0, "source": "GPS_RAW_INT.h_acc"}},
    )


def test_a_log_stating_exact_geotags_is_not_registered(exact_log):
    result = stitch_log(exact_log)
    assert result.registration is None
    plain = stitch_log(exact_log, register=False)
    assert [p for _, p in result.placements] == [p for _, p in plain.placements]


def test_a_stated_accuracy_or_an_explicit_sigma_registers(exact_log, tmp_path):
    # The same log with geotags off by a little, its metadata still saying exact: only --gnss-sigma registers.
    noisy = degrade_geotags(shutil.copytree(exact_log, tmp_path / "log"), sigma_m=0.3, seed=4)
    assert stitch_log(noisy).registration is None
    assert stitch_log(noisy, gnss_sigma_m=0.3).registration is not None


@pytest.mark.parametrize(
    "metadata, exact",
    [
        ({"gnss": {"sigma_m": 0}}, True),
        ({"gnss": {"sigma_m": 0.001}}, True),
        ({"gnss": {"sigma_m": 0.007}}, False),
        ({"gnss": {"sigma_m": 1.5}}, False),
        ({"gnss": {}}, False),
        ({}, False),
        ({"gnss": {"sigma_m": None}}, False),
        ({"gnss": {"sigma_m": False}}, False),
        ({"gnss": {"sigma_m": -1}}, False),
        ({"gnss": "exact"}, False),
    ],
)
def test_only_a_stated_sub_pixel_accuracy_means_exact(metadata, exact):
    assert geotags_exact_in_log(metadata, gsd_m=0.0139) is exact


@pytest.mark.parametrize(
    "fields, accuracy",
    [
        ({"fix_type": 3, "h_acc": 1500}, 1.5),
        ({"fix_type": 6, "h_acc": 1}, 0.001),
        ({"fix_type": 3, "h_acc": 0}, None),  # the extension's default: the receiver did not say
        ({"fix_type": 1, "h_acc": 800}, None),
        ({"fix_type": 3}, None),
    ],
)
def test_the_companion_reads_the_stated_accuracy_from_gps_raw_int(fields, accuracy):
    from companion.link.vehicle_state import gnss_accuracy_m

    assert gnss_accuracy_m(fields) == accuracy


def test_flight_json_carries_the_stated_accuracy_only_when_there_is_one():
    from companion.log.metadata import gnss_metadata

    assert gnss_metadata(0.001) == {"gnss": {"sigma_m": 0.001, "source": "GPS_RAW_INT.h_acc"}}
    assert geotags_exact_in_log(gnss_metadata(0.001), gsd_m=0.0139)  # the simulator without noise
    assert not geotags_exact_in_log(gnss_metadata(3.0), gsd_m=0.0139)
    assert gnss_metadata(None) == {} and gnss_metadata(float("nan")) == {}
