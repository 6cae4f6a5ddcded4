"""Callback registration: the current window's callbacks (glutDisplayFunc, glutKeyboardFunc, ...),
the idle and menu status callbacks, and timers.

Callbacks are plain Python callables with PyOpenGL's arguments; ``None`` unregisters.
glutReshapeFunc(None) restores the default reshape; glutVisibilityFunc and glutWindowStatusFunc
replace each other (freeglut implements the first with the second)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fixedgl.glut import GLUTError
from fixedgl.glut.session import STATE, Timer, active_driver, check_callable, require_init, require_window


def _set_window_callback(registrar: str, name: str, function: Any) -> None:
    window = require_window(registrar)
    function = check_callable(registrar, function)
    if function is None:
        window.callbacks.pop(name, None)
    else:
        window.callbacks[name] = function


def _window_callback_setter(name: str) -> Callable[[Any], None]:
    registrar = f"glut{name}Func"

    def register(function: Any) -> None:
        _set_window_callback(registrar, name, function)

    register.__name__ = register.__qualname__ = registrar
    register.__doc__ = f"Set (or with None clear) the current window's {name} callback."
    return register


glutOverlayDisplayFunc = _window_callback_setter("OverlayDisplay")
glutPositionFunc = _window_callback_setter("Position")
glutKeyboardFunc = _window_callback_setter("Keyboard")
glutKeyboardUpFunc = _window_callback_setter("KeyboardUp")
glutSpecialFunc = _window_callback_setter("Special")
glutSpecialUpFunc = _window_callback_setter("SpecialUp")
glutMouseFunc = _window_callback_setter("Mouse")
glutMouseWheelFunc = _window_callback_setter("MouseWheel")
glutMotionFunc = _window_callback_setter("Motion")
glutPassiveMotionFunc = _window_callback_setter("PassiveMotion")
glutEntryFunc = _window_callback_setter("Entry")
glutCloseFunc = _window_callback_setter("Close")
glutWMCloseFunc = glutCloseFunc  # freeglut: the same callback
glutInitContextFunc = _window_callback_setter("InitContext")
glutAppStatusFunc = _window_callback_setter("AppStatus")
glutSpaceballMotionFunc = _window_callback_setter("SpaceballMotion")
glutSpaceballRotateFunc = _window_callback_setter("SpaceballRotate")
glutSpaceballButtonFunc = _window_callback_setter("SpaceballButton")
glutButtonBoxFunc = _window_callback_setter("ButtonBox")
glutDialsFunc = _window_callback_setter("Dials")
glutTabletMotionFunc = _window_callback_setter("TabletMotion")
glutTabletButtonFunc = _window_callback_setter("TabletButton")
glutMultiEntryFunc = _window_callback_setter("MultiEntry")
glutMultiButtonFunc = _window_callback_setter("MultiButton")
glutMultiMotionFunc = _window_callback_setter("MultiMotion")
glutMultiPassiveFunc = _window_callback_setter("MultiPassive")


def glutDisplayFunc(function: Any) -> None:
    """Set the current window's display callback (None is a fatal error, as in freeglut)."""
    if function is None:
        require_init("glutDisplayFunc")
        raise GLUTError("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ "
                        "or freeglut 2.0.1+")
    _set_window_callback("glutDisplayFunc", "Display", function)


def glutReshapeFunc(function: Any) -> None:
    """Set the reshape callback; None restores freeglut's default, glViewport(0, 0, w, h)."""
    _set_window_callback("glutReshapeFunc", "Reshape", function)


def glutVisibilityFunc(function: Any) -> None:
    """Set the visibility callback (GLUT_VISIBLE / GLUT_NOT_VISIBLE); replaces glutWindowStatusFunc."""
    _set_window_callback("glutVisibilityFunc", "Visibility", function)
    require_window("glutVisibilityFunc").callbacks.pop("WindowStatus", None)


def glutWindowStatusFunc(function: Any) -> None:
    """Set the window status callback (GLUT_HIDDEN ... GLUT_FULLY_COVERED); replaces glutVisibilityFunc."""
    _set_window_callback("glutWindowStatusFunc", "WindowStatus", function)
    require_window("glutWindowStatusFunc").callbacks.pop("Visibility", None)


def glutJoystickFunc(function: Any, poll_interval: int) -> None:
    _set_window_callback("glutJoystickFunc", "Joystick", function)
    require_window("glutJoystickFunc").joystick_poll_rate = int(poll_interval)


def glutForceJoystickFunc() -> None:
    require_window("glutForceJoystickFunc")


def glutIdleFunc(function: Any) -> None:
    require_init("glutIdleFunc")
    STATE.idle = check_callable("glutIdleFunc", function)


def glutMenuStatusFunc(function: Any) -> None:
    require_init("glutMenuStatusFunc")
    STATE.menu_status = check_callable("glutMenuStatusFunc", function)


def glutMenuStateFunc(function: Any) -> None:
    """GLUT 3's older menu callback: ``function(state)``."""
    require_init("glutMenuStateFunc")
    function = check_callable("glutMenuStateFunc", function)
    STATE.menu_status = None if function is None else (lambda status, x, y: function(status))


def glutTimerFunc(milliseconds: int, function: Any, value: int) -> None:
    """Call ``function(value)`` once, ``milliseconds`` from now (timers due together run in the
    order they were set)."""
    require_init("glutTimerFunc")
    function = check_callable("glutTimerFunc", function)
    if function is None:
        raise TypeError("glutTimerFunc: the callback is None")
    due = active_driver().now() + max(int(milliseconds), 0)
    timer = Timer(due, function, int(value))
    position = next((i for i, t in enumerate(STATE.timers) if t.due > due), len(STATE.timers))
    STATE.timers.insert(position, timer)


__all__ = [name for name in dir() if name.startswith("glut")]
