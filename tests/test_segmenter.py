"""The segmenter (semantics from pixels): training on real rendered frames, its files, and the refusals.

Frames: random views of a train home and of a validation apartment, rendered as `mjmultion
segmenter-frames` renders them (a few of each, kept small).
"""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest
import torch

import mjmultion
from mjmultion.agents import make_agent
from mjmultion.mapping import seg_data
from mjmultion.mapping.seg_train import (
    SegTrainConfig,
    SegTrainer,
    confusion_of,
    predict_batches,
    scores,
)
from mjmultion.mapping.segmenter import SegmenterError, load_segmenter, save_segmenter, segmenter_for
from mjmultion.mapping.segnet import SegNet, SegNetConfig

TRAIN_HOME = "Ashford"  # a train-split home


@pytest.fixture(scope="module")
def frames_dirs(tmp_path_factory):
    root = tmp_path_factory.mktemp("segframes")
    train = seg_data.FrameConfig(purpose="train", procedural=0, views=12, episodes=0)
    val = seg_data.FrameConfig(purpose="validation", procedural=1, shipped=False, views=6, episodes=0)
    dirs = {}
    for name, cfg, refs in (("train", train, [TRAIN_HOME]), ("val", val, seg_data.homes(val))):
        out = root / name
        seg_data.write_config(out, cfg, refs)
        for i, ref in enumerate(refs):
            seg_data.write_shard(out, ref, seg_data.render_home(ref, cfg, seg_data.home_rng(cfg, i)))
        dirs[name] = out
    return dirs


@pytest.fixture(scope="module")
def trained(frames_dirs, tmp_path_factory):
    out = tmp_path_factory.mktemp("segrun")
    config = SegTrainConfig(batch=4, epochs=25.0, validate_every=25, lr=3e-3)
    result = SegTrainer(out, frames_dirs["train"], frames_dirs["val"], config).run(progress=False)
    return out, result


def test_frames_are_what_the_robot_sees(frames_dirs):
    with np.load(seg_data.shard_path(frames_dirs["train"], TRAIN_HOME)) as d:
        assert d["rgb"].shape == (12, 120, 160, 3) and d["labels"].shape == (12, 120, 160)
        assert d["depth"].dtype == np.float16 and set(d["kind"]) == {0}
        assert d["labels"].max() >= 1 and len(d["assets"]) > 3
    # the same options give the same frames (one seed through everything)
    cfg = seg_data.FrameConfig(purpose="train", procedural=0, views=3, episodes=0)
    a = seg_data.render_home(TRAIN_HOME, cfg, seg_data.home_rng(cfg, 0))
    b = seg_data.render_home(TRAIN_HOME, cfg, seg_data.home_rng(cfg, 0))
    assert np.array_equal(a["rgb"], b["rgb"]) and np.array_equal(a["labels"], b["labels"])


def test_a_briefly_trained_segmenter_beats_chance_on_its_frames(frames_dirs, trained):
    out, result = trained
    with np.load(seg_data.shard_path(frames_dirs["train"], TRAIN_HOME)) as d:
        rgb, labels = d["rgb"], d["labels"]
    seg = load_segmenter(out / "segmenter.pt")  # the best on the validation apartment
    final = SegNet(SegNetConfig())
    final.load_state_dict(torch.load(out / "checkpoint.pt", weights_only=True)["net"])  # the last weights
    chance = np.random.default_rng(0).integers(0, 17, size=labels.shape)
    before = scores(confusion_of(labels, chance))["object_miou"]
    after = scores(confusion_of(labels, predict_batches(final, rgb)[0]))["object_miou"]
    assert after > max(0.08, 10 * before), (before, after)  # chance: about 0.005; trained: about 0.16
    ids, conf = seg(rgb[0])
    assert ids.shape == conf.shape == (120, 160) and ids.dtype == np.uint8 and 0 <= conf.min() <= conf.max() <= 1
    meta = json.loads((out / "segmenter.json").read_text())
    assert meta["frames"]["train_frames"] == 12 and meta["updates"] == result["updates"] > 0
    assert 0.0 <= seg.threshold <= 0.95 and meta["validation"]["goal_miou"] is not None
    assert (out / "log.csv").read_text().count("\n") >= 2


def test_one_training_per_directory_and_resume(frames_dirs, trained, tmp_path):
    out, _ = trained
    config = SegTrainConfig(batch=4, epochs=25.0, validate_every=25, lr=3e-3)
    with pytest.raises(RuntimeError, match="holds a segmenter training already"):
        SegTrainer(out, frames_dirs["train"], frames_dirs["val"], config).run(progress=False)
    with pytest.raises(RuntimeError, match="another recipe"):
        SegTrainer(out, frames_dirs["train"], frames_dirs["val"], SegTrainConfig(batch=8), resume=True).run(False)
    with pytest.raises(RuntimeError, match="no checkpoint"):
        SegTrainer(tmp_path / "new", frames_dirs["train"], frames_dirs["val"], config, resume=True).run(False)
    # a finished run resumed does nothing more, from its checkpoint
    again = SegTrainer(out, frames_dirs["train"], frames_dirs["val"], config, resume=True).run(progress=False)
    assert again["updates"] == trained[1]["updates"]


def test_training_frames_only_from_training_homes(frames_dirs, tmp_path):
    bad = tmp_path / "bad"
    seg_data.write_config(bad, seg_data.FrameConfig(purpose="train", procedural=0, views=1, episodes=0),
                          ["Alderbrook"])  # a test home written into a training frames directory
    np.savez(seg_data.shard_path(bad, "Alderbrook"), rgb=np.zeros((1, 120, 160, 3), np.uint8))
    with pytest.raises(ValueError, match="may not train on: Alderbrook"):
        seg_data.read_frames(bad, "train")
    with pytest.raises(ValueError, match="holds validation frames, not train"):
        seg_data.read_frames(frames_dirs["val"], "train")
    with pytest.raises(ValueError, match="not a frames directory"):
        seg_data.read_frames(tmp_path, "train")
    with pytest.raises(ValueError, match="other options"):
        seg_data.write_config(frames_dirs["train"], seg_data.FrameConfig(views=5), [TRAIN_HOME])
    assert not seg_data.allowed_for_training("procedural:7200000")
    assert seg_data.allowed_for_training("procedural:123456")


def test_bad_segmenter_files_are_refused_by_name(trained, tmp_path):
    out, _ = trained
    good = out / "segmenter.pt"
    with pytest.raises(SegmenterError, match=r"missing\.pt does not exist"):
        load_segmenter(tmp_path / "missing.pt")
    text = tmp_path / "notes.pt"
    text.write_text("not weights")
    with pytest.raises(SegmenterError, match="notes.pt is not a segmenter file"):
        load_segmenter(text)
    cut = tmp_path / "cut.pt"
    cut.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(SegmenterError, match="cut.pt"):
        load_segmenter(cut)
    payload = torch.load(good, weights_only=True)
    for name, change, match in (("policy.pt", {"format": "mjmultion-policy"}, "not a mjmultion-segmenter file"),
                                ("classes.pt", {"classes": ["chair", "couch"]}, "trained for the classes"),
                                ("frame.pt", {"frame": [240, 320]}, r"trained on \[240, 320\]"),
                                ("version.pt", {"version": 99}, "version 99"),
                                ("weights.pt", {"state_dict": {}}, "damaged")):
        path = tmp_path / name
        torch.save({**payload, **change}, path)
        assert zipfile.is_zipfile(path)
        with pytest.raises(SegmenterError, match=match):
            load_segmenter(path)
    with pytest.raises(SegmenterError, match="unknown semantics 'pixels'"):
        segmenter_for("pixels")
    with pytest.raises(SegmenterError, match="semantics 'gt'"):
        segmenter_for("gt", good)
    with pytest.raises(SegmenterError, match=r"needs a segmenter, but segmenter file .*nowhere\.pt does not exist"):
        make_agent("frontier", 0, semantics="predicted", segmenter=tmp_path / "nowhere.pt")
    with pytest.raises(SegmenterError, match=r"takes \(120, 160\)"):
        mjmultion.load(TRAIN_HOME, k=2, split="train", width=80, height=60, semantics="predicted", segmenter=good)


def test_predicted_labels_reach_the_observation_and_the_map(trained):
    out, _ = trained
    path = out / "segmenter.pt"
    env = mjmultion.load(TRAIN_HOME, k=2, split="train", episode=0, semantics="predicted", segmenter=path)
    ts = env.reset()
    seg = segmenter_for("predicted", path)
    ids, conf = seg(ts.observation["rgb"])
    assert np.array_equal(ts.observation["labels"], np.where(conf >= seg.threshold, ids, 0))
    assert env.semantics == "predicted" and env.segmenter_sha == seg.sha and env.truth_labels().shape == (120, 160)
    agent = make_agent("frontier", 0, semantics="predicted", segmenter=path)
    truth = mjmultion.load(TRAIN_HOME, k=2, split="train", episode=0)
    first = truth.reset()
    agent.reset(truth.task.episode_info(), first)
    assert np.array_equal(agent.semantic_map.labels, ts.observation["labels"])  # the same frame, labelled alike
    env.close()
    truth.close()


def test_save_refuses_nothing_it_cannot_read_back(tmp_path):
    net = SegNet(SegNetConfig(widths=(8, 8, 8), decoder=8, blocks=0))
    path = save_segmenter(tmp_path / "s.pt", net, 0.5, {"numbers": [np.float64(0.25)]})
    seg = load_segmenter(path)
    assert seg.threshold == 0.5 and seg.meta == {"numbers": [0.25]}


def test_training_environments_map_predicted_labels(trained, tmp_path):
    from mjmultion.agents.decision import DecisionEnv
    from mjmultion.agents.training import TrainConfig

    path = trained[0] / "segmenter.pt"
    with pytest.raises(SegmenterError, match="nowhere.pt does not exist"):
        TrainConfig(semantics="predicted", segmenter=str(tmp_path / "nowhere.pt")).validate()
    with pytest.raises(SegmenterError, match="semantics 'gt'"):
        TrainConfig(segmenter=str(path)).validate()
    config = TrainConfig(semantics="predicted", segmenter=str(path), fresh=0.0, ks=(2,))
    config.validate()
    env = DecisionEnv([TRAIN_HOME], ks=(2,), seed=3, env_options=config.env_options())
    env.reset()
    inner = env.env
    assert inner.semantics == "predicted" and inner.segmenter_sha == segmenter_for("predicted", path).sha
    env.close()


def test_held_out_meshes_are_never_in_the_training_homes(frames_dirs, trained, tmp_path):
    from mjmultion.mapping.seg_train import mesh_scores
    from mjmultion.scene.generate import generate_scene

    held = seg_data.HELD_OUT_MESHES
    scene = generate_scene(1_123_456, exclude_assets=held)
    assert not set(held) & {o["asset"] for o in scene.meta["objects"]}
    with pytest.raises(ValueError, match="unknown assets chair_9"):
        generate_scene(1_123_456, exclude_assets=("chair_9",))
    with pytest.raises(ValueError, match="leaves class bed no asset"):
        generate_scene(1_123_456, exclude_assets=("bed_0", "bed_1"))
    cfg = seg_data.FrameConfig(procedural=1, views=2, episodes=0, hold_out=held)
    refs = seg_data.homes(cfg)
    assert refs[-1].startswith("procedural:") and all(not set(held) & set(seg_data.home_assets(r))
                                                      for r in refs if not r.startswith("procedural:"))
    frames = seg_data.render_home(refs[-1], cfg, seg_data.home_rng(cfg, 0), tmp_path)
    assert not set(held) & set(frames["assets"].tolist()) and (tmp_path / "homes").is_dir()
    # views of a shipped home: which mesh each visible instance is, and the IoU split by mesh
    with np.load(seg_data.shard_path(frames_dirs["train"], TRAIN_HOME)) as d:
        inst, names, labels = d["instances"], d["instance_assets"], d["labels"]
    seen = {str(names[i]) for i in np.unique(inst[labels > 0])}
    assert seen and "" not in seen and seen <= set(seg_data.home_assets(TRAIN_HOME))
    result = mesh_scores(load_segmenter(trained[0] / "segmenter.pt"), frames_dirs["train"], held)
    assert set(result) == {"chair", "couch", "potted_plant", "bed", "toilet", "tv", "mean"}
    assert sum(r["frames_held_out"] + r["frames_seen"] for c, r in result.items() if c != "mean") > 0


def test_shipping_a_segmenter_with_its_tables(frames_dirs, trained, tmp_path, monkeypatch, capsys):
    from mjmultion import paths
    from mjmultion.commands import segmenter_iou, ship_segmenter

    run = trained[0]
    monkeypatch.setattr(paths, "POLICIES_DIR", tmp_path / "policies")
    (tmp_path / "policies").mkdir()
    iou = tmp_path / "iou"
    assert segmenter_iou.main(["--frames", str(frames_dirs["val"]), "--segmenter", str(run / "segmenter.pt"),
                               "--out", str(iou)]) == 0
    assert ship_segmenter.main([str(run), "--iou", str(iou)]) == 0
    doc = json.loads((tmp_path / "policies" / "segmenter.json").read_text())
    assert doc["sha256"] == load_segmenter(tmp_path / "policies" / "segmenter.pt").sha
    assert doc["evaluation"]["iou_md"] == "segmenter_iou.md" and (tmp_path / "policies" / "segmenter_iou.md").is_file()
    capsys.readouterr()
    assert ship_segmenter.main([str(run), "--name", "seg2"]) == 2
    assert "must be 'segmenter' or begin with 'segmenter_'" in capsys.readouterr().err
    assert ship_segmenter.main([str(tmp_path / "iou"), "--name", "segmenter_x"]) == 2  # no segmenter.pt there
    assert "segmenter.pt does not exist" in capsys.readouterr().err
    other = tmp_path / "other.pt"
    save_segmenter(other, SegNet(SegNetConfig(widths=(8, 8, 8), decoder=8, blocks=0)), 0.5)
    (tmp_path / "run2").mkdir()
    (tmp_path / "run2" / "segmenter.pt").write_bytes(other.read_bytes())
    assert ship_segmenter.main([str(tmp_path / "run2"), "--iou", str(iou)]) == 2  # tables of another segmenter
    assert "measured the segmenter" in capsys.readouterr().err
