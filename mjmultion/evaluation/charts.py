"""Small static SVG charts for the evaluation report: lines with markers, grouped bars, scatter.

Hand-written SVG keeps the report one static page with no plotting dependency: every chart is a
string to inline in HTML. Axes run from 0 to a rounded maximum, labelled, with a legend on the right.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from html import escape

PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
           "#bcbd22", "#17becf")  # matplotlib's tab10: series colours (agents), not class colours


def nice_max(value: float) -> float:
    """The smallest 1, 2, 2.5 or 5 x 10^n at or above value (100 for percentages that reach it)."""
    if value <= 0:
        return 1.0
    base = 10 ** math.floor(math.log10(value))
    return next(m * base for m in (1, 2, 2.5, 5, 10) if m * base >= value - 1e-9)


class Chart:
    """An x-y chart area of a fixed pixel size; add series, then `svg()`."""

    def __init__(self, title: str, xlabel: str, ylabel: str, xmax: float, ymax: float, width: int = 560,
                 height: int = 300, xmin: float = 0.0, legend_w: int = 170):
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.xmin, self.xmax, self.ymax = xmin, xmax, ymax
        self.w, self.h, self.legend_w = width, height, legend_w
        self.left, self.right, self.top, self.bottom = 56, width - legend_w, 30, height - 44
        self.parts: list[str] = []
        self.legend: list[tuple[str, str, str]] = []  # (kind, colour, text)

    def x(self, v: float) -> float:
        return self.left + (v - self.xmin) / (self.xmax - self.xmin) * (self.right - self.left)

    def y(self, v: float) -> float:
        return self.bottom - v / self.ymax * (self.bottom - self.top)

    def line(self, xs: Sequence[float], ys: Sequence[float], colour: str, label: str, dashed: bool = False) -> None:
        pts = " ".join(f"{self.x(a):.1f},{self.y(b):.1f}" for a, b in zip(xs, ys))
        dash = ' stroke-dasharray="5,3"' if dashed else ""
        self.parts.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>')
        self.legend.append(("line", colour, label))

    def points(self, xs: Sequence[float], ys: Sequence[float], colour: str, label: str | None = None,
               hollow: bool = False, shape: str = "circle", r: float = 4.0) -> None:
        fill = "white" if hollow else colour
        for a, b in zip(xs, ys):
            cx, cy = self.x(a), self.y(b)
            if shape == "diamond":
                d = r * 1.3
                self.parts.append(f'<polygon points="{cx:.1f},{cy - d:.1f} {cx + d:.1f},{cy:.1f} {cx:.1f},'
                                  f'{cy + d:.1f} {cx - d:.1f},{cy:.1f}" fill="{fill}" stroke="{colour}"/>')
            else:
                self.parts.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="{r}" fill="{fill}" stroke="{colour}"/>')
        if label:
            self.legend.append((shape + ("-hollow" if hollow else ""), colour, label))

    def bars(self, groups: Sequence[str], series: Sequence[tuple[str, str, Sequence[float | None]]]) -> None:
        """Grouped bars: one group per x category, one bar per series (label, colour, value per group)."""
        n = max(1, len(series))
        slot = (self.right - self.left) / max(1, len(groups))
        bw = slot * 0.8 / n
        for gi, g in enumerate(groups):
            x0 = self.left + gi * slot + slot * 0.1
            for si, (_, colour, values) in enumerate(series):
                v = values[gi]
                if v is None:
                    continue
                bx, top = x0 + si * bw, self.y(v)
                self.parts.append(f'<rect x="{bx:.1f}" y="{top:.1f}" width="{bw - 1:.1f}" '
                                  f'height="{self.bottom - top:.1f}" fill="{colour}"><title>{escape(g)}: '
                                  f'{v:.1f}</title></rect>')
                if bw >= 14:
                    self.parts.append(f'<text x="{bx + bw / 2:.1f}" y="{top - 3:.1f}" font-size="9" '
                                      f'text-anchor="middle">{v:.0f}</text>')
            self.parts.append(f'<text x="{self.left + (gi + 0.5) * slot:.1f}" y="{self.bottom + 14}" font-size="11" '
                              f'text-anchor="middle">{escape(g)}</text>')
        self.legend += [("box", colour, label) for label, colour, _ in series]
        self._categorical = True

    def diagonal(self, label: str) -> None:
        top = min(self.xmax, self.ymax)
        self.parts.append(f'<line x1="{self.x(0):.1f}" y1="{self.y(0):.1f}" x2="{self.x(top):.1f}" '
                          f'y2="{self.y(top):.1f}" stroke="#999" stroke-dasharray="4,3"/>')
        self.legend.append(("dash", "#999", label))

    def _axes(self) -> list[str]:
        out = [f'<text x="{self.left}" y="18" font-size="13" font-weight="bold">{escape(self.title)}</text>',
               f'<line x1="{self.left}" y1="{self.bottom}" x2="{self.right}" y2="{self.bottom}" stroke="black"/>',
               f'<line x1="{self.left}" y1="{self.top}" x2="{self.left}" y2="{self.bottom}" stroke="black"/>']
        for i in range(6):
            v = self.ymax * i / 5
            yy = self.y(v)
            out.append(f'<line x1="{self.left}" y1="{yy:.1f}" x2="{self.right}" y2="{yy:.1f}" stroke="#e5e5e5"/>')
            out.append(f'<text x="{self.left - 5}" y="{yy + 4:.1f}" font-size="10" text-anchor="end">{v:g}</text>')
        if not getattr(self, "_categorical", False):
            for i in range(6):
                v = self.xmin + (self.xmax - self.xmin) * i / 5
                xx = self.x(v)
                out.append(f'<line x1="{xx:.1f}" y1="{self.bottom}" x2="{xx:.1f}" y2="{self.bottom + 4}" '
                           f'stroke="black"/>')
                out.append(f'<text x="{xx:.1f}" y="{self.bottom + 15}" font-size="10" text-anchor="middle">'
                           f'{v:g}</text>')
        out.append(f'<text x="{(self.left + self.right) / 2:.1f}" y="{self.h - 8}" font-size="11" '
                   f'text-anchor="middle">{escape(self.xlabel)}</text>')
        out.append(f'<text transform="translate(14,{(self.top + self.bottom) / 2:.1f}) rotate(-90)" font-size="11" '
                   f'text-anchor="middle">{escape(self.ylabel)}</text>')
        return out

    def _legend(self) -> list[str]:
        out, x0 = [], self.right + 14
        for i, (kind, colour, text) in enumerate(self.legend):
            yy = self.top + 4 + i * 17
            if kind in ("line", "dash"):
                dash = ' stroke-dasharray="4,3"' if kind == "dash" else ""
                out.append(f'<line x1="{x0}" y1="{yy}" x2="{x0 + 16}" y2="{yy}" stroke="{colour}" stroke-width="2"'
                           f'{dash}/>')
            elif kind == "box":
                out.append(f'<rect x="{x0 + 2}" y="{yy - 6}" width="12" height="12" fill="{colour}"/>')
            elif kind.startswith("diamond"):
                fill = "white" if kind.endswith("hollow") else colour
                out.append(f'<polygon points="{x0 + 8},{yy - 6} {x0 + 14},{yy} {x0 + 8},{yy + 6} {x0 + 2},{yy}" '
                           f'fill="{fill}" stroke="{colour}"/>')
            else:
                fill = "white" if kind.endswith("hollow") else colour
                out.append(f'<circle cx="{x0 + 8}" cy="{yy}" r="4" fill="{fill}" stroke="{colour}"/>')
            out.append(f'<text x="{x0 + 22}" y="{yy + 4}" font-size="11">{escape(text)}</text>')
        return out

    def svg(self) -> str:
        body = "\n".join(self._axes() + self.parts + self._legend())
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.w}" height="{self.h}" '
                f'viewBox="0 0 {self.w} {self.h}" font-family="sans-serif" role="img" '
                f'aria-label="{escape(self.title)}">\n{body}\n</svg>')
