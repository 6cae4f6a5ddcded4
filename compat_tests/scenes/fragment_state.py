"""Per-fragment and framebuffer state against Mesa: hints, fog, stencil, accumulation, the color
buffer's logic op, blend equations and separate factors, draw and read buffers, color index
masks, multisampling, polygon offset and stipple, line stipple and point parameters.

Each area is a table row (:class:`Area`): the pnames and enables that make up its state, the
valid calls that change it (one scene per call: errors and state after it), the bad calls (one
scene each: the error, and the state unchanged), and its glPushAttrib bit. Every area also gets a
defaults scene, a scene of its calls made between glBegin and glEnd (GL_INVALID_OPERATION, no
change), a push/change/pop scene, and display-list scenes (state after glNewList(GL_COMPILE), after
glCallList; and GL_COMPILE_AND_EXECUTE). Scene names start with ``fragment-``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene
from compat_tests.scenes.common import errors

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234
NAN, INF = float("nan"), float("inf")
STATE_GETTERS = ("glGetFloatv", "glGetIntegerv", "glGetBooleanv", "glGetDoublev")


@dataclass(frozen=True)
class Area:
    """One area of state: what to read, the calls that change it, the ones that fail."""

    pnames: tuple[str, ...]
    enables: tuple[str, ...] = ()
    bit: str | None = None
    calls: dict[str, Call] = field(default_factory=dict)
    bad_calls: dict[str, Call] = field(default_factory=dict)
    # Extra state read by a function (glGetPolygonStipple).
    extra: Call | None = None
    # Labels of calls left out of the push/pop and display-list scenes, where Mesa 22.3 departs
    # from the spec (each has a scene of its own, marked as a Mesa divergence).
    attrib_skip: tuple[str, ...] = ()
    list_skip: tuple[str, ...] = ()

    def calls_but(self, skip: tuple[str, ...]) -> list[Call]:
        return [call for label, call in self.calls.items() if not any(part in label for part in skip)]


def read(gl: GLModule, area: Area) -> dict[str, Any]:
    """The area's state through every getter (and glIsEnabled for its enables)."""
    state: dict[str, Any] = {}
    for pname in area.pnames:
        enum = getattr(gl, pname)
        state[pname] = [getattr(gl, getter)(enum) for getter in STATE_GETTERS]
    for cap in area.enables:
        state[cap] = gl.glIsEnabled(getattr(gl, cap))
    if area.extra is not None:
        state["extra"] = area.extra(gl)
    return state


def stipple(gl: GLModule) -> list[int]:
    """The polygon stipple as 128 bytes (packed with the default pack modes)."""
    data = gl.glGetPolygonStipple()
    return list(bytes(data)) if isinstance(data, (bytes, bytearray)) else [int(v) for v in data]


STIPPLE = bytes((i * 37 + 11) & 0xFF for i in range(128))


def _enum(name: str) -> Call:
    return lambda gl: BAD_ENUM if name == "BAD_ENUM" else getattr(gl, name)


def _e(gl: GLModule, name: str) -> Any:
    return getattr(gl, name)


HINT_TARGETS = ("GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT", "GL_GENERATE_MIPMAP_HINT",
                "GL_TEXTURE_COMPRESSION_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT")
HINTS = Area(
    pnames=HINT_TARGETS, bit="GL_HINT_BIT",
    attrib_skip=("GL_GENERATE_MIPMAP_HINT", "GL_FRAGMENT_SHADER_DERIVATIVE_HINT"),
    calls={
        **{f"{t}-GL_NICEST": (lambda gl, t=t: gl.glHint(_e(gl, t), gl.GL_NICEST)) for t in HINT_TARGETS},
        **{f"{t}-GL_FASTEST": (lambda gl, t=t: gl.glHint(_e(gl, t), gl.GL_FASTEST)) for t in HINT_TARGETS},
        "GL_FOG_HINT-back_to_GL_DONT_CARE": lambda gl: (gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST),
                                                        gl.glHint(gl.GL_FOG_HINT, gl.GL_DONT_CARE)),
    },
    bad_calls={
        "bad_target": lambda gl: gl.glHint(BAD_ENUM, gl.GL_NICEST),
        "target_GL_FOG": lambda gl: gl.glHint(gl.GL_FOG, gl.GL_NICEST),
        "bad_mode": lambda gl: gl.glHint(gl.GL_FOG_HINT, BAD_ENUM),
        "mode_GL_TRUE": lambda gl: gl.glHint(gl.GL_LINE_SMOOTH_HINT, 1),
        "bad_target_and_mode": lambda gl: gl.glHint(BAD_ENUM, BAD_ENUM),
    },
)

FOG = Area(
    pnames=("GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX",
            "GL_FOG_COLOR", "GL_FOG_COORD_SRC"),
    enables=("GL_FOG",), bit="GL_FOG_BIT", attrib_skip=("GL_FOG_COORD_SRC",),
    # Mesa 22.3 compiles glFogi(GL_FOG_COLOR, c) as glFogiv with a 4-value array: it reads past c.
    list_skip=("glFogi-GL_FOG_COLOR",),
    calls={
        "glFogi-GL_FOG_MODE-GL_LINEAR": lambda gl: gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR),
        "glFogf-GL_FOG_MODE-GL_EXP2": lambda gl: gl.glFogf(gl.GL_FOG_MODE, float(gl.GL_EXP2)),
        "glFogiv-GL_FOG_MODE-GL_EXP": lambda gl: (gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR),
                                                  gl.glFogiv(gl.GL_FOG_MODE, [gl.GL_EXP])),
        "glFogf-GL_FOG_DENSITY": lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, 0.375),
        "glFogf-GL_FOG_DENSITY-zero": lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, 0.0),
        "glFogi-GL_FOG_DENSITY": lambda gl: gl.glFogi(gl.GL_FOG_DENSITY, 3),
        "glFogf-GL_FOG_START": lambda gl: gl.glFogf(gl.GL_FOG_START, -2.5),
        "glFogfv-GL_FOG_END": lambda gl: gl.glFogfv(gl.GL_FOG_END, [12.75]),
        "glFogi-GL_FOG_END": lambda gl: gl.glFogi(gl.GL_FOG_END, -7),
        "glFogf-GL_FOG_INDEX": lambda gl: gl.glFogf(gl.GL_FOG_INDEX, 5.5),
        "glFogi-GL_FOG_INDEX": lambda gl: gl.glFogi(gl.GL_FOG_INDEX, 9),
        "glFogfv-GL_FOG_COLOR": lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, (0.25, 0.5, 0.75, 1.0)),
        "glFogfv-GL_FOG_COLOR-out_of_range": lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, (-0.5, 1.5, 0.5, 2.0)),
        "glFogiv-GL_FOG_COLOR": lambda gl: gl.glFogiv(gl.GL_FOG_COLOR, (2**30, -(2**30), 2**31 - 1, 0)),
        "glFogf-GL_FOG_COLOR": lambda gl: gl.glFogf(gl.GL_FOG_COLOR, 0.5),
        "glFogfv-GL_FOG_COLOR-nan_inf": lambda gl: gl.glFogfv(gl.GL_FOG_COLOR, (NAN, INF, -INF, 0.5)),
        "glFogf-GL_FOG_DENSITY-nan": lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, NAN),
        "glFogi-GL_FOG_COLOR": lambda gl: gl.glFogi(gl.GL_FOG_COLOR, 2**30),
        "glFogi-GL_FOG_COORD_SRC": lambda gl: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD),
        "glFogf-GL_FOG_COORD_SRC-depth": lambda gl: (gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD),
                                                     gl.glFogf(gl.GL_FOG_COORD_SRC,
                                                               float(gl.GL_FRAGMENT_DEPTH))),
        "glEnable-GL_FOG": lambda gl: gl.glEnable(gl.GL_FOG),
    },
    bad_calls={
        "glFogi-bad_pname": lambda gl: gl.glFogi(BAD_ENUM, 1),
        "glFogf-bad_pname": lambda gl: gl.glFogf(BAD_ENUM, 1.0),
        "glFogfv-bad_pname": lambda gl: gl.glFogfv(BAD_ENUM, (1.0, 1.0, 1.0, 1.0)),
        "glFogi-GL_FOG_MODE-bad": lambda gl: gl.glFogi(gl.GL_FOG_MODE, BAD_ENUM),
        "glFogi-GL_FOG_MODE-GL_FOG": lambda gl: gl.glFogi(gl.GL_FOG_MODE, gl.GL_FOG),
        "glFogf-GL_FOG_MODE-nan": lambda gl: gl.glFogf(gl.GL_FOG_MODE, NAN),
        "glFogf-GL_FOG_MODE-huge": lambda gl: gl.glFogf(gl.GL_FOG_MODE, 1e30),
        "glFogf-GL_FOG_DENSITY-minus_inf": lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, -INF),
        "glFogf-GL_FOG_DENSITY-negative": lambda gl: gl.glFogf(gl.GL_FOG_DENSITY, -0.5),
        "glFogi-GL_FOG_DENSITY-negative": lambda gl: gl.glFogi(gl.GL_FOG_DENSITY, -1),
        "glFogi-GL_FOG_COORD_SRC-bad": lambda gl: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_LINEAR),
        "glFogi-pname_GL_FOG_HINT": lambda gl: gl.glFogi(gl.GL_FOG_HINT, gl.GL_NICEST),
    },
)

STENCIL_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                 "GL_GEQUAL", "GL_ALWAYS")
STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT", "GL_INCR_WRAP",
               "GL_DECR_WRAP")
STENCIL = Area(
    pnames=("GL_STENCIL_FUNC", "GL_STENCIL_REF", "GL_STENCIL_VALUE_MASK", "GL_STENCIL_FAIL",
            "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS", "GL_STENCIL_WRITEMASK",
            "GL_STENCIL_CLEAR_VALUE", "GL_STENCIL_BITS", "GL_STENCIL_BACK_FUNC", "GL_STENCIL_BACK_REF",
            "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_FAIL",
            "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_STENCIL_BACK_WRITEMASK"),
    enables=("GL_STENCIL_TEST",), bit="GL_STENCIL_BUFFER_BIT",
    calls={
        **{f"glStencilFunc-{f}": (lambda gl, f=f: gl.glStencilFunc(_e(gl, f), 7, 0x3C))
           for f in STENCIL_FUNCS},
        "glStencilFunc-ref_above_range": lambda gl: gl.glStencilFunc(gl.GL_LESS, 300, 0xFFFF),
        "glStencilFunc-ref_negative": lambda gl: gl.glStencilFunc(gl.GL_LESS, -5, 0),
        "glStencilFunc-mask_high_bit": lambda gl: gl.glStencilFunc(gl.GL_LESS, 1, 0x80000001),
        **{f"glStencilOp-{op}": (lambda gl, op=op: gl.glStencilOp(_e(gl, op), gl.GL_KEEP, _e(gl, op)))
           for op in STENCIL_OPS},
        "glStencilOp-three": lambda gl: gl.glStencilOp(gl.GL_INCR, gl.GL_DECR_WRAP, gl.GL_INVERT),
        "glStencilMask": lambda gl: gl.glStencilMask(0xA5),
        "glStencilMask-zero": lambda gl: gl.glStencilMask(0),
        "glStencilMask-wide": lambda gl: gl.glStencilMask(0x12345),
        **{f"glStencilFuncSeparate-{face}": (lambda gl, face=face: gl.glStencilFuncSeparate(
            _e(gl, face), gl.GL_GEQUAL, 9, 0x0F)) for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")},
        **{f"glStencilOpSeparate-{face}": (lambda gl, face=face: gl.glStencilOpSeparate(
            _e(gl, face), gl.GL_INCR_WRAP, gl.GL_ZERO, gl.GL_REPLACE))
           for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")},
        **{f"glStencilMaskSeparate-{face}": (lambda gl, face=face: gl.glStencilMaskSeparate(
            _e(gl, face), 0x3)) for face in ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")},
        "glStencilFuncSeparate-back_then_glStencilFunc": lambda gl: (
            gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_NEVER, 3, 1), gl.glStencilFunc(gl.GL_EQUAL, 4, 2)),
        "glClearStencil": lambda gl: gl.glClearStencil(0x5A),
        "glClearStencil-above_range": lambda gl: gl.glClearStencil(0x1FF),
        "glClearStencil-negative": lambda gl: gl.glClearStencil(-3),
        "glEnable-GL_STENCIL_TEST": lambda gl: gl.glEnable(gl.GL_STENCIL_TEST),
    },
    bad_calls={
        "glStencilFunc-bad": lambda gl: gl.glStencilFunc(BAD_ENUM, 1, 1),
        "glStencilFunc-GL_KEEP": lambda gl: gl.glStencilFunc(gl.GL_KEEP, 1, 1),
        "glStencilOp-bad_fail": lambda gl: gl.glStencilOp(BAD_ENUM, gl.GL_ZERO, gl.GL_ZERO),
        "glStencilOp-bad_zfail": lambda gl: gl.glStencilOp(gl.GL_ZERO, BAD_ENUM, gl.GL_ZERO),
        "glStencilOp-bad_zpass": lambda gl: gl.glStencilOp(gl.GL_ZERO, gl.GL_ZERO, gl.GL_LESS),
        "glStencilFuncSeparate-bad_face": lambda gl: gl.glStencilFuncSeparate(gl.GL_LEFT, gl.GL_LESS, 1, 1),
        "glStencilFuncSeparate-bad_func": lambda gl: gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_KEEP, 1, 1),
        "glStencilOpSeparate-bad_face": lambda gl: gl.glStencilOpSeparate(
            BAD_ENUM, gl.GL_ZERO, gl.GL_ZERO, gl.GL_ZERO),
        "glStencilOpSeparate-bad_op": lambda gl: gl.glStencilOpSeparate(
            gl.GL_FRONT, gl.GL_ZERO, gl.GL_ZERO, gl.GL_NEVER),
        "glStencilMaskSeparate-bad_face": lambda gl: gl.glStencilMaskSeparate(gl.GL_NONE, 0),
    },
)

ACCUM = Area(
    pnames=("GL_ACCUM_CLEAR_VALUE", "GL_ACCUM_RED_BITS", "GL_ACCUM_GREEN_BITS", "GL_ACCUM_BLUE_BITS",
            "GL_ACCUM_ALPHA_BITS"),
    bit="GL_ACCUM_BUFFER_BIT",
    calls={
        "glClearAccum": lambda gl: gl.glClearAccum(0.25, -0.5, 0.75, 1.0),
        "glClearAccum-clamped": lambda gl: gl.glClearAccum(-2.0, 1.5, 0.125, -1.0),
        "glClearAccum-nan_inf": lambda gl: gl.glClearAccum(NAN, INF, -INF, 0.5),
        **{f"glAccum-{op}": (lambda gl, op=op: gl.glAccum(_e(gl, op), 0.5))
           for op in ("GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD")},
    },
    bad_calls={
        "glAccum-bad_op": lambda gl: gl.glAccum(BAD_ENUM, 1.0),
        "glAccum-GL_ACCUM_BUFFER_BIT": lambda gl: gl.glAccum(gl.GL_ACCUM_BUFFER_BIT, 1.0),
        "glClear-bad_bit": lambda gl: gl.glClear(gl.GL_ACCUM_BUFFER_BIT | 0x8),
    },
)

BLEND_FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
                 "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
                 "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
                 "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE")
BLEND_EQUATIONS = ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX")
LOGIC_OPS = ("GL_CLEAR", "GL_AND", "GL_AND_REVERSE", "GL_COPY", "GL_AND_INVERTED", "GL_NOOP", "GL_XOR",
             "GL_OR", "GL_NOR", "GL_EQUIV", "GL_INVERT", "GL_OR_REVERSE", "GL_COPY_INVERTED",
             "GL_OR_INVERTED", "GL_NAND", "GL_SET")
DRAW_BUFFERS = ("GL_NONE", "GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_FRONT_AND_BACK")
ABSENT_BUFFERS = ("GL_BACK", "GL_BACK_LEFT", "GL_BACK_RIGHT", "GL_FRONT_RIGHT", "GL_RIGHT", "GL_AUX0",
                  "GL_AUX3")
COLOR_BUFFER = Area(
    pnames=("GL_LOGIC_OP_MODE", "GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA", "GL_BLEND_SRC",
            "GL_BLEND_DST", "GL_BLEND_SRC_RGB", "GL_BLEND_DST_RGB", "GL_BLEND_SRC_ALPHA",
            "GL_BLEND_DST_ALPHA", "GL_DRAW_BUFFER", "GL_INDEX_WRITEMASK", "GL_INDEX_CLEAR_VALUE"),
    enables=("GL_COLOR_LOGIC_OP", "GL_INDEX_LOGIC_OP", "GL_BLEND"), bit="GL_COLOR_BUFFER_BIT",
    list_skip=("glClearIndex",),
    calls={
        **{f"glLogicOp-{op}": (lambda gl, op=op: gl.glLogicOp(_e(gl, op))) for op in LOGIC_OPS},
        **{f"glBlendEquation-{eq}": (lambda gl, eq=eq: gl.glBlendEquation(_e(gl, eq)))
           for eq in BLEND_EQUATIONS},
        "glBlendEquationSeparate": lambda gl: gl.glBlendEquationSeparate(gl.GL_MIN, gl.GL_FUNC_SUBTRACT),
        "glBlendEquationSeparate-then_glBlendEquation": lambda gl: (
            gl.glBlendEquationSeparate(gl.GL_MAX, gl.GL_MIN),
            gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)),
        **{f"glBlendFuncSeparate-{f}": (lambda gl, f=f: gl.glBlendFuncSeparate(
            _e(gl, f), gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, _e(gl, f))) for f in BLEND_FACTORS},
        "glBlendFuncSeparate-then_glBlendFunc": lambda gl: (
            gl.glBlendFuncSeparate(gl.GL_DST_COLOR, gl.GL_SRC_COLOR, gl.GL_ZERO, gl.GL_ONE),
            gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)),
        **{f"glDrawBuffer-{b}": (lambda gl, b=b: gl.glDrawBuffer(_e(gl, b))) for b in DRAW_BUFFERS},
        "glIndexMask": lambda gl: gl.glIndexMask(0x0F0F),
        "glIndexMask-zero": lambda gl: gl.glIndexMask(0),
        "glClearIndex": lambda gl: gl.glClearIndex(7.0),
        "glClearIndex-fraction": lambda gl: gl.glClearIndex(2.75),
        "glClearIndex-large": lambda gl: gl.glClearIndex(1000.0),
        "glClearIndex-negative": lambda gl: gl.glClearIndex(-3.5),
        "glClearIndex-above_int_range": lambda gl: gl.glClearIndex(3e9),
        "glClearIndex-nan": lambda gl: (gl.glClearIndex(5.0), gl.glClearIndex(NAN)),
        "glIndexMask-high_bit": lambda gl: gl.glIndexMask(0x80000001),
        "glEnable-GL_COLOR_LOGIC_OP": lambda gl: gl.glEnable(gl.GL_COLOR_LOGIC_OP),
        "glEnable-GL_INDEX_LOGIC_OP": lambda gl: gl.glEnable(gl.GL_INDEX_LOGIC_OP),
    },
    bad_calls={
        "glLogicOp-bad": lambda gl: gl.glLogicOp(BAD_ENUM),
        "glLogicOp-GL_ZERO": lambda gl: gl.glLogicOp(gl.GL_ZERO),
        "glBlendEquation-bad": lambda gl: gl.glBlendEquation(BAD_ENUM),
        "glBlendEquation-GL_ONE": lambda gl: gl.glBlendEquation(gl.GL_ONE),
        "glBlendEquationSeparate-bad_rgb": lambda gl: gl.glBlendEquationSeparate(BAD_ENUM, gl.GL_MIN),
        "glBlendEquationSeparate-bad_alpha": lambda gl: gl.glBlendEquationSeparate(gl.GL_MIN, BAD_ENUM),
        "glBlendFuncSeparate-bad_src_rgb": lambda gl: gl.glBlendFuncSeparate(
            BAD_ENUM, gl.GL_ONE, gl.GL_ONE, gl.GL_ONE),
        "glBlendFuncSeparate-bad_dst_rgb": lambda gl: gl.glBlendFuncSeparate(
            gl.GL_ONE, gl.GL_FUNC_ADD, gl.GL_ONE, gl.GL_ONE),
        "glBlendFuncSeparate-bad_src_alpha": lambda gl: gl.glBlendFuncSeparate(
            gl.GL_ONE, gl.GL_ONE, BAD_ENUM, gl.GL_ONE),
        "glBlendFuncSeparate-bad_dst_alpha": lambda gl: gl.glBlendFuncSeparate(
            gl.GL_ONE, gl.GL_ONE, gl.GL_ONE, gl.GL_LESS),
        "glBlendFunc-bad_src": lambda gl: gl.glBlendFunc(BAD_ENUM, gl.GL_ONE),
        "glDrawBuffer-bad": lambda gl: gl.glDrawBuffer(BAD_ENUM),
        "glDrawBuffer-GL_ZERO_is_GL_NONE": lambda gl: (gl.glDrawBuffer(gl.GL_FRONT_LEFT), gl.glDrawBuffer(0)),
        "glDrawBuffer-GL_COLOR_ATTACHMENT0": lambda gl: gl.glDrawBuffer(0x8CE0),
        **{f"glDrawBuffer-{b}": (lambda gl, b=b: gl.glDrawBuffer(_e(gl, b))) for b in ABSENT_BUFFERS},
    },
)

READ_BUFFER = Area(
    pnames=("GL_READ_BUFFER",), bit="GL_PIXEL_MODE_BIT",
    calls={f"glReadBuffer-{b}": (lambda gl, b=b: gl.glReadBuffer(_e(gl, b)))
           for b in ("GL_FRONT", "GL_FRONT_LEFT", "GL_LEFT", "GL_NONE")},
    bad_calls={
        "glReadBuffer-bad": lambda gl: gl.glReadBuffer(BAD_ENUM),
        "glReadBuffer-GL_FRONT_AND_BACK": lambda gl: gl.glReadBuffer(gl.GL_FRONT_AND_BACK),
        **{f"glReadBuffer-{b}": (lambda gl, b=b: gl.glReadBuffer(_e(gl, b))) for b in ABSENT_BUFFERS},
    },
)

MULTISAMPLE = Area(
    pnames=("GL_SAMPLE_COVERAGE_VALUE", "GL_SAMPLE_COVERAGE_INVERT", "GL_SAMPLE_BUFFERS", "GL_SAMPLES"),
    enables=("GL_MULTISAMPLE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE",
             "GL_SAMPLE_COVERAGE"),
    bit="GL_MULTISAMPLE_BIT",
    calls={
        "glSampleCoverage": lambda gl: gl.glSampleCoverage(0.375, gl.GL_TRUE),
        "glSampleCoverage-clamped_high": lambda gl: gl.glSampleCoverage(1.5, gl.GL_FALSE),
        "glSampleCoverage-clamped_low": lambda gl: gl.glSampleCoverage(-0.5, gl.GL_TRUE),
        "glSampleCoverage-nan": lambda gl: gl.glSampleCoverage(NAN, gl.GL_FALSE),
        "glDisable-GL_MULTISAMPLE": lambda gl: gl.glDisable(gl.GL_MULTISAMPLE),
        "glEnable-GL_SAMPLE_ALPHA_TO_COVERAGE": lambda gl: gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE),
        "glEnable-GL_SAMPLE_COVERAGE": lambda gl: gl.glEnable(gl.GL_SAMPLE_COVERAGE),
    },
)

POLYGON = Area(
    pnames=("GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS"),
    enables=("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT",
             "GL_POLYGON_STIPPLE"),
    bit="GL_POLYGON_BIT",
    calls={
        "glPolygonOffset": lambda gl: gl.glPolygonOffset(1.5, -2.25),
        "glPolygonOffset-large": lambda gl: gl.glPolygonOffset(-1e6, 3e7),
        "glEnable-GL_POLYGON_OFFSET_FILL": lambda gl: gl.glEnable(gl.GL_POLYGON_OFFSET_FILL),
    },
)

POLYGON_STIPPLE = Area(
    pnames=(), enables=("GL_POLYGON_STIPPLE",), bit="GL_POLYGON_STIPPLE_BIT", extra=stipple,
    calls={
        "glPolygonStipple-bytes": lambda gl: gl.glPolygonStipple(STIPPLE),
        "glPolygonStipple-list": lambda gl: gl.glPolygonStipple(list(STIPPLE)),
        "glPolygonStipple-alignment_8": lambda gl: (
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8), gl.glPolygonStipple(STIPPLE * 2),
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)),
        "glPolygonStipple-row_length_and_skips": lambda gl: (
            gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 48), gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2),
            gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 8), gl.glPolygonStipple(STIPPLE * 3),
            gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0), gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0),
            gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)),
        "glEnable-GL_POLYGON_STIPPLE": lambda gl: gl.glEnable(gl.GL_POLYGON_STIPPLE),
    },
)

LINE = Area(
    pnames=("GL_LINE_STIPPLE_PATTERN", "GL_LINE_STIPPLE_REPEAT"),
    enables=("GL_LINE_STIPPLE", "GL_LINE_SMOOTH"), bit="GL_LINE_BIT",
    calls={
        "glLineStipple": lambda gl: gl.glLineStipple(3, 0xF0F0),
        "glLineStipple-factor_clamped_high": lambda gl: gl.glLineStipple(1000, 0x1234),
        "glLineStipple-factor_clamped_low": lambda gl: gl.glLineStipple(-4, 0x00FF),
        "glLineStipple-pattern_wide": lambda gl: gl.glLineStipple(2, 0x12345),
        "glEnable-GL_LINE_STIPPLE": lambda gl: gl.glEnable(gl.GL_LINE_STIPPLE),
    },
)

POINT = Area(
    pnames=("GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
            "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SPRITE_COORD_ORIGIN"),
    enables=("GL_POINT_SMOOTH",), bit="GL_POINT_BIT",
    list_skip=("glPointParameteriv-GL_POINT_DISTANCE_ATTENUATION",),
    calls={
        "glPointParameterf-GL_POINT_SIZE_MIN": lambda gl: gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 2.5),
        "glPointParameteri-GL_POINT_SIZE_MAX": lambda gl: gl.glPointParameteri(gl.GL_POINT_SIZE_MAX, 40),
        "glPointParameterf-GL_POINT_SIZE_MAX-zero": lambda gl: gl.glPointParameterf(
            gl.GL_POINT_SIZE_MAX, 0.0),
        "glPointParameterfv-GL_POINT_FADE_THRESHOLD_SIZE": lambda gl: gl.glPointParameterfv(
            gl.GL_POINT_FADE_THRESHOLD_SIZE, [3.25]),
        "glPointParameterfv-GL_POINT_DISTANCE_ATTENUATION": lambda gl: gl.glPointParameterfv(
            gl.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.25, -0.125)),
        "glPointParameteriv-GL_POINT_DISTANCE_ATTENUATION": lambda gl: gl.glPointParameteriv(
            gl.GL_POINT_DISTANCE_ATTENUATION, (2, 3, 4)),
        "glPointParameteri-GL_POINT_SPRITE_COORD_ORIGIN": lambda gl: gl.glPointParameteri(
            gl.GL_POINT_SPRITE_COORD_ORIGIN, gl.GL_LOWER_LEFT),
        "glPointParameteriv-GL_POINT_SIZE_MIN": lambda gl: gl.glPointParameteriv(gl.GL_POINT_SIZE_MIN, [6]),
        "glPointParameterf-GL_POINT_DISTANCE_ATTENUATION": lambda gl: gl.glPointParameterf(
            gl.GL_POINT_DISTANCE_ATTENUATION, 2.0),
    },
    bad_calls={
        "glPointParameterf-bad_pname": lambda gl: gl.glPointParameterf(BAD_ENUM, 1.0),
        "glPointParameteri-bad_pname": lambda gl: gl.glPointParameteri(gl.GL_POINT_SIZE, 1),
        "glPointParameterf-GL_POINT_SIZE_MIN-negative": lambda gl: gl.glPointParameterf(
            gl.GL_POINT_SIZE_MIN, -1.0),
        "glPointParameterf-GL_POINT_SIZE_MAX-negative": lambda gl: gl.glPointParameterf(
            gl.GL_POINT_SIZE_MAX, -0.5),
        "glPointParameterfv-GL_POINT_FADE_THRESHOLD_SIZE-negative": lambda gl: gl.glPointParameterfv(
            gl.GL_POINT_FADE_THRESHOLD_SIZE, [-2.0]),
        "glPointParameteri-GL_POINT_SPRITE_COORD_ORIGIN-bad": lambda gl: gl.glPointParameteri(
            gl.GL_POINT_SPRITE_COORD_ORIGIN, gl.GL_FRONT),
        "glPointParameterf-GL_POINT_SPRITE_COORD_ORIGIN-nan": lambda gl: gl.glPointParameterf(
            gl.GL_POINT_SPRITE_COORD_ORIGIN, NAN),
    },
)

AREAS: dict[str, Area] = {
    "hint": HINTS, "fog": FOG, "stencil": STENCIL, "accum": ACCUM, "color_buffer": COLOR_BUFFER,
    "read_buffer": READ_BUFFER, "multisample": MULTISAMPLE, "polygon": POLYGON,
    "polygon_stipple": POLYGON_STIPPLE, "line": LINE, "point": POINT,
}


# --- scene builders ----------------------------------------------------------------------------

def after(area: Area, call: Call) -> SceneFunction:
    """``call``, then the errors it recorded and the area's state."""

    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl, area)}

    return run


def defaults(area: Area) -> SceneFunction:
    return lambda gl: {"state": read(gl, area), "errors": errors(gl)}


def inside_begin(area: Area) -> SceneFunction:
    """Each of the area's calls between glBegin and glEnd: GL_INVALID_OPERATION, nothing changed."""

    def run(gl: GLModule) -> Any:
        found = {}
        for label, call in {**area.calls, **area.bad_calls}.items():
            if label.startswith(("glEnable", "glDisable")) or "glPixelStorei" in label:
                continue
            gl.glBegin(gl.GL_POINTS)
            call(gl)
            gl.glEnd()
            found[label] = errors(gl)
        return {"errors": found, "state": read(gl, area)}

    return run


def change_all(area: Area) -> Call:
    """Every valid call of the area but those Mesa compiles wrongly, in order (the state ends
    changed from its defaults)."""
    calls = area.calls_but(area.list_skip)

    def run(gl: GLModule) -> None:
        for call in calls:
            call(gl)

    return run


def push_change_pop(area: Area, bit: str) -> SceneFunction:
    """Make the first half of the area's calls, push ``bit``, make the second half, pop: the state
    after the first half is back."""
    calls = area.calls_but(area.attrib_skip)

    def run(gl: GLModule) -> Any:
        for call in calls[: len(calls) // 2]:
            call(gl)
        errors(gl)
        before = read(gl, area)
        gl.glPushAttrib(getattr(gl, bit))
        for call in calls[len(calls) // 2:]:
            call(gl)
        changed = read(gl, area)
        gl.glPopAttrib()
        return {"before": before, "changed": changed, "popped": read(gl, area), "errors": errors(gl)}

    return run


def push_other_bits(area: Area) -> SceneFunction:
    """glPushAttrib of every bit but the area's own does not restore the area's state."""

    def run(gl: GLModule) -> Any:
        others = gl.GL_ALL_ATTRIB_BITS & ~getattr(gl, area.bit)
        gl.glPushAttrib(others)
        change_all(area)(gl)
        gl.glPopAttrib()
        return {"state": read(gl, area), "errors": errors(gl)}

    return run


def display_list(area: Area, mode: str) -> SceneFunction:
    """The area's calls compiled into a list: state after glNewList/glEndList, then after glCallList."""

    def run(gl: GLModule) -> Any:
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        change_all(area)(gl)
        gl.glEndList()
        compiled = {"state": read(gl, area), "errors": errors(gl)}
        gl.glCallList(name)
        gl.glDeleteLists(name, 1)
        return {"compiled": compiled, "called": {"state": read(gl, area), "errors": errors(gl)}}

    return run


def bad_calls_in_list(area: Area) -> SceneFunction:
    """Bad calls compiled into a list record no error until the list is called."""

    def run(gl: GLModule) -> Any:
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        for call in area.bad_calls.values():
            call(gl)
        gl.glEndList()
        compiled = errors(gl)
        gl.glCallList(name)
        return {"compiled": compiled, "called": errors(gl), "state": read(gl, area)}

    return run


for _name, _area in AREAS.items():
    add_scene(f"fragment-default-{_name}", defaults(_area))
    for _label, _call in _area.calls.items():
        add_scene(f"fragment-set-{_name}-{_label}", after(_area, _call))
    for _label, _call in _area.bad_calls.items():
        add_scene(f"fragment-error-{_name}-{_label}", after(_area, _call))
    add_scene(f"fragment-inside_begin-{_name}", inside_begin(_area))
    if _area.bit is not None:
        add_scene(f"fragment-attrib-{_name}-{_area.bit}", push_change_pop(_area, _area.bit))
        add_scene(f"fragment-attrib-{_name}-GL_ALL_ATTRIB_BITS", push_change_pop(_area, "GL_ALL_ATTRIB_BITS"))
        add_scene(f"fragment-attrib-{_name}-other_bits", push_other_bits(_area))
    add_scene(f"fragment-list-{_name}-GL_COMPILE", display_list(_area, "GL_COMPILE"))
    add_scene(f"fragment-list-{_name}-GL_COMPILE_AND_EXECUTE", display_list(_area, "GL_COMPILE_AND_EXECUTE"))
    if _area.bad_calls:
        add_scene(f"fragment-list-{_name}-bad_calls", bad_calls_in_list(_area))




# --- where Mesa 22.3 departs from the spec (strict xfails: a fixed Mesa is noticed) -----------------

def _restored(area: Area, bit: str, call: Call) -> SceneFunction:
    """``call`` between glPushAttrib(``bit``) and glPopAttrib: the area's state is the default again."""

    def run(gl: GLModule) -> Any:
        gl.glPushAttrib(getattr(gl, bit))
        call(gl)
        gl.glPopAttrib()
        return {"state": read(gl, area), "errors": errors(gl)}

    return run


def _compiled(area: Area, call: Call) -> SceneFunction:
    """``call`` compiled into a list and called: the state is as the call itself makes it."""

    def run(gl: GLModule) -> Any:
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        call(gl)
        gl.glEndList()
        gl.glCallList(name)
        return {"state": read(gl, area), "errors": errors(gl)}

    return run


POP_LEAVES = "Mesa 22.3's glPopAttrib({bit}) does not restore {pname}, which GL 2.1 table {table} puts in it"
for _label in HINTS.attrib_skip:
    add_scene(f"fragment-attrib-hint-{_label}_restored",
              _restored(HINTS, "GL_HINT_BIT", HINTS.calls[f"{_label}-GL_NICEST"]),
              mesa_divergence=POP_LEAVES.format(bit="GL_HINT_BIT", pname=_label, table="6.31"))
add_scene("fragment-attrib-fog-GL_FOG_COORD_SRC_restored",
          _restored(FOG, "GL_FOG_BIT", FOG.calls["glFogi-GL_FOG_COORD_SRC"]),
          mesa_divergence=POP_LEAVES.format(bit="GL_FOG_BIT", pname="GL_FOG_COORD_SRC", table="6.8"))
add_scene("fragment-list-color_buffer-glClearIndex",
          _compiled(COLOR_BUFFER, COLOR_BUFFER.calls["glClearIndex"]),
          mesa_divergence="Mesa 22.3 executes a compiled glClearIndex(c) with the bits of the float c read "
                          "as an integer (glClearIndex(7.0) gives GL_INDEX_CLEAR_VALUE 1088421888)")
add_scene("fragment-list-point-glPointParameteriv-GL_POINT_DISTANCE_ATTENUATION",
          _compiled(POINT, POINT.calls["glPointParameteriv-GL_POINT_DISTANCE_ATTENUATION"]),
          mesa_divergence="Mesa 22.3 compiles glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, v) with "
                          "v[1] and v[2] as zero")


# --- accumulation and stencil buffer contents -----------------------------------------------------

def _pixels(gl: GLModule, x: int = 0, y: int = 0, width: int = 4, height: int = 4) -> list[int]:
    data = gl.glReadPixels(x, y, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return list(data) if isinstance(data, (bytes, bytearray)) else [int(v) for v in bytes(data)]


def _accum_ops(gl: GLModule) -> Any:
    """glAccum's five operations, read back through GL_RETURN, inside and outside a scissor box."""
    frames = {}
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glAccum(gl.GL_RETURN, 0.5)
    frames["load_return"] = _pixels(gl)
    gl.glClearColor(0.5, 0.25, 0.125, 0.25)  # the sums stay inside [-1, 1], where GL defines them
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_ACCUM, 0.5)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["accum"] = _pixels(gl)
    gl.glAccum(gl.GL_MULT, 0.5)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["mult"] = _pixels(gl)
    gl.glAccum(gl.GL_ADD, 0.25)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["add"] = _pixels(gl)
    gl.glAccum(gl.GL_RETURN, 4.0)
    frames["return_clamped"] = _pixels(gl)
    gl.glClearAccum(0.1, 0.2, 0.3, 0.4)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(1, 1, 2, 2)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["scissored_clear"] = _pixels(gl)
    gl.glClearAccum(0.9, 0.9, 0.9, 0.9)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 0, 3, 2)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["masked_scissored_return"] = _pixels(gl)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_RETURN, 0.0)
    frames["draw_buffer_none"] = _pixels(gl)
    gl.glDrawBuffer(gl.GL_FRONT)
    gl.glReadBuffer(gl.GL_NONE)
    gl.glAccum(gl.GL_LOAD, 1.0)  # reads no color: the accumulation buffer keeps its 0.9s
    gl.glReadBuffer(gl.GL_FRONT)
    gl.glAccum(gl.GL_RETURN, 1.0)
    frames["read_buffer_none"] = _pixels(gl)
    return {"frames": frames, "errors": errors(gl)}


def _accum_negative(gl: GLModule) -> Any:
    """Negative accumulation values: subtracting one image from another, then returning it."""
    gl.glClearColor(0.75, 0.5, 0.25, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glClearColor(0.25, 0.5, 0.75, 0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_ACCUM, -1.0)
    gl.glAccum(gl.GL_RETURN, 1.0)
    first = _pixels(gl)
    gl.glAccum(gl.GL_MULT, -1.0)
    gl.glAccum(gl.GL_RETURN, 1.0)
    return {"difference": first, "negated": _pixels(gl), "errors": errors(gl)}


add_scene("fragment-accum_buffer-operations", _accum_ops, rel_tol=0, abs_tol=0)
add_scene("fragment-accum_buffer-negative", _accum_negative)


def _accum_in_feedback(gl: GLModule) -> Any:
    """glAccum and glClear outside GL_RENDER mode change no pixel."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_LOAD, 1.0)
    gl.glSelectBuffer(16)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glAccum(gl.GL_LOAD, 0.0)
    gl.glAccum(gl.GL_RETURN, 0.0)
    gl.glClearColor(1.0, 1.0, 1.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_ACCUM_BUFFER_BIT)
    gl.glRenderMode(gl.GL_RENDER)
    before = _pixels(gl)
    gl.glAccum(gl.GL_RETURN, 1.0)
    return {"before": before, "after": _pixels(gl), "errors": errors(gl)}


add_scene("fragment-accum_buffer-select_mode", _accum_in_feedback)


def _read_buffer_none(gl: GLModule) -> Any:
    """glReadPixels of colors with the read buffer GL_NONE; depth can still be read."""
    gl.glReadBuffer(gl.GL_NONE)
    gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    color = errors(gl)
    gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
    return {"color": color, "depth": errors(gl)}


add_scene("fragment-read_buffer-none-glReadPixels", _read_buffer_none)


def _stencil_clears(gl: GLModule) -> Any:
    """glClear(GL_STENCIL_BUFFER_BIT) through the write mask and the scissor box, read back with
    glReadPixels(GL_STENCIL_INDEX); clear values above the buffer's 8 bits and negative ones."""

    def stencil() -> list[int]:
        data = gl.glReadPixels(0, 0, 4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)
        return list(data) if isinstance(data, (bytes, bytearray)) else [int(v) for v in bytes(data)]

    found = {}
    gl.glClearStencil(0xC3)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    found["full"] = stencil()
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(1, 1, 2, 3)
    gl.glStencilMask(0x3C)
    gl.glClearStencil(0x1A5)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    found["masked_scissored"] = stencil()
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glStencilMask(0xFFFFFFFF)
    gl.glClearStencil(-2)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    found["negative"] = stencil()
    return {"stencil": found, "errors": errors(gl)}


add_scene("fragment-stencil_buffer-clears", _stencil_clears)


def _argument_forms(gl: GLModule) -> Any:
    """numpy arrays and ctypes arrays as the vector arguments, as PyOpenGL takes them."""
    import ctypes

    import numpy as np

    gl.glFogfv(gl.GL_FOG_COLOR, np.array([0.125, 0.25, 0.5, 0.75], dtype=np.float32))
    gl.glFogiv(gl.GL_FOG_END, np.array([9], dtype=np.int32))
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, np.array([0.5, 0.125, 2.0]))
    gl.glPointParameterfv(gl.GL_POINT_SIZE_MAX, (ctypes.c_float * 1)(7.5))
    gl.glPolygonStipple(np.frombuffer(STIPPLE, dtype=np.uint8))
    into = np.zeros(128, dtype=np.uint8)
    returned = gl.glGetPolygonStipple(into)
    return {"fog": read(gl, FOG), "point": read(gl, POINT), "stipple": stipple(gl), "into": into.tolist(),
            "returned": [int(v) for v in returned], "errors": errors(gl)}


add_scene("fragment-argument_forms", _argument_forms)
