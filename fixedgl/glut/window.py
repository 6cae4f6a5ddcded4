"""GLUT's session state: glutInit, windows, callbacks, menus, queries (freeglut 3.4's rules).

A GLUT window here is a fixedgl :class:`~fixedgl.context.Context` of the window's size (its
framebuffer) plus freeglut's per-window state: callbacks, pending *work* (init, display, size,
position, visibility) and pending *events* (what the windowing system would report: reshape,
window status, input). The main loop (:mod:`fixedgl.glut.loop`) turns work into events through
the active driver and events into callbacks, in freeglut's order.

freeglut's behaviour kept here:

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
"""

from __future__ import annotations

import re
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from fixedgl.context import Context, make_current
from fixedgl.glut import GLUTError, target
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

def _driver() -> Any:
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


def _text(value: str | bytes | None) -> str:
    if value is None:
        return ""
    return value.decode("utf-8", "replace") if isinstance(value, (bytes, bytearray)) else str(value)


def _int(name: str, value: Any) -> int:
    try:
        return int(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected an integer, got {value!r}") from None


def resize_framebuffer(window: Window, width: int, height: int) -> None:
    """The window's framebuffer (its fixedgl context) takes the new size.

    The rasterizer on ``ctx.raster`` is told with ``raster.resize(width, height)`` if it has that
    method; otherwise a raster with a ``framebuffer`` gets a new framebuffer of the new size (its
    contents are undefined after a resize in GL too). The context's ``width``/``height`` follow.
    The viewport is not touched: that is the reshape callback's job (the default one sets it).
    """
    window.width, window.height = width, height
    ctx = window.context
    ctx.flush_vertices()  # into the framebuffer they were drawn for
    ctx.width, ctx.height = width, height
    raster = getattr(ctx, "raster", None)
    resize = getattr(raster, "resize", None)
    if callable(resize):
        resize(width, height)
    elif raster is not None and hasattr(raster, "framebuffer"):
        raster.framebuffer = type(raster.framebuffer)(width, height)


def new_context(width: int, height: int, display_mode: int = 0) -> Context:
    """The framebuffer of a new window: a fresh fixedgl context of the window's size, with the
    stencil and accumulation buffers and the double buffering its display mode asks for."""
    return Context(max(int(width), 1), max(int(height), 1), stencil=bool(display_mode & glut.GLUT_STENCIL),
                   accum=bool(display_mode & glut.GLUT_ACCUM),
                   double_buffered=bool(display_mode & glut.GLUT_DOUBLE))


# --- glutInit and the initial window settings -----------------------------------------------------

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
    words = [_text(w) for w in words] or ["foo"]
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
    _driver().start()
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
    STATE.init_size = (_int("glutInitWindowSize", width), _int("glutInitWindowSize", height))
    STATE.init_size_used = STATE.init_size[0] > 0 and STATE.init_size[1] > 0


def glutInitWindowPosition(x: int, y: int) -> None:
    STATE.init_position = (_int("glutInitWindowPosition", x), _int("glutInitWindowPosition", y))
    STATE.init_position_used = STATE.allow_negative_position or (
        STATE.init_position[0] >= 0 and STATE.init_position[1] >= 0)


def glutInitDisplayMode(mode: int) -> None:
    STATE.display_mode = _int("glutInitDisplayMode", mode)


def glutInitDisplayString(string: str | bytes) -> None:
    """Accepted; the display string is not parsed (fixedgl's framebuffer is always RGBA)."""
    STATE.display_string = _text(string)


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


def deinitialize() -> None:
    """freeglut's fgDeinitialize: windows, menus, timers and settings go; glutInit may run again.

    The GL context of the last current window stays current, so a caller can still read the
    frame the program drew.
    """
    driver = _driver()
    for window in list(STATE.windows.values()) + STATE.to_destroy:
        if not window.destroyed:
            window.destroyed = True
            driver.window_destroyed(window)
    fresh = SessionState()
    for name in vars(fresh):
        setattr(STATE, name, getattr(fresh, name))
    driver.stop()


# --- windows ----------------------------------------------------------------------------------------

def _create(title: str, parent: Window | None, x: int, y: int, width: int, height: int) -> Window:
    window = Window(id=STATE.next_window_id, title=title, x=x, y=y, width=max(width, 1),
                    height=max(height, 1), display_mode=STATE.display_mode,
                    context=new_context(width, height, STATE.display_mode), parent=parent)
    STATE.next_window_id += 1
    STATE.windows[window.id] = window
    if parent is not None:
        parent.children.append(window)
    set_current(window)
    _driver().window_created(window)
    return window


def glutCreateWindow(title: str | bytes) -> int:
    """A new top-level window of the initial size and position; it becomes current."""
    require_init("glutCreateWindow")
    width, height = STATE.init_size if STATE.init_size_used else DEFAULT_SIZE
    x, y = STATE.init_position if STATE.init_position_used else (0, 0)
    return _create(_text(title), None, x, y, width, height).id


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
    _schedule_destroy(target_window)


def _schedule_destroy(window: Window) -> None:
    """fgAddToWindowDestroyList: forget the callbacks now (not the close callback), destroy later."""
    for child in list(window.children):
        _schedule_destroy(child)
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
    driver = _driver()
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


def glutSetWindowTitle(title: str | bytes) -> None:
    window = require_window("glutSetWindowTitle")
    if window.parent is None:
        window.title = _text(title)
        _driver().window_changed(window, "title")


def glutSetIconTitle(title: str | bytes) -> None:
    window = require_window("glutSetIconTitle")
    if window.parent is None:
        window.icon_title = _text(title)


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


def glutPostRedisplay() -> None:
    require_window("glutPostRedisplay").work.add(DISPLAY_WORK)


def glutPostWindowRedisplay(window: int) -> None:
    require_init("glutPostWindowRedisplay")
    found = STATE.windows.get(int(window))
    if found is None:
        raise GLUTError(f"Function <glutPostWindowRedisplay> called with invalid window {window}.")
    found.work.add(DISPLAY_WORK)


def glutPostOverlayRedisplay() -> None:
    require_window("glutPostOverlayRedisplay")


def glutPostWindowOverlayRedisplay(window: int) -> None:
    require_init("glutPostWindowOverlayRedisplay")


def glutSwapBuffers() -> None:
    """The frame of the current window is finished: :func:`fixedgl.frames.frame_finished` is told
    (``how="glutSwapBuffers"``), which is where headless runs count and capture frames and where
    the window driver presents it. A single-buffered window reports the frame the same way."""
    window = require_window("glutSwapBuffers")
    from fixedgl import frames

    frames.frame_finished(window.context, "glutSwapBuffers")


def glutSetCursor(cursor: int) -> None:
    window = require_window("glutSetCursor")
    window.cursor = int(cursor)
    _driver().window_changed(window, "cursor")


def glutWarpPointer(x: int, y: int) -> None:
    window = require_window("glutWarpPointer")
    _driver().warp_pointer(window, int(x), int(y))


def glutSetWindowData(data: Any) -> None:
    require_window("glutSetWindowData").user_data = data


def glutGetWindowData() -> Any:
    return require_window("glutGetWindowData").user_data


def glutSetColor(index: int, red: float, green: float, blue: float) -> None:
    """Color-index mode is not supported (fixedgl is RGBA); accepted and ignored."""
    require_window("glutSetColor")


def glutGetColor(index: int, component: int) -> float:
    require_window("glutGetColor")
    return -1.0  # freeglut's answer for an RGBA window


def glutCopyColormap(window: int) -> None:
    require_window("glutCopyColormap")


def glutIgnoreKeyRepeat(ignore: int) -> None:
    require_window("glutIgnoreKeyRepeat").ignore_key_repeat = bool(ignore)


def glutSetKeyRepeat(mode: int) -> None:
    require_init("glutSetKeyRepeat")
    if int(mode) not in (glut.GLUT_KEY_REPEAT_OFF, glut.GLUT_KEY_REPEAT_ON, glut.GLUT_KEY_REPEAT_DEFAULT):
        raise GLUTError(f"Invalid glutSetKeyRepeat mode: {mode}")
    STATE.key_repeat = int(mode)


def glutReportErrors() -> None:
    """Accepted: fixedgl reports GL errors as exceptions (or through glGetError)."""


def glutExtensionSupported(name: str | bytes) -> int:
    require_window("glutExtensionSupported")
    return 0


def glutGetProcAddress(name: str | bytes) -> None:
    return None


def glutEstablishOverlay() -> None:
    require_window("glutEstablishOverlay")


def glutRemoveOverlay() -> None:
    require_window("glutRemoveOverlay")


def glutUseLayer(layer: int) -> None:
    require_window("glutUseLayer")


def glutShowOverlay() -> None:
    require_window("glutShowOverlay")


def glutHideOverlay() -> None:
    require_window("glutHideOverlay")


def glutSetVertexAttribCoord3(attribute: int) -> None:
    """Accepted; fixedgl has no shaders, so the shapes always use the fixed-function arrays."""
    STATE.vertex_attributes["coord"] = int(attribute)


def glutSetVertexAttribNormal(attribute: int) -> None:
    STATE.vertex_attributes["normal"] = int(attribute)


def glutSetVertexAttribTexCoord2(attribute: int) -> None:
    STATE.vertex_attributes["texcoord"] = int(attribute)


# --- callbacks ----------------------------------------------------------------------------------------

def _check_callable(name: str, function: Any) -> Callback | None:
    if function is not None and not callable(function):
        raise TypeError(f"{name}: expected a callable or None, got {function!r}")
    return function


def _set_window_callback(registrar: str, name: str, function: Any) -> None:
    window = require_window(registrar)
    function = _check_callable(registrar, function)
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
    STATE.idle = _check_callable("glutIdleFunc", function)


def glutMenuStatusFunc(function: Any) -> None:
    require_init("glutMenuStatusFunc")
    STATE.menu_status = _check_callable("glutMenuStatusFunc", function)


def glutMenuStateFunc(function: Any) -> None:
    """GLUT 3's older menu callback: ``function(state)``."""
    require_init("glutMenuStateFunc")
    function = _check_callable("glutMenuStateFunc", function)
    STATE.menu_status = None if function is None else (lambda status, x, y: function(status))


def glutTimerFunc(milliseconds: int, function: Any, value: int) -> None:
    """Call ``function(value)`` once, ``milliseconds`` from now (timers due together run in the
    order they were set)."""
    require_init("glutTimerFunc")
    function = _check_callable("glutTimerFunc", function)
    if function is None:
        raise TypeError("glutTimerFunc: the callback is None")
    due = _driver().now() + max(int(milliseconds), 0)
    timer = Timer(due, function, int(value))
    position = next((i for i, t in enumerate(STATE.timers) if t.due > due), len(STATE.timers))
    STATE.timers.insert(position, timer)


# --- menus (kept as data: never shown, so their callbacks are not called) ---------------------------

def glutCreateMenu(function: Any) -> int:
    require_init("glutCreateMenu")
    menu = Menu(STATE.next_menu_id, _check_callable("glutCreateMenu", function))
    STATE.next_menu_id += 1
    STATE.menus[menu.id] = menu
    STATE.current_menu = menu
    return menu.id


def _require_menu(name: str) -> Menu:
    require_init(name)
    if STATE.current_menu is None:
        raise GLUTError(f"Function <{name}> called with no current menu defined.")
    return STATE.current_menu


def glutDestroyMenu(menu: int) -> None:
    require_init("glutDestroyMenu")
    found = STATE.menus.pop(int(menu), None)
    if found is not None and found.destroy is not None:
        saved, STATE.current_menu = STATE.current_menu, found
        found.destroy()
        STATE.current_menu = saved
    if found is not None and STATE.current_menu is found:
        STATE.current_menu = None
    for window in STATE.windows.values():
        window.menus = {b: m for b, m in window.menus.items() if m != int(menu)}


def glutGetMenu() -> int:
    require_init("glutGetMenu")
    return STATE.current_menu.id if STATE.current_menu is not None else 0


def glutSetMenu(menu: int) -> None:
    require_init("glutSetMenu")
    found = STATE.menus.get(int(menu))
    if found is not None:
        STATE.current_menu = found


def glutAddMenuEntry(label: str | bytes, value: int) -> None:
    _require_menu("glutAddMenuEntry").entries.append(MenuEntry(_text(label), int(value)))


def glutAddSubMenu(label: str | bytes, submenu: int) -> None:
    menu = _require_menu("glutAddSubMenu")
    if int(submenu) not in STATE.menus:
        raise GLUTError(f"Function <glutAddSubMenu> called with invalid submenu {submenu}.")
    menu.entries.append(MenuEntry(_text(label), int(submenu), submenu=True))


def _entry(name: str, item: int) -> tuple[Menu, int]:
    menu = _require_menu(name)
    index = int(item) - 1
    if not 0 <= index < len(menu.entries):
        raise GLUTError(f"Function <{name}> called with invalid menu item {item}.")
    return menu, index


def glutChangeToMenuEntry(item: int, label: str | bytes, value: int) -> None:
    menu, index = _entry("glutChangeToMenuEntry", item)
    menu.entries[index] = MenuEntry(_text(label), int(value))


def glutChangeToSubMenu(item: int, label: str | bytes, submenu: int) -> None:
    menu, index = _entry("glutChangeToSubMenu", item)
    menu.entries[index] = MenuEntry(_text(label), int(submenu), submenu=True)


def glutRemoveMenuItem(item: int) -> None:
    menu, index = _entry("glutRemoveMenuItem", item)
    del menu.entries[index]


def glutAttachMenu(button: int) -> None:
    window = require_window("glutAttachMenu")
    menu = _require_menu("glutAttachMenu")
    window.menus[int(button)] = menu.id


def glutDetachMenu(button: int) -> None:
    require_window("glutDetachMenu").menus.pop(int(button), None)


def glutSetMenuFont(menu: int, font: Any) -> None:
    require_init("glutSetMenuFont")
    found = STATE.menus.get(int(menu))
    if found is not None:
        found.font = font


def glutSetMenuData(data: Any) -> None:
    _require_menu("glutSetMenuData").user_data = data


def glutGetMenuData() -> Any:
    return _require_menu("glutGetMenuData").user_data


# --- game mode and video resizing (not available: the answers of a system without them) -------------

def glutGameModeString(string: str | bytes) -> None:
    require_init("glutGameModeString")


def glutEnterGameMode() -> int:
    """Game mode is not supported: no window is made (returns 0, as when freeglut fails)."""
    require_init("glutEnterGameMode")
    return 0


def glutLeaveGameMode() -> None:
    require_init("glutLeaveGameMode")


def glutGameModeGet(what: int) -> int:
    require_init("glutGameModeGet")
    return 0


def glutVideoResizeGet(what: int) -> int:
    require_init("glutVideoResizeGet")
    return 0


def glutSetupVideoResizing() -> None:
    require_init("glutSetupVideoResizing")


def glutStopVideoResizing() -> None:
    require_init("glutStopVideoResizing")


def glutVideoResize(x: int, y: int, width: int, height: int) -> None:
    require_init("glutVideoResize")


def glutVideoPan(x: int, y: int, width: int, height: int) -> None:
    require_init("glutVideoPan")


def glutMenuDestroyFunc(function: Any) -> None:
    """The current menu's destroy callback (kept; menus are destroyed only by glutDestroyMenu)."""
    _require_menu("glutMenuDestroyFunc").destroy = _check_callable("glutMenuDestroyFunc", function)


# --- queries and options -------------------------------------------------------------------------------

def glutSetOption(what: int, value: int) -> None:
    require_init("glutSetOption")
    what, value = int(what), int(value)
    if what == glut.GLUT_INIT_WINDOW_X:
        STATE.init_position = (value, STATE.init_position[1])
    elif what == glut.GLUT_INIT_WINDOW_Y:
        STATE.init_position = (STATE.init_position[0], value)
    elif what == glut.GLUT_INIT_WINDOW_WIDTH:
        STATE.init_size = (value, STATE.init_size[1])
    elif what == glut.GLUT_INIT_WINDOW_HEIGHT:
        STATE.init_size = (STATE.init_size[0], value)
    elif what == glut.GLUT_INIT_DISPLAY_MODE:
        STATE.display_mode = value
    elif what == glut.GLUT_ACTION_ON_WINDOW_CLOSE:
        STATE.action_on_window_close = value
    elif what == glut.GLUT_RENDERING_CONTEXT:
        STATE.use_current_context = value == glut.GLUT_USE_CURRENT_CONTEXT
    elif what == glut.GLUT_DIRECT_RENDERING:
        STATE.direct_rendering = value
    elif what == glut.GLUT_WINDOW_CURSOR:
        if STATE.current is not None:
            STATE.current.cursor = value
    elif what == glut.GLUT_AUX:
        STATE.aux_buffers = value
    elif what == glut.GLUT_MULTISAMPLE:
        STATE.samples = value
    elif what == glut.GLUT_SKIP_STALE_MOTION_EVENTS:
        STATE.skip_stale_motion = bool(value)
    elif what == glut.GLUT_GEOMETRY_VISUALIZE_NORMALS:
        if STATE.current is not None:
            STATE.current.visualize_normals = bool(value)
    elif what == glut.GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
        STATE.stroke_join_dots = bool(value)
    elif what == glut.GLUT_ALLOW_NEGATIVE_WINDOW_POSITION:
        STATE.allow_negative_position = bool(value)


def _buffer_sizes(mode: int) -> dict[int, int]:
    alpha = 8 if mode & glut.GLUT_ALPHA else 0
    accum = 16 if mode & glut.GLUT_ACCUM else 0
    return {
        glut.GLUT_WINDOW_BUFFER_SIZE: 24 + alpha,
        glut.GLUT_WINDOW_STENCIL_SIZE: 8 if mode & glut.GLUT_STENCIL else 0,
        glut.GLUT_WINDOW_DEPTH_SIZE: 24 if mode & glut.GLUT_DEPTH else 0,
        glut.GLUT_WINDOW_RED_SIZE: 8, glut.GLUT_WINDOW_GREEN_SIZE: 8, glut.GLUT_WINDOW_BLUE_SIZE: 8,
        glut.GLUT_WINDOW_ALPHA_SIZE: alpha,
        glut.GLUT_WINDOW_ACCUM_RED_SIZE: accum, glut.GLUT_WINDOW_ACCUM_GREEN_SIZE: accum,
        glut.GLUT_WINDOW_ACCUM_BLUE_SIZE: accum, glut.GLUT_WINDOW_ACCUM_ALPHA_SIZE: accum,
        glut.GLUT_WINDOW_DOUBLEBUFFER: 1 if mode & glut.GLUT_DOUBLE else 0,
        glut.GLUT_WINDOW_RGBA: 0 if mode & glut.GLUT_INDEX else 1,
        glut.GLUT_WINDOW_COLORMAP_SIZE: 0,
        glut.GLUT_WINDOW_NUM_SAMPLES: 0,
        glut.GLUT_WINDOW_STEREO: 1 if mode & glut.GLUT_STEREO else 0,
        glut.GLUT_WINDOW_SRGB: 1 if mode & glut.GLUT_SRGB else 0,
        glut.GLUT_WINDOW_FORMAT_ID: 0,
    }


def glutGet(what: int) -> int:
    """freeglut's glutGet. Time is the driver's clock (virtual time on the headless driver)."""
    what = int(what)
    if what == glut.GLUT_INIT_STATE:
        return int(STATE.initialized)
    if what == glut.GLUT_ELAPSED_TIME:
        return int(_driver().now()) if STATE.initialized else 0
    require_init("glutGet")
    window = STATE.current
    driver = _driver()
    simple: dict[int, Callable[[], int]] = {
        glut.GLUT_SCREEN_WIDTH: lambda: driver.screen_size()[0],
        glut.GLUT_SCREEN_HEIGHT: lambda: driver.screen_size()[1],
        glut.GLUT_SCREEN_WIDTH_MM: lambda: driver.screen_size_mm()[0],
        glut.GLUT_SCREEN_HEIGHT_MM: lambda: driver.screen_size_mm()[1],
        glut.GLUT_INIT_WINDOW_X: lambda: STATE.init_position[0] if STATE.init_position_used else -1,
        glut.GLUT_INIT_WINDOW_Y: lambda: STATE.init_position[1] if STATE.init_position_used else -1,
        glut.GLUT_INIT_WINDOW_WIDTH: lambda: STATE.init_size[0] if STATE.init_size_used else -1,
        glut.GLUT_INIT_WINDOW_HEIGHT: lambda: STATE.init_size[1] if STATE.init_size_used else -1,
        glut.GLUT_INIT_DISPLAY_MODE: lambda: STATE.display_mode,
        glut.GLUT_INIT_MAJOR_VERSION: lambda: STATE.context_version[0],
        glut.GLUT_INIT_MINOR_VERSION: lambda: STATE.context_version[1],
        glut.GLUT_INIT_FLAGS: lambda: STATE.context_flags,
        glut.GLUT_INIT_PROFILE: lambda: STATE.context_profile,
        glut.GLUT_MENU_NUM_ITEMS: lambda: len(STATE.current_menu.entries) if STATE.current_menu else 0,
        glut.GLUT_ACTION_ON_WINDOW_CLOSE: lambda: STATE.action_on_window_close,
        glut.GLUT_VERSION: lambda: GLUT_VERSION_NUMBER,
        glut.GLUT_RENDERING_CONTEXT: lambda: (glut.GLUT_USE_CURRENT_CONTEXT if STATE.use_current_context
                                              else glut.GLUT_CREATE_NEW_CONTEXT),
        glut.GLUT_DIRECT_RENDERING: lambda: STATE.direct_rendering,
        glut.GLUT_AUX: lambda: STATE.aux_buffers,
        glut.GLUT_MULTISAMPLE: lambda: STATE.samples,
        glut.GLUT_SKIP_STALE_MOTION_EVENTS: lambda: int(STATE.skip_stale_motion),
        glut.GLUT_STROKE_FONT_DRAW_JOIN_DOTS: lambda: int(STATE.stroke_join_dots),
        glut.GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: lambda: int(STATE.allow_negative_position),
        glut.GLUT_DISPLAY_MODE_POSSIBLE: lambda: 0 if STATE.display_mode & glut.GLUT_INDEX else 1,
    }
    if what in simple:
        return int(simple[what]())
    per_window: dict[int, Callable[[], int]] = {
        glut.GLUT_WINDOW_X: lambda: window.x,
        glut.GLUT_WINDOW_Y: lambda: window.y,
        glut.GLUT_WINDOW_WIDTH: lambda: window.width,
        glut.GLUT_WINDOW_HEIGHT: lambda: window.height,
        glut.GLUT_WINDOW_PARENT: lambda: window.parent.id if window.parent is not None else 0,
        glut.GLUT_WINDOW_NUM_CHILDREN: lambda: len(window.children),
        glut.GLUT_WINDOW_CURSOR: lambda: window.cursor,
        glut.GLUT_FULL_SCREEN: lambda: int(window.fullscreen),
        glut.GLUT_GEOMETRY_VISUALIZE_NORMALS: lambda: int(window.visualize_normals),
        glut.GLUT_WINDOW_BORDER_WIDTH: lambda: 0,
        glut.GLUT_WINDOW_HEADER_HEIGHT: lambda: 0,
    }
    sizes = _buffer_sizes(window.display_mode if window is not None else 0)
    if what not in per_window and what not in sizes:
        return -1          # freeglut: "glutGet(): missing enum handle"
    if window is None:
        return 0
    return int(per_window[what]()) if what in per_window else sizes[what]


def glutDeviceGet(what: int) -> int:
    require_init("glutDeviceGet")
    what = int(what)
    window = STATE.current
    values = {
        glut.GLUT_HAS_KEYBOARD: 1, glut.GLUT_HAS_MOUSE: 1, glut.GLUT_NUM_MOUSE_BUTTONS: 3,
        glut.GLUT_HAS_SPACEBALL: 0, glut.GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, glut.GLUT_HAS_TABLET: 0,
        glut.GLUT_NUM_SPACEBALL_BUTTONS: 0, glut.GLUT_NUM_BUTTON_BOX_BUTTONS: 0, glut.GLUT_NUM_DIALS: 0,
        glut.GLUT_NUM_TABLET_BUTTONS: 0, glut.GLUT_HAS_JOYSTICK: 0, glut.GLUT_OWNS_JOYSTICK: 0,
        glut.GLUT_JOYSTICK_BUTTONS: 0, glut.GLUT_JOYSTICK_AXES: 0,
        glut.GLUT_JOYSTICK_POLL_RATE: window.joystick_poll_rate if window else 0,
        glut.GLUT_DEVICE_IGNORE_KEY_REPEAT: int(window.ignore_key_repeat) if window else 0,
        glut.GLUT_DEVICE_KEY_REPEAT: STATE.key_repeat,
    }
    return values.get(what, -1)


def glutLayerGet(what: int) -> int:
    require_init("glutLayerGet")
    return {glut.GLUT_OVERLAY_POSSIBLE: 0, glut.GLUT_LAYER_IN_USE: glut.GLUT_NORMAL,
            glut.GLUT_HAS_OVERLAY: 0, glut.GLUT_TRANSPARENT_INDEX: 0, glut.GLUT_NORMAL_DAMAGED: 0,
            glut.GLUT_OVERLAY_DAMAGED: -1}.get(int(what), -1)


def glutGetModifiers() -> int:
    """The GLUT_ACTIVE_* keys held during the current input callback (0 outside one)."""
    require_init("glutGetModifiers")
    return 0 if STATE.modifiers == INVALID_MODIFIERS else STATE.modifiers


def glutGetModeValues(what: int) -> list[int]:
    require_init("glutGetModeValues")
    return [0, 2, 4, 8] if int(what) == glut.GLUT_MULTISAMPLE else []


# --- events: what the windowing system reported, turned into callbacks -------------------------------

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
    _schedule_destroy(window)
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
    driver = _driver()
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


__all__ = [name for name in dir() if name.startswith("glut")]
