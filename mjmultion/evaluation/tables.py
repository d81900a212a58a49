"""Summaries and the paper's tables (I-IV) from evaluated episodes, with the paper's numbers for reference.

`summary(results)`: ``{agent: {"2": metrics.summarize(...), ...}}`` (percentages for rates, means
over successful episodes for timesteps and path length).

`tables_markdown(results, run_limits, config)`: Table II (success, sub-success, G-SPL, timesteps,
path length per agent and k), Tables III / IV (success and sub-success when the step limit is cut:
2-ON 600 / 300 / 200, 3-ON 1000 / 500 / 300, computed from the same runs with
`metrics.truncate_result`) and Table I (paired runs ``B@A``: per scene, the mean timesteps and path
length of A and of B pre-sequenced by A's order, over the episodes both completed). The paper's
published numbers (Gibson scenes in Habitat) are printed beside ours, labelled as the paper's.
"Stuck episodes" counts, per agent and k, the episodes whose ``stuck_steps`` (`metrics.stuck_steps`,
in each row's ``extra``) exceeds `metrics.STUCK_LONG`, out of the episodes that recorded it: rows
written before it was measured lack it and count as not measured, never as 0.

The document says which semantics its rows used (`semantics_line`: the renderer's labels, or a
segmenter's, named by its file and sha256). ``predicted=(results, config)`` adds, under Table II,
each of Tables III / IV and each paired table, a "Predicted semantics" block: the same table of the
rows of an evaluation with predicted semantics (the same split, seed and step limits).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from mjmultion.task.metrics import STUCK_LONG, STUCK_RADIUS, EpisodeResult, mean_se, summarize, truncate_result

PAIR_SEP = "@"

# The paper's numbers (Gireesh et al., "Sequence-Agnostic Multi-Object Navigation", Tables I-IV),
# on Gibson in Habitat: not ours.
# Table II: (success, sub-success, G-SPL) per k; 4-ON success from the text (section V).
PAPER_TABLE_II: dict[str, dict[int, tuple]] = {
    "Random": {2: (3.3, 11.5, 0.0), 3: (4.7, 14.2, 0.0)},
    "M-SemExp": {2: (60.5, 73.1, 30.5), 3: (61.7, 76.6, 29.8), 4: (61.0, None, None)},
    "SAM": {2: (70.7, 82.5, 39.3), 3: (72.3, 86.9, 39.3), 4: (64.6, None, None)},
}
# Tables III / IV: limit -> {method: (success, sub-success)}
PAPER_TRUNCATED: dict[int, dict[int, dict[str, tuple]]] = {
    2: {600: {"M-SemExp": (60.5, 73.1), "SAM": (70.7, 82.5)},
        300: {"M-SemExp": (49.6, 67.2), "SAM": (60.3, 77.1)},
        200: {"M-SemExp": (34.7, 56.5), "SAM": (48.6, 70.2)}},
    3: {1000: {"M-SemExp": (61.71, 76.6), "SAM": (72.3, 86.9)},
        500: {"M-SemExp": (41.34, 64.6), "SAM": (63.7, 84.3)},
        300: {"M-SemExp": (32.49, 55.0), "SAM": (45.3, 76.4)}},
}
TRUNCATION_TABLES = {2: "Table III: 2-ON", 3: "Table IV: 3-ON"}
# Table I: scene -> (PSM timesteps, SAM timesteps, PSM path m, SAM path m), 3-ON paired episodes.
PAPER_TABLE_I = {
    "Collierville": (242, 122, 29.53, 16.16), "Corozal": (336, 179, 46.23, 27.28),
    "Darden": (248, 117, 31.43, 16.08), "Markleeville": (272, 140, 35.41, 18.87),
    "Wiconisco": (389, 224, 52.81, 33.94),
}
DASH = "—"


def _agents_in_order(results: Sequence[EpisodeResult]) -> list[str]:
    plain = list(dict.fromkeys(r.agent for r in results if PAIR_SEP not in r.agent))
    paired = list(dict.fromkeys(r.agent for r in results if PAIR_SEP in r.agent))
    return plain + paired


def _group(results: Iterable[EpisodeResult]) -> dict[tuple[str, int], list[EpisodeResult]]:
    out: dict = {}
    for r in results:
        out.setdefault((r.agent, r.k), []).append(r)
    return out


def summary(results: Iterable[EpisodeResult]) -> dict:
    """{agent: {str(k): summarize(...)}} over all given results (agents in first-seen order, k ascending)."""
    results = list(results)
    groups = _group(results)
    out: dict = {}
    for agent in _agents_in_order(results):
        out[agent] = {str(k): summarize(groups[(agent, k)]) for k in sorted(k for a, k in groups if a == agent)}
    return out


# ---- formatting ---------------------------------------------------------------------------------
def _f(x, digits: int = 1) -> str:
    return DASH if x is None else f"{x:.{digits}f}"


def _row(cells) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _table(header: Sequence[str], rows: Sequence[Sequence], subheader: Sequence[str] | None = None) -> list[str]:
    lines = [_row(header), _row(["---"] * len(header))]
    if subheader is not None:
        lines.append(_row(subheader))
    lines += [_row(r) for r in rows]
    return lines


# ---- Table II ------------------------------------------------------------------------------------
def table_ii(results: Sequence[EpisodeResult]) -> list[str]:
    groups = _group(results)
    ks = sorted({k for _, k in groups})
    metrics = (("Success (%) ↑", "success", 1), ("Sub-success (%) ↑", "sub_success", 1),
               ("G-SPL (%) ↑", "g_spl", 1), ("Timesteps ↓", "timesteps", 1),
               ("Global path length (m) ↓", "path_length", 2))
    header = ["Method"]
    sub = [""]
    for name, _, _ in metrics:
        header += [name] + [""] * (len(ks) - 1)
        sub += [f"{k}-ON" for k in ks]
    header.append("Episodes")
    sub.append(" / ".join(f"{k}-ON" for k in ks))
    rows = []
    for agent in _agents_in_order(results):
        s = {k: summarize(groups[(agent, k)]) for k in ks if (agent, k) in groups}
        cells = [f"{agent} (ours)"]
        for _, key, d in metrics:
            cells += [_f(s[k][key], d) if k in s else DASH for k in ks]
        cells.append(" / ".join(str(s[k]["episodes"]) if k in s else "0" for k in ks))
        rows.append(cells)
    for method, by_k in PAPER_TABLE_II.items():
        cells = [f"*{method} (paper, Gibson)*"]
        for i, (_, _, d) in enumerate(metrics):
            cells += [_f(by_k[k][i], d) if k in by_k and i < 3 else DASH for k in ks]
        cells.append(" / ".join(DASH if k not in by_k else ("1000" if k in (2, 3) else "subset") for k in ks))
        rows.append(cells)
    return _table(header, rows, sub)


# ---- Tables III / IV --------------------------------------------------------------------------------
def truncated_summary(results: Sequence[EpisodeResult], limit: int) -> dict:
    return summarize(truncate_result(r, limit) for r in results)


def table_truncated(results: Sequence[EpisodeResult], k: int, run_limit: int) -> list[str]:
    groups = _group(results)
    agents = [a for a in _agents_in_order(results) if (a, k) in groups]
    paper = PAPER_TRUNCATED.get(k, {})
    limits = sorted(set(paper) | {run_limit}, reverse=True)
    header = ["Timesteps"]
    for a in agents:
        header += [f"{a} Success (%)", f"{a} Sub-success (%)"]
    methods = sorted({m for by in paper.values() for m in by}, key=lambda m: m != "M-SemExp")
    for m in methods:
        header += [f"*{m} (paper)* Success (%)", f"*{m} (paper)* Sub-success (%)"]
    rows = []
    for limit in limits:
        cells = [str(limit) + (" (run limit)" if limit == run_limit else "")]
        for a in agents:
            if limit > run_limit:
                cells += ["n/a", "n/a"]
            else:
                s = truncated_summary(groups[(a, k)], limit)
                cells += [_f(s["success"]), _f(s["sub_success"])]
        for m in methods:
            v = paper.get(limit, {}).get(m)
            cells += [_f(v[0]), _f(v[1])] if v else [DASH, DASH]
        rows.append(cells)
    return _table(header, rows)


# ---- per scene ------------------------------------------------------------------------------------
def table_per_scene(results: Sequence[EpisodeResult]) -> list[str]:
    """Success / G-SPL (%) of every agent and k in each scene (where an agent fails, and how far it walks)."""
    scenes = list(dict.fromkeys(r.scene for r in results))
    by: dict = {}
    for r in results:
        by.setdefault((r.agent, r.k, r.scene), []).append(r)
    groups = _group(results)
    rows = []
    for agent in _agents_in_order(results):
        for k in sorted(k for a, k in groups if a == agent):
            cells = [agent, f"{k}-ON"]
            for scene in scenes:
                rs = by.get((agent, k, scene))
                if not rs:
                    cells.append(DASH)
                    continue
                s = summarize(rs)
                cells.append(f"{_f(s['success'], 0)} / {_f(s['g_spl'], 0)} ({s['episodes']})")
            rows.append(cells)
    return _table(["Method", "k", *scenes], rows)


# ---- stuck episodes ---------------------------------------------------------------------------------
def stuck_steps_of(result: EpisodeResult) -> int | None:
    """The episode's longest stuck stretch (actions), or None where its row did not record one (older rows)."""
    v = result.extra.get("stuck_steps")
    return None if v is None else int(v)


def table_stuck(results: Sequence[EpisodeResult]) -> list[str]:
    """Per agent and k: episodes stuck over STUCK_LONG steps / episodes that recorded it, and the worst stretch."""
    groups = _group(results)
    rows = []
    for agent in _agents_in_order(results):
        for k in sorted(k for a, k in groups if a == agent):
            steps = [s for s in map(stuck_steps_of, groups[(agent, k)]) if s is not None]
            rows.append([agent, f"{k}-ON", f"{sum(s > STUCK_LONG for s in steps)} / {len(steps)}" if steps else DASH,
                         max(steps) if steps else DASH])
    return _table(["Method", "k", f"Stuck > {STUCK_LONG} steps / episodes measured", "Worst stretch (steps)"], rows)


# ---- Table I ----------------------------------------------------------------------------------------
def paired_table(results: Sequence[EpisodeResult], paired_agent: str, k: int) -> tuple[list[str], int, int, str]:
    """Per scene: mean timesteps / path length of A and B@A over the episodes both completed.

    Returns the table's lines, the number of paired episodes, how many both completed and a
    sentence with A's paired difference per episode (timesteps, path length; mean ± standard error).
    """
    b_name, a_name = paired_agent.split(PAIR_SEP, 1)
    by_key = {(r.agent, r.k, r.scene, r.episode_id): r for r in results}
    pairs = []
    for r in results:
        if r.agent == paired_agent and r.k == k:
            a = by_key.get((a_name, k, r.scene, r.episode_id))
            if a is not None:
                pairs.append((a, r))
    both = [(a, b) for a, b in pairs if a.success and b.success and not a.error and not b.error]
    scenes = list(dict.fromkeys(a.scene for a, _ in pairs))

    def mean(xs):
        xs = list(xs)
        return sum(xs) / len(xs) if xs else None

    header = ["Scene", "Episodes (both completed / paired)", f"Timesteps {paired_agent} (pre-seq.)",
              f"Timesteps {a_name}", f"Path length (m) {paired_agent}", f"Path length (m) {a_name}"]
    rows = []
    for scene in scenes + ["All"]:
        sel = [(a, b) for a, b in both if scene == "All" or a.scene == scene]
        n_pairs = sum(1 for a, _ in pairs if scene == "All" or a.scene == scene)
        rows.append([f"**{scene}**" if scene == "All" else scene, f"{len(sel)} / {n_pairs}",
                     _f(mean(b.timesteps for _, b in sel)), _f(mean(a.timesteps for a, _ in sel)),
                     _f(mean(b.path_length for _, b in sel), 2), _f(mean(a.path_length for a, _ in sel), 2)])
    diff = ""
    if len(both) >= 2:  # a standard error needs two
        steps = mean_se([a.timesteps - b.timesteps for a, b in both])
        metres = mean_se([a.path_length - b.path_length for a, b in both])
        share = mean(a.timesteps for a, _ in both) / mean(b.timesteps for _, b in both) - 1
        diff = (f"Per episode, {a_name} minus {paired_agent}: {steps[0]:+.1f} ± {steps[1]:.1f} timesteps "
                f"({100 * share:+.0f}% of {paired_agent}'s mean), {metres[0]:+.2f} ± {metres[1]:.2f} m of path "
                "(mean ± standard error over the episodes both completed).")
    return _table(header, rows), len(pairs), len(both), diff


def paper_table_i() -> list[str]:
    header = ["Scene (Gibson)", "Timesteps PSM", "Timesteps SAM", "Path length (m) PSM", "Path length (m) SAM"]
    rows = [[s, t_psm, t_sam, f"{p_psm:.2f}", f"{p_sam:.2f}"] for s, (t_psm, t_sam, p_psm, p_sam)
            in PAPER_TABLE_I.items()]
    return _table(header, rows)


# ---- the whole document -----------------------------------------------------------------------------
def semantics_line(config: Mapping) -> str:
    """The sentence that says which labels an evaluation's agents mapped."""
    if config.get("semantics", "gt") == "gt":
        return "Semantics: **ground truth** (every agent mapped the renderer's labels)."
    seg = config.get("segmenter") if isinstance(config.get("segmenter"), Mapping) else {}
    return (f"Semantics: **predicted** (every agent mapped the labels of the segmenter `{seg.get('path')}`, "
            f"sha256 `{seg.get('sha256')}`, learned from rendered frames).")


PREDICTED_HEADING = "Predicted semantics"


def tables_markdown(results: Sequence[EpisodeResult], run_limits: Mapping[int, int], config: Mapping,
                    predicted: tuple[Sequence[EpisodeResult], Mapping] | None = None) -> str:
    """The tables document; ``predicted``: (results, config) of the same episodes with predicted semantics,
    shown in a block under each table (the caller checks that their split, seed and step limits agree)."""
    results = list(results)
    pred = list(predicted[0]) if predicted is not None else None
    lines = ["# Evaluation tables", ""]
    if not results:
        return "\n".join(lines + [semantics_line(config), "", "No episodes evaluated yet.", ""])
    ks = sorted({r.k for r in results})
    errors = sum(1 for r in results if r.error)
    lines += [f"Split `{config.get('split')}`, seed {config.get('seed')}, frames "
              f"{config.get('width')}x{config.get('height')}, step limits "
              + ", ".join(f"{k}-ON {run_limits[k]}" for k in ks)
              + (" (overridden by max_steps)" if config.get("max_steps") else " (the paper's)")
              + f"; {len(results)} episodes" + (f", {errors} crashed (counted as failures)" if errors else "") + ".",
              "Rows marked *(paper, Gibson)* are the paper's published numbers on Gibson scenes in Habitat, "
              "shown for reference only: they are not results of this code.", "", semantics_line(config), ""]

    lines += ["## Table II: success, sub-success, G-SPL, timesteps and path length", "",
              "Success, sub-success and G-SPL over all episodes (%); timesteps and global path length are means "
              "over the successful episodes. `B@A` rows are B run pre-sequenced by A's found order (Table I).", ""]
    lines += table_ii(results) + [""]
    if pred is not None:
        lines += [f"### {PREDICTED_HEADING}", "", semantics_line(predicted[1]) + " The same table of those rows ("
                  f"{len(pred)} episodes).", ""]
        lines += (table_ii(pred) if pred else ["No episodes with predicted semantics yet."]) + [""]

    lines += ["## Tables III / IV: success at shorter step limits", "",
              "The same runs cut at a smaller step limit (`metrics.truncate_result`): an episode succeeds at "
              "limit L only if it found every class within L actions.", ""]
    shown = False
    for k in ks:
        if k not in TRUNCATION_TABLES:
            continue
        shown = True
        paper_limits = " / ".join(str(v) for v in PAPER_TRUNCATED[k])
        lines += [f"### {TRUNCATION_TABLES[k]} (the paper's limits {paper_limits})", ""]
        lines += table_truncated(results, k, run_limits[k]) + [""]
        if pred is not None:
            lines += [f"#### {PREDICTED_HEADING}: {TRUNCATION_TABLES[k]}", ""]
            lines += (table_truncated(pred, k, run_limits[k]) if any(r.k == k for r in pred)
                      else [f"No {k}-ON episodes with predicted semantics."]) + [""]
    if not shown:
        lines += ["No 2-ON or 3-ON runs: Tables III / IV need them.", ""]

    lines += ["## Per scene: success / G-SPL (%) (episodes)", ""]
    lines += table_per_scene(results) + [""]

    lines += ["## Stuck episodes", "",
              f"An episode's stuck stretch (`stuck_steps`) is its longest stretch of actions in which the robot "
              f"stayed within {STUCK_RADIUS:g} m (net) of where the stretch began; counted here: the episodes with "
              f"one over {STUCK_LONG} steps, out of those that recorded it ({DASH}: no row recorded it).", ""]
    lines += table_stuck(results) + [""]

    lines += ["## Table I: paired episodes (sequence-agnostic A vs B pre-sequenced by A's found order)", ""]
    paired = [a for a in _agents_in_order(results) if PAIR_SEP in a]
    if not paired:
        lines += ["No paired runs in this evaluation (run with `--pair A:B`).", ""]
    for name in paired:
        for k in ks:
            table, n_pairs, n_both, diff = paired_table(results, name, k)
            if not n_pairs:
                continue
            b_name, a_name = name.split(PAIR_SEP, 1)
            lines += [f"### {k}-ON: {a_name} vs {name}", "",
                      f"Means over the {n_both} of {n_pairs} paired episodes that both {a_name} and {name} "
                      f"completed. {diff}".rstrip(), ""]
            lines += table + [""]
            if pred is not None and any(r.agent == name and r.k == k for r in pred):
                table, n_pairs, n_both, diff = paired_table(pred, name, k)
                lines += [f"#### {PREDICTED_HEADING}: {k}-ON: {a_name} vs {name}", "",
                          f"Means over the {n_both} of {n_pairs} paired episodes with predicted semantics that "
                          f"both completed. {diff}".rstrip(), ""]
                lines += table + [""]
    lines += ["*The paper's Table I (Gibson; PSM given the order SAM found; not ours):*", ""]
    lines += paper_table_i() + [""]
    return "\n".join(lines)
