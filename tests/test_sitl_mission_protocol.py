"""The vehicle side of the mission protocol as a pure state machine: messages in, messages out."""

from __future__ import annotations

import os

import numpy as np

os.environ["MAVLINK20"] = "1"

from pymavlink.dialects.v20 import common as mavlink

from sitl_bridge.protocol.mission import MissionTransfer

MISSION_ACCEPTED = mavlink.MAV_MISSION_ACCEPTED
MISSION_INVALID_SEQUENCE = mavlink.MAV_MISSION_INVALID_SEQUENCE
TYPE_MISSION, TYPE_FENCE = mavlink.MAV_MISSION_TYPE_MISSION, mavlink.MAV_MISSION_TYPE_FENCE
RELATIVE_ALT_INT, WAYPOINT = mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT, mavlink.MAV_CMD_NAV_WAYPOINT

GCS = mavlink.MAVLink(None, srcSystem=255, srcComponent=190)
OTHER_GCS = mavlink.MAVLink(None, srcSystem=254, srcComponent=190)


def wire(msg, sender=GCS):
    """Through real MAVLink 2 bytes, so the message carries its sender as from a socket."""
    parser = mavlink.MAVLink(None)
    return parser.parse_buffer(msg.pack(sender))[0]


def item(seq: int, mission_type: int = TYPE_MISSION, lat: float = 50.6, lon: float = 9.0):
    return wire(
        mavlink.MAVLink_mission_item_int_message(
            1,
            1,
            seq,
            RELATIVE_ALT_INT,
            WAYPOINT,
            0,
            1,
            0.0,
            2.0,
            0.0,
            float("nan"),
            int(lat * 1e7) + seq,
            int(lon * 1e7),
            10.0 + seq,
            mission_type,
        )
    )


def count(n: int, mission_type: int = TYPE_MISSION, sender=GCS):
    return wire(mavlink.MAVLink_mission_count_message(1, 1, n, mission_type), sender)


def only(replies, name):
    assert [r.name for r in replies] == [name], replies
    return replies[0].fields


def test_upload_requests_each_item_then_acks_and_commits():
    transfer = MissionTransfer()
    request = only(transfer.handle(count(3), 0.0), "MISSION_REQUEST_INT")
    assert (request["seq"], request["target_system"], request["target_component"]) == (0, 255, 190)
    for seq in range(3):
        replies = transfer.handle(item(seq), 0.01 * seq)
        if seq < 2:
            assert only(replies, "MISSION_REQUEST_INT")["seq"] == seq + 1
            assert transfer.mission == []  # nothing changes until the upload is complete
    assert only(replies, "MISSION_ACK")["type"] == MISSION_ACCEPTED
    assert [i.seq for i in transfer.mission] == [0, 1, 2]
    assert transfer.mission[2].z == 12.0 and transfer.mission[2].x == int(50.6 * 1e7) + 2
    assert [e.mission_type for e in transfer.take_events()] == [TYPE_MISSION]


def test_lost_requests_are_repeated_without_limit_and_a_silent_upload_times_out():
    # PX4 mavlink_mission.cpp: re-request after MAVLINK_MISSION_RETRY_TIMEOUT_DEFAULT, no retry limit;
    # MAVLINK_MISSION_PROTOCOL_TIMEOUT_DEFAULT (5 s) after the GCS was last heard: "Operation timeout", no ACK.
    transfer = MissionTransfer(retry_s=0.1)
    transfer.handle(count(2), 0.0)
    assert transfer.tick(0.05) == []
    requests = [transfer.tick(0.11 * n) for n in range(1, 45)]  # 4.84 s of retries
    assert all(only(r, "MISSION_REQUEST_INT")["seq"] == 0 for r in requests)
    assert transfer.uploading
    timeout = only(transfer.tick(5.01), "STATUSTEXT")
    assert timeout["text"] == b"Operation timeout" and timeout["severity"] == mavlink.MAV_SEVERITY_CRITICAL
    assert not transfer.uploading and transfer.mission == []


def test_out_of_sequence_item_is_ignored_and_the_expected_one_requested_again():
    # PX4 mavlink_mission.cpp handle_mission_item_both: "Item sequence not expected, ignore item".
    transfer = MissionTransfer()
    transfer.handle(count(3), 1.0)
    transfer.handle(item(0), 1.0)
    assert only(transfer.handle(item(2), 1.0), "MISSION_REQUEST_INT")["seq"] == 1
    assert transfer.uploading and transfer.mission == []
    transfer.handle(item(1), 1.1)
    assert only(transfer.handle(item(2), 1.2), "MISSION_ACK")["type"] == MISSION_ACCEPTED
    assert [i.seq for i in transfer.mission] == [0, 1, 2]


def test_repeated_items_and_counts_from_a_retrying_gcs():
    transfer = MissionTransfer()
    transfer.handle(count(2), 0.0)
    assert only(transfer.handle(count(2), 0.1), "MISSION_REQUEST_INT")["seq"] == 0  # our request was lost
    transfer.handle(item(0), 0.2)
    assert only(transfer.handle(item(0), 0.3), "MISSION_REQUEST_INT")["seq"] == 1  # repeat: ask for the next
    assert only(transfer.handle(item(1), 0.4), "MISSION_ACK")["type"] == MISSION_ACCEPTED
    # The final ACK got lost and the GCS sends the last item again: it gets the ACK again.
    assert only(transfer.handle(item(1), 0.5), "MISSION_ACK")["type"] == MISSION_ACCEPTED
    assert len(transfer.mission) == 2


def test_a_second_gcs_is_refused_during_an_upload():
    transfer = MissionTransfer()
    transfer.handle(count(2), 0.0)
    assert only(transfer.handle(count(5, sender=OTHER_GCS), 0.1), "MISSION_ACK")["type"] != MISSION_ACCEPTED
    assert transfer.upload_partner == (255, 190)


def test_download_clear_and_separate_lists():
    transfer = MissionTransfer()
    transfer.handle(count(2), 0.0)
    transfer.handle(item(0), 0.0)
    transfer.handle(item(1), 0.0)
    transfer.handle(count(1, TYPE_FENCE), 0.0)
    transfer.handle(item(0, TYPE_FENCE), 0.0)
    listed = only(
        transfer.handle(wire(mavlink.MAVLink_mission_request_list_message(1, 1, 0)), 1.0), "MISSION_COUNT"
    )
    assert listed["count"] == 2
    got = only(
        transfer.handle(wire(mavlink.MAVLink_mission_request_int_message(1, 1, 1, 0)), 1.0),
        "MISSION_ITEM_INT",
    )
    assert (got["seq"], got["x"], got["z"], got["current"]) == (1, int(50.6 * 1e7) + 1, 11.0, 0)
    bad = transfer.handle(wire(mavlink.MAVLink_mission_request_int_message(1, 1, 7, 0)), 1.0)
    assert only(bad, "MISSION_ACK")["type"] == MISSION_INVALID_SEQUENCE
    legacy = only(
        transfer.handle(wire(mavlink.MAVLink_mission_request_message(1, 1, 0, 0)), 1.0), "MISSION_ITEM"
    )
    assert abs(legacy["x"] - 50.6) < 1e-6
    assert len(transfer.lists[TYPE_FENCE]) == 1
    only(transfer.handle(wire(mavlink.MAVLink_mission_clear_all_message(1, 1, 0)), 2.0), "MISSION_ACK")
    assert transfer.mission == [] and len(transfer.lists[TYPE_FENCE]) == 1


def test_legacy_float_items_are_stored_as_int():
    transfer = MissionTransfer()
    transfer.handle(count(1), 0.0)
    msg = wire(
        mavlink.MAVLink_mission_item_message(
            1, 1, 0, RELATIVE_ALT_INT, WAYPOINT, 0, 1, 0, 0, 0, 0, 50.61234567, 9.1234567, 10.0, 0
        )
    )
    assert only(transfer.handle(msg, 0.0), "MISSION_ACK")["type"] == MISSION_ACCEPTED
    # float32 on the wire (why MISSION_ITEM_INT exists): about a metre of rounding, kept as sent.
    assert transfer.mission[0].x == round(float(np.float32(50.61234567)) * 1e7)
    assert transfer.mission[0].y == round(float(np.float32(9.1234567)) * 1e7)


def test_impossible_coordinates_reject_the_upload():
    transfer = MissionTransfer()
    transfer.handle(count(1), 0.0)
    transfer.handle(item(0), 0.0)
    good = transfer.mission
    # x, y and z are params 5, 6 and 7 of the item: the result names the bad one (PX4's checks, which the
    # hand-copied numbers here once got wrong by one).
    for x, y, z, result in (
        (2**31 - 1, 0, 10.0, mavlink.MAV_MISSION_INVALID_PARAM5_X),
        (int(50.6e7), 2**31 - 1, 10.0, mavlink.MAV_MISSION_INVALID_PARAM6_Y),
        (int(50.6e7), int(9e7), 20_000.0, mavlink.MAV_MISSION_INVALID_PARAM7),
    ):
        transfer.handle(count(2), 1.0)
        transfer.handle(item(0), 1.0)
        bad = wire(
            mavlink.MAVLink_mission_item_int_message(
                1, 1, 1, RELATIVE_ALT_INT, WAYPOINT, 0, 1, 0, 0, 0, 0, x, y, z, 0
            )
        )
        assert only(transfer.handle(bad, 1.0), "MISSION_ACK")["type"] == result
        assert transfer.mission == good and not transfer.uploading
