"""Window creation and destruction, the current window, and each window's user data.

Window ids start at 1 and are never reused; a new window becomes current; glutDestroyWindow
forgets the callbacks at once and destroys the window at the end of the event pass."""

from __future__ import annotations

from typing import Any

from fixedgl.glut import GLUTError
from fixedgl.glut.framebuffer import new_context
from fixedgl.glut.session import (
    DEFAULT_SIZE,
    STATE,
    Window,
    active_driver,
    as_text,
    invoke,
    require_init,
    require_window,
    restore_current,
    set_current,
)


def _create(title: str, parent: Window | None, x: int, y: int, width: int, height: int) -> Window:
    window = Window(id=STATE.next_window_id, title=title, x=x, y=y, width=max(width, 1),
                    height=max(height, 1), display_mode=STATE.display_mode,
                    context=new_context(width, height, STATE.display_mode), parent=parent)
    STATE.next_window_id += 1
    STATE.windows[window.id] = window
    if parent is not None:
        parent.children.append(window)
    set_current(window)
    active_driver().window_created(window)
    return window


def glutCreateWindow(title: str | bytes) -> int:
    """A new top-level window of the initial size and position; it becomes current."""
    require_init("glutCreateWindow")
    width, height = STATE.init_size if STATE.init_size_used else DEFAULT_SIZE
    x, y = STATE.init_position if STATE.init_position_used else (0, 0)
    return _create(as_text(title), None, x, y, width, height).id


def glutCreateSubWindow(window: int, x: int, y: int, width: int, height: int) -> int:
    """A child window with a framebuffer of its own (not composited into the parent's)."""
    require_init("glutCreateSubWindow")
    parent = STATE.windows.get(int(window))
    if parent is None:
        raise GLUTError(f"Function <glutCreateSubWindow> called with invalid parent window {window}.")
    return _create("", parent, int(x), int(y), int(width), int(height)).id


def glutDestroyWindow(window: int) -> None:
    require_init("glutDestroyWindow")
    target_window = STATE.windows.get(int(window))
    if target_window is None:
        return
    schedule_destroy(target_window)


def schedule_destroy(window: Window) -> None:
    """fgAddToWindowDestroyList: forget the callbacks now (not the close callback), destroy later."""
    for child in list(window.children):
        schedule_destroy(child)
    close = window.callbacks.get("Close")
    window.callbacks = {"Close": close} if close is not None else {}
    window.work.clear()
    window.events.clear()
    STATE.windows.pop(window.id, None)
    if window not in STATE.to_destroy:
        STATE.to_destroy.append(window)
    if STATE.current is window:
        STATE.current = None


def close_destroyed_windows() -> None:
    """fgCloseWindows: destroy the windows scheduled for it, calling their close callbacks."""
    driver = active_driver()
    while STATE.to_destroy:
        window = STATE.to_destroy.pop(0)
        saved = STATE.current
        invoke(window, "Close")
        window.destroyed = True
        restore_current(saved)
        if window.parent is not None and window in window.parent.children:
            window.parent.children.remove(window)
        driver.window_destroyed(window)


def glutSetWindow(window: int) -> None:
    require_init("glutSetWindow")
    found = STATE.windows.get(int(window))
    if found is not None:
        set_current(found)


def glutGetWindow() -> int:
    require_init("glutGetWindow")
    return STATE.current.id if STATE.current is not None else 0


def glutSetWindowData(data: Any) -> None:
    require_window("glutSetWindowData").user_data = data


def glutGetWindowData() -> Any:
    return require_window("glutGetWindowData").user_data


__all__ = [name for name in dir() if name.startswith("glut")]
