"""Rollout videos (H.264 read back), their frame layout, the trajectory figure and the rollout's output directory."""

from __future__ import annotations

import json

import av
import cv2
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.evaluation import plots
from mjmultion.evaluation.evaluate import episode_seed
from mjmultion.evaluation.frames import FrameComposer
from mjmultion.evaluation.rollout import VideoWriter, rollout
from mjmultion.evaluation.store import EvaluationError
from mjmultion.geometry import GridSpec
from mjmultion.scene.scene import load_scene


def _read_video(path):
    """(codec name, pixel format, decoded RGB frames) of a video file."""
    with av.open(str(path)) as c:
        s = c.streams.video[0]
        frames = [f.to_ndarray(format="rgb24") for f in c.decode(s)]
        return s.codec_context.name, s.codec_context.pix_fmt, frames


def test_rollout_writes_h264_video_figure_metrics(tmp_path):
    out = tmp_path / "ro"
    rep = rollout("random", "Alderbrook", 2, episode=1, seed=3, out=out, max_steps=20, size=(80, 60))
    assert rep["result"].timesteps == 20 and rep["frames"] == 21
    codec, pix_fmt, frames = _read_video(out / "rollout.mp4")
    assert (codec, pix_fmt) == ("h264", "yuv420p")  # what browsers play
    assert len(frames) == 21
    h, w = frames[0].shape[:2]
    assert (w, h) == rep["frame_size"] and w % 2 == 0 and h % 2 == 0
    fig = cv2.imread(str(out / "trajectory.png"))
    assert fig is not None and fig.shape[1] >= 900
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["result"]["timesteps"] == 20 and doc["result"]["agent"] == "random"
    assert len(doc["trajectory"]["poses"]) == 21 and len(doc["trajectory"]["actions"]) == 20
    assert doc["args"]["episode"] == 1 and doc["agent_seed"] == episode_seed(3, "random", 2, "Alderbrook", 1)
    # the same directory again without a video: the old video must not stay beside the new metrics
    rep = rollout("random", "Alderbrook", 2, episode=0, out=out, max_steps=5, video=False)
    assert str(out / "rollout.mp4") in rep["removed"] and not (out / "rollout.mp4").exists()
    assert json.loads((out / "metrics.json").read_text())["result"]["timesteps"] == 5


def test_video_writer_errors_are_clear(tmp_path):
    with pytest.raises(RuntimeError, match="cannot write the video .*v.mp4"):
        VideoWriter(tmp_path / "no" / "such" / "dir" / "v.mp4", (64, 48))
    with pytest.raises(ValueError, match="even frame size.*65x48"):
        VideoWriter(tmp_path / "v.mp4", (65, 48))
    for fps in (0, -1, float("nan"), "8"):
        with pytest.raises(ValueError, match="fps must be"):
            VideoWriter(tmp_path / "v.mp4", (64, 48), fps=fps)
    with VideoWriter(tmp_path / "v.mp4", (64, 48), fps=2.5) as w:
        with pytest.raises(ValueError, match="frame is 32x48"):
            w.write(np.zeros((48, 32, 3), np.uint8))
        w.write(np.full((48, 64, 3), 200, np.uint8))
    assert len(_read_video(tmp_path / "v.mp4")[2]) == 1


def test_rollout_output_directory_errors(tmp_path):
    afile = tmp_path / "a_file"
    afile.write_text("x")
    with pytest.raises(EvaluationError, match="not a directory"):
        rollout("random", "Alderbrook", 2, out=afile, max_steps=2)
    with pytest.raises(EvaluationError, match="cannot create the output directory"):
        rollout("random", "Alderbrook", 2, out=afile / "sub", max_steps=2)
    with pytest.raises(ValueError, match="fps must be"):
        rollout("random", "Alderbrook", 2, out=tmp_path / "o", max_steps=2, fps=0)
    assert not (tmp_path / "o").exists()  # refused before anything was written


@pytest.mark.parametrize("args, message", [
    (["--out", "/sys/mjmultion_test"], "cannot create the output directory /sys/mjmultion_test"),  # unwritable
    (["--fps", "0"], "fps must be"),
])
def test_rollout_cli_refuses_bad_output(args, message, run_command):
    p = run_command("rollout", "--agent", "random", "--scene", "Alderbrook", "--k", "2", "--max-steps", "2", *args)
    assert p.returncode == 2 and message in p.stderr and "Traceback" not in p.stderr, p.stderr


def _lab_distance(a, b) -> float:
    lab = cv2.cvtColor(np.array([[a, b]], np.uint8), cv2.COLOR_RGB2Lab)[0].astype(float)
    return float(np.linalg.norm(lab[0] - lab[1]))


def test_goal_and_path_colours_lie_outside_the_class_palette():
    for colour in (plots.GOAL_COLOR, plots.PATH_COLOR):
        nearest = min(_lab_distance(colour, c.color) for c in catalog.CLASSES)
        assert nearest > 60, (colour, nearest)


# ---- the frame layout -------------------------------------------------------------------------------
class _Map:
    """A semantic map over the apartment: explored up to a given x, a wall and a chair at fixed places."""

    def __init__(self, scene, explored_to_x: float):
        self.grid = GridSpec.covering(scene.bounds, margin=1.0)
        self.map = np.zeros((20,) + self.grid.shape, dtype=np.float32)
        r0, c0 = self.grid.to_cell(scene.bounds[0], scene.bounds[1])
        r1, c1 = self.grid.to_cell(explored_to_x, scene.bounds[3])
        self.map[1, r0:r1, c0:c1] = 1  # explored
        r, c = self.grid.to_cell(2.0, 2.0)
        self.map[4, r:r + 6, c:c + 6] = 1  # a chair
        self.map[0, r0:r1, c0] = 1  # a wall


class _MapAgent:
    goal_kind = "ltg"

    def __init__(self, smap, goal_xy):
        self.semantic_map = smap
        self.goal_mask = np.zeros(smap.grid.shape, dtype=bool)
        r, c = smap.grid.to_cell(*goal_xy)
        self.goal_mask[r, c] = True  # a one-cell goal must still show


def _obs(w=80, h=60):
    return {"rgb": np.zeros((h, w, 3), np.uint8), "depth": np.full((h, w), 2.0, np.float32),
            "labels": np.zeros((h, w), np.uint8)}


def _map_panel(comp, frame):
    return frame[comp.top:comp.top + comp.mh, 2 * comp.pw:2 * comp.pw + comp.mw]


def test_frame_shows_goal_path_robot_in_a_map_view_that_does_not_move():
    scene = load_scene("Alderbrook", "test")
    comp = FrameComposer(scene, 80, 60, 600, ("chair", "bed"), title="test")
    w, h = comp.frame_size
    assert w % 2 == 0 and h % 2 == 0
    poses = [[1.5, 1.5, 0.0], [1.75, 1.5, 0.3], [2.5, 3.0, 1.0]]
    small = comp.frame(_obs(), _MapAgent(_Map(scene, 3.0), (4.0, 4.0)), poses, [1, 1], [])
    big = comp.frame(_obs(), _MapAgent(_Map(scene, scene.bounds[2]), (4.0, 4.0)), poses, [1, 1], [])
    assert small.shape == big.shape == (h, w, 3)
    chair = np.array(catalog.class_by_name("chair").color)
    where = [np.argwhere((_map_panel(comp, f) == chair).all(axis=2)) for f in (small, big)]
    assert len(where[0]) > 0 and np.array_equal(where[0], where[1])  # the chair stays put as the map grows
    panel = _map_panel(comp, big)
    assert (panel == plots.GOAL_COLOR).all(axis=2).sum() >= 9  # a one-cell goal drawn big enough to see
    assert (panel == plots.PATH_COLOR).all(axis=2).any()
    assert (panel == plots.ROBOT_COLOR).all(axis=2).any()
    # without a map: the apartment picture, the same frame size
    frame = comp.frame(_obs(), object(), poses, [1, 1], [(2, "chair", [1.0, 1.0])])
    assert frame.shape == (h, w, 3)
    assert (_map_panel(comp, frame) == plots.PATH_COLOR).all(axis=2).any()


def test_frame_legend_lists_the_classes_in_the_apartment():
    scene = load_scene("Alderbrook", "test")
    comp = FrameComposer(scene, 160, 120, 600, ("chair", "bed"))
    names = [e.text for e in comp.class_entries]
    assert set(scene.classes()) <= set(names)
    assert not set(names) & ({c.name for c in catalog.CLASSES} - set(scene.classes()))  # only those present
    assert {e.text for e in comp.class_entries if e.bold} == {"chair", "bed"}  # the targets stand out
    # the depth colour bar: viridis from near (bright) to far (dark), with black for no reading
    bar = plots.depth_colour_bar(320)
    row = bar[10, 8:308].astype(int)
    assert (row[:20] == 0).all() and row[40].sum() > row[-5].sum()


def test_trajectory_figure_legend_names_what_fades():
    scene = load_scene("Alderbrook", "test")
    fig = plots.trajectory_figure(scene, [[1.5, 1.5, 0.0], [2.0, 1.5, 0.0]], [], ("chair",), "caption")
    faded = plots._dim(np.array([[catalog.class_by_name("bed").color]], np.uint8), plots.FADE)[0, 0]
    legend = fig[-200:]
    assert (legend == faded).all(axis=2).any()  # the faded bed colour is explained below the map


# seed 12: a five-room home (3 s of view search); seed 0, the demo's default (nine rooms, 3,600 candidate
# views rendered, 8-15 s), runs under -m slow
@pytest.mark.parametrize("seed", [12, pytest.param(0, marks=pytest.mark.slow)])
def test_demo_frames_are_labelled_informative_views(tmp_path, run_command, seed):
    p = run_command("demo", "--out", tmp_path, "--seed", seed, "--size", "80x60")
    assert p.returncode == 0, p.stderr
    views = [line for line in p.stdout.splitlines() if line.startswith("  view ")]
    assert len(views) >= 4
    for line in views:  # no camera against a wall or an oven: every view sees the room
        median = float(line.split("median depth ")[1].split(" m")[0])
        assert median >= 1.2, line
    frames = cv2.imread(str(tmp_path / "frames.png"))
    assert frames.shape[1] == 190 + 3 * 80 and frames.shape[0] > len(views) * 60  # a label column, titles, legend
    top = cv2.imread(str(tmp_path / "topdown.png"))
    assert top.shape[1] >= 900
