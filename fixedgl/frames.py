"""Finished frames: glutSwapBuffers, glFlush and glFinish report here.

``python -m fixedgl run`` listens to capture a legacy program's frames; anything else that wants
to know when a frame is complete (a window backend, a test) can listen too.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from fixedgl.context import Context

FrameListener = Callable[["Context", str], None]
_listeners: list[FrameListener] = []


def add_listener(listener: FrameListener) -> None:
    _listeners.append(listener)


def remove_listener(listener: FrameListener) -> None:
    if listener in _listeners:
        _listeners.remove(listener)


def frame_finished(ctx: Context, how: str) -> None:
    """A frame of ``ctx`` is complete; ``how`` names the call (e.g. "glutSwapBuffers")."""
    ctx.flush_vertices()
    for listener in list(_listeners):
        listener(ctx, how)
