"""Pipeline state records: viewport, render mode, feedback, selection, display lists."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fixedgl import constants as gl

MAX_NAME_STACK_DEPTH = 64
MAX_LIST_NESTING = 64
MAX_CLIP_PLANES = 8


@dataclass(frozen=True)
class ViewportState:
    """GL_VIEWPORT_BIT: the viewport and the depth range."""

    x: int = 0
    y: int = 0
    width: int = 0
    height: int = 0
    near: float = 0.0
    far: float = 1.0


@dataclass
class FeedbackState:
    """glFeedbackBuffer's buffer and the stream written into it (GL 2.1 section 5.3)."""

    size: int = 0
    type: int = gl.GL_2D
    buffer: np.ndarray | None = None
    values: list[float] = field(default_factory=list)
    # Mesa marks the first line an unfilled polygon emits with GL_LINE_RESET_TOKEN; a mark no
    # line consumed carries over to the next line record.
    line_reset_pending: bool = False

    @property
    def overflowed(self) -> bool:
        return len(self.values) > self.size


@dataclass
class SelectionState:
    """glSelectBuffer's buffer, the name stack and the pending hit (GL 2.1 section 5.2)."""

    size: int = 0
    buffer: np.ndarray | None = None
    names: list[int] = field(default_factory=list)
    records: list[int] = field(default_factory=list)
    hits: int = 0
    hit: bool = False
    min_z: float = 1.0
    max_z: float = 0.0

    @property
    def overflowed(self) -> bool:
        return len(self.records) > self.size


@dataclass
class DisplayList:
    """One compiled display list: the recorded commands with their arguments."""

    commands: list[tuple[Any, tuple[Any, ...]]] = field(default_factory=list)
    mode: int = gl.GL_COMPILE


@dataclass
class DisplayLists:
    """The context's display lists and the one being compiled (if any)."""

    lists: dict[int, DisplayList] = field(default_factory=dict)
    reserved: set[int] = field(default_factory=set)
    compiling: DisplayList | None = None
    compiling_name: int = 0
    base: int = 0
    nesting: int = 0
