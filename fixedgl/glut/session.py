"""GLUT's session state (freeglut 3.4's ``fgState``): the window, menu and timer records, the
session record :data:`STATE`, and the helpers every GLUT function shares (the current window,
freeglut's fatal errors, invoking a callback).

A GLUT window here is a fixedgl :class:`~fixedgl.context.Context` of the window's size (its
framebuffer) plus freeglut's per-window state: callbacks, pending *work* (init, display, size,
position, visibility) and pending *events* (what the windowing system would report: reshape,
window status, input). The main loop (:mod:`fixedgl.glut.loop`) turns work into events through
the active driver and events into callbacks, in freeglut's order.

freeglut's behaviour kept by these modules:

* window ids start at 1 and are never reused; glutCreateWindow makes the new window (and its
  context) current; a callback runs with its window current (freeglut's ``INVOKE_WCB``), and
  the display callback's caller restores the previous window afterwards;
* glutReshapeFunc(None) restores the default reshape, ``glViewport(0, 0, width, height)``;
  glutVisibilityFunc and glutWindowStatusFunc replace each other (freeglut implements the first
  with the second);
* glutDestroyWindow clears the window's callbacks at once (except the close callback) and
  destroys it at the end of the current glutMainLoopEvent; the current window becomes none;
* glutGet/glutSetOption/glutDeviceGet/glutLayerGet answer as freeglut does on X11 with Mesa
  (buffer sizes of an RGB(A) visual, 24-bit depth, 8-bit stencil when requested);
* freeglut's fatal errors (a function called before glutInit, a window function without a
  current window, glutMainLoop without windows, a window without display callback) raise
  :class:`~fixedgl.glut.GLUTError` with freeglut's message instead of exiting the process.

Callbacks are plain Python callables with PyOpenGL's arguments: keys arrive as 1-byte ``bytes``
(``b'q'``, ``b'\\x1b'``), special keys, buttons and coordinates as ints. ``None`` unregisters.
An exception in a callback propagates out of glutMainLoop (PyOpenGL on Linux would print it and
carry on); the shapes work without glutInit (freeglut would exit).

The GLUT functions live by concern: :mod:`~fixedgl.glut.init` (glutInit and the initial
settings), :mod:`~fixedgl.glut.windows` (creation, destruction, the current window),
:mod:`~fixedgl.glut.window_operations` (titles, size, position, full screen, visibility, cursor),
:mod:`~fixedgl.glut.redisplay`, :mod:`~fixedgl.glut.callbacks`, :mod:`~fixedgl.glut.menus`,
:mod:`~fixedgl.glut.options`, :mod:`~fixedgl.glut.queries`, :mod:`~fixedgl.glut.input_settings`,
:mod:`~fixedgl.glut.overlays`, :mod:`~fixedgl.glut.colormap`, :mod:`~fixedgl.glut.extensions`,
:mod:`~fixedgl.glut.game_mode`, :mod:`~fixedgl.glut.vertex_attributes`; the windowing system's
events and each window's pending work are handled in :mod:`~fixedgl.glut.events`.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from fixedgl.context import Context, make_current
from fixedgl.glut import GLUTError
from fixedgl.glut import constants as glut

Callback = Callable[..., Any]

# freeglut's defaults (fgState in fg_init.c)
DEFAULT_SIZE = (300, 300)
DEFAULT_DISPLAY_MODE = glut.GLUT_RGBA | glut.GLUT_SINGLE | glut.GLUT_DEPTH
GLUT_VERSION_NUMBER = 30400          # glutGet(GLUT_VERSION): freeglut 3.4.0
INVALID_MODIFIERS = -1

# Pending work (freeglut's WorkMask bits).
INIT_WORK, DISPLAY_WORK, POSITION_WORK, SIZE_WORK, FULL_SCREEN_WORK, VISIBILITY_WORK = (
    "init", "display", "position", "size", "full screen", "visibility")

WINDOW_CALLBACKS = (
    "Display", "OverlayDisplay", "Reshape", "Position", "Keyboard", "KeyboardUp", "Special",
    "SpecialUp", "Mouse", "MouseWheel", "Motion", "PassiveMotion", "Entry", "Visibility",
    "WindowStatus", "Close", "InitContext", "AppStatus", "Joystick", "SpaceballMotion",
    "SpaceballRotate", "SpaceballButton", "ButtonBox", "Dials", "TabletMotion", "TabletButton",
    "MultiEntry", "MultiButton", "MultiMotion", "MultiPassive",
)


@dataclass
class Event:
    """Something the windowing system reports to one window (queued until glutMainLoopEvent)."""

    kind: str                 # "reshape", "position", "status", "keyboard", "mouse", "close", ...
    args: tuple[Any, ...] = ()
    modifiers: int = 0        # GLUT_ACTIVE_* during an input callback


@dataclass
class Window:
    """A GLUT window: its fixedgl context and freeglut's per-window state."""

    id: int
    title: str
    x: int
    y: int
    width: int
    height: int
    display_mode: int
    context: Context
    parent: Window | None = None
    children: list[Window] = field(default_factory=list)
    callbacks: dict[str, Callback] = field(default_factory=dict)
    work: set[str] = field(default_factory=lambda: {INIT_WORK})
    events: deque[Event] = field(default_factory=deque)
    visible: bool = False
    shown: bool = True               # glutShowWindow / glutHideWindow / glutIconifyWindow
    iconified: bool = False
    fullscreen: bool = False
    cursor: int = glut.GLUT_CURSOR_INHERIT
    icon_title: str = ""
    visualize_normals: bool = False
    ignore_key_repeat: bool = False
    joystick_poll_rate: int = 0
    user_data: Any = None
    menus: dict[int, int] = field(default_factory=dict)   # mouse button -> menu id
    requested_size: tuple[int, int] | None = None
    requested_position: tuple[int, int] | None = None
    notified_size: tuple[int, int] | None = None      # the size the last reshape callback saw
    destroyed: bool = False
    native: Any = None               # the driver's handle (e.g. a glfw window)
    native_callbacks: tuple[Any, ...] = ()   # what the driver must keep alive for it

    @property
    def double_buffered(self) -> bool:
        return bool(self.display_mode & glut.GLUT_DOUBLE)

    def callback(self, name: str) -> Callback | None:
        return self.callbacks.get(name)


@dataclass
class MenuEntry:
    label: str
    value: int               # the callback's argument, or the submenu's id
    submenu: bool = False


@dataclass
class Menu:
    id: int
    callback: Callback | None
    entries: list[MenuEntry] = field(default_factory=list)
    font: Any = None
    user_data: Any = None
    destroy: Callback | None = None


@dataclass
class Timer:
    due: float               # milliseconds since glutInit
    callback: Callback
    value: int


@dataclass
class SessionState:
    """Everything glutInit sets up and glutMainLoop's end tears down (freeglut's fgState)."""

    initialized: bool = False
    program_name: str = ""
    init_position: tuple[int, int] = (-1, -1)
    init_position_used: bool = False
    init_size: tuple[int, int] = DEFAULT_SIZE
    init_size_used: bool = True
    display_mode: int = DEFAULT_DISPLAY_MODE
    display_string: str | None = None
    context_version: tuple[int, int] = (1, 0)
    context_flags: int = 0
    context_profile: int = 0
    action_on_window_close: int = glut.GLUT_ACTION_EXIT
    use_current_context: bool = False
    direct_rendering: int = glut.GLUT_TRY_DIRECT_CONTEXT
    aux_buffers: int = 0
    samples: int = 4
    skip_stale_motion: bool = False
    stroke_join_dots: bool = False
    allow_negative_position: bool = False
    key_repeat: int = glut.GLUT_KEY_REPEAT_ON
    windows: dict[int, Window] = field(default_factory=dict)
    next_window_id: int = 1
    current: Window | None = None
    to_destroy: list[Window] = field(default_factory=list)
    menus: dict[int, Menu] = field(default_factory=dict)
    next_menu_id: int = 1
    current_menu: Menu | None = None
    idle: Callback | None = None
    menu_status: Callback | None = None
    timers: list[Timer] = field(default_factory=list)
    running: bool = False
    modifiers: int = INVALID_MODIFIERS
    vertex_attributes: dict[str, int] = field(default_factory=dict)


STATE = SessionState()


# --- helpers ------------------------------------------------------------------------------------

def active_driver() -> Any:
    """The active main-loop driver (imported late: the loop imports this module)."""
    from fixedgl.glut import loop

    return loop.driver()


def require_init(name: str) -> None:
    if not STATE.initialized:
        raise GLUTError(f"Function <{name}> called without first calling 'glutInit'.")


def require_window(name: str) -> Window:
    require_init(name)
    if STATE.current is None:
        raise GLUTError(f"Function <{name}> called with no current window defined.")
    return STATE.current


def current_window_or_none() -> Window | None:
    return STATE.current


def set_current(window: Window | None) -> None:
    """freeglut's fgSetWindow: the window and its GL context become current."""
    STATE.current = window
    if window is not None:
        make_current(window.context)


def restore_current(saved: Window | None) -> None:
    """fgSetWindow(saved) after a callback: back to ``saved`` (none if it was destroyed since;
    the GL context then stays as it is, as freeglut leaves it)."""
    if saved is None or saved.destroyed or saved.id not in STATE.windows:
        STATE.current = None
    else:
        set_current(saved)


def window_of(context: Context) -> Window | None:
    """The GLUT window whose framebuffer ``context`` is, if any."""
    for window in STATE.windows.values():
        if window.context is context:
            return window
    return None


def finishes_frame(context: Context, how: str) -> bool:
    """Whether ``how`` (glutSwapBuffers, glFlush, glFinish) finishes a frame of ``context``:
    swapping always does; flushing only a single-buffered window or a context of no window."""
    if how == "glutSwapBuffers":
        return True
    window = window_of(context)
    return window is None or not window.double_buffered


def invoke(window: Window, name: str, *args: Any) -> bool:
    """freeglut's INVOKE_WCB: make ``window`` current and call its ``name`` callback, if set."""
    function = window.callbacks.get(name)
    if function is None:
        return False
    set_current(window)
    function(*args)
    return True


def as_text(value: str | bytes | None) -> str:
    """A title, label or argument as ``str`` (PyOpenGL programs pass ``bytes`` or ``str``)."""
    if value is None:
        return ""
    return value.decode("utf-8", "replace") if isinstance(value, (bytes, bytearray)) else str(value)


def checked_int(name: str, value: Any) -> int:
    """``value`` as an int, or a TypeError naming the GLUT function ``name``."""
    try:
        return int(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected an integer, got {value!r}") from None


def check_callable(name: str, function: Any) -> Callback | None:
    """``function`` if it is a callable or None, else a TypeError naming the GLUT function ``name``."""
    if function is not None and not callable(function):
        raise TypeError(f"{name}: expected a callable or None, got {function!r}")
    return function
