"""The evaluation report: ``DIR/report.html``, one static page to open in any browser.

`write_report(out)` reads the evaluation directory (``episodes.csv``, ``config.json``) and writes

- ``report.html``: the tables of ``tables.md`` (Tables I-IV, per scene), inline SVG plots (success
  against the step limit per k, the curves behind Tables III / IV, with the paper's points; G-SPL
  per agent and scene; timesteps of paired episodes, A against B@A) and a gallery: per agent its
  best episode (highest G-SPL), a median one, a failed one and, where one was stuck for more than
  `metrics.STUCK_LONG` steps, its most stuck one (largest ``stuck_steps``), each as its trajectory
  picture with its video where one was made. No script, no network: CSS, SVG and relative links only.
- ``gallery/AGENT_SCENE_kK_epI/``: a rollout of each gallery episode (`rollout.rollout`: trajectory.png,
  metrics.json, rollout.mp4 with ``videos=True``), replayed with the evaluation's seed and settings,
  so it is the evaluated episode; the report says when a replay does not match its row. A rollout
  already there that matches is reused, so a rerun replays nothing.

The registered agents (`agents.AGENTS`) and the agent classes of one's own that config.json
records (``classes``: replayed from the same file, refused if it changed) are replayed; agents
given as factories through the Python API, and paired runs (``B@A``), appear in the tables and
plots but not in the gallery.

Semantics: the page says which labels the rows' agents mapped, and gallery replays use the same
(predicted: the segmenter file config.json records). ``predicted=PRED_DIR`` (`mjmultion report DIR
--predicted PRED_DIR`) adds to tables.md and to the page a "Predicted semantics" block under Tables
II, III, IV and the paired tables, from PRED_DIR's rows: an evaluation with predicted semantics of
the same split, seed, step limits and frame size (`check_predicted`). Where the segmenter's ``.json``
beside its ``.pt`` holds ``"evaluation": {"iou_md": markdown or a file, "confusion_png": a file}``
(files relative to the .json), the page shows the segmenter's IoU table and confusion matrix.
"""

from __future__ import annotations

import base64
import json
import re
import sys
from collections.abc import Callable, Sequence
from html import escape
from pathlib import Path

from mjmultion.evaluation import tables
from mjmultion.evaluation.charts import PALETTE, Chart, nice_max
from mjmultion.evaluation.store import (
    CLASSES_KEY,
    CONFIG_NAME,
    CSV_NAME,
    SEGMENTER_KEY,
    SUMMARY_NAME,
    TABLES_NAME,
    EvaluationError,
    config_semantics,
    read_rows,
    row_result,
)
from mjmultion.task.metrics import STUCK_LONG, STUCK_RADIUS, EpisodeResult, summarize, truncate_result

REPORT_NAME, GALLERY_DIR = "report.html", "gallery"
CURVE_POINTS = 60  # step limits per success curve
PAIR_SEP = tables.PAIR_SEP


# ---- reading the directory --------------------------------------------------------------------------
def run_limits(config: dict, ks) -> dict[int, int]:
    from mjmultion.task.episodes import MAX_STEPS

    return {k: config.get("max_steps") or MAX_STEPS.get(k, 1000) for k in ks}


def _agents(results: Sequence[EpisodeResult]) -> list[str]:
    return tables._agents_in_order(results)


def segmenter_file(config: dict) -> Path | None:
    """The segmenter file an evaluation of predicted semantics ran (a relative record: the package data's)."""
    from mjmultion import paths

    record = config.get(SEGMENTER_KEY)
    if config_semantics(config) != "predicted" or not isinstance(record, dict) or not record.get("path"):
        return None
    path = Path(record["path"])
    return path if path.is_absolute() else paths.DATA_ROOT / path


def semantics_options(config: dict) -> dict:
    """The rollout options that replay an evaluation's semantics."""
    if config_semantics(config) == "gt":
        return {}
    seg = segmenter_file(config)
    return {"semantics": config_semantics(config), "segmenter": None if seg is None else str(seg)}


PREDICTED_SETTINGS = ("split", "seed", "max_steps", "width", "height")


def check_predicted(config: dict, pred_dir: Path) -> tuple[list[EpisodeResult], dict]:
    """The rows and config of PRED_DIR for a "Predicted semantics" block beside an evaluation of ``config``:
    refused unless PRED_DIR is an evaluation with predicted semantics of the same split, seed, step
    limits and frame size."""
    pred_dir = Path(pred_dir)
    path = pred_dir / CONFIG_NAME
    if not path.is_file():
        raise EvaluationError(f"{pred_dir} is not an evaluation's directory (no {CONFIG_NAME}); give the --out of "
                              "mjmultion evaluate --semantics predicted")
    pred = json.loads(path.read_text())
    if config_semantics(pred) != "predicted":
        raise EvaluationError(f"{pred_dir} holds an evaluation with {config_semantics(pred)} semantics, not predicted "
                              "(mjmultion evaluate --semantics predicted makes one)")
    if config_semantics(config) != "gt":
        raise EvaluationError("the predicted block goes under an evaluation with ground-truth semantics; this one's "
                              f"are {config_semantics(config)}")
    diff = [f"{k}: {config.get(k)!r} here, {pred.get(k)!r} there" for k in PREDICTED_SETTINGS
            if config.get(k) != pred.get(k)]
    if diff:
        raise EvaluationError(f"{pred_dir} is an evaluation of other settings ({'; '.join(diff)}): its rows are not "
                              "the same episodes'; evaluate them with the same --split, --seed, --max-steps and --size")
    rows = read_rows(pred_dir) if (pred_dir / CSV_NAME).is_file() else []
    return [row_result(r) for r in rows], pred


# ---- the gallery ----------------------------------------------------------------------------------------
def _stuck(row: dict) -> int | None:
    return tables.stuck_steps_of(row_result(row))


def gallery_picks(rows: Sequence[dict]) -> dict[str, list[tuple[str, dict]]]:
    """Per plain agent: [(label, row)] for its best, median and failed episodes, and its most stuck one
    (largest stuck_steps) where that exceeds STUCK_LONG (one row may carry several labels)."""
    picks: dict[str, list[tuple[str, dict]]] = {}
    by_agent: dict[str, list[dict]] = {}
    for row in rows:
        if PAIR_SEP not in row["agent"] and not row["error"]:
            by_agent.setdefault(row["agent"], []).append(row)

    def key(r):  # higher is better: G-SPL, then sub-success, then fewer steps; the row key breaks ties
        return (float(r["g_spl"] or 0), float(r["sub_success"] or 0), -int(r["timesteps"]),
                r["scene"], r["k"], -int(r["episode"]))

    for agent, rs in by_agent.items():
        ranked = sorted(rs, key=key, reverse=True)
        chosen = [("best", ranked[0]), ("median", ranked[len(ranked) // 2])]
        failed = [r for r in rs if r["success"] != "1"]
        if failed:  # the failure that found least, with the longest shortest path (the hardest)
            chosen.append(("failed", min(failed, key=lambda r: (float(r["sub_success"] or 0), -float(r["g"] or 0),
                                                                  r["scene"], r["k"], r["episode"]))))
        stuck = [(s, r) for r in rs if (s := _stuck(r)) is not None and s > STUCK_LONG]
        if stuck:  # the longest stretch; the row key breaks ties
            chosen.append(("most stuck", max(stuck, key=lambda t: (t[0], t[1]["scene"], t[1]["k"],
                                                                   -int(t[1]["episode"])))[1]))
        merged: dict[tuple, tuple[str, dict]] = {}
        for label, r in chosen:
            k = (r["scene"], r["k"], r["episode"])
            merged[k] = (f"{merged[k][0]}, {label}" if k in merged else label, r)
        picks[agent] = list(merged.values())
    return picks


def episode_dir_name(row: dict) -> str:
    from mjmultion.scene.scene import scene_name

    name = f"{row['agent']}_{scene_name(row['scene'])}_k{row['k']}_ep{row['episode']}"
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


def _matches(doc: dict, row: dict, config: dict | None = None) -> bool:
    r = doc.get("result", {})
    if config is not None and doc.get("semantics", "gt") != config_semantics(config):
        return False
    return (r.get("timesteps") == int(row["timesteps"]) and bool(r.get("success")) == (row["success"] == "1")
            and r.get("found_steps") == json.loads(row["found_steps"]))


def replay(out: Path, row: dict, config: dict, video: bool, factories: dict | None = None) -> dict:
    """The gallery rollout of one row (reused when one that matches is there): {dir, matches, error, reused}."""
    from mjmultion.evaluation.rollout import METRICS_NAME, VIDEO_NAME, rollout

    where = out / GALLERY_DIR / episode_dir_name(row)
    metrics = where / METRICS_NAME
    if metrics.is_file():
        try:
            doc = json.loads(metrics.read_text())
        except (OSError, ValueError):
            doc = {}
        if _matches(doc, row, config) and ((where / VIDEO_NAME).is_file() or not video):
            return {"dir": where, "matches": True, "error": "", "reused": True}
    try:
        rollout(row["agent"], row["scene"], int(row["k"]), split=config.get("split", "test"),
                episode=int(row["episode"]), seed=int(config.get("seed", 0)), out=where,
                size=(int(config.get("width", 160)), int(config.get("height", 120))), video=video,
                max_steps=config.get("max_steps"), agent_factories=factories, **semantics_options(config))
    except Exception as err:  # noqa: BLE001 - the report shows it; the evaluation's results are safe
        return {"dir": where, "matches": False, "error": f"{type(err).__name__}: {err}", "reused": False}
    return {"dir": where, "matches": _matches(json.loads(metrics.read_text()), row), "error": "", "reused": False}


def rollout_command(row: dict, config: dict, where: str | None = None) -> str:
    """The `mjmultion rollout` command that replays a row of an evaluation (into `where`, if given)."""
    own = config.get(CLASSES_KEY, {}).get(row["agent"])
    flag = "--agent-class" if own and own["kind"] == "agent" else "--goal-source"
    agent = f"{flag} {row['agent']}={own['path']}:{own['class']}" if own else f"--agent {row['agent']}"
    parts = ["mjmultion rollout", agent, f"--scene {row['scene']}", f"--k {row['k']}",
             f"--episode {row['episode']}", f"--split {config.get('split', 'test')}", f"--seed {config.get('seed', 0)}",
             f"--size {config.get('width', 160)}x{config.get('height', 120)}"]
    if config.get("max_steps"):
        parts.append(f"--max-steps {config['max_steps']}")
    sem = semantics_options(config)
    if sem:
        parts.append(f"--semantics {sem['semantics']}")
        if sem["segmenter"]:
            parts.append(f"--segmenter {sem['segmenter']}")
    return " ".join(parts + ([f"--out {where}"] if where is not None else []))


def _card(out: Path, label: str, row: dict, config: dict, rep: dict | None, reason: str = "") -> str:
    r = row_result(row)
    found = sum(v is not None for v in r.found_steps.values())
    stuck = tables.stuck_steps_of(r)
    head = (f"<h4>{escape(label)}: {escape(r.scene if '/' not in r.scene else Path(r.scene).stem)}, {r.k}-ON "
            f"episode {escape(row['episode'])}</h4><p>{'success' if r.success else 'failure'}, found {found}/{r.k}, "
            f"{r.timesteps} steps, path {r.path_length:.1f} m (g {r.g:.1f} m), G-SPL {100 * r.g_spl:.0f}%"
            + ("" if stuck is None else f", stuck {stuck} steps") + "</p>")
    if rep is None:
        return f'<div class="card">{head}<p class="note">{escape(reason)}</p></div>'
    rel = rep["dir"].relative_to(out).as_posix()
    body = []
    if rep["error"]:
        body.append(f'<p class="note">replay failed: {escape(rep["error"])}</p>')
    else:
        if (rep["dir"] / "rollout.mp4").is_file():
            body.append(f'<video controls preload="none" poster="{rel}/trajectory.png" src="{rel}/rollout.mp4">'
                        f'</video><p><a href="{rel}/rollout.mp4">video</a> · ')
        else:
            body.append(f'<a href="{rel}/trajectory.png"><img src="{rel}/trajectory.png" loading="lazy" '
                        f'alt="trajectory of {escape(label)}"></a><p>')
        body.append(f'<a href="{rel}/trajectory.png">trajectory</a> · <a href="{rel}/metrics.json">metrics</a></p>')
        if not rep["matches"]:
            body.append('<p class="note">the replay does not match the evaluated row (see its metrics)</p>')
        if not (rep["dir"] / "rollout.mp4").is_file():
            body.append(f'<p class="cmd">video: <code>{escape(rollout_command(row, config, str(rep["dir"])))}</code>'
                        f'</p>')
    return f'<div class="card">{head}{"".join(body)}</div>'


def gallery_html(out: Path, rows: Sequence[dict], config: dict, videos: bool, log: Callable[[str], None]) -> str:
    from mjmultion.agents import AGENTS
    from mjmultion.evaluation.plan import ClassAgent

    own = {name: ClassAgent.from_record(name, rec) for name, rec in config.get(CLASSES_KEY, {}).items()}
    picks = gallery_picks(rows)
    parts, replayed, reused, differ = [], 0, 0, 0
    for agent, chosen in picks.items():
        cards = []
        for label, row in chosen:
            if agent in AGENTS or agent in own:
                rep = replay(out, row, config, videos, {agent: own[agent]} if agent in own else None)
                reused, replayed = reused + rep["reused"], replayed + (not rep["reused"])
                differ += not rep["matches"]
                cards.append(_card(out, label, row, config, rep))
            else:
                cards.append(_card(out, label, row, config, None, f"no picture: {agent} is not a registered agent "
                                                                  "(it was given by a factory), so it is not replayed"))
        parts.append(f"<h3>{escape(agent)}</h3><div class=\"gallery\">{''.join(cards)}</div>")
    if replayed or reused:
        log(f"report gallery: {replayed} episode(s) replayed, {reused} reused from {out / GALLERY_DIR}"
            + (f"; {differ} did not match their rows (see the report)" if differ else ""))
    if not parts:
        return "<p>No episodes to show.</p>"
    return "\n".join(parts)


# ---- plots ------------------------------------------------------------------------------------------------
def success_curves(results: Sequence[EpisodeResult], limits: dict[int, int]) -> list[str]:
    """Per k: success (%) of every agent if the run had been cut at each step limit, with the paper's points."""
    charts = []
    agents = _agents(results)
    for k in sorted(limits):
        rs = {a: [r for r in results if r.agent == a and r.k == k] for a in agents}
        rs = {a: v for a, v in rs.items() if v}
        if not rs:
            continue
        xs = [round(limits[k] * i / CURVE_POINTS) for i in range(CURVE_POINTS + 1)]
        c = Chart(f"{k}-ON: success if the episodes had been cut at a step limit", "step limit",
                  "success (%)", limits[k], 100.0)
        for i, (a, v) in enumerate(rs.items()):
            ys = [summarize(truncate_result(r, x) for r in v)["success"] for x in xs]
            c.line(xs, ys, PALETTE[i % len(PALETTE)], f"{a} ({len(v)})")
        for j, method in enumerate(("M-SemExp", "SAM")):
            pts = [(lim, by[method][0]) for lim, by in tables.PAPER_TRUNCATED.get(k, {}).items()
                   if method in by and lim <= limits[k]]
            if pts:
                c.points([p[0] for p in pts], [p[1] for p in pts], ("#444", "#000")[j], f"{method} (paper)",
                         hollow=j == 0, shape="diamond")
        charts.append(c.svg())
    return charts


def gspl_bars(results: Sequence[EpisodeResult]) -> list[str]:
    """Per k: G-SPL (%) per scene, one bar per agent."""
    charts = []
    agents = _agents(results)
    for k in sorted({r.k for r in results}):
        scenes = list(dict.fromkeys(r.scene for r in results if r.k == k))
        labels = [s if "/" not in s else Path(s).stem for s in scenes]
        series = []
        for i, a in enumerate(agents):
            vals = []
            for s in scenes:
                rs = [r for r in results if r.agent == a and r.k == k and r.scene == s]
                vals.append(summarize(rs)["g_spl"] if rs else None)
            if any(v is not None for v in vals):
                series.append((a, PALETTE[i % len(PALETTE)], vals))
        top = max([v for _, _, vals in series for v in vals if v is not None] + [1.0])
        c = Chart(f"{k}-ON: G-SPL per scene", "scene", "G-SPL (%)", 1.0, nice_max(top),
                  width=max(560, 90 * len(scenes) + 230))
        c.bars(labels, series)
        charts.append(c.svg())
    return charts


def paired_scatter(results: Sequence[EpisodeResult]) -> list[str]:
    """Per pair B@A and k: A's timesteps against B@A's in each paired episode (hollow: either failed)."""
    charts = []
    by_key = {(r.agent, r.k, r.scene, r.episode_id): r for r in results}
    for name in [a for a in _agents(results) if PAIR_SEP in a]:
        a_name = name.split(PAIR_SEP, 1)[1]
        for k in sorted({r.k for r in results if r.agent == name}):
            pairs = [(by_key.get((a_name, k, r.scene, r.episode_id)), r) for r in results
                     if r.agent == name and r.k == k]
            pairs = [(a, b) for a, b in pairs if a is not None]
            if not pairs:
                continue
            top = nice_max(max(max(a.timesteps, b.timesteps) for a, b in pairs))
            c = Chart(f"{k}-ON: timesteps, {a_name} vs {name} (pre-sequenced by {a_name}'s order)",
                      f"{a_name} timesteps", f"{name} timesteps", top, top, width=600, height=360, legend_w=210)
            c.diagonal("equal timesteps")
            both = [(a, b) for a, b in pairs if a.success and b.success]
            other = [(a, b) for a, b in pairs if not (a.success and b.success)]
            c.points([a.timesteps for a, _ in both], [b.timesteps for _, b in both], PALETTE[0],
                     f"both completed ({len(both)})")
            c.points([a.timesteps for a, _ in other], [b.timesteps for _, b in other], PALETTE[3],
                     f"either failed ({len(other)})", hollow=True)
            charts.append(c.svg())
    return charts


# ---- markdown tables to HTML ------------------------------------------------------------------------------
def _inline(text: str) -> str:
    text = escape(text, quote=False)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", text)
    return re.sub(r"\*([^*]+)\*", r"<em>\1</em>", text)


def markdown_html(md: str) -> str:
    """The subset of Markdown that `tables.tables_markdown` writes: headings, paragraphs, pipe tables."""
    out, table = [], []

    def flush_table():
        if not table:
            return
        cells = [[c.strip() for c in line.strip().strip("|").split("|")] for line in table]
        head, body = cells[0], [r for r in cells[1:] if not all(set(c) <= {"-", ":"} and c for c in r)]
        html = ["<table><thead><tr>" + "".join(f"<th>{_inline(c)}</th>" for c in head) + "</tr></thead><tbody>"]
        html += ["<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in body]
        out.append("\n".join(html) + "</tbody></table>")
        table.clear()

    for line in md.splitlines():
        if line.startswith("|"):
            table.append(line)
            continue
        flush_table()
        m = re.match(r"(#{1,4}) (.*)", line)
        if m:
            level = min(4, len(m.group(1)) + 1)  # the page's own title is the only h1
            out.append(f"<h{level}>{_inline(m.group(2))}</h{level}>")
        elif line.strip():
            out.append(f"<p>{_inline(line)}</p>")
    flush_table()
    return "\n".join(out)


# ---- the page ---------------------------------------------------------------------------------------------
CSS = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 6px; text-align: right; }
th:first-child, td:first-child { text-align: left; }
thead th { background: #f2f2f2; }
.plots { display: flex; flex-wrap: wrap; gap: 12px; }
.gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(360px, 1fr)); gap: 14px; }
.card { border: 1px solid #ddd; padding: 8px; border-radius: 4px; }
.card h4 { margin: 0 0 4px; } .card p { margin: 4px 0; font-size: 13px; }
.card img, .card video { width: 100%; height: auto; border: 1px solid #eee; }
.note { color: #a33; } .cmd code { font-size: 11px; word-break: break-all; }
nav a { margin-right: 1em; }
"""


def segmenter_section(config: dict) -> str:
    """The segmenter's IoU table and confusion matrix, where its .json records an "evaluation"; else ""."""
    seg = segmenter_file(config)
    meta = seg.with_suffix(".json") if seg is not None else None
    if meta is None or not meta.is_file():
        return ""
    try:
        ev = json.loads(meta.read_text()).get("evaluation")
    except (OSError, ValueError, AttributeError):
        return ""
    if not isinstance(ev, dict):
        return ""
    parts = [f"<h2 id=\"segmenter\">Segmenter</h2><p>The labels of the predicted semantics: "
             f"<code>{escape(str(config[SEGMENTER_KEY].get('path')))}</code> (sha256 "
             f"<code>{escape(str(config[SEGMENTER_KEY].get('sha256')))}</code>), as its "
             f"<code>{escape(meta.name)}</code> records it.</p>"]
    iou = ev.get("iou_md")
    if isinstance(iou, str) and iou.strip():
        src = meta.parent / iou
        if "\n" not in iou and len(iou) < 500 and src.is_file():
            iou = src.read_text()
        parts.append(markdown_html(iou))
    png = ev.get("confusion_png")
    if isinstance(png, str) and (meta.parent / png).is_file():
        data = base64.b64encode((meta.parent / png).read_bytes()).decode("ascii")
        parts.append(f'<p><img src="data:image/png;base64,{data}" alt="confusion matrix of the segmenter" '
                     'style="max-width: 100%"></p>')
    return "\n".join(parts) if len(parts) > 1 else ""


def report_html(out: Path, rows: Sequence[dict], config: dict, gallery: str,
                predicted: tuple[Sequence[EpisodeResult], dict] | None = None) -> str:
    results = [row_result(r) for r in rows]
    ks = sorted({r.k for r in results})
    limits = run_limits(config, ks)
    md = tables.tables_markdown(results, limits, config, predicted)
    md = md.split("\n", 1)[1] if md.startswith("# ") else md  # its title: the page's "Tables" section
    plots = success_curves(results, limits) + gspl_bars(results)
    paired = paired_scatter(results)
    files = [n for n in (CSV_NAME, SUMMARY_NAME, TABLES_NAME, CONFIG_NAME) if (out / n).is_file()]
    summary = (f"{len(results)} episodes of {', '.join(_agents(results)) or 'no agent'} at k = "
               f"{', '.join(map(str, ks)) or '-'} on the {escape(str(config.get('split')))} split "
               f"(seed {config.get('seed')}, frames {config.get('width')}x{config.get('height')}). "
               + _inline(tables.semantics_line(config))
               + ("" if predicted is None else f" With a block of {len(predicted[0])} episodes with predicted "
                  "semantics under each table."))
    seg_html = segmenter_section(predicted[1] if predicted is not None else config)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Evaluation report: {escape(out.name)}</title>
<style>{CSS}</style></head>
<body>
<h1>Evaluation report</h1>
<p>{summary} Files: {' · '.join(f'<a href="{n}">{n}</a>' for n in files)}.</p>
<nav><a href="#plots">plots</a><a href="#gallery">gallery</a><a href="#tables">tables</a>{
'<a href="#segmenter">segmenter</a>' if seg_html else ''}</nav>
<h2 id="plots">Plots</h2>
<p>Success if the same runs had been cut at a smaller step limit (the curves behind Tables III / IV; the
paper's published points on Gibson for reference), and G-SPL per scene.</p>
<div class="plots">{''.join(plots)}</div>
<h3>Timesteps of paired episodes</h3>
{'<div class="plots">' + ''.join(paired) + '</div>' if paired else
 '<p>No paired runs in this evaluation (tools/evaluate.py --pair A:B runs B pre-sequenced by the order A '
 'found the classes in).</p>'}
<h2 id="gallery">Gallery</h2>
<p>Per agent: its best episode (highest G-SPL), a median one, a failed one and, where one was stuck for more
than {STUCK_LONG} steps, its most stuck one (the longest stretch of actions within {STUCK_RADIUS:g} m of where
the stretch began: "stuck N steps" on each card), replayed with the evaluation's seeds (the same episodes).
The path is black, S the start, n the n-th target found.</p>
{gallery}
<h2 id="tables">Tables</h2>
{markdown_html(md)}
{seg_html}
</body></html>
"""


def write_report(out: Path | str, gallery: bool = True, videos: bool = False, quiet: bool = False,
                 predicted: Path | str | None = None) -> Path:
    """Write DIR/report.html (and the gallery's rollouts under DIR/gallery/); returns the page's path.

    predicted: an evaluation directory with predicted semantics of the same episodes (`check_predicted`,
    an EvaluationError if not): tables.md is rewritten and the page made with its "Predicted semantics"
    blocks."""
    out = Path(out)

    def log(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr)

    config = json.loads((out / CONFIG_NAME).read_text())
    rows = read_rows(out) if (out / CSV_NAME).is_file() else []
    pred = check_predicted(config, Path(predicted)) if predicted is not None else None
    if pred is not None:
        results = [row_result(r) for r in rows]
        md = tables.tables_markdown(results, run_limits(config, sorted({r.k for r in results})), config, pred)
        tmp = out / (TABLES_NAME + ".tmp")
        tmp.write_text(md)
        tmp.replace(out / TABLES_NAME)
    html_gallery = gallery_html(out, rows, config, videos, log) if gallery else "<p>(gallery not made)</p>"
    path = out / REPORT_NAME
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text(report_html(out, rows, config, html_gallery, pred), encoding="utf-8")
    tmp.replace(path)
    return path
