"""Benchmarks of mjmultion's hot paths; prints a flat dict of metrics, and writes it to JSON with --out.

    mjmultion bench [--out FILE.json] [--quick] [--scene PATH] [--groups a,b] [--no-large]
                    [--semantics gt|predicted] [--segmenter FILE]

Each group of metrics is one ``bench_*`` function here returning a flat dict (the timing code lives
in `mjmultion.benchmarks`); `main` merges them with the machine info. Add a group by writing a
function and listing it in ``GROUPS``. The groups also run on the largest shipped test apartment
(keys ``*_large``) unless --no-large or --quick. --quick runs every group once at small sizes on
the one apartment (under a minute on a 2-core machine; the figures are then rough), as a check that
all of them work; ``bench_s_<group>`` says what each took.

With --semantics predicted the agent and learning groups run with the segmenter's labels (the
shipped segmenter, or --segmenter FILE), and their keys end in ``_predicted``; the segmenter group
times the segmenter itself (``segmenter_ms``).

The scene is --scene PATH, else the first shipped ``scenes/test/*.xml``, else (or with
``--scene standin``) a stand-in apartment built with MjSpec (`benchmarks.render.standin_apartment_spec`).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import mjmultion  # noqa: F401 - first: it sets MUJOCO_GL before mujoco's own renderer is imported

# isort: split
import mujoco
import numpy as np

from mjmultion import paths
from mjmultion.benchmarks.render import Floor, median_ms, standin_apartment_spec

STANDIN = "standin"


def resolve_scene(scene: str | None) -> str | None:
    """--scene, else the first shipped ``scenes/test/*.xml``; None means the stand-in."""
    if scene == STANDIN:
        return None
    if scene is not None:
        return scene
    shipped = sorted((paths.SCENES_DIR / "test").glob("*.xml"))
    return str(shipped[0]) if shipped else None


def scene_source(scene: str | None) -> str:
    """Where the benchmarked scene came from: its path relative to the shipped data, or 'standin'."""
    path = resolve_scene(scene)
    return STANDIN if path is None else paths.data_relative(path)


def load_model(scene: str | None) -> mujoco.MjModel:
    path = resolve_scene(scene)
    return standin_apartment_spec().compile() if path is None else mujoco.MjModel.from_xml_path(path)


def machine_info() -> dict:
    return {
        "machine_cpu_count": os.cpu_count(),
        "machine_load_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None,
        "machine_platform": platform.platform(),
        "machine_python": platform.python_version(),
        "mujoco_version": mujoco.__version__,
        "numpy_version": np.__version__,
        "MUJOCO_GL": os.environ.get("MUJOCO_GL", ""),
    }


# ---- metric groups: f(scene, quick, large) -> flat dict ------------------------------------
def bench_render(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """Per-frame times of mjmultion's Renderer and of the plain-mujoco floor (`benchmarks.render`)."""
    from mjmultion.benchmarks.render import bench_render as render

    return render(load_model(scene), quick, large)


def bench_scenes(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """Generating one apartment (median over seeds, files not written), compiling a shipped one, and
    the geodesics of a new apartment (every goal instance's reach and distance field, no cache).

    ``large``: the generation times are of the benchmarked apartment's own seed, repeated.
    """
    from mjmultion.scene.generate import generate_scene
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.geodesics import compute

    path = resolve_scene(scene)
    comp = []
    for _ in range(2 if quick else 10):
        t = time.perf_counter()
        load_model(path or STANDIN)
        comp.append(time.perf_counter() - t)
    out = {}
    if path is not None:
        shipped = load_scene(path)
        seeds = [shipped.meta["seed"]] * (1 if quick else 5) if large else range(9000, 9002 if quick else 9010)
        geo = []
        for _ in range(1 if quick else 5):
            t = time.perf_counter()
            compute(load_scene(path))
            geo.append(time.perf_counter() - t)
        out["geodesics_s"] = round(statistics.median(geo), 4)
    else:
        seeds = range(9000, 9002 if quick else 9010)
    gen = []
    for seed in seeds:
        t = time.perf_counter()
        generate_scene(seed)
        gen.append(time.perf_counter() - t)
    # the first compile in a process reads the mesh files; MuJoCo caches them for later ones
    return {"scene_gen_s": round(statistics.median(gen), 4), "scene_gen_max_s": round(max(gen), 4),
            "compile_s": round(statistics.median(comp), 4), "compile_first_s": round(comp[0], 4), **out}


def bench_env(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """One environment step (action in physics + RGB, depth, labels at 160x120) and one reset."""
    path = resolve_scene(scene)
    if path is None:
        return {}
    env = mjmultion.load(Path(path).stem, k=2, seed=0, max_steps=10_000)
    resets = []
    for _ in range(2 if quick else 10):
        t = time.perf_counter()
        env.reset()
        resets.append(time.perf_counter() - t)
    rng = np.random.default_rng(0)
    steps, n = [], 40 if quick else 300
    for _ in range(n):
        action = int(rng.choice([1, 1, 1, 2, 3]))
        t = time.perf_counter()
        env.step(action)
        steps.append(time.perf_counter() - t)
    # the floor: a plain mujoco.Renderer (no multisampling, as ours), same model and robot camera,
    # the three passes and nothing else
    plain = Floor(env.physics.model.ptr, 160, 120, offsamples=0)
    floor = [sum(plain.frame(env.physics.data.ptr, "robot/camera")) for _ in range(n // 3)]
    plain.close()
    env.close()
    step_ms, floor_ms = median_ms(steps), median_ms(floor)
    return {"env_step_ms": step_ms, "env_steps_per_s": round(1e3 / step_ms, 1), "env_floor_ms_160": floor_ms,
            "env_overhead_ratio": round(step_ms / floor_ms, 3), "reset_s": round(statistics.median(resets), 4),
            "reset_first_s": round(resets[0], 4)}


def bench_robot(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """Physics alone: one forward and one turn action of the robot in the apartment."""
    from mjmultion.benchmarks.robot import bench_actions

    path = resolve_scene(scene)
    if path is None:
        return {}
    start = mjmultion.load(Path(path).stem, k=2, episode=0).task._fixed.start
    return {f"robot_{k}": v for k, v in bench_actions(path, start=start, repeats=5 if quick else 20).items()}


def bench_mapping(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """One 160x120 frame into the full semantic map (real frames of a shipped test apartment)."""
    from mjmultion.benchmarks.mapping import BENCH_SCENE, bench_mapper

    path = resolve_scene(scene)
    return bench_mapper(quick, Path(path).stem if large and path else BENCH_SCENE)


def bench_planning(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """One FMM local-policy step on the full map (median over episodes driven in the environment)."""
    from mjmultion.benchmarks.planning import bench_planner

    path = resolve_scene(scene)
    return bench_planner(quick, (Path(path).stem,)) if large and path else bench_planner(quick)


def bench_agent(scene: str | None, quick: bool = False, large: bool = False, env_options: dict | None = None) -> dict:
    """One step of the modular navigator (environment + mapper + planner) in one process."""
    from mjmultion.agents import make_agent
    from mjmultion.runner import start_episode

    path = resolve_scene(scene)
    if path is None:
        return {}
    times, steps = [], 0
    for episode in range(1 if quick else 3):
        env = mjmultion.load(Path(path).stem, k=3, episode=episode, max_steps=40 if quick else 400,
                             **(env_options or {}))
        agent = make_agent("frontier", seed=episode)
        ts, _ = start_episode(env, agent)
        while not ts.last():
            t = time.perf_counter()
            ts = env.step(agent.act(ts))
            times.append(time.perf_counter() - t)
        steps += env.episode_stats()["timesteps"]
        env.close()
    ms = median_ms(times)
    return {"agent_step_ms": ms, "agent_steps_per_s": round(1e3 / ms, 1), "agent_step_mean_ms": round(
        1e3 * statistics.fmean(times), 3), "agent_steps_timed": steps}


def bench_learning(scene: str | None, quick: bool = False, large: bool = False,
                   env_options: dict | None = None) -> dict:
    """The learner: one SAC update, a short training run, one step of the SAM agent."""
    from mjmultion.benchmarks.learning import bench_sac, bench_sam_agent, bench_training

    path = resolve_scene(scene)
    out = {} if large or env_options else bench_sac(quick)  # the update does not depend on the semantics
    if not large:
        out.update(bench_training(quick, env_options))
    return {**out, **(bench_sam_agent(Path(path).stem, quick, env_options) if path else {})}


def bench_segmenter(scene: str | None, quick: bool = False, large: bool = False,
                    env_options: dict | None = None) -> dict:
    """One 160x120 frame through the segmenter (two threads)."""
    from mjmultion.benchmarks.segmenter import bench_segmenter as bench

    return bench(quick, (env_options or {}).get("segmenter"))


def bench_prior(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """One call of the map prior on the navigator's 680 x 680 map (two threads)."""
    from mjmultion.benchmarks.prior import bench_prior as bench

    return bench(quick)


def bench_distributed(scene: str | None, quick: bool = False, large: bool = False) -> dict:
    """Evaluation on the local and ray backends, two workers each (shipped Alderbrook, whatever the scene)."""
    from mjmultion.benchmarks.distributed import bench_eval_backends

    return bench_eval_backends(quick)


GROUPS = (bench_scenes, bench_render, bench_robot, bench_env, bench_mapping, bench_planning, bench_agent,
          bench_learning, bench_segmenter, bench_prior, bench_distributed)
SEMANTIC_GROUPS = (bench_agent, bench_learning, bench_segmenter)  # given the semantics' env options
LARGE_GROUPS = (bench_scenes, bench_render, bench_env, bench_mapping, bench_planning, bench_agent)


def group_name(group) -> str:
    return group.__name__.removeprefix("bench_")


def largest_test_scene() -> str | None:
    """The shipped test apartment with the largest floor area (its XML path), for the ``*_large`` keys."""
    metas = [(json.loads(p.read_text()).get("area", 0.0), p.with_suffix(".xml"))
             for p in sorted((paths.SCENES_DIR / "test").glob("*.json"))]
    return str(max(metas)[1]) if metas else None


def _measure(group, scene, quick: bool, large: bool, semantics: str, segmenter: str | None) -> dict:
    """One group's figures; with predicted semantics those of the agent and learning groups end in ``_predicted``."""
    if group is bench_segmenter:
        return group(scene, quick=quick, large=large, env_options={"segmenter": segmenter})
    if group not in SEMANTIC_GROUPS:
        return group(scene, quick=quick, large=large)
    if semantics == "gt":
        return group(scene, quick=quick, large=large)
    got = group(scene, quick=quick, large=large, env_options={"semantics": semantics, "segmenter": segmenter})
    return {f"{k}_predicted": v for k, v in got.items()}


def run(groups: list[str], scene: str | None = None, quick: bool = False, large: bool = True,
        semantics: str = "gt", segmenter: str | None = None) -> dict:
    """The metrics of the named groups (and their ``*_large`` figures), with the machine's info and
    the seconds each group took (``bench_s_<group>``, ``bench_wall_s``)."""
    from mjmultion.mapping.segmenter import check_semantics, segmenter_for

    if check_semantics(semantics) == "predicted":
        segmenter_for(semantics, segmenter)  # the file, checked before anything is timed
    metrics: dict = {"scene": scene_source(scene), "quick": bool(quick), "semantics": semantics, **machine_info()}
    t0 = time.perf_counter()
    for group in GROUPS:
        if group_name(group) in groups:
            t = time.perf_counter()
            metrics.update(_measure(group, scene, quick, False, semantics, segmenter))
            metrics[f"bench_s_{group_name(group)}"] = round(time.perf_counter() - t, 1)
    large_groups = [g for g in LARGE_GROUPS if group_name(g) in groups]
    largest = largest_test_scene() if large_groups and large else None
    if largest is not None:  # the same figures on the largest shipped test apartment, as *_large
        metrics["scene_large"] = scene_source(largest)
        for group in large_groups:
            t = time.perf_counter()
            metrics.update({f"{k}_large": v for k, v in
                            _measure(group, largest, quick, True, semantics, segmenter).items()})
            metrics[f"bench_s_{group_name(group)}_large"] = round(time.perf_counter() - t, 1)
    metrics["bench_wall_s"] = round(time.perf_counter() - t0, 2)
    return metrics


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    names = [group_name(g) for g in GROUPS]
    parser = argparse.ArgumentParser(prog="mjmultion bench", description=__doc__, formatter_class=HelpFormatter)
    parser.add_argument("--out", default=None, help="JSON file to write the metrics to (default: print them only)")
    parser.add_argument("--no-large", action="store_true", help="skip the *_large figures (the largest test home)")
    parser.add_argument("--quick", action="store_true",
                        help="every group at small sizes, without the *_large figures (under a minute)")
    parser.add_argument("--scene", default=None,
                        help=f"MJCF file, or '{STANDIN}' for the built-in stand-in apartment "
                             "(default: the first scenes/test/*.xml, else the stand-in)")
    parser.add_argument("--groups", default=None,
                        help=f"comma-separated groups to run, e.g. distributed,env (default: all: {', '.join(names)})")
    parser.add_argument("--semantics", default="gt", choices=("gt", "predicted"),
                        help="the agents' labels: the renderer's (gt) or the segmenter's (predicted)")
    parser.add_argument("--segmenter", default=None, metavar="FILE",
                        help="the segmenter file (default: the shipped one)")
    args = parser.parse_args(argv)
    chosen = [t.strip() for t in args.groups.split(",") if t.strip()] if args.groups else names
    unknown = [t for t in chosen if t not in names]
    if unknown or not chosen:
        parser.error(f"--groups: unknown {', '.join(unknown) or '(none given)'}; groups are {', '.join(names)}")
    from mjmultion.mapping.segmenter import SegmenterError

    try:
        metrics = run(chosen, args.scene, quick=args.quick, large=not (args.no_large or args.quick),
                      semantics=args.semantics, segmenter=args.segmenter)
    except SegmenterError as err:
        parser.error(str(err))
    for key, value in metrics.items():
        print(f"{key:32s} {value}")
    if args.out is None:
        print("(printed only: give --out FILE.json to keep them, as docs/bench.json is kept)")
        return 0
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(metrics, indent=2) + "\n")
    print(f"wrote {out}")
    return 0
