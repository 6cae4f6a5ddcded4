"""glutGet, glutDeviceGet, glutLayerGet and glutGetModeValues, answered as freeglut does on X11
with Mesa (buffer sizes of an RGB(A) visual, 24-bit depth, 8-bit stencil when requested)."""

from __future__ import annotations

from collections.abc import Callable

from fixedgl.glut import constants as glut
from fixedgl.glut.session import GLUT_VERSION_NUMBER, STATE, active_driver, require_init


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
        return int(active_driver().now()) if STATE.initialized else 0
    require_init("glutGet")
    window = STATE.current
    driver = active_driver()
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


def glutGetModeValues(what: int) -> list[int]:
    require_init("glutGetModeValues")
    return [0, 2, 4, 8] if int(what) == glut.GLUT_MULTISAMPLE else []


__all__ = [name for name in dir() if name.startswith("glut")]
