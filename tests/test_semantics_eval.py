"""Evaluations, merges, reports and rollouts with --semantics gt|predicted and --segmenter PATH.

The segmenters here are untrained (a few seconds would not make them useful): what is tested is the
plumbing — every episode's environment labels with the file given, config.json and the rows record
it, directories never mix semantics or segmenters, the report shows both."""

from __future__ import annotations

import json

import av
import numpy as np
import pytest

from mjmultion import paths
from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.frames import FALSE_COLOR, MISSED_COLOR, WRONG_COLOR, label_differences
from mjmultion.evaluation.merge import merge
from mjmultion.evaluation.rollout import rollout
from mjmultion.evaluation.store import EvaluationError, Settings, read_rows
from mjmultion.evaluation.worker import Worker

SCENE, STEPS = "Alderbrook", 5
RUN = dict(ks=[2], scenes=[SCENE], episodes_per_scene=1, max_steps=STEPS, progress=False, gallery=False)


def _segmenter(path, seed: int):
    import torch

    from mjmultion.mapping.segmenter import save_segmenter
    from mjmultion.mapping.segnet import SegNet, SegNetConfig

    torch.manual_seed(seed)
    return save_segmenter(path, SegNet(SegNetConfig(widths=(8, 8, 8), decoder=8, blocks=0)), threshold=0.5)


@pytest.fixture(scope="module")
def segs(tmp_path_factory):
    d = tmp_path_factory.mktemp("segs")
    return _segmenter(d / "seg.pt", 0), _segmenter(d / "other.pt", 1)


@pytest.fixture(scope="module")
def pred_eval(segs, tmp_path_factory):
    out = tmp_path_factory.mktemp("pred") / "eval"
    evaluate(out, ["frontier"], semantics="predicted", segmenter=segs[0], **RUN)
    return out


@pytest.fixture(scope="module")
def gt_eval(tmp_path_factory):
    out = tmp_path_factory.mktemp("gt") / "eval"
    evaluate(out, ["random"], **RUN)
    return out


def test_predicted_evaluation_records_semantics_and_segmenter(pred_eval, gt_eval, segs):
    config = json.loads((pred_eval / "config.json").read_text())
    sha = paths.file_sha(segs[0])
    assert config["semantics"] == "predicted"
    assert config["segmenter"] == {"path": str(segs[0].resolve()), "sha256": sha}
    rows = read_rows(pred_eval)
    assert len(rows) == 1 and not rows[0]["error"]
    extra = json.loads(rows[0]["extra"])
    assert extra["semantics"] == "predicted" and extra["segmenter"] == sha
    gt_config = json.loads((gt_eval / "config.json").read_text())
    assert gt_config["semantics"] == "gt" and "segmenter" not in gt_config
    assert json.loads(read_rows(gt_eval)[0]["extra"])["semantics"] == "gt"
    tables = (pred_eval / "tables.md").read_text()
    assert "Semantics: **predicted**" in tables and sha in tables
    assert "Semantics: **ground truth**" in (gt_eval / "tables.md").read_text()
    assert "predicted" in (pred_eval / "report.html").read_text()


def test_workers_build_environments_with_the_semantics(pred_eval, segs):
    settings = Settings.from_config(json.loads((pred_eval / "config.json").read_text()))
    settings = Settings(**{**settings.__dict__, "segmenter_path": str(segs[0]),
                           "segmenter_sha": paths.file_sha(segs[0])})
    worker = Worker(settings)
    try:
        _, env = worker._env(SCENE, 2, {})
        ts = env.reset()
        assert env.semantics == "predicted" and env.segmenter_sha == paths.file_sha(segs[0])
        # the labels observation is the segmenter's, not the renderer's (an untrained net labels differently)
        assert not np.array_equal(ts.observation["labels"], env.truth_labels())
    finally:
        worker.close()


def test_resuming_with_other_semantics_or_segmenter_is_refused(pred_eval, segs, tmp_path):
    with pytest.raises(EvaluationError, match="predicted semantics.*asks for gt"):
        evaluate(pred_eval, ["frontier"], **RUN)
    with pytest.raises(EvaluationError, match=r"another segmenter.*other\.pt|other\.pt.*another segmenter"):
        evaluate(pred_eval, ["frontier"], semantics="predicted", segmenter=segs[1], **RUN)
    evaluate(pred_eval, ["frontier"], semantics="predicted", segmenter=segs[0], **RUN)  # the same: resumes
    assert len(read_rows(pred_eval)) == 1
    import shutil

    changed = tmp_path / "changed"
    shutil.copytree(pred_eval, changed)
    config = json.loads((changed / "config.json").read_text())
    config["segmenter"]["sha256"] = "0" * 16  # as if the file had been retrained in place since
    (changed / "config.json").write_text(json.dumps(config))
    with pytest.raises(EvaluationError, match=f"segmenter {segs[0].resolve()} .*that file changed"):
        evaluate(changed, ["frontier"], semantics="predicted", segmenter=segs[0], **RUN)


def test_an_old_config_without_semantics_resumes_as_ground_truth(gt_eval, segs, tmp_path):
    import shutil

    old = tmp_path / "old"
    shutil.copytree(gt_eval, old)
    config = json.loads((old / "config.json").read_text())
    del config["semantics"]
    (old / "config.json").write_text(json.dumps(config))
    evaluate(old, ["random"], **RUN)  # kept, not refused
    assert len(read_rows(old)) == 1
    with pytest.raises(EvaluationError, match="gt semantics"):
        evaluate(old, ["random"], semantics="predicted", segmenter=segs[0], **RUN)


def test_merging_across_semantics_is_refused(pred_eval, gt_eval, tmp_path):
    with pytest.raises(EvaluationError, match="semantics"):
        merge(tmp_path / "m", [(gt_eval, ["random"]), (pred_eval, ["frontier"])])
    assert not (tmp_path / "m").exists()
    with pytest.raises(EvaluationError, match="semantics"):
        merge(gt_eval, [(pred_eval, ["frontier"])], write_tables=False)
    merge(tmp_path / "p", [(pred_eval, ["frontier"])], write_tables=False)  # same semantics: copied
    assert json.loads((tmp_path / "p" / "config.json").read_text())["segmenter"]["sha256"]


def test_missing_segmenter_is_one_line_before_any_episode(tmp_path, run_command):
    missing = tmp_path / "missing.pt"
    p = run_command("evaluate", "--agents", "frontier", "--scenes", SCENE, "--max-steps", "5",
                    "--semantics", "predicted", "--segmenter", missing, "--out", tmp_path / "o")
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and str(missing) in lines[0] and "does not exist" in lines[0], p.stderr
    assert not (tmp_path / "o").exists()
    p = run_command("evaluate", "--agents", "frontier", "--segmenter", missing, "--out", tmp_path / "o")
    assert p.returncode == 2 and "semantics 'gt'" in p.stderr
    bad = tmp_path / "notes.pt"
    bad.write_text("not a network")
    p = run_command("evaluate", "--agents", "frontier", "--semantics", "predicted", "--segmenter", bad,
                    "--out", tmp_path / "o")
    assert p.returncode == 2 and str(bad) in p.stderr and "not a segmenter file" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and not (tmp_path / "o").exists()
    p = run_command("rollout", "--agent", "frontier", "--scene", SCENE, "--k", "2", "--semantics", "predicted",
                    "--segmenter", missing, "--out", tmp_path / "r")
    assert p.returncode == 2 and str(missing) in p.stderr and not (tmp_path / "r").exists()


def test_rollout_with_predicted_semantics_shows_the_truth_beside(segs, tmp_path):
    gt = rollout("random", SCENE, 2, out=tmp_path / "gt", max_steps=2)
    pred = rollout("random", SCENE, 2, out=tmp_path / "pred", max_steps=2, semantics="predicted", segmenter=segs[0])
    (gw, _), (pw, ph) = gt["frame_size"], pred["frame_size"]
    assert pw - gw == 2 * 160  # a third column of camera panels (160-pixel frames drawn twice as large)
    with av.open(str(tmp_path / "pred" / "rollout.mp4")) as f:
        frame = next(f.decode(video=0))
        assert (frame.width, frame.height) == (pw, ph)
    doc = json.loads((tmp_path / "pred" / "metrics.json").read_text())
    assert doc["semantics"] == "predicted" and doc["segmenter"]["sha256"] == paths.file_sha(segs[0])
    assert json.loads((tmp_path / "gt" / "metrics.json").read_text())["segmenter"] is None


def test_label_differences_colours():
    truth = np.array([[0, 3, 3, 0]], dtype=np.uint8)
    pred = np.array([[0, 3, 5, 4]], dtype=np.uint8)
    img = label_differences(pred, truth)
    assert tuple(img[0, 2]) == WRONG_COLOR and tuple(img[0, 3]) == FALSE_COLOR
    assert tuple(label_differences(np.zeros_like(truth), truth)[0, 1]) == MISSED_COLOR
    assert tuple(img[0, 0]) != tuple(img[0, 1])  # agreeing object and agreeing floor differ


def test_report_with_a_predicted_block(pred_eval, gt_eval, segs, tmp_path, run_command):
    import shutil

    gt = tmp_path / "gt"
    shutil.copytree(gt_eval, gt)
    (segs[0].with_suffix(".json")).write_text(json.dumps({"evaluation": {
        "iou_md": "| class | IoU |\n| --- | --- |\n| bed | 0.42 |", "confusion_png": "confusion.png"}}))
    from mjmultion.evaluation import plots

    plots.write_png(segs[0].parent / "confusion.png", np.full((8, 8, 3), 200, np.uint8))
    p = run_command("report", gt, "--no-gallery", "--predicted", pred_eval)
    assert p.returncode == 0, p.stderr
    tables = (gt / "tables.md").read_text()
    assert tables.count("Predicted semantics") == 2  # under Table II and Table III (2-ON)
    block = tables.split("### Predicted semantics", 1)[1].split("## Tables III", 1)[0]
    assert "frontier (ours)" in block and "random (ours)" not in block
    html = (gt / "report.html").read_text()
    assert "Predicted semantics" in html and "0.42" in html and "data:image/png;base64," in html
    p = run_command("report", gt, "--no-gallery", "--predicted", gt_eval)
    assert p.returncode == 2 and "not predicted" in p.stderr
    longer = tmp_path / "longer"
    shutil.copytree(pred_eval, longer)
    config = json.loads((longer / "config.json").read_text())
    (longer / "config.json").write_text(json.dumps({**config, "max_steps": STEPS + 1}))
    p = run_command("report", gt, "--no-gallery", "--predicted", longer)
    assert p.returncode == 2 and "max_steps" in p.stderr


def test_gallery_replays_with_the_evaluation_segmenter(pred_eval, segs, tmp_path):
    import shutil

    from mjmultion.evaluation.report import rollout_command, write_report

    copy = tmp_path / "pred"
    shutil.copytree(pred_eval, copy)
    write_report(copy, quiet=True)
    (metrics,) = (copy / "gallery").glob("*/metrics.json")
    doc = json.loads(metrics.read_text())
    assert doc["semantics"] == "predicted" and doc["segmenter"]["sha256"] == paths.file_sha(segs[0])
    assert "does not match" not in (copy / "report.html").read_text()
    command = rollout_command(read_rows(copy)[0], json.loads((copy / "config.json").read_text()))
    assert f"--semantics predicted --segmenter {segs[0].resolve()}" in command


def test_compare_refuses_directories_of_different_semantics(tmp_path):
    from mjmultion.commands.compare import table

    dirs = []
    for name, semantics in (("gt", None), ("pred", "predicted")):
        d = tmp_path / name
        d.mkdir()
        (d / "config.json").write_text(json.dumps({} if semantics is None else {"semantics": semantics}))
        (d / "episodes.csv").write_text("agent,k,scene,episode,success,g_spl,error\n")
        dirs.append(d)
    with pytest.raises(SystemExit, match=r"different semantics \(.*gt: gt; .*pred: predicted\)"):
        table(dirs, "frontier", {})
