"""glPushAttrib / glPopAttrib: what each group saves and restores, and what it leaves alone.

Each scene pushes a group, changes state inside and outside that group, pops, and reads all of
it back, so both "restored" and "not touched" are compared.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import (
    current_state,
    enables,
    errors,
    get,
    lighting_state,
    matrices,
    stack_depths,
)

Call = Callable[[GLModule], Any]
BITS = ("GL_LIGHTING_BIT", "GL_CURRENT_BIT", "GL_ENABLE_BIT", "GL_TRANSFORM_BIT", "GL_POLYGON_BIT")


def everything(gl: GLModule) -> Any:
    """All the state these groups cover (and some they do not)."""
    return {
        "lighting": lighting_state(gl),
        "current": current_state(gl),
        "enables": enables(gl),
        "matrix_mode": get(gl, "GL_MATRIX_MODE", "glGetIntegerv"),
        "matrices": matrices(gl),
        "depths": stack_depths(gl),
        "polygon": [get(gl, "GL_FRONT_FACE", "glGetIntegerv"), get(gl, "GL_CULL_FACE_MODE", "glGetIntegerv")],
        "attrib_depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv"),
    }


def change_everything(gl: GLModule) -> None:
    """Change state in every group (exact float32 values only)."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_DIFFUSE, (0.5, 0.25, 0.125, 1.0))
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
    gl.glLightf(gl.GL_LIGHT3, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glLightf(gl.GL_LIGHT3, gl.GL_SPOT_EXPONENT, 4.0)
    gl.glLightf(gl.GL_LIGHT3, gl.GL_QUADRATIC_ATTENUATION, 0.5)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.75, 0.75, 0.75, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_EMISSION, (0.25, 0.0, 0.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 32.0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glColor4f(0.25, 0.5, 0.75, 0.5)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glDisable(gl.GL_DITHER)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glFrontFace(gl.GL_CW)
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_TEXTURE)


def change_everything_but_light_enables(gl: GLModule) -> None:
    """:func:`change_everything` without enabling or disabling single lights (Mesa bug M1)."""
    change_everything(gl)
    gl.glDisable(gl.GL_LIGHT0)
    gl.glDisable(gl.GL_LIGHT3)


def settle(gl: GLModule) -> None:
    """Read state back once before glPopAttrib.

    Mesa 22.3 keeps glColor/glNormal/glMaterial values in its vertex buffer module until
    something flushes them; values still pending at glPopAttrib survive the pop (bugs M2 and
    M3 in ``mesa_bug-*``). Queries flush, and a query changes no state, so the scenes that test
    what the groups restore settle first.
    """
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)


def push_change_pop(bits: tuple[str, ...], before: Call = lambda gl: None,
                    change: Call = change_everything) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        before(gl)
        mask = 0
        for bit in bits:
            mask |= int(getattr(gl, bit))
        gl.glPushAttrib(mask)
        pushed = {"errors": errors(gl), "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv")}
        change(gl)
        settle(gl)
        gl.glPopAttrib()
        return {"pushed": pushed, "errors": errors(gl), "state": everything(gl)}

    return run


def _reset_lighting(gl: GLModule) -> None:
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_LIGHT3)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    gl.glLightf(gl.GL_LIGHT3, gl.GL_SPOT_CUTOFF, 180.0)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 0.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glShadeModel(gl.GL_SMOOTH)


def _reset_enables(gl: GLModule) -> None:
    for cap in ("GL_LIGHTING", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_CULL_FACE",
                "GL_DEPTH_TEST", "GL_BLEND"):
        gl.glDisable(getattr(gl, cap))
    gl.glEnable(gl.GL_DITHER)
    gl.glEnable(gl.GL_COLOR_MATERIAL)


for _bit in BITS:
    _change = change_everything_but_light_enables if _bit == "GL_ENABLE_BIT" else change_everything
    add_scene(f"attrib-{_bit}", push_change_pop((_bit,), change=_change))
add_scene("attrib-all_five", push_change_pop(BITS))
add_scene("attrib-GL_ALL_ATTRIB_BITS", push_change_pop(("GL_ALL_ATTRIB_BITS",)))
add_scene("attrib-GL_LIGHTING_BIT_from_changed_state", push_change_pop(
    ("GL_LIGHTING_BIT",), before=change_everything, change=lambda gl: (gl.glMatrixMode(gl.GL_MODELVIEW),
                                                                       gl.glLoadIdentity(),
                                                                       _reset_lighting(gl))))
add_scene("attrib-GL_ENABLE_BIT_from_changed_state", push_change_pop(
    ("GL_ENABLE_BIT",), before=change_everything_but_light_enables, change=_reset_enables))


def _nested(gl: GLModule) -> Any:
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_CURRENT_BIT)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glLightf(gl.GL_LIGHT5, gl.GL_SPOT_CUTOFF, 10.0)
    inner = everything(gl)  # (reading it back also settles, see settle())
    gl.glPopAttrib()
    middle = everything(gl)
    gl.glPopAttrib()
    return {"inner": inner, "middle": middle, "outer": everything(gl), "errors": errors(gl)}


add_scene("attrib-nested", _nested)


def _positions_restored_in_eye_space(gl: GLModule) -> Any:
    """Popped light positions are the saved eye-space values, not transformed again."""
    gl.glTranslatef(10.0, 0.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (1.0, 0.0, 0.0))
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glLoadIdentity()
    gl.glScalef(4.0, 4.0, 4.0)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.0, 0.0, 0.0, 1.0))
    gl.glPopAttrib()
    return {"position": gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION),
            "direction": gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION),
            "modelview": get(gl, "GL_MODELVIEW_MATRIX"), "errors": errors(gl)}


add_scene("attrib-positions_restored_in_eye_space", _positions_restored_in_eye_space)


# Color material meets glPopAttrib: which popped state re-applies the current color?
def _pop_enable_reenables_color_material(gl: GLModule) -> Any:
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    settle(gl)
    gl.glPopAttrib()
    return {"materials": everything(gl)["lighting"]["materials"], "current": current_state(gl),
            "enabled": gl.glIsEnabled(gl.GL_COLOR_MATERIAL), "errors": errors(gl)}


def _pop_current_with_color_material(gl: GLModule) -> Any:
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    settle(gl)
    gl.glPopAttrib()
    return {"materials": everything(gl)["lighting"]["materials"], "current": current_state(gl),
            "errors": errors(gl)}


def _pop_lighting_with_color_material(gl: GLModule) -> Any:
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.0, 0.0, 1.0, 1.0))
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    settle(gl)
    gl.glPopAttrib()
    return {"materials": everything(gl)["lighting"]["materials"], "current": current_state(gl),
            "enabled": gl.glIsEnabled(gl.GL_COLOR_MATERIAL), "errors": errors(gl)}


def _pop_lighting_tracking_changed(gl: GLModule) -> Any:
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_EMISSION)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    settle(gl)
    gl.glPopAttrib()
    return {"lighting": everything(gl)["lighting"], "current": current_state(gl), "errors": errors(gl)}


def _pop_enable_with(extra_bit: str) -> SceneFunction:
    """Re-enabling color material by a pop together with another group: the groups are restored
    in GL's order (current, enable, lighting), so the copy sees the restored current color and
    a restored material overrides it."""

    def run(gl: GLModule) -> Any:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(1.0, 0.0, 0.0, 1.0)
        gl.glPushAttrib(gl.GL_ENABLE_BIT | getattr(gl, extra_bit))
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.0, 0.0, 1.0, 1.0))
        gl.glColor4f(0.0, 1.0, 0.0, 1.0)
        settle(gl)
        gl.glPopAttrib()
        return {"materials": everything(gl)["lighting"]["materials"], "current": current_state(gl),
                "enabled": gl.glIsEnabled(gl.GL_COLOR_MATERIAL), "errors": errors(gl)}

    return run

add_scene("attrib-pop_enable_reenables_color_material", _pop_enable_reenables_color_material)
add_scene("attrib-pop_enable_and_current_reenables_color_material", _pop_enable_with("GL_CURRENT_BIT"))
add_scene("attrib-pop_enable_and_lighting_reenables_color_material", _pop_enable_with("GL_LIGHTING_BIT"))
add_scene("attrib-pop_current_with_color_material", _pop_current_with_color_material)
add_scene("attrib-pop_lighting_with_color_material", _pop_lighting_with_color_material)
add_scene("attrib-pop_lighting_tracking_changed", _pop_lighting_tracking_changed)


# --- known Mesa 22.3 bugs: fixedgl follows the specification; these tests xfail strictly ------

M1 = ("Mesa 22.3 bug M1: glPopAttrib(GL_ENABLE_BIT) does not restore GL_LIGHTi enables "
      "(attrib.c pop_enable_group saves Light[i] at push but never restores them)")
M2 = ("Mesa 22.3 bug M2: glMaterial changes made after glPushAttrib(GL_LIGHTING_BIT) and not yet "
      "flushed from the vbo module survive glPopAttrib")
M3 = ("Mesa 22.3 bug M3: after glPopAttrib(GL_CURRENT_BIT), the next state change re-applies a "
      "glColor/glNormal issued since the push that was not yet flushed (later Mesa calls "
      "vbo_reset_all_attr in glPopAttrib)")


def _m1(gl: GLModule) -> Any:
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPopAttrib()
    return {"enables": enables(gl), "errors": errors(gl)}


def _m2(gl: GLModule) -> Any:
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 32.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glPopAttrib()
    return {"shininess": gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS),
            "cutoff": gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF), "errors": errors(gl)}


def _m3(gl: GLModule) -> Any:
    gl.glPushAttrib(gl.GL_CURRENT_BIT)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    gl.glNormal3f(1.0, 0.0, 0.0)
    gl.glPopAttrib()
    popped = current_state(gl)
    gl.glEnable(gl.GL_LIGHTING)
    return {"popped": popped, "after_enable": current_state(gl), "errors": errors(gl)}


add_scene("mesa_bug-M1-pop_enable_bit_light_enables", _m1, mesa_divergence=M1)
add_scene("mesa_bug-M2-pop_lighting_bit_unflushed_material", _m2, mesa_divergence=M2)
add_scene("mesa_bug-M3-pop_current_bit_unflushed_color", _m3, mesa_divergence=M3)
