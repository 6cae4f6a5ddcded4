"""The window driver: each GLUT window is a glfw window showing its software framebuffer.

A glfw window with an OpenGL 3.3 core context is created per GLUT window. When a frame is
finished (glutSwapBuffers, or glFlush in a single-buffered window) the fixedgl context's picture,
``ctx.raster.image()`` (an (H, W, 3|4) array, top row first), is uploaded to a texture and drawn
on a full-screen quad by a two-line shader, then the glfw buffers are swapped. A context without
a picture yet (no rasterizer attached) shows black.

glfw's events become GLUT events, delivered at the next glutMainLoopEvent:

* keys: printable characters (with shift and keyboard layout, from glfw's character callback)
  and Escape, Enter, Tab, Backspace, Delete go to the keyboard callbacks as 1-byte ``bytes``;
  Ctrl+letter gives the control character (b'\\x01' for Ctrl+A), as X11 freeglut does; F1-F12,
  arrows, Page Up/Down, Home, End, Insert, Num Lock, Shift, Ctrl, Alt and Super go to the special
  callbacks as GLUT_KEY_*; releases go to the ...Up callbacks; key repeat follows
  glutIgnoreKeyRepeat / glutSetKeyRepeat. glutGetModifiers gives GLUT_ACTIVE_SHIFT/CTRL/ALT/SUPER.
* mouse: buttons (left 0, middle 1, right 2; the wheel as buttons 3/4, or glutMouseWheelFunc),
  motion while a button is held, passive motion otherwise, entry/leave; coordinates in window
  pixels from the top-left corner, as in GLUT.
* window: resize (reshape callback, the framebuffer follows), move (position callback), expose
  (redisplay), iconify (window status), close (GLUT_ACTION_ON_WINDOW_CLOSE).

glutFullScreen puts the window on the primary monitor at its video mode; glutSetCursor(
GLUT_CURSOR_NONE) hides the pointer and other GLUT cursors map to glfw's standard shapes.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from fixedgl.glut import GLUTError, events, glcore, session
from fixedgl.glut import constants as glut
from fixedgl.glut.loop import Driver, Frame, FrameCallback

VERTEX_SHADER = """#version 330 core
layout(location = 0) in vec2 position;
out vec2 uv;
void main() {
    uv = vec2(position.x * 0.5 + 0.5, 0.5 - position.y * 0.5);  // the image's top row at the top
    gl_Position = vec4(position, 0.0, 1.0);
}
"""
FRAGMENT_SHADER = """#version 330 core
in vec2 uv;
uniform sampler2D frame;
out vec4 color;
void main() { color = vec4(texture(frame, uv).rgb, 1.0); }
"""
QUAD = np.array([-1, -1, 1, -1, -1, 1, 1, 1], dtype=np.float32)


def frame_image(ctx: Any) -> np.ndarray:
    """The picture of a fixedgl context as (H, W, 4) uint8, top row first (black if none yet)."""
    raster = getattr(ctx, "raster", None)
    image = getattr(raster, "image", None)
    if not callable(image):
        return np.zeros((max(ctx.height, 1), max(ctx.width, 1), 4), dtype=np.uint8)
    pixels = np.asarray(image())
    if pixels.dtype != np.uint8:
        pixels = (np.clip(pixels.astype(np.float64), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    if pixels.ndim == 2:
        pixels = np.repeat(pixels[:, :, None], 3, axis=2)
    if pixels.shape[2] == 3:
        pixels = np.concatenate([pixels, np.full(pixels.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return np.ascontiguousarray(pixels[:, :, :4])


class Presenter:
    """The GL objects that draw one window's frames (per glfw window: contexts are not shared)."""

    def __init__(self, core: glcore.CoreGL) -> None:
        self.core = core
        c = core
        self.program = glcore.compile_program(c, VERTEX_SHADER, FRAGMENT_SHADER)
        handles = (ctypes.c_uint * 1)()
        c.glGenVertexArrays(1, handles)
        self.vao = handles[0]
        c.glBindVertexArray(self.vao)
        c.glGenBuffers(1, handles)
        self.vbo = handles[0]
        c.glBindBuffer(glcore.GL_ARRAY_BUFFER, self.vbo)
        c.glBufferData(glcore.GL_ARRAY_BUFFER, QUAD.nbytes, QUAD.ctypes.data, glcore.GL_STATIC_DRAW)
        c.glEnableVertexAttribArray(0)
        c.glVertexAttribPointer(0, 2, glcore.GL_FLOAT, 0, 0, None)
        c.glGenTextures(1, handles)
        self.texture = handles[0]
        c.glBindTexture(glcore.GL_TEXTURE_2D, self.texture)
        for parameter, value in ((glcore.GL_TEXTURE_MIN_FILTER, glcore.GL_NEAREST),
                                 (glcore.GL_TEXTURE_MAG_FILTER, glcore.GL_NEAREST),
                                 (glcore.GL_TEXTURE_WRAP_S, glcore.GL_CLAMP_TO_EDGE),
                                 (glcore.GL_TEXTURE_WRAP_T, glcore.GL_CLAMP_TO_EDGE)):
            c.glTexParameteri(glcore.GL_TEXTURE_2D, parameter, value)
        self.texture_size: tuple[int, int] | None = None
        c.glUseProgram(self.program)
        c.glUniform1i(c.glGetUniformLocation(self.program, b"frame"), 0)
        core.check("setting up the presenter")

    def draw(self, pixels: np.ndarray, framebuffer_size: tuple[int, int]) -> None:
        c = self.core
        height, width = pixels.shape[:2]
        c.glViewport(0, 0, *framebuffer_size)
        c.glClearColor(0.0, 0.0, 0.0, 1.0)
        c.glClear(glcore.GL_COLOR_BUFFER_BIT)
        c.glUseProgram(self.program)
        c.glBindVertexArray(self.vao)
        c.glActiveTexture(glcore.GL_TEXTURE0)
        c.glBindTexture(glcore.GL_TEXTURE_2D, self.texture)
        c.glPixelStorei(glcore.GL_UNPACK_ALIGNMENT, 1)
        data = pixels.ctypes.data
        if self.texture_size != (width, height):
            c.glTexImage2D(glcore.GL_TEXTURE_2D, 0, glcore.GL_RGBA8, width, height, 0, glcore.GL_RGBA,
                           glcore.GL_UNSIGNED_BYTE, data)
            self.texture_size = (width, height)
        else:
            c.glTexSubImage2D(glcore.GL_TEXTURE_2D, 0, 0, 0, width, height, glcore.GL_RGBA,
                              glcore.GL_UNSIGNED_BYTE, data)
        c.glDrawArrays(glcore.GL_TRIANGLE_STRIP, 0, 4)

    def read_back(self, framebuffer_size: tuple[int, int]) -> np.ndarray:
        """What was just drawn (before the swap), as (H, W, 4) uint8, top row first."""
        width, height = framebuffer_size
        pixels = np.empty((height, width, 4), dtype=np.uint8)
        self.core.glReadBuffer(glcore.GL_BACK)
        self.core.glPixelStorei(glcore.GL_PACK_ALIGNMENT, 1)
        self.core.glReadPixels(0, 0, width, height, glcore.GL_RGBA, glcore.GL_UNSIGNED_BYTE,
                               pixels.ctypes.data)
        return pixels[::-1].copy()


def _special_keys(glfw: Any) -> dict[int, int]:
    keys = {getattr(glfw, f"KEY_F{n}"): getattr(glut, f"GLUT_KEY_F{n}") for n in range(1, 13)}
    for name, special in (("LEFT", "LEFT"), ("UP", "UP"), ("RIGHT", "RIGHT"), ("DOWN", "DOWN"),
                          ("PAGE_UP", "PAGE_UP"), ("PAGE_DOWN", "PAGE_DOWN"), ("HOME", "HOME"),
                          ("END", "END"), ("INSERT", "INSERT"), ("NUM_LOCK", "NUM_LOCK"),
                          ("LEFT_SHIFT", "SHIFT_L"), ("RIGHT_SHIFT", "SHIFT_R"),
                          ("LEFT_CONTROL", "CTRL_L"), ("RIGHT_CONTROL", "CTRL_R"),
                          ("LEFT_ALT", "ALT_L"), ("RIGHT_ALT", "ALT_R"),
                          ("LEFT_SUPER", "SUPER_L"), ("RIGHT_SUPER", "SUPER_R")):
        keys[getattr(glfw, f"KEY_{name}")] = getattr(glut, f"GLUT_KEY_{special}")
    return keys


CURSOR_SHAPES = {
    glut.GLUT_CURSOR_TEXT: "IBEAM_CURSOR", glut.GLUT_CURSOR_CROSSHAIR: "CROSSHAIR_CURSOR",
    glut.GLUT_CURSOR_FULL_CROSSHAIR: "CROSSHAIR_CURSOR", glut.GLUT_CURSOR_INFO: "HAND_CURSOR",
    glut.GLUT_CURSOR_UP_DOWN: "VRESIZE_CURSOR", glut.GLUT_CURSOR_TOP_SIDE: "VRESIZE_CURSOR",
    glut.GLUT_CURSOR_BOTTOM_SIDE: "VRESIZE_CURSOR", glut.GLUT_CURSOR_LEFT_RIGHT: "HRESIZE_CURSOR",
    glut.GLUT_CURSOR_LEFT_SIDE: "HRESIZE_CURSOR", glut.GLUT_CURSOR_RIGHT_SIDE: "HRESIZE_CURSOR",
}


class GlfwDriver(Driver):
    """GLUT windows as glfw windows (see the module docstring).

    ``capture=True`` keeps a copy of the last frame presented in each window
    (:attr:`presented`, by window id), read back from the real framebuffer before the swap.
    ``frames``/``on_frame`` count frames as the headless driver does (without stopping early
    unless a budget is given).
    """

    name = "window"

    def __init__(self, frames: int | None = None, on_frame: FrameCallback | None = None, *,
                 on_budget: str = "return", capture: bool = False) -> None:
        super().__init__(frames, on_frame, on_budget)
        self.capture = capture
        self.presented: dict[int, np.ndarray] = {}
        self._glfw: Any = None
        self._presenters: dict[int, Presenter] = {}
        self._buttons: dict[int, set[int]] = {}
        self._chars: dict[int, dict[int, bytes]] = {}
        self._last_key: dict[int, int] = {}
        self._cursors: dict[int, Any] = {}
        self._special: dict[int, int] = {}

    # --- life cycle ------------------------------------------------------------------------------
    @property
    def glfw(self) -> Any:
        if self._glfw is None:
            import glfw

            self._glfw = glfw
            self._special = _special_keys(glfw)
        return self._glfw

    def start(self) -> None:
        glfw = self.glfw
        if not glfw.init():
            raise GLUTError("failed to open display: glfw could not initialise (is DISPLAY set?)")
        super().start()

    def stop(self) -> None:
        super().stop()
        self._presenters.clear()
        if self._glfw is not None:
            self._glfw.terminate()

    def screen_size(self) -> tuple[int, int]:
        monitor = self.glfw.get_primary_monitor()
        mode = self.glfw.get_video_mode(monitor) if monitor else None
        return (mode.size.width, mode.size.height) if mode else super().screen_size()

    def screen_size_mm(self) -> tuple[int, int]:
        monitor = self.glfw.get_primary_monitor()
        if monitor:
            width, height = self.glfw.get_monitor_physical_size(monitor)
            if width > 0 and height > 0:
                return (width, height)
        return super().screen_size_mm()

    # --- windows ---------------------------------------------------------------------------------
    def window_created(self, window: session.Window) -> None:
        glfw = self.glfw
        glfw.default_window_hints()
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        glfw.window_hint(glfw.DOUBLEBUFFER, True)
        handle = glfw.create_window(window.width, window.height, window.title or "fixedgl", None, None)
        if not handle:
            raise GLUTError("glfw could not create an OpenGL 3.3 core window")
        window.native = handle
        if window.parent is None and session.STATE.init_position_used:
            glfw.set_window_pos(handle, window.x, window.y)
        glfw.make_context_current(handle)
        glfw.swap_interval(0)
        self._presenters[window.id] = Presenter(glcore.CoreGL(glfw.get_proc_address))
        self._buttons[window.id] = set()
        self._chars[window.id] = {}
        self._install_callbacks(window)
        events.post_event(window, "reshape", window.width, window.height)
        events.post_event(window, "status", glut.GLUT_FULLY_RETAINED)
        events.post_event(window, "expose")

    def window_destroyed(self, window: session.Window) -> None:
        self._presenters.pop(window.id, None)
        if window.native is not None:
            self.glfw.destroy_window(window.native)
            window.native = None

    def window_changed(self, window: session.Window, what: str) -> None:
        if window.native is None:
            return
        glfw = self.glfw
        if what == "title":
            glfw.set_window_title(window.native, window.title)
        elif what == "cursor":
            if window.cursor == glut.GLUT_CURSOR_NONE:
                glfw.set_input_mode(window.native, glfw.CURSOR, glfw.CURSOR_HIDDEN)
                return
            glfw.set_input_mode(window.native, glfw.CURSOR, glfw.CURSOR_NORMAL)
            shape = CURSOR_SHAPES.get(window.cursor)
            if shape is None:
                glfw.set_cursor(window.native, None)
                return
            if shape not in self._cursors:
                self._cursors[shape] = glfw.create_standard_cursor(getattr(glfw, shape))
            glfw.set_cursor(window.native, self._cursors[shape])

    def warp_pointer(self, window: session.Window, x: int, y: int) -> None:
        if window.native is not None:
            self.glfw.set_cursor_pos(window.native, x, y)

    def apply_geometry(self, window: session.Window, work: set[str]) -> None:
        glfw, handle = self.glfw, window.native
        if handle is None:
            return
        if session.FULL_SCREEN_WORK in work:
            if window.fullscreen:
                monitor = glfw.get_primary_monitor()
                mode = glfw.get_video_mode(monitor)
                glfw.set_window_monitor(handle, monitor, 0, 0, mode.size.width, mode.size.height,
                                        mode.refresh_rate)
            else:
                glfw.set_window_monitor(handle, None, window.x, window.y, window.width, window.height, 0)
        if session.SIZE_WORK in work and window.requested_size is not None:
            glfw.set_window_size(handle, *(max(v, 1) for v in window.requested_size))
            window.requested_size = None
        if session.POSITION_WORK in work and window.requested_position is not None:
            glfw.set_window_pos(handle, *window.requested_position)
            window.requested_position = None

    def apply_visibility(self, window: session.Window) -> None:
        glfw, handle = self.glfw, window.native
        if handle is None:
            return
        if window.shown:
            if glfw.get_window_attrib(handle, glfw.ICONIFIED):
                glfw.restore_window(handle)
            glfw.show_window(handle)
            events.post_event(window, "status", glut.GLUT_FULLY_RETAINED)
            events.post_event(window, "expose")
        elif window.iconified:
            glfw.iconify_window(handle)
            events.post_event(window, "status", glut.GLUT_HIDDEN)
        else:
            glfw.hide_window(handle)
            events.post_event(window, "status", glut.GLUT_HIDDEN)

    # --- events ----------------------------------------------------------------------------------
    def poll(self) -> None:
        self.glfw.poll_events()
        for window in list(session.STATE.windows.values()):
            if window.native is not None:
                size = self.glfw.get_window_size(window.native)
                if size[0] > 0 and size[1] > 0 and tuple(size) != (window.width, window.height) and not any(
                        e.kind == "reshape" for e in window.events):
                    events.post_event(window, "reshape", *size)

    def wait(self, timeout_ms: float | None) -> bool:
        if timeout_ms is None:
            self.glfw.wait_events()
        else:
            self.glfw.wait_events_timeout(max(timeout_ms, 0.0) / 1000.0)
        return True

    def _install_callbacks(self, window: session.Window) -> None:
        glfw, handle = self.glfw, window.native

        def position() -> tuple[int, int]:
            x, y = glfw.get_cursor_pos(handle)
            return int(x), int(y)

        def on_key(_h: Any, key: int, _scancode: int, action: int, mods: int) -> None:
            repeat = action == glfw.REPEAT
            if repeat and (window.ignore_key_repeat or session.STATE.key_repeat == glut.GLUT_KEY_REPEAT_OFF):
                self._last_key[window.id] = -1     # and no character for this repeat either
                return
            down = action in (glfw.PRESS, glfw.REPEAT)
            x, y = position()
            chars = self._chars[window.id]
            if key in self._special:
                events.post_event(window, "special" if down else "special_up", self._special[key], x, y,
                               modifiers=mods)
                return
            control = {glfw.KEY_ESCAPE: b"\x1b", glfw.KEY_ENTER: b"\r", glfw.KEY_KP_ENTER: b"\r",
                       glfw.KEY_TAB: b"\t", glfw.KEY_BACKSPACE: b"\x08", glfw.KEY_DELETE: b"\x7f"}
            if down:
                character = control.get(key)
                if character is None and mods & (glfw.MOD_CONTROL | glfw.MOD_ALT):
                    character = self._chord(key, mods)
                if character is not None:
                    chars[key] = character
                    events.post_event(window, "keyboard", character, x, y, modifiers=mods)
                else:
                    self._last_key[window.id] = key   # its character comes from on_char
            elif key in chars:
                events.post_event(window, "keyboard_up", chars.pop(key), x, y, modifiers=mods)

        def on_char(_h: Any, codepoint: int) -> None:
            character = chr(codepoint).encode("latin-1", "replace")[:1]
            key = self._last_key.pop(window.id, None)
            if key == -1:
                return                              # an ignored key repeat
            if key is not None:
                self._chars[window.id][key] = character
            x, y = position()
            events.post_event(window, "keyboard", character, x, y, modifiers=self._modifiers(handle))

        def on_button(_h: Any, button: int, action: int, mods: int) -> None:
            glut_button = {glfw.MOUSE_BUTTON_LEFT: glut.GLUT_LEFT_BUTTON,
                           glfw.MOUSE_BUTTON_MIDDLE: glut.GLUT_MIDDLE_BUTTON,
                           glfw.MOUSE_BUTTON_RIGHT: glut.GLUT_RIGHT_BUTTON}.get(button, button)
            held = self._buttons[window.id]
            if action == glfw.PRESS:
                held.add(glut_button)
            else:
                held.discard(glut_button)
            state = glut.GLUT_DOWN if action == glfw.PRESS else glut.GLUT_UP
            events.post_event(window, "mouse", glut_button, state, *position(), modifiers=mods)

        def on_scroll(_h: Any, dx: float, dy: float) -> None:
            x, y = position()
            mods = self._modifiers(handle)
            for amount, positive, negative in ((dy, 3, 4), (dx, 6, 5)):
                if amount:
                    button = positive if amount > 0 else negative
                    events.post_event(window, "mouse", button, glut.GLUT_DOWN, x, y, modifiers=mods)
                    events.post_event(window, "mouse", button, glut.GLUT_UP, x, y, modifiers=mods)

        def on_cursor(_h: Any, x: float, y: float) -> None:
            kind = "motion" if self._buttons[window.id] else "passive_motion"
            events.post_event(window, kind, int(x), int(y), modifiers=self._modifiers(handle))

        def on_enter(_h: Any, entered: int) -> None:
            events.post_event(window, "entry", glut.GLUT_ENTERED if entered else glut.GLUT_LEFT)

        def on_size(_h: Any, width: int, height: int) -> None:
            if width > 0 and height > 0:
                events.post_event(window, "reshape", width, height)

        def on_move(_h: Any, x: int, y: int) -> None:
            events.post_event(window, "position", x, y)

        def on_refresh(_h: Any) -> None:
            events.post_event(window, "expose")

        def on_close(_h: Any) -> None:
            glfw.set_window_should_close(handle, False)
            events.post_event(window, "close")

        def on_iconify(_h: Any, iconified: int) -> None:
            events.post_event(window, "status", glut.GLUT_HIDDEN if iconified else glut.GLUT_FULLY_RETAINED)
            if not iconified:
                events.post_event(window, "expose")

        callbacks = (on_key, on_char, on_button, on_scroll, on_cursor, on_enter, on_size, on_move,
                     on_refresh, on_close, on_iconify)
        window.native_callbacks = callbacks
        glfw.set_key_callback(handle, on_key)
        glfw.set_char_callback(handle, on_char)
        glfw.set_mouse_button_callback(handle, on_button)
        glfw.set_scroll_callback(handle, on_scroll)
        glfw.set_cursor_pos_callback(handle, on_cursor)
        glfw.set_cursor_enter_callback(handle, on_enter)
        glfw.set_window_size_callback(handle, on_size)
        glfw.set_window_pos_callback(handle, on_move)
        glfw.set_window_refresh_callback(handle, on_refresh)
        glfw.set_window_close_callback(handle, on_close)
        glfw.set_window_iconify_callback(handle, on_iconify)

    def _modifiers(self, handle: Any) -> int:
        glfw = self.glfw
        pressed = {key: glfw.get_key(handle, key) == glfw.PRESS for key in (
            glfw.KEY_LEFT_SHIFT, glfw.KEY_RIGHT_SHIFT, glfw.KEY_LEFT_CONTROL, glfw.KEY_RIGHT_CONTROL,
            glfw.KEY_LEFT_ALT, glfw.KEY_RIGHT_ALT, glfw.KEY_LEFT_SUPER, glfw.KEY_RIGHT_SUPER)}
        mods = 0
        for bit, left, right in ((glut.GLUT_ACTIVE_SHIFT, glfw.KEY_LEFT_SHIFT, glfw.KEY_RIGHT_SHIFT),
                                 (glut.GLUT_ACTIVE_CTRL, glfw.KEY_LEFT_CONTROL, glfw.KEY_RIGHT_CONTROL),
                                 (glut.GLUT_ACTIVE_ALT, glfw.KEY_LEFT_ALT, glfw.KEY_RIGHT_ALT),
                                 (glut.GLUT_ACTIVE_SUPER, glfw.KEY_LEFT_SUPER, glfw.KEY_RIGHT_SUPER)):
            if pressed[left] or pressed[right]:
                mods |= bit
        return mods

    def _chord(self, key: int, mods: int) -> bytes | None:
        """The character X11 freeglut reports for Ctrl/Alt + key (glfw sends no character)."""
        glfw = self.glfw
        if mods & glfw.MOD_CONTROL and glfw.KEY_A <= key <= glfw.KEY_Z:
            return bytes([key - glfw.KEY_A + 1])
        name = glfw.get_key_name(key, 0)
        if not name:
            return None
        text = name.decode() if isinstance(name, bytes) else str(name)
        if mods & glfw.MOD_SHIFT:
            text = text.upper()
        return text.encode("latin-1", "replace")[:1]

    # --- frames ----------------------------------------------------------------------------------
    def frame_done(self, frame: Frame, window: session.Window | None) -> None:
        if window is None or window.native is None:
            return
        presenter = self._presenters.get(window.id)
        if presenter is None:
            return
        glfw = self.glfw
        glfw.make_context_current(window.native)
        framebuffer = tuple(glfw.get_framebuffer_size(window.native))
        presenter.draw(frame_image(frame.context), framebuffer)
        if self.capture:
            self.presented[window.id] = presenter.read_back(framebuffer)
        glfw.swap_buffers(window.native)
