"""GL_COLOR_MATERIAL: which material terms follow the current color, and when they are copied.

While enabled, the tracked terms follow the current color (enabling copies it at once, and so
does changing glColorMaterial), and glMaterial on a tracked term is ignored. After disabling,
the material keeps the last tracked value. Colors are exact in float32.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import current_state, errors, get, materials

Call = Callable[[GLModule], Any]
RED = (1.0, 0.0, 0.0, 0.5)
GREEN = (0.0, 1.0, 0.0, 0.25)
BLUE = (0.0, 0.0, 1.0, 0.75)
GREY = (0.5, 0.5, 0.5, 1.0)


def _state(gl: GLModule) -> Any:
    return {"errors": errors(gl), "materials": materials(gl), "current": current_state(gl),
            "enabled": gl.glIsEnabled(gl.GL_COLOR_MATERIAL),
            "face": get(gl, "GL_COLOR_MATERIAL_FACE", "glGetIntegerv"),
            "parameter": get(gl, "GL_COLOR_MATERIAL_PARAMETER", "glGetIntegerv")}


def steps(*calls: Call) -> SceneFunction:
    """Run ``calls`` in order and read the material, current color and color material state."""

    def run(gl: GLModule) -> Any:
        for call in calls:
            call(gl)
        return _state(gl)

    return run


def color(rgba: tuple[float, ...]) -> Call:
    return lambda gl: gl.glColor4f(*rgba)


def enable(gl: GLModule) -> None:
    gl.glEnable(gl.GL_COLOR_MATERIAL)


def disable(gl: GLModule) -> None:
    gl.glDisable(gl.GL_COLOR_MATERIAL)


def color_material(face: str, mode: str) -> Call:
    return lambda gl: gl.glColorMaterial(getattr(gl, face), getattr(gl, mode))


def material(face: str, pname: str, rgba: tuple[float, ...]) -> Call:
    return lambda gl: gl.glMaterialfv(getattr(gl, face), getattr(gl, pname), rgba)


add_scene("color_material-enable_copies_current_color", steps(color(RED), enable))
add_scene("color_material-enable_with_default_color", steps(enable))
add_scene("color_material-color_while_enabled", steps(enable, color(GREEN)))
add_scene("color_material-color3_while_enabled", steps(enable, lambda gl: gl.glColor3f(0.25, 0.5, 0.75)))
add_scene("color_material-integer_color_while_enabled",
          steps(enable, lambda gl: gl.glColor4ub(255, 0, 51, 0)))
add_scene("color_material-glMaterial_on_tracked_term_ignored", steps(
    color(RED), enable, material("GL_FRONT_AND_BACK", "GL_AMBIENT", BLUE),
    material("GL_FRONT", "GL_DIFFUSE", BLUE), material("GL_BACK", "GL_AMBIENT_AND_DIFFUSE", BLUE)))
add_scene("color_material-glMaterial_on_untracked_term_applies", steps(
    color(RED), enable, material("GL_FRONT_AND_BACK", "GL_SPECULAR", BLUE),
    material("GL_BACK", "GL_EMISSION", GREY), lambda gl: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 9.0)))
add_scene("color_material-glMaterial_on_untracked_face_applies", steps(
    color_material("GL_FRONT", "GL_DIFFUSE"), color(RED), enable,
    material("GL_BACK", "GL_DIFFUSE", BLUE), material("GL_FRONT_AND_BACK", "GL_AMBIENT", GREY)))
add_scene("color_material-disable_keeps_last_value", steps(enable, color(GREEN), disable, color(BLUE)))
add_scene("color_material-glMaterial_after_disable_applies", steps(
    enable, color(GREEN), disable, material("GL_FRONT", "GL_AMBIENT_AND_DIFFUSE", BLUE)))
add_scene("color_material-change_while_enabled_copies", steps(
    color(RED), enable, color(GREEN), color_material("GL_FRONT", "GL_SPECULAR")))
add_scene("color_material-change_while_enabled_then_color", steps(
    color(RED), enable, color_material("GL_BACK", "GL_EMISSION"), color(BLUE)))
add_scene("color_material-change_while_disabled_copies_nothing", steps(
    color(RED), color_material("GL_FRONT", "GL_EMISSION")))
add_scene("color_material-change_while_disabled_then_enable", steps(
    color(RED), color_material("GL_BACK", "GL_SPECULAR"), enable))
add_scene("color_material-same_mode_again_while_enabled", steps(
    enable, color(RED), disable, color(GREEN), enable,
    color_material("GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE")))
add_scene("color_material-reenable_copies_again", steps(
    enable, color(RED), disable, material("GL_FRONT_AND_BACK", "GL_DIFFUSE", BLUE), color(GREEN), enable))
add_scene("color_material-enable_twice", steps(
    color(RED), enable, material("GL_FRONT", "GL_SPECULAR", BLUE), enable))

for _face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"):
    for _mode in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"):
        add_scene(f"color_material-track-{_face}-{_mode}", steps(
            color_material(_face, _mode), color(RED), enable, color(GREEN)))


def _inside_begin_end(gl: GLModule) -> Any:
    """glColor between glBegin and glEnd updates the tracked material too (no vertex follows)."""
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4f(*BLUE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, GREY)
    gl.glEnd()
    return _state(gl)


add_scene("color_material-inside_begin_end", _inside_begin_end)
