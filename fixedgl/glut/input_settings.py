"""Keyboard and pointer settings: key repeat, the modifiers of the current input callback, and
warping the pointer."""

from __future__ import annotations

from fixedgl.glut import GLUTError
from fixedgl.glut import constants as glut
from fixedgl.glut.session import INVALID_MODIFIERS, STATE, active_driver, require_init, require_window


def glutWarpPointer(x: int, y: int) -> None:
    window = require_window("glutWarpPointer")
    active_driver().warp_pointer(window, int(x), int(y))


def glutIgnoreKeyRepeat(ignore: int) -> None:
    require_window("glutIgnoreKeyRepeat").ignore_key_repeat = bool(ignore)


def glutSetKeyRepeat(mode: int) -> None:
    require_init("glutSetKeyRepeat")
    if int(mode) not in (glut.GLUT_KEY_REPEAT_OFF, glut.GLUT_KEY_REPEAT_ON, glut.GLUT_KEY_REPEAT_DEFAULT):
        raise GLUTError(f"Invalid glutSetKeyRepeat mode: {mode}")
    STATE.key_repeat = int(mode)


def glutGetModifiers() -> int:
    """The GLUT_ACTIVE_* keys held during the current input callback (0 outside one)."""
    require_init("glutGetModifiers")
    return 0 if STATE.modifiers == INVALID_MODIFIERS else STATE.modifiers


__all__ = [name for name in dir() if name.startswith("glut")]
