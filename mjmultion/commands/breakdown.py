"""Where one agent's G-SPL edge over another comes from, on the episodes both ran.

    mjmultion breakdown docs/eval_sam_point/2on_3on:sam docs/eval:sam [--k K] [--out FILE.md]

Each argument is an evaluation directory (`mjmultion evaluate --out`) and an agent in it, A first.
The episodes are paired as in `mjmultion compare` (the same scene, k and episode index, so the same
targets and start; error rows left out). Three tables, each difference A minus B with its standard
error over the paired episodes:

- G-SPL by the episode's optimal path length g (thirds of the paired episodes, short to long);
- the steps from one find to the next (the first find counted from the start), over the episodes
  in which both agents made that find;
- how often each found the targets in the optimal order (the order of the shortest tour, ``g_order``
  in the row's ``extra``), over the episodes both completed, and the mean number of collisions.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from mjmultion.cli import HelpFormatter
from mjmultion.commands.compare import emit  # the comparison table's output
from mjmultion.task.metrics import mean_se


def agent_dir(text: str) -> tuple[Path, str]:
    """'DIR:AGENT' as (directory, agent)."""
    directory, sep, agent = text.rpartition(":")
    if not sep or not directory or not agent:
        raise argparse.ArgumentTypeError(f"must be DIR:AGENT (an evaluation directory and an agent in it), "
                                         f"not {text!r}")
    return Path(directory), agent


def read_episodes(directory: Path, agent: str, k: int | None = None) -> dict:
    """One agent's episodes of an evaluation directory, by (scene, k, episode index)."""
    from mjmultion.evaluation.store import CSV_NAME, read_rows

    if not (directory / CSV_NAME).is_file():
        raise SystemExit(f"mjmultion breakdown: error: {directory} is not an evaluation directory: it has no "
                         f"{CSV_NAME}")
    rows = read_rows(directory)
    agents = sorted({r["agent"] for r in rows})
    if agent not in agents:
        raise SystemExit(f"mjmultion breakdown: error: no agent {agent!r} in {directory}; it has {', '.join(agents)}")
    return {(r["scene"], int(r["k"]), int(r["episode"])): r for r in rows
            if r["agent"] == agent and not r["error"] and k in (None, int(r["k"]))}


def difference(values: list[float]) -> str:
    """A mean difference with its standard error, as the tables show it ('-' for fewer than two)."""
    if len(values) < 2:
        return "-"
    mean, se = mean_se(values)
    return f"{mean:+.1f} ± {se:.1f}"


def find_steps(row: dict) -> list[int]:
    """The step of each find in the order made."""
    return sorted(s for s in json.loads(row["found_steps"] or "{}").values() if s is not None)


def optimal_order(row: dict) -> bool:
    return json.loads(row["found_order"] or "[]") == json.loads(row["extra"] or "{}").get("g_order")


def breakdown(a: dict, b: dict, names: tuple[str, str]) -> str:
    A, B = names
    keys = sorted(set(a) & set(b))
    if len(keys) < 3:
        raise SystemExit(f"mjmultion breakdown: error: {A} and {B} share {len(keys)} episodes; at least 3 are needed")

    def g_spl(chunk):  # A's G-SPL minus B's, in points, over these episodes
        return difference([100 * (float(a[k]["g_spl"]) - float(b[k]["g_spl"])) for k in chunk])

    out = [f"{len(keys)} paired episodes; G-SPL of {A} minus {B}: {g_spl(keys)} points", ""]
    out += ["| optimal path g (m) | episodes | G-SPL difference (points, ± s.e.) |", "|---|---|---|"]
    by_g = sorted(keys, key=lambda k: float(a[k]["g"]))
    for i, part in enumerate(("short", "middle", "long")):
        chunk = by_g[i * len(by_g) // 3:(i + 1) * len(by_g) // 3]
        lo, hi = float(a[chunk[0]]["g"]), float(a[chunk[-1]]["g"])
        out.append(f"| {part}: {lo:.1f}-{hi:.1f} | {len(chunk)} | {g_spl(chunk)} |")
    out += ["", f"| find | episodes (both made it) | steps, {A} | steps, {B} | difference (± s.e.) |",
            "|---|---|---|---|---|"]
    for i in range(max(int(k[1]) for k in keys)):
        both = [(find_steps(a[k]), find_steps(b[k])) for k in keys]
        gaps = [(sa[i] - (sa[i - 1] if i else 0), sb[i] - (sb[i - 1] if i else 0))
                for sa, sb in both if len(sa) > i and len(sb) > i]
        if gaps:
            out.append(f"| {'first' if i == 0 else f'{i + 1} (after {i})'} | {len(gaps)} | "
                       f"{sum(g for g, _ in gaps) / len(gaps):.1f} | {sum(g for _, g in gaps) / len(gaps):.1f} | "
                       f"{difference([float(ga - gb) for ga, gb in gaps])} |")
    done = [k for k in keys if a[k]["success"] == "1" and b[k]["success"] == "1"]
    collisions = {n: sum(json.loads(r[k]["extra"] or "{}").get("collisions", 0) for k in keys) / len(keys)
                  for n, r in ((A, a), (B, b))}
    out += ["", f"| agent | optimal order (of {len(done)} both completed) | collisions per episode |", "|---|---|---|"]
    for n, r in ((A, a), (B, b)):
        share = 100 * sum(optimal_order(r[k]) for k in done) / len(done) if done else float("nan")
        out.append(f"| {n} | {share:.0f}% | {collisions[n]:.1f} |")
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="mjmultion breakdown", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("a", type=agent_dir, metavar="DIR:AGENT", help="the agent whose edge is broken down")
    ap.add_argument("b", type=agent_dir, metavar="DIR:AGENT", help="the agent it is compared with")
    ap.add_argument("--k", type=int, help="only the K-ON episodes (default: all)")
    ap.add_argument("--out", type=Path, help="also write the tables here (markdown)")
    args = ap.parse_args(argv)
    names = (f"{args.a[1]} ({args.a[0]})", f"{args.b[1]} ({args.b[0]})")
    emit(breakdown(read_episodes(*args.a, args.k), read_episodes(*args.b, args.k), names), args.out)
    return 0
