"""What the windowing system reported, turned into callbacks, and each window's pending work.

The main loop (:mod:`fixedgl.glut.loop`) calls :func:`handle_event` for each queued event and
:func:`process_work` for each window's pending work, in freeglut's order."""

from __future__ import annotations

from typing import Any

from fixedgl.glut import GLUTError, target
from fixedgl.glut import constants as glut
from fixedgl.glut.framebuffer import resize_framebuffer
from fixedgl.glut.init import deinitialize
from fixedgl.glut.session import (
    DISPLAY_WORK,
    FULL_SCREEN_WORK,
    INIT_WORK,
    INVALID_MODIFIERS,
    POSITION_WORK,
    SIZE_WORK,
    STATE,
    VISIBILITY_WORK,
    Event,
    Window,
    active_driver,
    invoke,
    restore_current,
    set_current,
)
from fixedgl.glut.windows import close_destroyed_windows, schedule_destroy


def post_event(window: Window, kind: str, *args: Any, modifiers: int = 0) -> None:
    """Queue an event for ``window`` (drivers and tests use this); handled at glutMainLoopEvent."""
    window.events.append(Event(kind, tuple(args), modifiers))


def default_reshape(width: int, height: int) -> None:
    target().glViewport(0, 0, int(width), int(height))


def handle_event(window: Window, event: Event) -> None:
    """One event, as freeglut's X11 event handler treats it."""
    kind, args = event.kind, event.args
    if window.destroyed:
        return
    if kind == "reshape":
        width, height = int(args[0]), int(args[1])
        if (width, height) != window.notified_size:   # fghOnReshapeNotify
            if (width, height) != (window.width, window.height):
                resize_framebuffer(window, width, height)
            window.notified_size = (width, height)
            if not invoke(window, "Reshape", width, height):
                set_current(window)
                default_reshape(width, height)
            window.work.add(DISPLAY_WORK)
    elif kind == "position":
        x, y = int(args[0]), int(args[1])
        if (x, y) != (window.x, window.y):
            window.x, window.y = x, y
            saved = STATE.current
            invoke(window, "Position", x, y)
            restore_current(saved)
    elif kind == "status":
        status = int(args[0])
        window.visible = status in (glut.GLUT_FULLY_RETAINED, glut.GLUT_PARTIALLY_RETAINED)
        if not invoke(window, "WindowStatus", status):
            visible = glut.GLUT_VISIBLE if window.visible else glut.GLUT_NOT_VISIBLE
            invoke(window, "Visibility", visible)
    elif kind == "expose":
        window.work.add(DISPLAY_WORK)
    elif kind == "entry":
        invoke(window, "Entry", int(args[0]))
    elif kind == "close":
        close_requested(window)
    else:
        _input_event(window, event)


def _input_event(window: Window, event: Event) -> None:
    kind, args = event.kind, event.args
    names = {"keyboard": "Keyboard", "keyboard_up": "KeyboardUp", "special": "Special",
             "special_up": "SpecialUp", "motion": "Motion", "passive_motion": "PassiveMotion",
             "mouse_wheel": "MouseWheel"}
    STATE.modifiers = event.modifiers
    try:
        if kind == "mouse":
            button, state = int(args[0]), int(args[1])
            if button in window.menus:
                return  # a button with a menu attached opens the menu; menus are never shown
            if button in (3, 4, 5, 6) and "MouseWheel" in window.callbacks:
                if state == glut.GLUT_DOWN:
                    direction = 1 if button in (3, 5) else -1
                    invoke(window, "MouseWheel", 0 if button < 5 else 1, direction, *args[2:4])
                return
            invoke(window, "Mouse", button, state, int(args[2]), int(args[3]))
        elif kind in names:
            invoke(window, names[kind], *args)
        else:
            raise ValueError(f"unknown GLUT event kind {kind!r}")
    finally:
        STATE.modifiers = INVALID_MODIFIERS


def close_requested(window: Window) -> None:
    """The user closed the window (window driver): freeglut's GLUT_ACTION_ON_WINDOW_CLOSE."""
    from fixedgl.glut import loop

    action = STATE.action_on_window_close
    schedule_destroy(window)
    close_destroyed_windows()
    if action == glut.GLUT_ACTION_EXIT:
        deinitialize()
        raise SystemExit(0)
    if action == glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS:
        loop.glutLeaveMainLoop()


def pending_work() -> bool:
    """Whether any window has work or events waiting (freeglut's fghHavePendingWork)."""
    return any(w.work or w.events for w in STATE.windows.values())


def windows_in_order() -> list[Window]:
    """Top-level windows in creation order, each followed by its children (freeglut's walk)."""
    ordered: list[Window] = []

    def walk(window: Window) -> None:
        ordered.append(window)
        for child in window.children:
            walk(child)

    for window in list(STATE.windows.values()):
        if window.parent is None:
            walk(window)
    return ordered


def process_work(window: Window) -> None:
    """freeglut's fgProcessWork: init checks, size/position/visibility requests, then display."""
    work = set(window.work)
    window.work.clear()
    driver = active_driver()
    if INIT_WORK in work:
        invoke(window, "InitContext")
        if "Display" not in window.callbacks:
            raise GLUTError(f"ERROR:  No display callback registered for window {window.id}")
    if work & {POSITION_WORK, SIZE_WORK, FULL_SCREEN_WORK}:
        driver.apply_geometry(window, work)
    if VISIBILITY_WORK in work:
        driver.apply_visibility(window)
    if DISPLAY_WORK in work or DISPLAY_WORK in window.work:
        if window.visible and not window.destroyed:
            window.work.discard(DISPLAY_WORK)
            saved = STATE.current
            invoke(window, "Display")
            restore_current(saved)
        elif DISPLAY_WORK in work:
            window.work.add(DISPLAY_WORK)   # kept until the window is visible
