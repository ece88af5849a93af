import asyncio
import socket

import numpy as np
import pytest

from companion.flight.cameras import (
    Backoff,
    CameraClosed,
    CameraError,
    LatestFrame,
    OpenCvCamera,
    StreamCamera,
    open_camera,
)
from mission.errors import UnreachableError, UserError
from mission.frame_stream import encode_frame, read_ack


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def image(value: int) -> np.ndarray:
    return np.full((48, 64, 3), value, dtype=np.uint8)


async def lockstep_server(frames: int, acks: list[int], *, close_after: int | None = None):
    """A lockstep camera: sends a frame, waits for its ack, sends the next."""

    async def handle(reader, writer):
        for seq in range(frames):
            if close_after is not None and seq == close_after:
                writer.close()
                return
            writer.write(encode_frame({"seq": seq, "t": 10.0 + seq, "lat": 1.0}, image(seq)))
            await writer.drain()
            acks.append(await asyncio.wait_for(read_ack(reader), 5))
        writer.close()

    return await asyncio.start_server(handle, "127.0.0.1", 0)


def test_stream_camera_reads_frames_and_acks():
    async def run():
        acks: list[int] = []
        server = await lockstep_server(3, acks)
        port = server.sockets[0].getsockname()[1]
        async with server:
            camera = StreamCamera(f"tcp://127.0.0.1:{port}")
            await camera.open(2.0)
            got = []
            for _ in range(3):
                frame = await camera.read()
                got.append(frame)
                await camera.ack(frame.seq)
            await camera.close()
        return got, acks

    got, acks = asyncio.run(asyncio.wait_for(run(), 20))
    assert [f.seq for f in got] == [0, 1, 2] == acks
    assert got[1].t == 11.0 and got[1].clock == "vehicle" and got[1].header["lat"] == 1.0
    assert int(got[2].image[0, 0, 0]) == 2 and got[2].image.shape == (48, 64, 3)


def test_latest_frame_reconnects_after_the_stream_drops():
    async def run():
        acks: list[int] = []
        server = await lockstep_server(4, acks, close_after=2)  # every connection drops after 2 frames
        port = server.sockets[0].getsockname()[1]
        events = []
        async with server:
            camera = StreamCamera(f"tcp://127.0.0.1:{port}")
            await camera.open(2.0)
            latest = LatestFrame(
                camera, backoff=Backoff(first_s=0.05), on_event=lambda kind, msg: events.append(kind)
            )
            latest.start()
            seqs = []
            for _ in range(4):
                frame = await latest.next(5.0)
                assert frame is not None
                seqs.append(frame.seq)
                await camera.ack(frame.seq)
            await latest.stop()
        return seqs, events, latest.reconnects

    seqs, events, reconnects = asyncio.run(asyncio.wait_for(run(), 20))
    assert seqs == [0, 1, 0, 1]
    assert "camera_lost" in events and "camera_back" in events and reconnects >= 1


def test_stream_camera_that_does_not_open_is_a_clear_error():
    async def run():
        await StreamCamera(f"tcp://127.0.0.1:{free_port()}").open(1.0)

    with pytest.raises(UnreachableError, match="does not open") as raised:
        asyncio.run(run())
    assert not isinstance(raised.value, UserError)  # nothing the user typed was wrong: its own exit code
    with pytest.raises(CameraError, match="tcp://HOST:PORT"):
        StreamCamera("tcp://nowhere")


def test_a_half_open_stream_that_sends_nothing_times_out():
    """A camera that accepts the connection and then says nothing (a half-open TCP stream, a hung camera)
    must not block the reader for ever."""

    async def run():
        async def silent(reader, writer):
            await reader.read()  # holds the connection open, sends nothing

        server = await asyncio.start_server(silent, "127.0.0.1", 0)
        port = server.sockets[0].getsockname()[1]
        async with server:
            camera = StreamCamera(f"tcp://127.0.0.1:{port}", read_timeout_s=0.3)
            await camera.open(2.0)
            loop = asyncio.get_running_loop()
            started = loop.time()
            with pytest.raises(CameraClosed, match="no frame for 0.3 s"):
                await camera.read()
            waited = loop.time() - started
            await camera.close()
        return waited

    waited = asyncio.run(asyncio.wait_for(run(), 10))
    assert 0.25 <= waited < 3.0


def test_a_camera_that_stays_away_is_given_up_after_a_bounded_back_off():
    """The stream drops after one frame and nothing listens any more: the reader tries a few times, waiting
    longer each time, then ends with a camera_gone event instead of retrying for ever."""

    async def run():
        acks: list[int] = []
        server = await lockstep_server(1, acks)
        port = server.sockets[0].getsockname()[1]
        camera = StreamCamera(f"tcp://127.0.0.1:{port}", read_timeout_s=5.0)
        await camera.open(2.0)
        server.close()
        await server.wait_closed()  # nobody listens on the port from now on
        events: list[tuple[str, str]] = []
        gone = asyncio.Event()

        def on_event(kind, msg):
            events.append((kind, msg))
            if kind == "camera_gone":
                gone.set()

        latest = LatestFrame(
            camera,
            backoff=Backoff(first_s=0.05, max_s=0.2, attempts=4),
            open_timeout_s=0.5,
            on_event=on_event,
        )
        loop = asyncio.get_running_loop()
        started = loop.time()
        latest.start()
        first = await latest.next(5.0)
        await camera.ack(first.seq)
        await asyncio.wait_for(gone.wait(), 8.0)
        ended_after = loop.time() - started
        await asyncio.sleep(0.05)  # the reader task returns right after its last event
        await latest.stop()
        return first, events, latest, ended_after

    first, events, latest, ended_after = asyncio.run(asyncio.wait_for(run(), 15))
    kinds = [kind for kind, _ in events]
    assert first.seq == 0 and latest.ended and not latest.connected
    assert kinds[0] == "camera_lost" and kinds[-1] == "camera_gone" and "camera_back" not in kinds
    assert "4 attempts" in events[-1][1]
    assert 0.05 + 0.1 + 0.2 + 0.2 <= ended_after < 5.0  # the back-off's waits, and no more


def test_backoff_doubles_up_to_its_cap_and_stops():
    assert list(Backoff(first_s=0.5, max_s=3.0, attempts=5).delays()) == [0.5, 1.0, 2.0, 3.0, 3.0]


def test_camera_urls(tmp_path):
    assert isinstance(open_camera("tcp://127.0.0.1:5600"), StreamCamera)
    assert open_camera("/dev/video0").kind == "device"
    assert open_camera("v4l2:///dev/video2").source == "/dev/video2"
    assert open_camera("0").source == 0
    assert open_camera("rtsp://10.0.0.2:8554/cam").kind == "url"
    with pytest.raises(CameraError, match="neither"):
        open_camera(str(tmp_path / "missing.mp4"))
    with pytest.raises(CameraError, match="unknown scheme"):
        open_camera("ftp://x/y")


def test_video_file_plays_at_the_frame_rate(tmp_path):
    import cv2

    path = tmp_path / "clip.avi"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 20.0, (64, 48))
    for i in range(12):
        writer.write(np.full((48, 64, 3), (0, 20 * i, 200), dtype=np.uint8))  # BGR: red, rising green
    writer.release()

    async def run():
        camera = OpenCvCamera(str(path), frame_rate_hz=10.0)
        await camera.open(5.0)
        frames = []
        try:
            while True:
                frames.append(await camera.read())
        except Exception as exc:  # noqa: BLE001 - CameraClosed at the end of the file
            end = exc
        await camera.close()
        return frames, end

    frames, end = asyncio.run(asyncio.wait_for(run(), 20))
    assert type(end).__name__ == "CameraClosed"
    assert 3 <= len(frames) <= 8  # 0.6 s of video sampled at 10 Hz
    assert all(b - a >= 0.05 for a, b in zip([f.t for f in frames], [f.t for f in frames][1:], strict=False))
    assert frames[0].image[0, 0, 0] > 150 and frames[0].image[0, 0, 2] < 60  # RGB order
    assert frames[-1].image[0, 0, 1] > frames[0].image[0, 0, 1]


def test_camera_file_that_is_not_a_video():
    async def run(path):
        await OpenCvCamera(str(path)).open(5.0)

    import tempfile

    with tempfile.NamedTemporaryFile(suffix=".mp4") as fh:
        fh.write(b"not a video")
        fh.flush()
        with pytest.raises(CameraError, match="does not open"):
            asyncio.run(run(fh.name))
