"""Compare agents or training runs on the same episodes: each row's G-SPL paired with a baseline's (ablations).

    mjmultion compare runs/val_base runs/val_sam_reach33 ... [--baseline frontier]
        [--reference assets/policies/sam.json] [--episodes FIRST-LAST] [--k K] [--out docs/training/ablations.md]

Each argument is an evaluation directory (`mjmultion evaluate --out`, for instance on the train split,
whose episode files training never draws from). One row per agent in it; a learned agent is named by
the run its policy file came from (the directory of ``--policy sam=runs/NAME/policy.pt``) and shows
that run's settings that differ from ``--reference`` (the shipped SAM's config by default); a paired
agent's rows (``--pair sam:psm``: ``psm@sam``) are named by B's run, in A's run's order. An agent
or run found in several directories is one row over all their episodes (the first directory's
where they share one).

Besides success and G-SPL per k, each row gives the paired difference in G-SPL to ``--baseline`` on
the episodes both ran (the same scene, k and episode index, so the same targets and start): its
mean and standard error over those episodes, and how many episodes that is. A row whose
difference is within two standard errors of 0 has not been shown to differ from the baseline.

``--episodes FIRST-LAST`` keeps only the episodes of those indices (inclusive) of each scene and k:
for instance episodes no recipe was chosen on, to confirm a choice made on the others. ``--k K``
keeps only the K-ON episodes, for the paired difference at one k.
"""

from __future__ import annotations

import argparse
import csv
import functools
import json
from pathlib import Path

from mjmultion import paths
from mjmultion.cli import HelpFormatter
from mjmultion.task.metrics import mean_se

ROOT = paths.DATA_ROOT  # holds assets/: evaluations record a shipped policy's path relative to it


def episode_range(text: str) -> tuple[int, int]:
    """'FIRST-LAST' (or 'N') as inclusive episode indices, 0 <= FIRST <= LAST."""
    first, _, last = text.partition("-")
    try:
        a, b = int(first), int(last or first)
    except ValueError:
        a, b = -1, -1
    if not 0 <= a <= b:
        raise argparse.ArgumentTypeError(f"must be FIRST-LAST with 0 <= FIRST <= LAST (or one index), not {text!r}")
    return a, b


def read_rows(directory: Path, indices: tuple[int, int] | None = None, k: int | None = None) -> list[dict]:
    """The agents of one evaluation directory: name, run directory (or None) and episodes by key
    (only those whose index lies in ``indices``, inclusive, and of ``k`` targets, if given)."""
    config_path, episodes_path = directory / "config.json", directory / "episodes.csv"
    for path in (config_path, episodes_path):
        if not path.is_file():
            raise SystemExit(f"mjmultion compare: error: {directory} is not an evaluation directory: it has no "
                             f"{path.name}")
    policies = json.loads(config_path.read_text()).get("policies", {})
    by_agent: dict[str, dict] = {}
    with open(episodes_path, newline="") as f:
        for row in csv.DictReader(f):
            if row["error"]:
                continue
            key = (row["scene"], int(row["k"]), int(row["episode"]))
            if (indices is not None and not indices[0] <= key[2] <= indices[1]) or k not in (None, key[1]):
                continue
            by_agent.setdefault(row["agent"], {})[key] = {"success": float(row["success"]),
                                                         "g_spl": float(row["g_spl"])}
    rows = []
    for agent, episodes in by_agent.items():
        base, _, leader = agent.partition("@")  # 'B@A': B run in the order A found the classes (--pair A:B)
        policy = _in_repo(policies[base]["path"]) if base in policies else None
        name, config, decisions = trained_with(policy, policies[base].get("sha256")) if policy else (base, None, "-")
        if leader:
            lead = _in_repo(policies[leader]["path"]) if leader in policies else None
            lead_name = trained_with(lead, policies[leader].get("sha256"))[0] if lead else leader
            name = f"{name} (in {lead_name}'s order)"
        rows.append({"name": name, "agent": agent, "config": config, "decisions": decisions, "episodes": episodes})
    return rows


def _in_repo(path: str) -> Path:
    """A recorded policy path: a relative one is the repository's (evaluate records it so)."""
    return Path(path) if Path(path).is_absolute() else ROOT / path


def _meta(policy: Path) -> dict:
    """A policy file's meta (what training wrote in it), read once per file version."""
    stat = policy.stat()
    return _read_meta(policy.resolve(), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=None)
def _read_meta(policy: Path, mtime_ns: int, size: int) -> dict:
    import torch

    return torch.load(policy, map_location="cpu", weights_only=True).get("meta", {})


def trained_with(policy: Path, sha: str | None = None) -> tuple[str, dict | None, str]:
    """(name, training config, decisions) of a policy file: a run's policy.pt (named by the run) or a
    shipped one (assets/policies/NAME.pt with its NAME.json). ``sha``: what the evaluation recorded of
    the file it ran; where a shipped file has been replaced since, the policy is the one shipped
    earlier, documented in assets/policies/previous/NAME_SHA.json."""
    run, shipped = policy.parent, policy.with_suffix(".json")
    if (run / "config.json").is_file():
        decisions = "?"
        if policy.is_file():  # the count the policy was written at (scalars.csv's last row may be older)
            decisions = str(_meta(policy).get("decisions", "?"))
        if decisions == "?" and (run / "scalars.csv").is_file():
            with open(run / "scalars.csv", newline="") as f:
                logged = list(csv.DictReader(f))
            decisions = logged[-1]["decisions"] if logged else "?"
        return run.name, json.loads((run / "config.json").read_text()), decisions
    if shipped.is_file():
        from mjmultion.agents.learned import PREVIOUS_DIR, policy_sha

        if sha and policy.is_file() and policy_sha(policy) != sha:
            earlier = policy.parent / PREVIOUS_DIR.name / f"{policy.stem}_{sha}.json"
            if not earlier.is_file():
                return f"{policy.stem} (shipped earlier, sha256 {sha})", None, "?"
            doc = json.loads(earlier.read_text())
            return f"{policy.stem} (shipped earlier)", doc["config"], str(doc["trained"]["decisions"])
        doc = json.loads(shipped.read_text())
        return f"{policy.stem} (shipped)", doc["config"], str(doc["trained"]["decisions"])
    doc = shipped_by_sha(sha) if sha else None
    if doc is not None:  # a run directory gone since (a copy of its evaluation in docs/): the shipped file's run
        return doc["run"], doc["config"], str(doc["trained"]["decisions"])
    return str(policy), None, "?"


def shipped_by_sha(sha: str, policies: Path = ROOT / "assets" / "policies") -> dict | None:
    """The document (NAME.json) of the shipped policy, current or earlier, whose file has this sha256."""
    for path in sorted(policies.glob("*.json")) + sorted(policies.glob("previous/*.json")):
        doc = json.loads(path.read_text())
        if doc.get("sha256") == sha:
            return doc
    return None


def settings(config: dict | None, reference: dict) -> str:
    """The settings of a training config that differ from the reference config."""
    if config is None:
        return "-"
    from mjmultion.agents.training import TrainConfig

    full = {**TrainConfig().to_dict(), **config}
    ref = {**TrainConfig().to_dict(), **reference}
    return ", ".join(f"{k}={v}" for k, v in full.items() if ref.get(k) != v) or "(the reference's)"


def paired(a: dict, b: dict) -> tuple[float, float, int]:
    """Mean and standard error of a's G-SPL minus b's over the episodes both ran (percent)."""
    keys = sorted(set(a) & set(b))
    d = [100 * (a[k]["g_spl"] - b[k]["g_spl"]) for k in keys]
    return (*mean_se(d), len(d))


def emit(text: str, out: Path | None) -> None:
    """Print a table, and also write it to ``out`` (markdown) if given."""
    if out:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text)
    print(text, end="")


def per_k(episodes: dict, k: int, measure: str) -> str:
    values = [v[measure] for (_, kk, _), v in episodes.items() if kk == k]
    return f"{100 * sum(values) / len(values):.1f}" if values else "-"


def semantics_of(directory: Path) -> str:
    """The semantics of an evaluation directory's rows (an old config.json without it: gt)."""
    return json.loads((directory / "config.json").read_text()).get("semantics", "gt")


def table(directories: list[Path], baseline: str, reference: dict,
          episodes: tuple[int, int] | None = None, k: int | None = None) -> str:
    kinds = {str(d): semantics_of(d) for d in directories if (d / "config.json").is_file()}
    if len(set(kinds.values())) > 1:
        listed = "; ".join(f"{d}: {v}" for d, v in kinds.items())
        raise SystemExit(f"mjmultion compare: error: the directories map with different semantics ({listed}); "
                         "compare the directories of one semantics at a time")
    by_name: dict[str, dict] = {}  # the same agent or run in several directories: one row over all their episodes
    for r in (r for d in directories for r in read_rows(d, episodes, k)):
        if r["name"] in by_name:
            by_name[r["name"]]["episodes"] = {**r["episodes"], **by_name[r["name"]]["episodes"]}
        else:
            by_name[r["name"]] = r
    rows = [r for r in by_name.values() if r["episodes"]]  # --k: an agent not run at that k has no row
    base = next((r for r in rows if r["name"] == baseline), None)
    if base is None:
        raise SystemExit(f"mjmultion compare: error: no agent named {baseline!r} in {', '.join(map(str, directories))}")
    ks = sorted({kk for r in rows for (_, kk, _) in r["episodes"]})
    head = (["run", "settings (differing from the reference)", "decisions", "episodes"]
            + [f"success {k}-ON" for k in ks] + [f"G-SPL {k}-ON" for k in ks]
            + [f"G-SPL minus {baseline} (paired, ± s.e.)", "paired episodes"])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        changed = settings(r["config"], reference)
        cells = [r["name"], changed, r["decisions"], str(len(r["episodes"]))]
        cells += [per_k(r["episodes"], k, "success") for k in ks] + [per_k(r["episodes"], k, "g_spl") for k in ks]
        if r is base:
            cells += ["(the baseline)", "-"]
        else:
            mean, se, n = paired(r["episodes"], base["episodes"])
            cells += [f"{mean:+.1f} ± {se:.1f}", str(n)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="mjmultion compare", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("evaluations", nargs="+", type=Path, help="evaluation directories (mjmultion evaluate --out)")
    ap.add_argument("--baseline", default="frontier", help="the agent (or run name) every row is paired with")
    ap.add_argument("--reference", type=Path, default=ROOT / "assets" / "policies"
                    / "sam.json", help="a shipped policy's .json (or a run's config.json) whose settings rows are "
                    "compared with (default: the shipped SAM)")
    ap.add_argument("--episodes", type=episode_range, metavar="FIRST-LAST",
                    help="only the episodes of these indices (inclusive) of each scene and k (default: all)")
    ap.add_argument("--k", type=int, help="only the K-ON episodes (default: all)")
    ap.add_argument("--out", type=Path, help="also write the table here (markdown)")
    args = ap.parse_args(argv)
    if not args.reference.is_file():
        ap.error(f"--reference {args.reference} does not exist")
    ref = json.loads(args.reference.read_text())
    ref = ref.get("config", ref)
    emit(table(args.evaluations, args.baseline, ref, args.episodes, args.k), args.out)
    return 0
