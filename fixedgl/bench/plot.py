"""A small plot writer on Pillow (no plotting library needed): log or linear axes, a grid, a
legend, per series a polyline and/or point markers (``line=False``: a scatter). Points with NaN
values are left out; on a log axis with a floor (``x_floor``, ``y_floor``) values at or below it
are drawn on the floor (an error of exactly 0, say). A series with no points and ``legend=True``
is a legend entry only (a marker shape or a color explained once for several series).

Used by ``python -m fixedgl bench --plot`` and ``benchmarks/error_growth.py``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from PIL import Image, ImageDraw, ImageFont

WIDTH, HEIGHT = 900, 540
MARGIN_LEFT, MARGIN_RIGHT, MARGIN_TOP, MARGIN_BOTTOM = 90, 30, 50, 70
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2")


@dataclass(frozen=True)
class Series:
    name: str
    xs: Sequence[float]
    ys: Sequence[float]
    dashed: bool = False
    color: str | None = None  # None: the next color of the palette
    marker: str | None = "circle"  # one of MARKERS, or None: no markers
    line: bool = True  # False: markers only (a scatter)
    legend: bool = True  # False: not listed in the legend


MARKERS = ("circle", "square", "triangle", "diamond")


@dataclass(frozen=True)
class Axis:
    low: float
    high: float
    log: bool

    def fraction(self, value: float) -> float:
        if self.log:
            return (math.log10(value) - math.log10(self.low)) / (math.log10(self.high) - math.log10(self.low))
        return (value - self.low) / (self.high - self.low)

    def ticks(self) -> list[float]:
        if self.log:
            first, last = math.floor(math.log10(self.low)), math.ceil(math.log10(self.high))
            step = max(1, (last - first) // 10)
            return [10.0**k for k in range(first, last + 1, step) if self.low <= 10.0**k <= self.high]
        span = self.high - self.low
        step = 10 ** math.floor(math.log10(span / 5)) if span > 0 else 1.0
        for factor in (1, 2, 5, 10):
            if span / (step * factor) <= 8:
                step *= factor
                break
        start = math.ceil(self.low / step) * step
        return [start + k * step for k in range(int((self.high - start) / step) + 1)]

    def label(self, value: float) -> str:
        if self.log:
            return f"1e{round(math.log10(value))}"
        return f"{value:g}"


def _axis(values: list[float], log: bool, floor: float | None) -> Axis:
    finite = [v for v in values if math.isfinite(v) and (not log or v > 0)] or [floor or 1.0]
    if log:
        low = floor if floor is not None else min(finite)
        high = max(finite + [low * 10])
        return Axis(10.0 ** math.floor(math.log10(low)), 10.0 ** math.ceil(math.log10(high)), True)
    low, high = min(finite), max(finite)
    return Axis(low, high if high > low else low + 1, False)


def line_plot(path: str, title: str, x_label: str, y_label: str, series: Sequence[Series], *,
              log_x: bool, log_y: bool, y_floor: float | None = None, legend_y: float | None = None,
              x_floor: float | None = None, legend: str = "right") -> None:
    """Write a PNG of ``series`` to ``path``; ``y_floor`` (``x_floor``) is the log y (x) axis's
    bottom, ``legend_y`` the y value the legend is centered on (default: the middle of the plot),
    ``legend`` where it goes: "right" or "left" inside the plot, or "outside" (right of it, the
    image made wider)."""
    if legend not in ("right", "left", "outside"):
        raise ValueError(f"legend must be 'right', 'left' or 'outside', got {legend!r}")
    x_axis = _axis([x for s in series for x in s.xs], log_x, x_floor)
    y_axis = _axis([y for s in series for y in s.ys], log_y, y_floor)
    font, small = ImageFont.load_default(size=16), ImageFont.load_default(size=13)
    listed = [(s, PALETTE[k % len(PALETTE)] if s.color is None else s.color)
              for k, s in enumerate(series) if s.legend]
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    legend_width = max((probe.textlength(s.name, font=small) for s, _ in listed), default=0) + 62
    extra = int(legend_width) + 20 if legend == "outside" else 0
    image = Image.new("RGB", (WIDTH + extra, HEIGHT), "white")
    draw = ImageDraw.Draw(image)
    left, right, top, bottom = MARGIN_LEFT, WIDTH - MARGIN_RIGHT, MARGIN_TOP, HEIGHT - MARGIN_BOTTOM

    def to_pixel(x: float, y: float) -> tuple[float, float]:
        if log_y and y_floor is not None:
            y = max(y, y_axis.low)
        if log_x and x_floor is not None:
            x = max(x, x_axis.low)
        return (left + x_axis.fraction(x) * (right - left), bottom - y_axis.fraction(y) * (bottom - top))

    for tick in x_axis.ticks():
        px = to_pixel(tick, y_axis.low)[0]
        draw.line([(px, top), (px, bottom)], fill="#e6e6e6")
        draw.text((px, bottom + 8), x_axis.label(tick), fill="black", font=small, anchor="mt")
    for tick in y_axis.ticks():
        py = to_pixel(x_axis.low, tick)[1]
        draw.line([(left, py), (right, py)], fill="#e6e6e6")
        draw.text((left - 8, py), y_axis.label(tick), fill="black", font=small, anchor="rm")
    draw.rectangle([left, top, right, bottom], outline="black")
    draw.text(((left + right) / 2, 18), title, fill="black", font=font, anchor="mm")
    draw.text(((left + right) / 2, HEIGHT - 22), x_label, fill="black", font=font, anchor="mm")
    label = Image.new("RGBA", (bottom - top, 24), (255, 255, 255, 0))
    ImageDraw.Draw(label).text(((bottom - top) / 2, 12), y_label, fill="black", font=font, anchor="mm")
    image.paste(label.rotate(90, expand=True), (8, top), label.rotate(90, expand=True))

    colors = [s.color or PALETTE[k % len(PALETTE)] for k, s in enumerate(series)]
    def shown(value: float, log: bool, floor: float | None) -> bool:
        return math.isfinite(value) and (not log or value > 0 or floor is not None)

    for s, color in zip(series, colors):
        points = [to_pixel(x, y) for x, y in zip(s.xs, s.ys)
                  if shown(x, log_x, x_floor) and shown(y, log_y, y_floor)]
        if s.line and s.dashed:
            for a, b in zip(points, points[1:]):
                _dashed(draw, a, b, color)
        elif s.line and len(points) > 1:
            draw.line(points, fill=color, width=2)
        for point in points:
            _marker(draw, point, s.marker, color, 3 if s.line else 5)
    # The legend: a box at the right (or left, or right of the plot), centered on legend_y.
    width, height = legend_width, 16 + 20 * len(listed)
    center = (top + bottom) / 2 if legend_y is None else to_pixel(x_axis.low, legend_y)[1]
    x0 = {"left": left + 10, "right": right - 10 - width, "outside": right + 20}[legend]
    y0 = min(max(center - height / 2, top + 4), bottom - 4 - height)
    if listed:
        draw.rectangle([x0, y0, x0 + width, y0 + height], fill="white", outline="#999999")
    for k, (s, color) in enumerate(listed):
        legend_y = y0 + 18 + 20 * k
        if s.line and s.dashed:
            _dashed(draw, (x0 + 8, legend_y), (x0 + 38, legend_y), color)
        elif s.line:
            draw.line([(x0 + 8, legend_y), (x0 + 38, legend_y)], fill=color, width=2)
        if not s.line or s.marker != "circle":
            _marker(draw, (x0 + 23, legend_y), s.marker, color, 3 if s.line else 5)
        draw.text((x0 + 46, legend_y), s.name, fill="black", font=small, anchor="lm")
    image.save(path)


def _marker(draw: ImageDraw.ImageDraw, point: tuple[float, float], shape: str | None, color: str,
            radius: float) -> None:
    """A filled marker of ``shape`` (one of MARKERS; None: nothing) centered on ``point``."""
    x, y, r = point[0], point[1], radius
    if shape == "circle":
        draw.ellipse([x - r, y - r, x + r, y + r], fill=color)
    elif shape == "square":
        draw.rectangle([x - r, y - r, x + r, y + r], fill=color)
    elif shape == "triangle":
        draw.polygon([(x, y - 1.2 * r), (x - 1.1 * r, y + 0.8 * r), (x + 1.1 * r, y + 0.8 * r)], fill=color)
    elif shape == "diamond":
        draw.polygon([(x, y - 1.3 * r), (x + 1.3 * r, y), (x, y + 1.3 * r), (x - 1.3 * r, y)], fill=color)
    elif shape is not None:
        raise ValueError(f"unknown marker {shape!r}: one of {MARKERS} or None")


def _dashed(draw: ImageDraw.ImageDraw, a: tuple[float, float], b: tuple[float, float], color: str,
            dash: float = 7.0) -> None:
    length = math.dist(a, b)
    steps = max(1, int(length // dash))
    for k in range(0, steps, 2):
        t0, t1 = k / steps, min(1.0, (k + 1) / steps)
        draw.line([(a[0] + (b[0] - a[0]) * t0, a[1] + (b[1] - a[1]) * t0),
                   (a[0] + (b[0] - a[0]) * t1, a[1] + (b[1] - a[1]) * t1)], fill=color, width=2)
