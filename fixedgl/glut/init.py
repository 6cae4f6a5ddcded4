"""glutInit, the initial window settings (glutInitWindowSize, glutInitDisplayMode, ...) and the
session's end (:func:`deinitialize`, freeglut's ``fgDeinitialize``)."""

from __future__ import annotations

import re
from typing import Any

from fixedgl.glut.session import STATE, Callback, SessionState, active_driver, as_text, checked_int

GEOMETRY = re.compile(r"^=?(?:(\d+)[xX](\d+))?(?:([+-]-?\d+)([+-]-?\d+))?$")


def glutInit(*args: Any) -> list[bytes] | tuple[Any, ...]:
    """Start a GLUT session; returns the arguments freeglut leaves (as ``bytes``, like PyOpenGL).

    Takes PyOpenGL's forms: ``glutInit()``, ``glutInit(sys.argv)``, ``glutInit('prog', '-x')``
    or ``glutInit(count, 'prog', ...)``. freeglut's own options are consumed: ``-display NAME``,
    ``-geometry WxH+X+Y`` (sets the initial window size and position), ``-direct``,
    ``-indirect``, ``-iconic``, ``-gldebug``, ``-sync``. A second call while a session is running
    returns its arguments unchanged (PyOpenGL's behaviour).
    """
    if STATE.initialized:
        return args
    if args and isinstance(args[0], int) and not isinstance(args[0], bool):
        count, words = args[0], list(args[1:])
        if count != len(words):
            raise ValueError(f"Specified count of {count} does not match length ({len(words)}) "
                             f"of argument list {words}")
    elif args and isinstance(args[0], (str, bytes)):
        words = list(args)
    elif args:
        words = list(args[0])
    else:
        words = []
    words = [as_text(w) for w in words] or ["foo"]
    remaining = [words[0]]
    i = 1
    while i < len(words):
        word = words[i]
        if word in ("-display", "-geometry") and i + 1 < len(words):
            value = words[i + 1]
            if word == "-display":
                STATE.display_string = value
            else:
                _apply_geometry(value)
            i += 2
            continue
        if word not in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
            remaining.append(word)
        i += 1
    STATE.initialized = True
    STATE.program_name = remaining[0]
    active_driver().start()
    return [w.encode() for w in remaining]


def _apply_geometry(text: str) -> None:
    match = GEOMETRY.match(text.strip())
    if not match:
        return
    width, height, x, y = match.groups()
    if width and height:
        glutInitWindowSize(int(width), int(height))
    if x is not None and y is not None:
        glutInitWindowPosition(int(x), int(y))


def glutInitWindowSize(width: int, height: int) -> None:
    STATE.init_size = (checked_int("glutInitWindowSize", width), checked_int("glutInitWindowSize", height))
    STATE.init_size_used = STATE.init_size[0] > 0 and STATE.init_size[1] > 0


def glutInitWindowPosition(x: int, y: int) -> None:
    STATE.init_position = (checked_int("glutInitWindowPosition", x), checked_int("glutInitWindowPosition", y))
    STATE.init_position_used = STATE.allow_negative_position or (
        STATE.init_position[0] >= 0 and STATE.init_position[1] >= 0)


def glutInitDisplayMode(mode: int) -> None:
    STATE.display_mode = checked_int("glutInitDisplayMode", mode)


def glutInitDisplayString(string: str | bytes) -> None:
    """Accepted; the display string is not parsed (fixedgl's framebuffer is always RGBA)."""
    STATE.display_string = as_text(string)


def glutInitContextVersion(major: int, minor: int) -> None:
    STATE.context_version = (int(major), int(minor))


def glutInitContextFlags(flags: int) -> None:
    STATE.context_flags = int(flags)


def glutInitContextProfile(profile: int) -> None:
    STATE.context_profile = int(profile)


def glutInitErrorFunc(function: Callback | None) -> None:
    """Accepted for compatibility; fixedgl raises GLUTError for freeglut's fatal errors."""


def glutInitWarningFunc(function: Callback | None) -> None:
    """Accepted for compatibility; fixedgl does not print freeglut's warnings."""


def glutReportErrors() -> None:
    """Accepted: fixedgl reports GL errors as exceptions (or through glGetError)."""


def deinitialize() -> None:
    """freeglut's fgDeinitialize: windows, menus, timers and settings go; glutInit may run again.

    The GL context of the last current window stays current, so a caller can still read the
    frame the program drew.
    """
    driver = active_driver()
    for window in list(STATE.windows.values()) + STATE.to_destroy:
        if not window.destroyed:
            window.destroyed = True
            driver.window_destroyed(window)
    fresh = SessionState()
    for name in vars(fresh):
        setattr(STATE, name, getattr(fresh, name))
    driver.stop()


__all__ = [name for name in dir() if name.startswith("glut")]
