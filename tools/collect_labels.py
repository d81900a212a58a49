"""Collect a teacher's labelled states on new procedural homes, for offline fits (tools/label_fit.py).

    python tools/collect_labels.py --teacher room_oracle --decisions 8000 --out runs/labels_room
        [--workers 2] [--label-every 5] [--seed 0] [--fresh 1.0] [--chunk 500]

No learner runs: the teacher takes every decision (`DecisionEnv.teacher_action`), in ``--workers``
`DecisionEnv` processes, each episode on a new procedural home with ``--fresh 1.0`` (the default;
never one of the 25 train homes, so that the validation episodes on them stay unseen). Each
decision's state, and with ``--label-every M`` every M-th step's on the way to its goal, is kept
with the teacher's action and the actions of every live frontier blob it chose among, nearest
first (`GoalDecoder.candidates`; the first is the frontier explorer's choice), in
``OUT/replay/labels_NNNNN.npz`` (`training.read_label_chunk`; views bit-packed), written every
``--chunk`` decisions and when the run is stopped (Ctrl-C, SIGTERM). ``OUT/config.json`` holds the
settings (the agent whose targets the views encode, and the view), ``OUT/summary.json`` the counts
and the time taken. The views are the shipped policies' ("blob" goals, the window on the action's
centre).
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402


def make_env(teacher: str, seed: int, fresh: float, label_every: int, ks: tuple, view: dict):
    from mjmultion.agents.decision import DecisionEnv
    from mjmultion.scene.scene import list_scenes

    return DecisionEnv(list_scenes("train"), ks=ks, split="train", reward="sam", view=view, seed=seed, fresh=fresh,
                       teacher=teacher, label_every=label_every, candidates=True, bonus_per="decision")


def collect(out: Path, teacher: str, decisions: int, workers: int, label_every: int, seed: int, fresh: float,
            chunk: int, ks: tuple = (2, 3), progress: bool = True) -> dict:
    from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv

    from mjmultion.agents.training import _save_label_chunk
    from mjmultion.agents.view import ViewConfig

    view = ViewConfig(goal="blob", centre="action")
    if (out / "config.json").exists():
        raise SystemExit(f"collect_labels.py: error: {out} already holds a collection; choose another --out")
    (out / "replay").mkdir(parents=True, exist_ok=True)
    config = {"agent": "sam", "teacher": teacher, "view": view.to_dict(), "ks": list(ks), "fresh": fresh,
              "seed": seed, "workers": workers, "label_every": label_every, "decisions": decisions}
    (out / "config.json").write_text(json.dumps(config, indent=1) + "\n")
    n = max(workers, 1)
    fns = [partial(make_env, teacher, int(np.random.SeedSequence([seed, i]).generate_state(1)[0]), fresh,
                   label_every, ks, view.to_dict()) for i in range(n)]
    envs = (AsyncVectorEnv(fns, context="spawn", autoreset_mode=AutoresetMode.SAME_STEP) if workers
            else SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP))
    count = {"decisions": 0, "episodes": 0, "env_steps": 0, "labelled_states": 0, "chunks": 0, "seconds": 0.0}
    items, start = [], time.monotonic()

    def flush() -> None:
        if items:
            _save_label_chunk(out / "replay" / f"labels_{count['chunks']:05d}.npz", items)
            count["chunks"] += 1
            count["labelled_states"] += len(items)
            items.clear()
        count["seconds"] = round(time.monotonic() - start, 1)
        (out / "summary.json").write_text(json.dumps(count, indent=1) + "\n")

    try:
        obs, _ = envs.reset()
        while count["decisions"] < decisions:
            actions = np.stack(envs.call("teacher_action")).astype(np.float32)
            cands = envs.call("candidate_actions")
            states = [(obs["map"][i], obs["targets"][i], actions[i], cands[i]) for i in range(n)]
            obs, _, terminated, truncated, info = envs.step(actions)
            between = envs.call("take_labels")
            for i in range(n):  # each decision's state, then those labelled on its way
                items.extend([states[i], *between[i]])
                end = bool(terminated[i] or truncated[i])
                count["env_steps"] += int((info["final_info"] if end else info)["steps"][i])
                count["episodes"] += end
            count["decisions"] += n
            if progress:
                print(f"\r{count['decisions']} decisions, {count['episodes']} episodes, "
                      f"{count['labelled_states'] + len(items)} labelled states", end="", flush=True)
            if count["decisions"] // chunk > (count["decisions"] - n) // chunk:
                flush()
    finally:
        flush()
        envs.close(terminate=True)
        if progress:
            print()
    return count


def main(argv=None) -> int:
    from mjmultion.agents.decision import TEACHERS

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--teacher", required=True, choices=TEACHERS)
    ap.add_argument("--decisions", type=int, required=True, help="decisions to collect (all workers together)")
    ap.add_argument("--out", type=Path, required=True, help="a new directory")
    ap.add_argument("--workers", type=int, default=2, help="DecisionEnv processes (default 2; 0: in this process)")
    ap.add_argument("--label-every", type=int, default=5,
                    help="also label every M-th step on the way to a goal (default 5; 0: decisions only)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--fresh", type=float, default=1.0,
                    help="share of episodes on new procedural homes (default 1: never a train home)")
    ap.add_argument("--chunk", type=int, default=500, help="decisions per label chunk (default 500)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    for name in ("decisions", "chunk"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} must be >= 1")
    if args.workers < 0 or args.label_every < 0:
        ap.error("--workers and --label-every must be >= 0")
    if not 0.0 <= args.fresh <= 1.0:
        ap.error(f"--fresh is a share in [0, 1], not {args.fresh}")

    def _terminate(signum, frame):  # a kill writes what was collected, as Ctrl-C does
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _terminate)
    try:
        count = collect(args.out, args.teacher, args.decisions, args.workers, args.label_every, args.seed,
                        args.fresh, args.chunk, progress=not args.no_progress)
    except KeyboardInterrupt:
        print(f"\ninterrupted: what was collected is in {args.out / 'replay'} ({args.out / 'summary.json'})",
              file=sys.stderr)
        return 130
    print(f"collected {count['decisions']} decisions, {count['episodes']} episodes, {count['labelled_states']} "
          f"labelled states in {count['seconds'] / 3600:.2f} h: {args.out / 'replay'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
