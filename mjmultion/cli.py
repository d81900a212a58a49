"""The `mjmultion` console command: one subcommand per user job, and what every command's --help shows.

    mjmultion --help                 the subcommands, one line each
    mjmultion SUB --help             a subcommand's options, with their defaults
    mjmultion SUB [options]          run it (the same as python tools/SUB.py, with dashes as underscores)

Each subcommand is a module ``mjmultion.commands.<name>`` exposing ``main(argv) -> int``, imported
only when it runs (`COMMANDS`), so that ``mjmultion --help`` answers at once. Its parser uses
`HelpFormatter` (its module docstring as written, each option's default after its help) and
`choices_epilog` (the agents, splits, scenes and k that exist).
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import re
import sys
import textwrap
from typing import NamedTuple


class Command(NamedTuple):
    module: str  # mjmultion.commands.<module>
    summary: str  # one line for `mjmultion --help`
    tool: str  # its front end in tools/ (python tools/<tool>.py)


COMMANDS: dict[str, Command] = {
    "demo": Command("demo", "generate an apartment and render RGB / depth / labels from a view in each room", "demo"),
    "rollout": Command("rollout", "run one episode offscreen: video, trajectory figure and metrics", "rollout"),
    "evaluate": Command("evaluate", "evaluate agents (built-in or one's own) over a split's episodes: tables, report",
                        "evaluate"),
    "train": Command("train", "train a learned long-term-goal policy (SAM, PSM, M-SemExp)", "train"),
    "report": Command("report", "write (or rewrite) an evaluation's report.html, optionally with videos", "report"),
    "bench": Command("bench", "measure the speed of rendering, stepping, mapping, planning and learning", "bench"),
    "generate-scenes": Command("generate_scenes", "generate procedural apartments (or regenerate the shipped ones)",
                               "generate_scenes"),
    "generate-episodes": Command("generate_episodes", "generate the shipped episode files of the splits",
                                 "generate_episodes"),
    "generate-assets": Command("generate_assets", "generate the furniture meshes and the floor and wall textures",
                               "generate_assets"),
    "ship-policy": Command("ship_policy", "ship a trained run's policy into assets/policies with its documents",
                           "ship_policy"),
    "merge-evals": Command("merge_evals", "copy agents' rows from evaluation directories into another",
                           "merge_evals"),
    "plot-training": Command("plot_training", "plot training runs' curves (and a table of the runs)", "plot_training"),
    "compare": Command("compare", "paired differences in G-SPL between evaluation rows (the ablation table)",
                       "ablations"),
    "breakdown": Command("breakdown", "where one agent's G-SPL edge over another comes from", "breakdown"),
    "segmenter-frames": Command("segmenter_frames", "render RGB / depth / label frames to train or measure the "
                                "segmenter", "segmenter_frames"),
    "train-segmenter": Command("train_segmenter", "train the segmenter (semantics from pixels) on rendered frames",
                               "train_segmenter"),
    "ship-segmenter": Command("ship_segmenter", "ship a trained segmenter into assets/policies with its documents",
                              "ship_segmenter"),
    "segmenter-iou": Command("segmenter_iou", "a segmenter's IoU, precision, recall and confusion on frames",
                             "segmenter_iou"),
    "prior-data": Command("prior_data", "make map / potential pairs to train the map prior (explorer episodes, "
                          "partial maps)", "prior_data"),
    "train-prior": Command("train_prior", "train the map prior (where each goal class lies) on its pairs",
                           "train_prior"),
    "fuzz": Command("fuzz", "agents on fresh procedural apartments: list every episode where the robot got stuck",
                    "fuzz"),
}


def usage() -> str:
    """What ``mjmultion --help`` prints: the subcommands, one line each."""
    width = max(map(len, COMMANDS))
    lines = ["usage: mjmultion SUBCOMMAND [options]   (mjmultion SUBCOMMAND --help: its options and defaults)", "",
             "Sequence-agnostic multi-object navigation (SAM) on MuJoCo. Subcommands:", ""]
    lines += [f"  {name:<{width}}  {c.summary}" for name, c in COMMANDS.items()]
    lines += ["", "Each is also python tools/TOOL.py with the same options (compare: tools/ablations.py)."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Run ``mjmultion SUBCOMMAND ...``: the subcommand's ``main`` with the rest of the arguments."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        (sys.stdout if argv else sys.stderr).write(usage())
        return 0 if argv else 2
    name = argv[0].replace("_", "-")
    if name not in COMMANDS:
        close = difflib.get_close_matches(name, COMMANDS, n=1)
        hint = f" (did you mean {close[0]}?)" if close else ""
        print(f"mjmultion: error: unknown subcommand {argv[0]!r}{hint}; the subcommands are "
              f"{', '.join(COMMANDS)} (mjmultion --help says what each does)", file=sys.stderr)
        return 2
    module = importlib.import_module(f"mjmultion.commands.{COMMANDS[name].module}")
    return int(module.main(argv[1:]) or 0)


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """The module docstring as written, and each option's default after its help (unless it says one)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        if "default" in text or default is None or default is False or default == argparse.SUPPRESS or (
                isinstance(default, (str, list)) and not default):  # an empty default says nothing
            return text
        return f"{text} (default: {default})"


def episode_ks(split: str) -> list[int]:
    """The k values with a shipped episode file for a split (scenes/episodes/{split}_{k}on.json.gz)."""
    from mjmultion.task.episodes import EPISODES_DIR

    found = (re.fullmatch(rf"{re.escape(split)}_(\d+)on\.json\.gz", p.name) for p in EPISODES_DIR.glob("*.json.gz"))
    return sorted(int(m.group(1)) for m in found if m)


def choices_epilog(agents: bool = True, scenes: bool = True, ks: bool = True, other_refs: bool = True) -> str:
    """A help epilog listing what exists: agents, splits with their scenes, the k each split has episodes for."""
    from mjmultion.scene.scene import SPLITS, list_scenes

    lines = []
    if agents:
        from mjmultion.agents import AGENTS

        lines.append(f"agents: {', '.join(AGENTS)}")
    if scenes or ks:
        from mjmultion.task.episodes import MAX_STEPS

        lines.append("splits (shipped scenes; k with episode files, the paper's step limit):")
        for split in SPLITS:
            names = list_scenes(split)
            k_text = ", ".join(f"{k} ({MAX_STEPS.get(k, '-')} steps)" for k in episode_ks(split)) or "none"
            head = f"  {split}: k = {k_text}; {len(names)} scenes" + (":" if scenes else "")
            lines.append(head)
            if scenes:
                lines += textwrap.wrap(", ".join(names), 96, initial_indent="    ", subsequent_indent="    ")
        if scenes and other_refs:
            lines.append("  also: an apartment's NAME.xml, or procedural:SEED (episodes drawn from --seed)")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
