"""What a program asks of the current window: titles, size, position, full screen, show/hide/
iconify, stacking, cursor. Size, position, full screen and visibility are *work*, carried out
by the driver at the next event pass (freeglut's ``fgProcessWork``)."""

from __future__ import annotations

from fixedgl.glut.session import (
    DISPLAY_WORK,
    FULL_SCREEN_WORK,
    POSITION_WORK,
    SIZE_WORK,
    VISIBILITY_WORK,
    active_driver,
    as_text,
    require_window,
)


def glutSetWindowTitle(title: str | bytes) -> None:
    window = require_window("glutSetWindowTitle")
    if window.parent is None:
        window.title = as_text(title)
        active_driver().window_changed(window, "title")


def glutSetIconTitle(title: str | bytes) -> None:
    window = require_window("glutSetIconTitle")
    if window.parent is None:
        window.icon_title = as_text(title)


def glutReshapeWindow(width: int, height: int) -> None:
    window = require_window("glutReshapeWindow")
    if window.fullscreen:
        window.fullscreen = False      # freeglut leaves full screen first
    window.requested_size = (int(width), int(height))
    window.work.add(SIZE_WORK)


def glutPositionWindow(x: int, y: int) -> None:
    window = require_window("glutPositionWindow")
    window.requested_position = (int(x), int(y))
    window.work.add(POSITION_WORK)


def glutFullScreen() -> None:
    """Full screen on the window driver; nothing changes headless (the frame keeps its size)."""
    window = require_window("glutFullScreen")
    if window.parent is None and not window.fullscreen:
        window.fullscreen = True
        window.work.add(FULL_SCREEN_WORK)


def glutLeaveFullScreen() -> None:
    window = require_window("glutLeaveFullScreen")
    if window.fullscreen:
        window.fullscreen = False
        window.work.add(FULL_SCREEN_WORK)


def glutFullScreenToggle() -> None:
    window = require_window("glutFullScreenToggle")
    window.fullscreen = not window.fullscreen
    window.work.add(FULL_SCREEN_WORK)


def glutShowWindow() -> None:
    window = require_window("glutShowWindow")
    window.shown, window.iconified = True, False
    window.work.update((VISIBILITY_WORK, DISPLAY_WORK))


def glutHideWindow() -> None:
    window = require_window("glutHideWindow")
    window.shown = False
    window.work.add(VISIBILITY_WORK)


def glutIconifyWindow() -> None:
    window = require_window("glutIconifyWindow")
    window.shown, window.iconified = False, True
    window.work.add(VISIBILITY_WORK)


def glutPushWindow() -> None:
    require_window("glutPushWindow")


def glutPopWindow() -> None:
    require_window("glutPopWindow")


def glutSetCursor(cursor: int) -> None:
    window = require_window("glutSetCursor")
    window.cursor = int(cursor)
    active_driver().window_changed(window, "cursor")


__all__ = [name for name in dir() if name.startswith("glut")]
