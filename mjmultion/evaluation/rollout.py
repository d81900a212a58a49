"""One episode offscreen: a video of what the robot saw and mapped, the trajectory figure, the metrics.

`rollout(agent, scene, k, ...)` runs episode ``episode`` of the scene's k-ON episodes with the
agent seeded as `evaluate` seeds it (`episode_seed`), so a rollout replays an evaluated episode,
and writes into ``out``. The scene is a shipped name, an apartment's NAME.xml or
``procedural:SEED``; the episodes of the last two are drawn from ``seed`` as `evaluate` draws them.

- ``rollout.mp4``: per step one frame RGB | depth | labels | map (`plots.FrameComposer`), ~8 fps;
- ``trajectory.png``: the path over the apartment map, start, numbered finds, legend, metrics;
- ``metrics.json``: the EpisodeResult (``to_dict``), the trajectory (poses, actions, found
  events) and the arguments.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from pathlib import Path

import cv2
import numpy as np

from mjmultion.evaluation import plots
from mjmultion.evaluation.evaluate import (
    agent_env_options,
    build_agent,
    check_agents,
    check_request,
    episode_seed,
    scene_episodes,
)
from mjmultion.evaluation.store import EvaluationError

VIDEO_NAME, TRAJECTORY_NAME, METRICS_NAME = "rollout.mp4", "trajectory.png", "metrics.json"


class VideoWriter:
    """cv2.VideoWriter for RGB frames of one size; raises a clear RuntimeError when it cannot be opened."""

    def __init__(self, path: Path | str, size: tuple[int, int], fps: float = 8.0, codec: str = "mp4v"):
        self.path, self.size, self.codec = Path(path), (int(size[0]), int(size[1])), codec
        if len(codec) != 4:
            raise RuntimeError(f"cannot open video writer for {self.path}: codec {codec!r} is not a FourCC "
                               "(4 characters, e.g. 'mp4v')")
        self._w = cv2.VideoWriter(str(self.path), cv2.VideoWriter_fourcc(*codec), float(fps), self.size)
        if not self._w.isOpened():
            self._w.release()
            raise RuntimeError(f"cannot open video writer for {self.path} with codec {codec!r} "
                               f"({self.size[0]}x{self.size[1]} at {fps} fps): is the directory writable and "
                               "the codec available in this OpenCV build?")
        self.frames = 0

    def write(self, rgb: np.ndarray) -> None:
        h, w = rgb.shape[:2]
        if (w, h) != self.size:
            raise ValueError(f"frame is {w}x{h}, the video is {self.size[0]}x{self.size[1]}")
        self._w.write(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))
        self.frames += 1

    def close(self) -> None:
        if self._w is not None:
            self._w.release()
            self._w = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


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
            max_steps: int | None = None, fps: float = 8.0, codec: str = "mp4v",
            agent_factories: Mapping | None = None, args: Mapping | None = None) -> dict:
    """Run one episode offscreen and write the video, trajectory figure and metrics; returns a report."""
    import mjmultion
    from mjmultion.evaluation.runner import run_episode
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.episodes import MAX_STREAM_EPISODES, EpisodeError

    check_agents([agent], agent_factories)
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
    out.mkdir(parents=True, exist_ok=True)
    options = agent_env_options(agent, agent_factories)
    if max_steps is not None:
        options["max_steps"] = max_steps
    agent_seed = episode_seed(seed, agent, k, ref, episode)
    env = mjmultion.load(ref, k=k, split=split, episode=ep, seed=seed, width=width, height=height, **options)
    writer = None
    t0 = time.perf_counter()
    try:
        task = env.task
        bot = build_agent(agent, agent_seed, agent_factories)
        on_step = None
        if video:
            composer = plots.FrameComposer(task.scene, width, height, task.max_steps, ep.targets)
            writer = VideoWriter(out / VIDEO_NAME, composer.frame_size, fps=fps, codec=codec)

            def on_step(ts, agent_obj, traj):
                writer.write(composer.frame(ts.observation, agent_obj, traj.poses, traj.actions, traj.found))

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
            "size": f"{width}x{height}", "video": video, "max_steps": max_steps},
        "agent_seed": agent_seed, "files": files, "frames": frames, "wall_s": round(run_s, 3),
    }
    (out / METRICS_NAME).write_text(json.dumps(doc, indent=1, default=_jsonable) + "\n")
    return {"out": str(out), "files": files, "result": result, "trajectory": traj, "frames": frames,
            "wall_s": run_s, "frame_size": composer.frame_size if video else None}


def _jsonable(x):
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"not JSON serialisable: {x!r}")
