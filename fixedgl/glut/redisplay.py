"""glutPostRedisplay, glutPostWindowRedisplay and glutSwapBuffers: asking for a frame and
finishing one."""

from __future__ import annotations

from fixedgl.glut import GLUTError
from fixedgl.glut.session import DISPLAY_WORK, STATE, require_init, require_window


def glutPostRedisplay() -> None:
    require_window("glutPostRedisplay").work.add(DISPLAY_WORK)


def glutPostWindowRedisplay(window: int) -> None:
    require_init("glutPostWindowRedisplay")
    found = STATE.windows.get(int(window))
    if found is None:
        raise GLUTError(f"Function <glutPostWindowRedisplay> called with invalid window {window}.")
    found.work.add(DISPLAY_WORK)


def glutSwapBuffers() -> None:
    """The frame of the current window is finished: :func:`fixedgl.frames.frame_finished` is told
    (``how="glutSwapBuffers"``), which is where headless runs count and capture frames and where
    the window driver presents it. A single-buffered window reports the frame the same way."""
    window = require_window("glutSwapBuffers")
    from fixedgl import frames

    frames.frame_finished(window.context, "glutSwapBuffers")


__all__ = [name for name in dir() if name.startswith("glut")]
