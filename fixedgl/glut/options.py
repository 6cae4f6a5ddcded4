"""glutSetOption: the session settings and current-window settings freeglut lets a program change."""

from __future__ import annotations

from fixedgl.glut import constants as glut
from fixedgl.glut.session import STATE, require_init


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


__all__ = [name for name in dir() if name.startswith("glut")]
