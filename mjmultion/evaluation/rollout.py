"""One episode offscreen: a video of what the robot saw and mapped, the trajectory figure, the metrics.

`rollout(agent, scene, k, ...)` runs episode ``episode`` of the scene's k-ON episodes with the
agent seeded as `evaluate` seeds it (`episode_seed`), so a rollout replays an evaluated episode,
and writes into ``out``. The scene is a shipped name, an apartment's NAME.xml or
``procedural:SEED``; the episodes of the last two are drawn from ``seed`` as `evaluate` draws them.

- ``rollout.mp4``: per step one frame RGB | depth | labels | map with titles, legends and the
  episode's state (`frames.FrameComposer`), H.264 at 8 fps (`VideoWriter`); with
  ``semantics="predicted"`` (the segmenter file ``segmenter``, None: the shipped one) the labels
  panel shows the segmenter's labels, and a third column the ground truth (`env.truth_labels`) and
  where the two differ;
- ``trajectory.png``: the path over the apartment map, start, numbered finds, legend, metrics;
- ``metrics.json``: the EpisodeResult (``to_dict``), the trajectory (poses, actions, found
  events), the arguments, the semantics and the segmenter file ({path, sha256}, or null).
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Mapping
from fractions import Fraction
from pathlib import Path

import numpy as np

from mjmultion.evaluation import plots
from mjmultion.evaluation.frames import FrameComposer
from mjmultion.evaluation.plan import (
    ClassAgent,
    agent_env_options,
    build_agent,
    check_agents,
    check_request,
    check_segmenter,
    episode_seed,
    scene_episodes,
)
from mjmultion.evaluation.store import EvaluationError

VIDEO_NAME, TRAJECTORY_NAME, METRICS_NAME = "rollout.mp4", "trajectory.png", "metrics.json"


class VideoWriter:
    """An H.264 MP4 (yuv420p, the format browsers play) of RGB frames of one even size.

    Written with PyAV, whose wheels ship FFmpeg with libx264; the moov atom goes first
    (``faststart``) so that a browser starts playing before the whole file has loaded. Bad
    arguments raise ValueError, a file that cannot be written RuntimeError, both saying why.
    """

    CODEC, PIX_FMT = "libx264", "yuv420p"

    def __init__(self, path: Path | str, size: tuple[int, int], fps: float = 8.0, crf: int = 30):
        import av

        self.path, self.size = Path(path), (int(size[0]), int(size[1]))
        w, h = self.size
        if w < 2 or h < 2 or w % 2 or h % 2:
            raise ValueError(f"an H.264 video in {self.PIX_FMT} needs an even frame size, not {w}x{h}")
        check_fps(fps)
        try:  # opened here so that a bad path fails now (FFmpeg would say nothing until the end)
            self._file = open(self.path, "w+b")
        except OSError as err:
            raise RuntimeError(f"cannot write the video {self.path}: {err.strerror or err}") from err
        self._c = av.open(self._file, mode="w", format="mp4", options={"movflags": "+faststart"})
        self._s = self._c.add_stream(self.CODEC, rate=Fraction(fps).limit_denominator(1000))
        self._s.width, self._s.height, self._s.pix_fmt = w, h, self.PIX_FMT
        self._s.options = {"crf": str(crf), "preset": "veryfast"}
        self._frame = av.VideoFrame
        self.frames = 0

    def write(self, rgb: np.ndarray) -> None:
        h, w = rgb.shape[:2]
        if (w, h) != self.size:
            raise ValueError(f"frame is {w}x{h}, the video is {self.size[0]}x{self.size[1]}")
        frame = self._frame.from_ndarray(np.ascontiguousarray(rgb, dtype=np.uint8), format="rgb24")
        self._c.mux(self._s.encode(frame))
        self.frames += 1

    def close(self) -> None:
        if self._c is not None:
            try:
                self._c.mux(self._s.encode(None))  # flush the encoder
            finally:
                self._c.close()
                self._file.close()
                self._c = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def check_fps(fps) -> float:
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not math.isfinite(fps) or not 0 < fps <= 240:
        raise ValueError(f"fps must be a number of frames per second in (0, 240], not {fps!r}")
    return float(fps)


def prepare_out(out: Path) -> list[Path]:
    """Create the output directory (a clear EvaluationError when it cannot be) and remove a previous
    rollout's files from it, so that a directory never mixes two rollouts; returns what was removed."""
    if out.exists() and not out.is_dir():
        raise EvaluationError(f"output {out} exists and is not a directory: give a directory (--out DIR)")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise EvaluationError(f"cannot create the output directory {out}: {err.strerror or err}") from err
    if not os.access(out, os.W_OK | os.X_OK):
        raise EvaluationError(f"cannot write into the output directory {out}: permission denied")
    removed = []
    for name in (VIDEO_NAME, TRAJECTORY_NAME, METRICS_NAME):
        if (out / name).is_file():
            (out / name).unlink()
            removed.append(out / name)
    return removed


def parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in str(text).lower().split("x"))
    except ValueError as err:
        raise EvaluationError(f"size must be WIDTHxHEIGHT (e.g. 160x120), not {text!r}") from err
    if w < 1 or h < 1:
        raise EvaluationError(f"size must be positive, not {text!r}")
    return w, h


def _caption(result) -> str:
    found = sum(v is not None for v in result.found_steps.values())
    text = (f"success {'yes' if result.success else 'no'} | found {found}/{result.k} | timesteps {result.timesteps} | "
            f"path length {result.path_length:.2f} m | g {result.g:.2f} m | G-SPL {100 * result.g_spl:.1f}%")
    return text + (f" | ERROR {result.error}" if result.error else "")


def rollout(agent: str, scene: str, k: int, split: str = "test", episode: int = 0, seed: int = 0,
            out: Path | str | None = None, size: tuple[int, int] = (160, 120), video: bool = True,
            max_steps: int | None = None, fps: float = 8.0,
            agent_factories: Mapping | None = None, args: Mapping | None = None, semantics: str = "gt",
            segmenter: str | Path | None = None) -> dict:
    """Run one episode offscreen and write the video, trajectory figure and metrics; returns a report.

    A previous rollout's files in ``out`` are removed first (reported under ``removed``): with
    ``video=False`` no old video is left beside the new metrics.
    """
    import mjmultion
    from mjmultion.runner import run_episode
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.episodes import MAX_STREAM_EPISODES, EpisodeError

    seg_record, seg_path, _ = check_segmenter(semantics, segmenter, size)
    check_agents([agent], agent_factories)
    fps = check_fps(fps)
    _, refs = check_request(split, [k], [scene], seed)
    if len(refs) != 1:
        raise EvaluationError(f"a rollout runs one scene; {scene!r} names {len(refs)}")
    ref = refs[0]
    sc = load_scene(ref, split, check=False)  # check_request checked it
    if isinstance(episode, bool) or not isinstance(episode, int):
        raise EpisodeError(f"episode must be an index, not {episode!r}")
    if sc.shipped:
        n = len(scene_episodes(sc, k, 10**9, split, seed))
        if not 0 <= episode < n:
            raise EpisodeError(f"scene {scene} has {n} {k}-ON {split} episodes (0..{n - 1}); episode {episode!r} "
                               "does not exist")
    elif not 0 <= episode < MAX_STREAM_EPISODES:
        raise EpisodeError(f"scene {scene} draws its episodes on the fly, numbered 0..{MAX_STREAM_EPISODES - 1}; "
                           f"episode {episode!r} does not exist")
    ep = scene_episodes(sc, k, episode + 1, split, seed)[episode]
    width, height = size
    out = Path(out) if out is not None else Path("out/rollout") / f"{agent}_{sc.name}_k{k}_ep{episode}"
    removed = prepare_out(out)
    options = agent_env_options(agent, agent_factories)
    if max_steps is not None:
        options["max_steps"] = max_steps
    options["semantics"] = semantics
    if seg_path is not None:
        options["segmenter"] = seg_path
    agent_seed = episode_seed(seed, agent, k, ref, episode)
    env = mjmultion.load(ref, k=k, split=split, episode=ep, seed=seed, width=width, height=height, **options)
    writer = None
    t0 = time.perf_counter()
    try:
        task = env.task
        bot = build_agent(agent, agent_seed, agent_factories)
        on_step = None
        if video:
            where = sc.name if sc.shipped else scene
            predicted = semantics != "gt"
            composer = FrameComposer(task.scene, width, height, task.max_steps, ep.targets,
                                     title=f"{agent} | {where} | {k}-ON episode {episode}"
                                     + (" | predicted semantics" if predicted else ""), truth_labels=predicted)
            writer = VideoWriter(out / VIDEO_NAME, composer.frame_size, fps=fps)

            def on_step(ts, agent_obj, traj):
                writer.write(composer.frame(ts.observation, agent_obj, traj.poses, traj.actions, traj.found,
                                            truth=env.truth_labels() if predicted else None))

        result, traj = run_episode(env, bot, on_step)
        result.agent = agent
        run_s = time.perf_counter() - t0
        frames = writer.frames if writer is not None else 0
    finally:
        if writer is not None:
            writer.close()
        scene_obj = env.task.scene
        env.close()
    where = f"{sc.name} ({split})" if sc.shipped else (
        f"{sc.name} ({ref})" if ref.startswith("procedural:") else sc.xml_path.name)
    title = (f"{agent} | {where} | {k}-ON episode {episode} (id {result.episode_id}) | targets: "
             + ", ".join(result.targets))
    fig = plots.trajectory_figure(scene_obj, traj.poses, traj.found, result.targets, _caption(result), title)
    plots.write_png(out / TRAJECTORY_NAME, fig)
    files = {"trajectory": str(out / TRAJECTORY_NAME), "metrics": str(out / METRICS_NAME)}
    if video:
        files["video"] = str(out / VIDEO_NAME)
    doc = {
        "result": result.to_dict(),
        "trajectory": {"poses": traj.poses, "actions": traj.actions,
                       "found": [{"step": s, "class": c, "xy": xy} for s, c, xy in traj.found]},
        "args": dict(args) if args is not None else {
            "agent": agent, "scene": scene, "k": k, "split": split, "episode": episode, "seed": seed,
            "size": f"{width}x{height}", "video": video, "max_steps": max_steps, "semantics": semantics,
            "segmenter": None if segmenter is None else str(segmenter)},
        "semantics": semantics, "segmenter": seg_record,
        "agent_seed": agent_seed, "files": files, "frames": frames, "wall_s": round(run_s, 3),
    }
    factory = (agent_factories or {}).get(agent)
    if isinstance(factory, ClassAgent):  # an agent class of one's own: the file (and its sha256) it ran
        doc["agent_class"] = factory.record()
    (out / METRICS_NAME).write_text(json.dumps(doc, indent=1, default=_jsonable) + "\n")
    return {"out": str(out), "files": files, "result": result, "trajectory": traj, "frames": frames,
            "wall_s": run_s, "frame_size": composer.frame_size if video else None,
            "removed": [str(p) for p in removed]}


def _jsonable(x):
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"not JSON serialisable: {x!r}")
