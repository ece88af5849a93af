"""ground_tools.training: data layouts, augmentation, a few training steps, export round trip, the CLI."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")
cv2 = pytest.importorskip("cv2")

from ground_tools.training.augment import AugmentConfig, sample_crop  # noqa: E402
from ground_tools.training.batches import sample_batch, split_rasters  # noqa: E402
from ground_tools.training.config import TrainConfig  # noqa: E402
from ground_tools.training.data import colour_labels_to_classes, load_sources  # noqa: E402
from ground_tools.training.model import build_model  # noqa: E402
from ground_tools.training.tensors import to_input_tensor  # noqa: E402
from ground_tools.training.train import train, training_loss  # noqa: E402
from ground_tools.training.validation import confusion_counts, iou_from_confusion  # noqa: E402
from mission.errors import UserError  # noqa: E402
from overfomo.cli import main  # noqa: E402


def _toy_raster(rng: np.random.Generator, height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Brown soil with green crop rows and red-ish weed blobs: learnable in a few steps."""
    image = np.empty((height, width, 3), dtype=np.uint8)
    image[:] = (120, 80, 50)
    labels = np.zeros((height, width), dtype=np.uint8)
    for x in range(6, width, 24):
        labels[:, x : x + 8] = 1
    for _ in range(max(1, height * width // 4000)):
        y, x = int(rng.integers(0, height - 6)), int(rng.integers(0, width - 6))
        labels[y : y + 6, x : x + 6] = 2
    image[labels == 1] = (40, 160, 40)
    image[labels == 2] = (150, 170, 40)
    noise = rng.integers(-15, 16, size=image.shape)
    return np.clip(image.astype(int) + noise, 0, 255).astype(np.uint8), labels


def _write_png_field(folder: Path, rng, height=160, width=192) -> Path:
    """A field folder in the contract's layout, with a WeedMap-style colour labels.png and a GeoTIFF."""
    import rasterio
    from rasterio.transform import from_origin

    image, labels = _toy_raster(rng, height, width)
    folder.mkdir(parents=True)
    profile = dict(
        driver="GTiff",
        width=width,
        height=height,
        count=3,
        dtype="uint8",
        crs="EPSG:32632",
        transform=from_origin(350000, 5600000, 0.0139, 0.0139),
    )
    with rasterio.open(folder / "orthomosaic.tif", "w", **profile) as dst:
        dst.write(np.moveaxis(image, 2, 0))
    colours = np.zeros((height, width, 3), dtype=np.uint8)
    colours[labels == 1] = (0, 255, 0)
    colours[labels == 2] = (255, 0, 0)
    cv2.imwrite(str(folder / "labels.png"), cv2.cvtColor(colours, cv2.COLOR_RGB2BGR))
    return folder


@pytest.fixture(scope="module")
def toy_fields(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("fields")
    rng = np.random.default_rng(7)
    for name in ("a", "b"):
        _write_png_field(root / name, rng)
    return root


def test_colour_labels_map_to_classes():
    colours = np.array([[[0, 0, 0], [0, 255, 0], [255, 0, 0], [250, 5, 5]]], dtype=np.uint8)
    assert colour_labels_to_classes(colours).tolist() == [[0, 1, 2, 2]]


def test_field_folders_load_and_exclude_by_name(toy_fields):
    rasters = load_sources([toy_fields])
    assert sorted(r.field for r in rasters) == ["a", "b"]
    assert rasters[0].image.shape == (160, 192, 3) and rasters[0].labels.dtype == np.uint8
    assert set(np.unique(rasters[0].labels)) == {0, 1, 2}
    assert [r.field for r in load_sources([toy_fields], exclude_fields=("a",))] == ["b"]
    with pytest.raises(UserError, match="names no field"):
        load_sources([toy_fields], exclude_fields=("zzz",))


def test_weedmap_tile_layout_loads(tmp_path):
    rng = np.random.default_rng(1)
    field = tmp_path / "003"
    (field / "tile" / "RGB").mkdir(parents=True)
    (field / "groundtruth").mkdir()
    for frame in ("frame0000", "frame0001"):
        image, labels = _toy_raster(rng, 48, 64)
        cv2.imwrite(str(field / "tile" / "RGB" / f"{frame}.png"), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
        cv2.imwrite(str(field / "groundtruth" / f"003_{frame}_GroundTruth_iMap.png"), labels)
    rasters = load_sources([tmp_path])
    assert [(r.field, r.name) for r in rasters] == [("003", "frame0000"), ("003", "frame0001")]
    assert rasters[1].labels.max() == 2


def test_dataset_folder_without_labels_is_a_user_error(tmp_path):
    (tmp_path / "f").mkdir()
    (tmp_path / "f" / "orthomosaic.tif").write_bytes(b"")
    with pytest.raises(UserError, match="no labels.tif or labels.png"):
        load_sources([tmp_path / "f"])
    (tmp_path / "empty").mkdir()
    with pytest.raises(UserError, match="holds no training field"):
        load_sources([tmp_path / "empty"])


def test_label_image_of_the_wrong_size_is_a_user_error(tmp_path):
    folder = _write_png_field(tmp_path / "f", np.random.default_rng(2))
    cv2.imwrite(str(folder / "labels.png"), np.zeros((10, 10, 3), dtype=np.uint8))
    with pytest.raises(UserError, match="same grid"):
        load_sources([folder])


def test_augmented_crops_keep_labels_aligned():
    rng = np.random.default_rng(0)
    image, labels = _toy_raster(rng, 200, 200)
    config = AugmentConfig(crop_px=64, blur_probability=0.0, brightness_range=(1, 1), contrast_range=(1, 1))
    for _ in range(5):
        crop, crop_labels = sample_crop(image, labels, rng, config)
        assert crop.shape == (64, 64, 3) and crop_labels.shape == (64, 64)
        soil = crop[crop_labels == 0].astype(int)
        green = crop[crop_labels == 1].astype(int)
        # Interpolation only blends at edges: most crop pixels are green, most soil pixels are not.
        assert np.median(green[:, 1] - green[:, 0]) > 50 and np.median(soil[:, 1] - soil[:, 0]) < 0


def test_validation_strip_is_never_sampled(toy_fields):
    rasters = load_sources([toy_fields])
    config = AugmentConfig(crop_px=32)
    split = split_rasters(
        rasters, val_rasters=None, val_fraction=0.2, tile_px=32, max_val_tiles=100, augment=config
    )
    assert all(region.labels.shape[0] == 160 - 32 for region in split.train)  # the last 32 rows held out
    assert len(split.val) == 2 * (192 // 32)
    images, labels = sample_batch(split.train, np.random.default_rng(0), 4, config)
    assert images.shape == (4, 32, 32, 3) and labels.shape == (4, 32, 32)


def test_iou_from_confusion():
    truth = np.array([0, 0, 1, 1, 2, 2])
    pred = np.array([0, 1, 1, 1, 2, 0])
    iou = iou_from_confusion(confusion_counts(pred, truth))
    assert iou == pytest.approx([1 / 3, 2 / 3, 1 / 2])


def test_a_few_training_steps_lower_the_loss():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    model = build_model("unet-tiny")
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-2)
    batches = [_toy_raster(rng, 64, 64) for _ in range(4)]
    x = to_input_tensor(np.stack([b[0] for b in batches]))
    y = torch.from_numpy(np.stack([b[1] for b in batches]).astype(np.int64))
    losses = []
    for _ in range(8):
        loss = torch.nn.functional.cross_entropy(model(x), y)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        losses.append(loss.item())
    assert losses[-1] < 0.7 * losses[0]


def test_unknown_architecture_lists_the_choices():
    with pytest.raises(UserError, match="unet-efficientnet-b1, unet-mobilenet-v2, unet-tiny"):
        build_model("resnet-9000")


def test_train_resume_and_export_round_trip(toy_fields, tmp_path):
    from companion.perception.segmenter import Segmenter

    out = tmp_path / "run"
    base = dict(
        data=(toy_fields,),
        out=out,
        architecture="unet-tiny",
        steps_per_epoch=2,
        batch_size=2,
        augment=AugmentConfig(crop_px=32),
        precision="fp32",
        val_tiles=4,
    )
    first = train(TrainConfig(epochs=1, class_weights=(1.0, 1.0, 3.0), **base))
    assert json.loads(Path(first["paths"]["onnx"]).with_suffix(".json").read_text())["training"][
        "class_weights"
    ] == [1.0, 1.0, 3.0]
    history = [json.loads(line) for line in (out / "history.jsonl").read_text().splitlines()]
    assert [h["epoch"] for h in history] == [1]
    assert {"iou_background", "iou_crop", "iou_weed"} <= set(history[0])
    with pytest.raises(UserError, match="--resume"):
        train(TrainConfig(epochs=1, **base))
    train(TrainConfig(epochs=2, resume=True, **base))
    history = [json.loads(line) for line in (out / "history.jsonl").read_text().splitlines()]
    assert [h["epoch"] for h in history] == [1, 2]
    # The exported files load in both backends and agree with the checkpoint's torch model.
    onnx_path = Path(first["paths"]["onnx"])
    frame = np.random.default_rng(5).integers(0, 256, size=(40, 56, 3), dtype=np.uint8)
    metadata = json.loads(onnx_path.with_suffix(".json").read_text())
    assert metadata["architecture"] == "unet-tiny" and metadata["training"]["validation_iou"]
    checkpoint = torch.load(out / "best.pt", weights_only=False)
    model = build_model("unet-tiny")
    model.load_state_dict(checkpoint["model"])
    from companion.perception.segmenter import pad_to_multiple

    padded, _ = pad_to_multiple(frame, 8)
    with torch.no_grad():
        logits = model.eval()(to_input_tensor(padded[None]).contiguous())[0, :, :40, :56].numpy()
    # onnxruntime: the export itself, in fp32 (OpenVINO, the default, infers in bf16 on a CPU that has it)
    assert np.abs(Segmenter.load(onnx_path, backend="onnxruntime").logits(frame) - logits).max() < 1e-4
    # NAME.pt holds fp16 weights: the torch backend matches the checkpoint's model rounded to fp16
    model.load_state_dict(
        {k: v.half() if v.is_floating_point() else v for k, v in checkpoint["model"].items()}
    )
    with torch.no_grad():
        rounded = model.eval()(to_input_tensor(padded[None]).contiguous())[0, :, :40, :56].numpy()
    assert np.abs(Segmenter.load(onnx_path, backend="torch").logits(frame) - rounded).max() < 1e-4


def test_cli_bad_input_exits_2_without_output(tmp_path, capsys):
    assert main(["train", "--data", str(tmp_path / "missing"), "--out", str(tmp_path / "run")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["train", "--synthetic", "5-6", "--out", str(tmp_path / "run")]) == 2
    assert ">= 1000" in capsys.readouterr().err
    assert main(["train", "--export", str(tmp_path / "none.pt"), "--out", str(tmp_path / "m.onnx")]) == 2
    assert not (tmp_path / "m.onnx").exists() and not (tmp_path / "run").exists()


def test_temperature_fit_is_stored_and_applied(toy_fields, tmp_path):
    from companion.perception.segmenter import Segmenter
    from ground_tools.training.export import base_metadata, export_model_files
    from ground_tools.training.temperature import cut_frames, fit_model_temperature, store_temperature

    torch.manual_seed(1)
    path = tmp_path / "m.onnx"
    export_model_files(build_model("unet-tiny"), path, base_metadata("unet-tiny"), with_state_dict=False)
    frames = cut_frames(load_sources([toy_fields]), frame_hw=(64, 96), max_frames=4)
    assert len(frames) == 4 and frames[0][0].shape == (64, 96, 3)
    segmenter = Segmenter.load(path)
    fit = fit_model_temperature(segmenter, frames, blur_px=(1, 5))
    assert fit.nll_after <= fit.nll_before + 1e-9  # the fit minimises the NLL, T = 1 is a candidate
    store_temperature(path, fit, source="test")
    reloaded = Segmenter.load(path)
    assert reloaded.temperature == pytest.approx(fit.temperature) and fit.temperature != 1.0
    metadata = json.loads(path.with_suffix(".json").read_text())
    assert metadata["temperature_fit"]["blur_px"] == [1.0, 5.0]


def test_init_from_starts_a_new_run_from_given_weights(toy_fields, tmp_path):
    base = dict(
        data=(toy_fields,),
        architecture="unet-tiny",
        steps_per_epoch=1,
        batch_size=2,
        epochs=1,
        augment=AugmentConfig(crop_px=32),
        precision="fp32",
        val_tiles=4,
        learning_rate=0.0,
    )
    weights = build_model("unet-tiny").state_dict()
    weights = {k: v + 0.01 if v.is_floating_point() else v for k, v in weights.items()}
    torch.save(weights, tmp_path / "start.pt")
    train(TrainConfig(out=tmp_path / "run", init_from=tmp_path / "start.pt", **base))
    trained = torch.load(tmp_path / "run" / "best.pt", weights_only=False)["model"]
    for name, value in weights.items():  # learning rate 0: the weights only pass through
        if value.is_floating_point() and "running" not in name:
            assert torch.equal(trained[name], value), name
    # a run's own checkpoint works too; weights of another architecture or a non-checkpoint do not
    train(TrainConfig(out=tmp_path / "again", init_from=tmp_path / "run" / "best.pt", **base))
    torch.save(build_model("unet-efficientnet-b1").state_dict(), tmp_path / "b1.pt")
    (tmp_path / "junk.pt").write_bytes(b"not a checkpoint")
    for bad, match in (
        ("b1.pt", "do not fit"),
        ("junk.pt", "not a torch checkpoint"),
        ("none.pt", "no such"),
    ):
        with pytest.raises(UserError, match=match):
            train(TrainConfig(out=tmp_path / f"run-{bad}", init_from=tmp_path / bad, **base))
        assert not (tmp_path / f"run-{bad}").exists()
    with pytest.raises(UserError, match="only one"):
        TrainConfig(out=tmp_path / "x", init_from=tmp_path / "start.pt", resume=True, **base)


def test_fp16_weights_load_into_the_fp32_model_and_fine_tune(toy_fields, tmp_path):
    """NAME.pt is stored in fp16 (half the repository's bytes); --init-from casts it back to fp32."""
    from ground_tools.training.checkpoints import load_initial_weights
    from ground_tools.training.export import base_metadata, export_model_files

    torch.manual_seed(3)
    source = build_model("unet-tiny")
    paths = export_model_files(source, tmp_path / "m.onnx", base_metadata("unet-tiny"))
    stored = torch.load(paths["pt"], weights_only=True)
    assert {v.dtype for v in stored.values() if v.is_floating_point()} == {torch.float16}
    target = build_model("unet-tiny")
    load_initial_weights(paths["pt"], target, "unet-tiny")
    for name, value in target.state_dict().items():
        if value.is_floating_point():
            assert value.dtype == torch.float32
            assert torch.equal(value, source.state_dict()[name].half().float()), name
    base = dict(
        data=(toy_fields,),
        architecture="unet-tiny",
        steps_per_epoch=1,
        batch_size=2,
        epochs=1,
        augment=AugmentConfig(crop_px=32),
        precision="fp32",
        val_tiles=4,
    )
    result = train(TrainConfig(out=tmp_path / "run", init_from=paths["pt"], **base))
    assert Path(result["paths"]["onnx"]).exists()


def test_class_weights_shift_the_model_towards_weed():
    # The same model, batch and optimizer; one step of each loss: weighting weed 20x raises the weed
    # calls on the batch from fewer than the true weed pixels to more (the prior shift it exists for).
    frames, labels = zip(
        *(_toy_raster(np.random.default_rng(seed), 64, 64) for seed in range(4)), strict=True
    )
    x = to_input_tensor(np.stack(frames))
    y = torch.from_numpy(np.stack(labels).astype(np.int64))
    weed_share = {}
    for weights in (None, (1.0, 1.0, 20.0)):
        torch.manual_seed(0)
        model = build_model("unet-tiny")
        optimizer = torch.optim.Adam(model.parameters(), lr=1e-2)
        config = TrainConfig(data=(Path("."),), out=Path("run"), class_weights=weights)
        for _ in range(3):
            loss = training_loss(config)(model(x), y)
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
        with torch.no_grad():
            weed_share[weights] = (model(x).argmax(dim=1) == 2).float().mean().item()
    true_share = (y == 2).float().mean().item()
    assert weed_share[None] < true_share < weed_share[(1.0, 1.0, 20.0)]


@pytest.mark.parametrize("weights", [(1.0, 1.0), (1.0, 0.0, 2.0), (1.0, 1.0, float("nan"))])
def test_bad_class_weights_are_user_errors(weights, tmp_path):
    with pytest.raises(UserError, match="--class-weights"):
        TrainConfig(data=(tmp_path,), out=tmp_path / "run", class_weights=weights)


def test_cli_bad_class_weights_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exited:
        main(["train", "--synthetic", "1000", "--class-weights", "1,1,-3", "--out", str(tmp_path / "run")])
    assert exited.value.code == 2 and "three positive numbers" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_ema_keeps_the_average_in_best_pt_and_resumes(toy_fields, tmp_path):
    """--ema: validation scores the average and the raw weights; best.pt holds the average (not the raw
    weights), last.pt carries it for --resume; a run without it cannot be resumed with it."""
    base = dict(
        data=(toy_fields,),
        architecture="unet-tiny",
        steps_per_epoch=3,
        batch_size=2,
        augment=AugmentConfig(crop_px=32),
        precision="fp32",
        val_tiles=4,
        learning_rate=1e-2,
    )
    out = tmp_path / "run"
    train(TrainConfig(out=out, epochs=1, ema_decay=0.5, **base))
    history = json.loads((out / "history.jsonl").read_text())
    assert {"iou_crop", "iou_weed"} <= set(history["raw"])
    last = torch.load(out / "last.pt", weights_only=False)
    best = torch.load(out / "best.pt", weights_only=False)
    average = {k[len("module.") :]: v for k, v in last["ema"].items() if k.startswith("module.")}
    name = next(k for k, v in average.items() if v.is_floating_point() and "running" not in k)
    assert torch.equal(best["model"][name], average[name])
    assert not torch.equal(last["model"][name], average[name])  # the raw weights moved past the average
    train(TrainConfig(out=out, epochs=2, ema_decay=0.5, resume=True, **base))
    assert int(torch.load(out / "last.pt", weights_only=False)["ema"]["n_averaged"]) == 6
    plain = tmp_path / "plain"
    train(TrainConfig(out=plain, epochs=1, **base))
    with pytest.raises(UserError, match="without --ema"):
        train(TrainConfig(out=plain, epochs=2, ema_decay=0.5, resume=True, **base))
    with pytest.raises(UserError, match="--ema"):
        TrainConfig(out=tmp_path / "x", epochs=1, ema_decay=1.0, **base)


# Worker processes run in a child interpreter: torch's DataLoader leaves a SIGCHLD handler in the process that
# used it, and the test process goes on to run other tests' subprocesses.
WORKER_CHECK = """
import sys
import numpy as np
from ground_tools.training.augment import AugmentConfig
from ground_tools.training.data import load_sources, synthetic_camera_rasters
from ground_tools.training.batches import RunBatches, batch_stream, make_region

rasters = load_sources([sys.argv[1]])
batches = RunBatches(
    regions=[make_region(r, (0, r.labels.shape[0])) for r in rasters],
    seed=3,
    steps_per_epoch=3,
    batch_size=2,
    augment=AugmentConfig(crop_px=32),
)
here = list(batch_stream(batches, range(2, 6), 0))
there = list(batch_stream(batches, range(2, 6), 2))
assert len(here) == len(there) == 4
for (image_a, labels_a), (image_b, labels_b) in zip(here, there, strict=True):
    assert np.array_equal(image_a, image_b) and np.array_equal(labels_a, labels_b)
assert not np.array_equal(here[0][0], here[1][0]), "each batch has its own stream"
assert np.array_equal(batches[3][0], here[1][0]), "run step 3 is epoch 1, step 0, whatever came before it"
pooled = synthetic_camera_rasters((1000, 1001), (2.0, 2.0), workers=2)
alone = synthetic_camera_rasters((1000, 1001), (2.0, 2.0), workers=1)
assert all(np.array_equal(a.image, b.image) and np.array_equal(a.labels, b.labels) for a, b in zip(pooled, alone))
print("ok")
"""


def test_worker_processes_cut_the_same_batches_as_this_process(toy_fields):
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[1]
    done = subprocess.run(
        [sys.executable, "-c", WORKER_CHECK, str(toy_fields)],
        cwd=root,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-2000:]


def test_training_on_synthetic_fields_drawn_in_memory_stops_at_max_minutes(tmp_path):
    """--synthetic / --val-synthetic draw the fields in memory (nothing written but the run); --max-minutes
    ends the run after the epoch past which another would not fit, and --resume continues it."""
    out = tmp_path / "run"
    base = dict(
        out=out,
        synthetic=(1000, 1001),
        val_synthetic=(1900,),
        synthetic_size_m=(3.0, 3.0),
        architecture="unet-tiny",
        epochs=3,
        steps_per_epoch=1,
        batch_size=2,
        augment=AugmentConfig(crop_px=64),
        precision="fp32",
        val_tiles=2,
        device="cpu",
    )
    train(TrainConfig(max_minutes=1e-6, **base))
    history = [json.loads(line) for line in (out / "history.jsonl").read_text().splitlines()]
    assert [h["epoch"] for h in history] == [1]
    assert sorted(p.name for p in out.iterdir()) == [
        "best.pt",
        "history.jsonl",
        "last.pt",
        "model.json",
        "model.onnx",
        "model.pt",
    ]
    metadata = json.loads((out / "model.json").read_text())
    assert metadata["training"]["synthetic"] == [1000, 1001]
    train(TrainConfig(resume=True, **base))
    history = [json.loads(line) for line in (out / "history.jsonl").read_text().splitlines()]
    assert [h["epoch"] for h in history] == [1, 2, 3]


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"device": "tpu"}, "unknown --device"),
        ({"workers": -1}, "--workers"),
        ({"max_minutes": 0.0}, "--max-minutes"),
        ({"synthetic": ()}, "no training data"),
    ],
)
def test_bad_device_workers_and_limits_are_user_errors(change, match, tmp_path):
    settings = {"out": tmp_path / "run", "synthetic": (1000,), **change}
    with pytest.raises(UserError, match=match):
        TrainConfig(**settings)
    assert not (tmp_path / "run").exists()


@pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has a CUDA GPU")
def test_cuda_without_a_gpu_is_a_one_line_error(tmp_path, capsys):
    code = main(
        [
            "train",
            "--synthetic",
            "1000",
            "--synthetic-size",
            "3x3",
            "--device",
            "cuda",
            "--out",
            str(tmp_path / "run"),
        ]
    )
    assert code == 2
    assert "torch sees no CUDA GPU" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_soft_targets_are_warped_with_the_crop_and_match_hard_labels_when_whole():
    from ground_tools.training.tensors import to_target_tensor

    rng = np.random.default_rng(4)
    image, labels = _toy_raster(rng, 200, 200)
    one_hot = (np.arange(3, dtype=np.uint8) == labels[..., None]).astype(np.uint8) * 255
    config = AugmentConfig(crop_px=64, blur_probability=0.0)
    hard = sample_crop(image, labels, np.random.default_rng(9), config)
    soft = sample_crop(image, one_hot, np.random.default_rng(9), config)
    assert np.array_equal(hard[0], soft[0])  # the same crop of the image
    assert soft[1].shape == (64, 64, 3) and np.abs(soft[1].sum(-1).astype(int) - 255).max() <= 3
    assert np.mean(soft[1].argmax(-1) == hard[1]) > 0.95  # they differ only along edges
    # a whole-pixel target is the hard label: the same loss, with the class weights too
    loss = training_loss(TrainConfig(out=Path("unused"), synthetic=(1000,), class_weights=(1.0, 1.0, 3.0)))
    logits = torch.randn(2, 3, 8, 8)
    classes = np.random.default_rng(0).integers(0, 3, (2, 8, 8)).astype(np.uint8)
    whole = (np.arange(3, dtype=np.uint8) == classes[..., None]).astype(np.uint8) * 255
    assert float(loss(logits, to_target_tensor(whole))) == pytest.approx(
        float(loss(logits, to_target_tensor(classes))), rel=1e-5
    )


def test_training_on_soft_labels_of_reduced_fields(tmp_path):
    out = tmp_path / "soft"
    train(
        TrainConfig(
            out=out,
            synthetic=(1000,),
            val_synthetic=(1900,),
            synthetic_size_m=(3.0, 3.0),
            soft_labels=True,
            architecture="unet-tiny",
            epochs=1,
            steps_per_epoch=2,
            batch_size=2,
            augment=AugmentConfig(crop_px=64),
            precision="fp32",
            val_tiles=2,
            device="cpu",
        )
    )
    history = json.loads((out / "history.jsonl").read_text())
    assert math.isfinite(history["loss"]) and 0 <= history["iou_weed"] <= 1
    assert json.loads((out / "model.json").read_text())["training"]["soft_labels"] is True
