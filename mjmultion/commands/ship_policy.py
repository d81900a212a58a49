"""Ship a trained policy: copy a run's policy.pt to assets/policies/<name>.pt with what documents it.

    mjmultion ship-policy runs/sam [--name sam_seed1] [--frontier]

Writes assets/policies/<name>.pt (checked by loading it back; at most 20 MB), <name>.json (the
run's config, its counts at the checkpoint: decisions, env steps, updates, training hours, and the
file's sha256) and <name>_curves.png (mjmultion plot-training of the run). The name is the run's agent
(what make_agent(agent) loads) unless --name gives another, which must begin with "<agent>_": a
policy shipped beside the agent's own, loaded with make_agent(agent, policy=...). The .json of a policy it
replaces is kept as assets/policies/previous/<name>_<sha256>.json (the first 16 hex digits, as an
evaluation's config.json records them), so that evaluations of the policy shipped before still say
what it was (mjmultion compare reads it).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
from pathlib import Path

from mjmultion.cli import HelpFormatter

MAX_BYTES = 20 * 2 ** 20


def archive(dest: Path, doc: Path, previous: Path) -> Path | None:
    """Keep the .json of the shipped policy `dest` (about to be replaced) as previous/<name>_<sha>.json."""
    from mjmultion.agents.learned import policy_sha

    if not (dest.is_file() and doc.is_file()):
        return None
    sha = policy_sha(dest)
    kept = previous / f"{dest.stem}_{sha}.json"
    previous.mkdir(parents=True, exist_ok=True)
    kept.write_text(json.dumps({**json.loads(doc.read_text()), "sha256": sha}, indent=1) + "\n")
    return kept


def main(argv: list[str] | None = None) -> int:
    from mjmultion.agents.learned import POLICY_DIR, PREVIOUS_DIR, load_policy, policy_sha

    ap = argparse.ArgumentParser(prog="mjmultion ship-policy", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("run", help="training run directory")
    ap.add_argument("--name", help="the shipped file's name (default: the run's agent)")
    ap.add_argument("--frontier", action="store_true", help="draw the frontier line in the curves")
    args = ap.parse_args(argv)
    run = Path(args.run)
    config = json.loads((run / "config.json").read_text())
    agent = config["agent"]
    name = args.name or agent
    if not (name == agent or re.fullmatch(f"{agent}_[A-Za-z0-9_]+", name)):
        ap.error(f"--name must be {agent!r} or begin with {agent + '_'!r} followed by letters, digits or "
                 f"underscores (the run trained {agent}), not {name!r}")
    from mjmultion.agents.base import LEARNED_AGENTS

    if name != agent and name in LEARNED_AGENTS:  # sam_prior: a learned agent of its own, not a SAM beside sam.pt
        ap.error(f"--name {name!r} is another learned agent's own name; give the {agent} policy another name")
    policy = load_policy(run / "policy.pt", agent)
    size = (run / "policy.pt").stat().st_size
    if size > MAX_BYTES:
        print(f"mjmultion ship-policy: error: {run / 'policy.pt'} is {size / 2 ** 20:.1f} MB, over 20 MB",
              file=sys.stderr)
        return 2
    from mjmultion.paths import check_writable

    check_writable(POLICY_DIR, "ship-policy")
    POLICY_DIR.mkdir(parents=True, exist_ok=True)
    dest = POLICY_DIR / f"{name}.pt"
    sha = policy_sha(run / "policy.pt")
    if dest.is_file() and policy_sha(dest) != sha:
        kept = archive(dest, dest.with_suffix(".json"), PREVIOUS_DIR)
        if kept:
            print(f"the policy it replaces is documented in {kept}")
    shutil.copyfile(run / "policy.pt", dest)
    load_policy(dest, agent)
    meta = {"agent": agent, "run": run.name, "config": config, "trained": policy.meta,
            "bytes": size, "sha256": sha}
    (POLICY_DIR / f"{name}.json").write_text(json.dumps(meta, indent=1) + "\n")
    from mjmultion.commands import plot_training

    plot_training.main([str(run), "--out", str(POLICY_DIR / f"{name}_curves.png")]
                       + (["--frontier"] if args.frontier else []))
    print(f"shipped {dest} ({size / 2 ** 20:.1f} MB): {policy.meta.get('decisions')} decisions, "
          f"{policy.meta.get('train_hours', 0):.2f} h")
    return 0
