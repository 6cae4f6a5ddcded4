"""Two frames of one program (Mesa's, the reference, and fixedgl's), compared pixel for pixel.

Rasterizers may differ on a few edge pixels, so the verdict is edge tolerant: the frames match
when at least ``SHARE`` of the pixels either side drew are within ``WITHIN``/255 on every RGB
channel. "Drawn" leaves out the pixels that are background on both sides (the background is the
most common color of Mesa's frame), so a small object on a large clear color still counts.
Alpha is left out: the window's visual decides it, not the program.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

WITHIN = 3  # of 255, per channel
SHARE = 0.99  # of the drawn pixels
GRID = 8  # cells across and down in the "where they differ" summary
CHANNELS = ("R", "G", "B")
DIFF_SCALE = 8  # the diff image shows the absolute difference times this


@dataclass(frozen=True)
class FrameComparison:
    """The statistics of a fixedgl frame against Mesa's (both (height, width, 3) uint8, top row first)."""

    width: int
    height: int
    background: tuple[int, int, int]
    drawn: int  # pixels that are not background on both sides
    within_share: float  # of the drawn pixels, within WITHIN on every channel (1.0 when none drawn)
    mean: tuple[float, float, float]  # per channel, over the drawn pixels
    maximum: tuple[int, int, int]  # per channel, over the whole frame
    differing: int  # pixels beyond WITHIN on some channel
    bounding_box: tuple[int, int, int, int] | None  # (x0, y0, x1, y1) of the differing pixels, inclusive
    grid: tuple[tuple[float, ...], ...]  # share of differing pixels of each cell, rows top to bottom
    cell_size: tuple[int, int]  # (width, height) of a grid cell, in pixels
    share_needed: float = SHARE

    @property
    def match(self) -> bool:
        return self.within_share >= self.share_needed

    def worst_cells(self, count: int = 3) -> list[tuple[int, int, float]]:
        """The ``count`` cells with the largest share of differing pixels, as (column, row, share)."""
        cells = [(column, row, share) for row, shares in enumerate(self.grid)
                 for column, share in enumerate(shares) if share > 0]
        return sorted(cells, key=lambda cell: -cell[2])[:count]

    def cell_extent(self, column: int, row: int) -> str:
        cell_width, cell_height = self.cell_size
        x0, y0 = column * cell_width, row * cell_height
        x1, y1 = min(x0 + cell_width, self.width) - 1, min(y0 + cell_height, self.height) - 1
        return f"x {x0}-{x1}, y {y0}-{y1}"

    def summary(self) -> list[str]:
        """The statistics as lines of text (pixel rows counted from the top, as in the PNGs)."""
        verdict = "match" if self.match else "MISMATCH"
        total = self.width * self.height
        lines = [
            f"frames {verdict}: {self.within_share:.2%} of drawn pixels within {WITHIN}/255 on every "
            f"channel (a match needs {self.share_needed:.0%})",
            f"drawn pixels (not background on both): {self.drawn:,} of {total:,} "
            f"({self.drawn / total:.1%}); background {self.background}",
            "difference      " + "".join(f"{name:>8}" for name in CHANNELS),
            "  mean (drawn)  " + "".join(f"{value:8.3f}" for value in self.mean),
            "  max           " + "".join(f"{value:8d}" for value in self.maximum),
        ]
        if self.bounding_box is None:
            lines.append(f"differing pixels (beyond {WITHIN}/255): none")
            return lines
        x0, y0, x1, y1 = self.bounding_box
        lines.append(f"differing pixels (beyond {WITHIN}/255): {self.differing:,}, "
                     f"inside x {x0}-{x1}, y {y0}-{y1} (rows from the top)")
        lines.append(f"where they differ ({len(self.grid[0])}x{len(self.grid)} cells, tenths of each "
                     "cell's pixels differing; . none, + under a tenth):")
        lines.extend("  " + " ".join(_cell_mark(share) for share in shares) for shares in self.grid)
        worst = ", ".join(f"{self.cell_extent(column, row)} ({share:.0%})"
                          for column, row, share in self.worst_cells())
        lines.append(f"worst cells: {worst}")
        return lines


def _cell_mark(share: float) -> str:
    if share == 0:
        return "."
    tenths = int(share * 10)
    return "+" if tenths == 0 else "X" if tenths >= 10 else str(tenths)


def rgb(frame: np.ndarray) -> np.ndarray:
    """A frame's RGB channels as (height, width, 3) uint8 (gray and RGBA frames accepted)."""
    frame = np.asarray(frame)
    if frame.ndim == 2:
        frame = np.repeat(frame[:, :, None], 3, axis=2)
    if frame.ndim != 3 or frame.shape[2] not in (3, 4):
        raise ValueError(f"a frame is (height, width, 3 or 4), not {frame.shape}")
    return frame[:, :, :3].astype(np.uint8, copy=False)


def most_common_color(frame: np.ndarray) -> tuple[int, int, int]:
    colors, counts = np.unique(rgb(frame).reshape(-1, 3), axis=0, return_counts=True)
    return tuple(int(c) for c in colors[int(np.argmax(counts))])


def compare_frames(mesa: np.ndarray, ours: np.ndarray, within: int = WITHIN, share: float = SHARE,
                   grid: int = GRID) -> FrameComparison:
    """Statistics of ``ours`` against ``mesa`` (same size; RGB or RGBA, top row first)."""
    mesa, ours = rgb(mesa), rgb(ours)
    if mesa.shape != ours.shape:
        raise ValueError(f"frame sizes differ: Mesa {mesa.shape[1]}x{mesa.shape[0]}, "
                         f"fixedgl {ours.shape[1]}x{ours.shape[0]}")
    height, width = mesa.shape[:2]
    background = most_common_color(mesa)
    near_background = [np.all(np.abs(frame.astype(int) - background) <= within, axis=-1)
                       for frame in (mesa, ours)]
    drawn = ~(near_background[0] & near_background[1])
    difference = np.abs(mesa.astype(int) - ours.astype(int))
    differs = np.any(difference > within, axis=-1)
    drawn_count = int(drawn.sum())
    within_share = 1.0 if drawn_count == 0 else float(1 - differs[drawn].sum() / drawn_count)
    mean = tuple(float(v) for v in difference[drawn].mean(axis=0)) if drawn_count else (0.0, 0.0, 0.0)
    rows, columns = np.nonzero(differs)
    box = None if rows.size == 0 else (int(columns.min()), int(rows.min()),
                                       int(columns.max()), int(rows.max()))
    cell_width, cell_height = -(-width // min(grid, width)), -(-height // min(grid, height))
    shares = tuple(
        tuple(float(differs[y:y + cell_height, x:x + cell_width].mean()) for x in range(0, width, cell_width))
        for y in range(0, height, cell_height))
    return FrameComparison(
        width=width, height=height, background=background, drawn=drawn_count, within_share=within_share,
        mean=mean, maximum=tuple(int(v) for v in difference.reshape(-1, 3).max(axis=0)),
        differing=int(differs.sum()), bounding_box=box, grid=shares, cell_size=(cell_width, cell_height),
        share_needed=share)


def diff_image(mesa: np.ndarray, ours: np.ndarray) -> np.ndarray:
    """The absolute RGB difference, DIFF_SCALE times, so a difference of a few levels shows."""
    difference = np.abs(rgb(mesa).astype(int) - rgb(ours).astype(int)) * DIFF_SCALE
    return np.clip(difference, 0, 255).astype(np.uint8)


def side_by_side(mesa: np.ndarray, ours: np.ndarray, gap: int = 4) -> np.ndarray:
    """Mesa | fixedgl | difference, on one row, split by gray bars ``gap`` pixels wide."""
    mesa, ours = rgb(mesa), rgb(ours)
    bar = np.full((mesa.shape[0], gap, 3), 128, dtype=np.uint8)
    return np.concatenate([mesa, bar, ours, bar, diff_image(mesa, ours)], axis=1)
