"""What the command-line tools say under --help: the agents, splits, scenes and k that exist, and defaults."""

from __future__ import annotations

import argparse
import re
import textwrap


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """The module docstring as written, and each option's default after its help (unless it says one)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        if "default" in text or default is None or default is False or default == argparse.SUPPRESS:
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
