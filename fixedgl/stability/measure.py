"""Lighting a :class:`Scene` with fixedgl, and reading GL feedback streams of a scene.

The same two readings are taken on Mesa by the compat harness (``compat_tests``): the scene is
applied with :func:`~fixedgl.stability.scene.apply` and drawn with
:func:`~fixedgl.stability.scene.draw` in GL_FEEDBACK / GL_3D_COLOR mode, and
:func:`parse_feedback` turns the raw float stream into records.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fixedgl import constants as glc
from fixedgl.stability.equations import eye_space
from fixedgl.stability.scene import Scene, apply, draw

PRECISIONS = ("float32", "float64")
POINT, POLYGON = int(glc.GL_POINT_TOKEN), int(glc.GL_POLYGON_TOKEN)
VALUES_PER_VERTEX = 7  # GL_3D_COLOR: window x, y, z, r, g, b, a


@dataclass(frozen=True)
class Record:
    """One feedback record: its token and per vertex window x, y, z and color r, g, b, a."""

    token: int
    window: np.ndarray  # (k, 3)
    color: np.ndarray  # (k, 4)


def parse_feedback(stream: Sequence[float]) -> list[Record]:
    """The records of a GL_3D_COLOR stream holding only point and polygon records."""
    records, i = [], 0
    values = np.asarray(stream, dtype=np.float64)
    while i < len(values):
        token = int(values[i])
        if token == POINT:
            count, i = 1, i + 1
        elif token == POLYGON:
            count, i = int(values[i + 1]), i + 2
        else:
            raise ValueError(f"unexpected feedback token {values[i]!r} at {i}")
        block = values[i:i + count * VALUES_PER_VERTEX].reshape(count, VALUES_PER_VERTEX)
        records.append(Record(token, block[:, :3], block[:, 3:]))
        i += count * VALUES_PER_VERTEX
    return records


class _FreshContext:
    """A new fixedgl context, current for the block; the previous one is current again after."""

    def __enter__(self) -> None:
        import fixedgl

        self.previous = fixedgl.current_context()
        fixedgl.make_current(fixedgl.Context())

    def __exit__(self, *exc: object) -> None:
        import fixedgl

        fixedgl.make_current(None if self.previous is fixedgl.default_context() else self.previous)


def light_with_fixedgl(s: Scene, precisions: Sequence[str] = PRECISIONS) -> dict[str, np.ndarray]:
    """The (N, 4) primary colors ``fixedgl.light`` gives the vertices of ``s``, per precision."""
    import fixedgl
    import fixedgl.GL as fgl

    with _FreshContext():
        apply(fgl, s)
        return {p: np.asarray(fixedgl.light(s.homogeneous_vertices(), s.array("normals"), s.array("colors"),
                                            precision=p).primary, dtype=np.float64)
                for p in precisions}


def feedback_with_fixedgl(s: Scene) -> list[Record]:
    """The feedback records fixedgl's pipeline gives ``s`` drawn with :func:`draw`."""
    import fixedgl.GL as fgl

    eye = eye_space(s)["vertices"]
    with _FreshContext():
        apply(fgl, s)
        buffer = fgl.glFeedbackBuffer(max(64, 16 * len(s.vertices)), fgl.GL_3D_COLOR)
        fgl.glRenderMode(fgl.GL_FEEDBACK)
        try:
            draw(fgl, s, eye)
        finally:
            records = fgl.glRenderMode(fgl.GL_RENDER)
        size = sum(1 + (int(r[0]) == POLYGON) + (len(r) - 1) * VALUES_PER_VERTEX for r in records)
        return parse_feedback(np.asarray(buffer[:size], dtype=np.float64))


def point_colors(records: list[Record], count: int) -> np.ndarray:
    """(count, 4) colors of a points scene's records, one per vertex (NaN rows if any point was
    clipped, since then the records no longer line up with the vertices)."""
    if len(records) != count or any(r.token != POINT for r in records):
        return np.full((count, 4), np.nan)
    return np.array([r.color[0] for r in records])


def error(colors: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Per vertex, the largest RGB difference (NaN if either side is NaN)."""
    return np.max(np.abs(colors[:, :3] - reference[:, :3]), axis=-1)
