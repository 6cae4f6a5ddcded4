"""Selection mode (GL_SELECT): hit records, the name stack and its errors, against Mesa 22.3.

Each scene returns the raw hit-record words and glRenderMode's return values
(``compat_tests.scenes.capture.selection``); counts and names compare exactly, depths as window z
within 1e-6. The rules are in docs/mesa-feedback.md section 10.
"""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import JSON, GLModule, SceneFunction, add_scene
from compat_tests.scenes.capture import Draw, compare_captures, feedback, selection
from compat_tests.scenes.common import errors
from compat_tests.scenes.feedback import CCW, CW, HEIGHT, SCATTER, WIDTH, immediate, sequence

# Scenes where fixedgl follows the spec and Mesa does not (docs/divergences.md): name -> reason.
MESA_DIVERGENCES = {
    "sel_size_zero": (
        "Mesa 22.3: glRenderMode(GL_SELECT) with a 0-size buffer sets GL_INVALID_OPERATION and still "
        "enters selection mode (an erroring command must have no effect)"),
    "sel_depth_one": (
        "Mesa 22.3 stores hit depths as (GLuint)(z * (float)0xffffffff); (float)0xffffffff is 2^32, "
        "so window z = 1.0 overflows to 0 instead of 0xffffffff"),
}


def register(name: str, function: SceneFunction, **options: Any) -> None:
    if name in MESA_DIVERGENCES:
        options.setdefault("mesa_divergence", MESA_DIVERGENCES[name])
    add_scene(name, function, width=WIDTH, height=HEIGHT, compare=compare_captures, **options)


def scene(function: Any) -> Any:
    """Register ``function`` (which returns a dict of captures) under its name; errors appended."""

    def run(gl: GLModule) -> JSON:
        result = function(gl)
        result["errors"] = errors(gl)
        return result

    register(function.__name__, run)
    return function


def triangle(z: float = 0.0, dz: float = 0.0) -> Draw:
    return immediate("GL_TRIANGLES", ((0.0, 0.0, z), (0.5, 0.0, z + dz), (0.0, 0.5, z)), colors=False)


def point(*position: float) -> Draw:
    return immediate("GL_POINTS", (position,), colors=False)


def named(*steps: Any) -> Draw:
    """Run ``steps``: a draw function, or ("push"|"load", name), "pop", "init"."""

    def draw(gl: GLModule) -> None:
        for step in steps:
            if step == "pop":
                gl.glPopName()
            elif step == "init":
                gl.glInitNames()
            elif isinstance(step, tuple):
                (gl.glPushName if step[0] == "push" else gl.glLoadName)(step[1])
            else:
                step(gl)

    return draw


@scene
def sel_names(gl: GLModule) -> dict[str, JSON]:
    """A record is written when the name stack changes after a hit, and when the mode ends."""
    return {
        "push_load_pop": selection(gl, named("init", ("push", 1), triangle(0.5), ("load", 2),
                                             triangle(-0.5, 0.25), ("push", 3), triangle(0.0), "pop", "pop")),
        "no_names": selection(gl, triangle(0.0)),
        "init_only": selection(gl, named("init", triangle(0.2))),
        "pending_at_render_mode": selection(gl, named("init", ("push", 5), triangle(0.0), ("push", 6),
                                                      ("push", 7))),
        "init_names_writes": selection(gl, named("init", ("push", 5), triangle(0.0), "init", ("push", 6),
                                                 triangle(0.1))),
        "nested": selection(gl, named("init", ("push", 1), ("push", 2), triangle(0.0), ("push", 3),
                                      triangle(0.2))),
        "no_hit_no_record": selection(gl, named("init", ("push", 1), ("load", 2), ("push", 3), "pop")),
        "large_names": selection(gl, named("init", ("push", 0xFFFFFFFF), ("push", 0x80000000), ("push", 0),
                                           triangle(-0.25))),
        "many_names": selection(gl, named("init", *(("push", 100 + k) for k in range(64)), triangle(0.0))),
    }


@scene
def sel_depths(gl: GLModule) -> dict[str, JSON]:
    """z_min / z_max over the vertices that reach the end of the pipeline (after clipping)."""
    return {
        "points": selection(gl, named("init", ("push", 1), point(0.0, 0.0, -0.5), point(0.2, 0.1, 0.6),
                                      ("load", 2), point(0.0, 0.0, -1.0), point(0.3, 0.3, 0.999))),
        "clipped_away_point": selection(gl, named("init", ("push", 7), point(0.0, 0.0, 2.0), ("load", 8),
                                                  point(2.0, 0.0, 0.0))),
        "clipped_line": selection(gl, named("init", ("push", 1), immediate(
            "GL_LINES", ((-2.0, 0.0, 0.5), (2.0, 0.0, -0.5)), colors=False))),
        "clipped_triangle_near": selection(gl, named("init", ("push", 1), immediate(
            "GL_TRIANGLES", ((-0.5, 0.0, 0.0), (0.5, 0.0, -3.0), (0.0, 0.5, 0.0)), colors=False))),
        "strip": selection(gl, named("init", ("push", 3), immediate("GL_TRIANGLE_STRIP", SCATTER[:6],
                                                                    colors=False))),
    }


def _depth_ranges(gl: GLModule) -> dict[str, JSON]:
    result: dict[str, JSON] = {}
    for near, far in ((0.25, 0.75), (0.75, 0.25), (0.2, 0.2)):
        gl.glDepthRange(near, far)
        result[f"depth_range{near, far}"] = selection(gl, named("init", ("push", 1), triangle(0.3, 0.2)))
    return result


register("sel_depth_range", lambda gl: {**_depth_ranges(gl), "errors": errors(gl)})


@scene
def sel_depth_one(gl: GLModule) -> dict[str, JSON]:
    """Window z = 1.0 (the far plane): 0xffffffff by the spec, 0 in Mesa."""
    return {"far": selection(gl, named("init", ("push", 4), point(0.0, 0.0, 1.0))),
            "near_and_far": selection(gl, named("init", ("push", 4), point(0.0, 0.0, -1.0),
                                                point(0.0, 0.0, 1.0)))}


@scene
def sel_culling_polygon_modes(gl: GLModule) -> dict[str, JSON]:
    """Culled triangles are no hits; GL_LINE and GL_POINT polygons are (their vertices' depths)."""
    result: dict[str, JSON] = {}
    shapes = named("init", ("push", 1), immediate("GL_TRIANGLES", CW, colors=False), ("load", 2),
                   immediate("GL_TRIANGLES", CCW, colors=False), ("load", 3), immediate("GL_LINES", CW[:2]))
    gl.glEnable(gl.GL_CULL_FACE)
    result["cull_back"] = selection(gl, shapes)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    result["cull_both"] = selection(gl, shapes)
    gl.glDisable(gl.GL_CULL_FACE)
    for mode in ("GL_LINE", "GL_POINT"):
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        result[mode[3:].lower()] = selection(gl, named("init", ("push", 9), triangle(0.1, 0.4)))
    return result


@scene
def sel_overflow(gl: GLModule) -> dict[str, JSON]:
    """Too small a buffer: glRenderMode returns -1, the buffer holds the first ``size`` words."""
    draw = named("init", ("push", 1), triangle(0.5), ("load", 2), triangle(-0.5, 0.25), ("push", 3),
                 triangle(0.0))
    return {f"size{size}": selection(gl, draw, size) for size in (1, 2, 3, 4, 7, 8, 12, 13, 14)}


@scene
def sel_size_zero(gl: GLModule) -> dict[str, JSON]:
    """A 0-word buffer is legal: a hit overflows it; without hits glRenderMode returns 0."""
    return {"hit": selection(gl, named("init", ("push", 1), triangle(0.0)), 0),
            "no_hit": selection(gl, named("init", ("push", 1)), 0)}


@scene
def sel_errors(gl: GLModule) -> dict[str, JSON]:
    """Name-stack errors in selection mode; the same calls are ignored in render mode."""
    found: dict[str, JSON] = {}

    def draw(gl: GLModule) -> None:
        gl.glPopName()
        found["pop_empty"] = errors(gl)
        gl.glInitNames()
        gl.glLoadName(3)
        found["load_empty"] = errors(gl)
        for k in range(65):
            gl.glPushName(k)
        found["push_65"] = errors(gl)
        found["depth_at_65"] = gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
        gl.glSelectBuffer(4)
        found["buffer_in_select_mode"] = errors(gl)
        gl.glBegin(gl.GL_POINTS)
        gl.glPushName(1)
        gl.glVertex3f(0.0, 0.0, 0.5)
        gl.glEnd()
        found["push_in_begin_end"] = errors(gl)
        gl.glPassThrough(1.0)  # ignored outside feedback mode
        found["pass_through"] = errors(gl)

    result: dict[str, JSON] = {"capture": selection(gl, draw)}
    result.update(found)
    gl.glPushName(1)
    gl.glLoadName(2)
    gl.glPopName()
    gl.glPopName()
    gl.glInitNames()
    result["render_mode_calls"] = errors(gl)
    result["depth_in_render_mode"] = gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)
    result["max_depth"] = gl.glGetIntegerv(gl.GL_MAX_NAME_STACK_DEPTH)
    result["buffer_size"] = gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)
    return result


@scene
def sel_and_feedback(gl: GLModule) -> dict[str, JSON]:
    """Names are ignored in feedback mode; selection after feedback starts afresh."""
    draw = named("init", ("push", 1), sequence(triangle(0.0), immediate("GL_POINTS", CCW)), ("load", 2))
    return {"feedback": feedback(gl, draw, "GL_3D"), "selection": selection(gl, draw),
            "feedback_again": feedback(gl, draw, "GL_2D")}
