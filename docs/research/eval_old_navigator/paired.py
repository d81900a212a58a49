"""Today's test-split rows (docs/eval) paired with the rows they replaced: those made before the
navigator gave up goals out of reach (2026-12-15 to 12-20, this directory) and the explorer rerun
of 2026-12-21 (../eval_frontier_rerun).

    python docs/research/eval_old_navigator/paired.py [NEW_EVALUATION_DIR]

Prints a markdown table: per agent and k, success and G-SPL before and now, the paired G-SPL
difference (now minus before, mean ± standard error over the episodes) and how many episodes
changed (other timesteps or path length). Random's rows were copied, not rerun: left out.
Run from the repository root.
"""

import collections
import sys

from mjmultion.commands.compare import paired
from mjmultion.evaluation.store import read_rows

OLD = [("docs/research/eval_old_navigator", "the rows of 2026-12-15 to 12-20"),
       ("docs/research/eval_frontier_rerun", "the explorer rerun of 2026-12-21")]
ORDER = ["frontier", "oracle", "sam", "msemexp", "psm", "psm@sam"]


def rows(out):
    return {(r["agent"], r["k"], r["scene"], r["episode"]): r for r in read_rows(out)}


def main(new_dir="docs/eval"):
    new = rows(new_dir)
    print("| agent | k | episodes | against | success before → now (%) | G-SPL before → now (%) "
          "| G-SPL now minus before (paired, ± s.e.) | episodes that changed |")
    print("|---|---|---|---|---|---|---|---|")
    for path, against in OLD:
        old = rows(path)
        groups = collections.defaultdict(list)
        for key in new:
            if key in old and key[0] in ORDER:
                groups[key[:2]].append(key)
        for (agent, k), keys in sorted(groups.items(), key=lambda g: (ORDER.index(g[0][0]), g[0][1])):
            success = [sum(float(rs[x]["success"]) for x in keys) / len(keys) * 100 for rs in (old, new)]
            before = sum(float(old[x]["g_spl"]) for x in keys) / len(keys) * 100
            mean, se, _ = paired({x: {"g_spl": float(new[x]["g_spl"])} for x in keys},
                                 {x: {"g_spl": float(old[x]["g_spl"])} for x in keys})
            changed = sum(old[x]["timesteps"] != new[x]["timesteps"] or old[x]["path_length"] != new[x]["path_length"]
                          for x in keys)
            print(f"| {agent} | {k}-ON | {len(keys)} | {against} | {success[0]:.1f} → {success[1]:.1f} "
                  f"| {before:.1f} → {before + mean:.1f} | {mean:+.2f} ± {se:.2f} | {changed} |")


if __name__ == "__main__":
    main(*sys.argv[1:])
