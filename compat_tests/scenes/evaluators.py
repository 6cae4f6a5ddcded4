"""Evaluators (GL 2.1 section 5.1) against Mesa 22.3: maps, grids, queries, errors, attribute
groups, display lists, and what glEvalCoord / glEvalPoint / glEvalMesh draw, seen in feedback.

glGetMap* are called in PyOpenGL's form, ``glGetMapfv(target, query, v)`` with an output array
(PyOpenGL has no other); the values written are read up to a sentinel. glMap* are called in
PyOpenGL's forms (points shaped (order, k) and (uorder, vorder, k)) and in the C form with strides
(``gl.glMap1f.baseFunction`` on PyOpenGL, where glMap1f is a wrapper; fixedgl's glMap1f takes both).
Control points and parameters are exact in float32 unless a scene is about rounding.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from compat_tests.mesa import JSON, GLModule, SceneFunction, add_scene
from compat_tests.scenes.capture import compare_captures, feedback, selection
from compat_tests.scenes.common import GETTERS, errors, get

Call = Callable[[GLModule], Any]
BAD_ENUM = 0x1234
SENTINEL = -12345.0
WIDTH = HEIGHT = 100

TARGET_SUFFIXES = ("VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL", "TEXTURE_COORD_1",
                   "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4")
COMPONENTS = dict(zip(TARGET_SUFFIXES, (3, 4, 1, 4, 3, 1, 2, 3, 4)))
MAP1_TARGETS = tuple(f"GL_MAP1_{s}" for s in TARGET_SUFFIXES)
MAP2_TARGETS = tuple(f"GL_MAP2_{s}" for s in TARGET_SUFFIXES)
EVAL_ENABLES = (*MAP1_TARGETS, *MAP2_TARGETS, "GL_AUTO_NORMAL")
GRID_PNAMES = ("GL_MAP1_GRID_DOMAIN", "GL_MAP1_GRID_SEGMENTS", "GL_MAP2_GRID_DOMAIN", "GL_MAP2_GRID_SEGMENTS")
MAP_GETTERS = {"glGetMapfv": np.float32, "glGetMapdv": np.float64, "glGetMapiv": np.int32}
QUERIES = ("GL_COEFF", "GL_ORDER", "GL_DOMAIN")


def components(target: str) -> int:
    return COMPONENTS[target[8:]]


# --- readers ---------------------------------------------------------------------------------------

def get_map(gl: GLModule, target: str, query: str, getter: str = "glGetMapfv") -> list[Any]:
    """What ``getter`` writes for (target, query): the output array up to the untouched tail."""
    out = np.full(30 * 30 * 4 + 4, SENTINEL, dtype=MAP_GETTERS[getter])
    getattr(gl, getter)(getattr(gl, target), getattr(gl, query), out)
    written = np.nonzero(out != MAP_GETTERS[getter](SENTINEL))[0]
    return out[:written[-1] + 1 if written.size else 0].tolist()


def map_state(gl: GLModule, target: str, getters: tuple[str, ...] = ("glGetMapfv",)) -> dict[str, Any]:
    return {f"{getter}/{query}": get_map(gl, target, query, getter)
            for getter in getters for query in QUERIES}


def grid_state(gl: GLModule, getters: tuple[str, ...] = GETTERS) -> dict[str, Any]:
    return {f"{getter}/{pname}": get(gl, pname, getter) for getter in getters for pname in GRID_PNAMES}


def eval_enables(gl: GLModule) -> dict[str, Any]:
    return {cap: gl.glIsEnabled(getattr(gl, cap)) for cap in EVAL_ENABLES}


def eval_state(gl: GLModule, targets: tuple[str, ...] = ("GL_MAP1_VERTEX_3", "GL_MAP2_COLOR_4")) -> JSON:
    """Grids, enables and the maps of ``targets``."""
    return {"grid": grid_state(gl, ("glGetFloatv",)), "enables": eval_enables(gl),
            "maps": {t: map_state(gl, t) for t in targets}}


# --- setting maps -----------------------------------------------------------------------------------

def c_form(gl: GLModule, name: str) -> Any:
    """The C signature of glMap1f/glMap2f...: PyOpenGL's wrapper keeps it as ``baseFunction``."""
    function = getattr(gl, name)
    return getattr(function, "baseFunction", function)


def points(shape: tuple[int, ...], seed: int = 0, scale: float = 1.0) -> np.ndarray:
    """Control points exact in float32 (multiples of 1/16 in [-scale, scale])."""
    rng = np.random.default_rng(seed)
    return (rng.integers(-16, 17, size=shape) / 16.0 * scale).astype(np.float32)


def curve(order: int, seed: int = 0) -> np.ndarray:
    """A 3D curve across the view: x spans [-0.8, 0.8], y and z wobble."""
    pts = points((order, 3), seed, 0.75)
    pts[:, 0] = np.linspace(-0.8, 0.8, order, dtype=np.float32)
    return pts


def patch(uorder: int, vorder: int, seed: int = 0, k: int = 3) -> np.ndarray:
    """A surface patch over [-0.75, 0.75]^2 in x, y, with z (and w) varying."""
    net = np.zeros((uorder, vorder, k), dtype=np.float32)
    net[..., 0] = np.linspace(-0.75, 0.75, uorder, dtype=np.float32)[:, None]
    net[..., 1] = np.linspace(-0.75, 0.75, vorder, dtype=np.float32)[None, :]
    net[..., 2] = points((uorder, vorder), seed, 0.5)
    if k == 4:
        net[..., 3] = 1.0 + np.abs(points((uorder, vorder), seed + 1, 0.5))
        net[..., :3] *= net[..., 3:4]
    return net


def set_color_maps(gl: GLModule, dims: int, uorder: int = 3, vorder: int = 2) -> None:
    """Color and texture coordinate maps with distinct values (exact in float32)."""
    if dims == 1:
        gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.abs(points((uorder, 4), 5)))
        gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, points((uorder, 2), 6))
    else:
        gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, np.abs(points((uorder, vorder, 4), 5)))
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, points((uorder, vorder, 2), 6))


# --- scene helpers -----------------------------------------------------------------------------------

def register(name: str, function: SceneFunction, **options: Any) -> None:
    add_scene(name, function, width=WIDTH, height=HEIGHT, compare=compare_captures, **options)


def after(call: Call, read: Call = eval_state) -> SceneFunction:
    """``call``, then the errors and the state ``read`` sees."""

    def run(gl: GLModule) -> Any:
        call(gl)
        return {"errors": errors(gl), "state": read(gl)}

    return run


def errors_only(*calls: Call) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        found = []
        for call in calls:
            call(gl)
            found.append(errors(gl))
        return found

    return run


def inside_begin(call: Call) -> Call:
    def run(gl: GLModule) -> None:
        gl.glBegin(gl.GL_POINTS)
        call(gl)
        gl.glEnd()

    return run


# --- defaults ------------------------------------------------------------------------------------------

def _defaults(gl: GLModule) -> JSON:
    return {
        "maps": {t: map_state(gl, t, tuple(MAP_GETTERS)) for t in MAP1_TARGETS + MAP2_TARGETS},
        "grid": grid_state(gl),
        "enables": eval_enables(gl),
        "max_order": [get(gl, "GL_MAX_EVAL_ORDER", g) for g in GETTERS],
        "errors": errors(gl),
    }


add_scene("eval_defaults", _defaults)


# --- setters and getters ------------------------------------------------------------------------------

def _set_every_map(form: str) -> SceneFunction:
    """Every target set with distinct orders and domains, read back with the three getters."""

    def run(gl: GLModule) -> JSON:
        for n, target in enumerate(MAP1_TARGETS):
            k, order = components(target), 2 + n % 4
            pts = points((order, k), n, 2.5)
            if form == "pyopengl":
                getattr(gl, "glMap1f" if n % 2 else "glMap1d")(getattr(gl, target), -1.5, 2.5 + n, pts)
            else:
                stride = k + 2  # the C form with padding between points
                padded = np.full((order, stride), 99.0, np.float32)
                padded[:, :k] = pts
                base = c_form(gl, "glMap1f" if n % 2 else "glMap1d")
                array = padded if n % 2 else padded.astype(np.float64)
                base(getattr(gl, target), -1.5, 2.5 + n, stride, order, array.reshape(-1))
        for n, target in enumerate(MAP2_TARGETS):
            k, uorder, vorder = components(target), 1 + n % 3, 2 + n % 4
            pts = points((uorder, vorder, k), 10 + n, 3.5)
            if form == "pyopengl":
                set_map = getattr(gl, "glMap2f" if n % 2 else "glMap2d")
                set_map(getattr(gl, target), 0.5, -2.5, -n - 1.0, n + 0.5, pts)
            else:
                # u-major with padding after each point and each row: vstride = k + 1, ustride larger.
                vstride, ustride = k + 1, (k + 1) * vorder + 3
                flat = np.full(ustride * uorder, 77.0, np.float32)
                for i in range(uorder):
                    for j in range(vorder):
                        flat[i * ustride + j * vstride:i * ustride + j * vstride + k] = pts[i, j]
                base = c_form(gl, "glMap2f" if n % 2 else "glMap2d")
                array = flat if n % 2 else flat.astype(np.float64)
                base(getattr(gl, target), 0.5, -2.5, ustride, uorder, -n - 1.0, n + 0.5, vstride, vorder,
                     array)
        return {"errors": errors(gl),
                "maps": {t: map_state(gl, t, tuple(MAP_GETTERS)) for t in MAP1_TARGETS + MAP2_TARGETS}}

    return run


add_scene("eval_set_maps_pyopengl_form", _set_every_map("pyopengl"))
add_scene("eval_set_maps_c_form", _set_every_map("c"))


def _rounding(gl: GLModule) -> JSON:
    """Values float32 rounds, and halves glGetMapiv / glGetIntegerv round (away from zero)."""
    gl.glMap1d(gl.GL_MAP1_VERTEX_3, 0.1, 1.0 / 3.0, np.array([[2.5, -2.5, 0.49999997], [1.5, -0.5, 1e10]]))
    gl.glMap2d(gl.GL_MAP2_INDEX, -0.5, 0.5, 1.5, 2.5, np.array([[[3.5], [-3.5]]]))
    gl.glMapGrid1d(3, 0.1, 2.5)
    gl.glMapGrid2d(7, -0.5, 1.5, 9, -2.5, 0.5)
    return {"errors": errors(gl), "map1": map_state(gl, "GL_MAP1_VERTEX_3", tuple(MAP_GETTERS)),
            "map2": map_state(gl, "GL_MAP2_INDEX", tuple(MAP_GETTERS)), "grid": grid_state(gl)}


add_scene("eval_rounding", _rounding)


def _grids(gl: GLModule) -> JSON:
    found = {}
    gl.glMapGrid1f(10, -2.0, 3.0)
    gl.glMapGrid2f(4, 1.0, -1.0, 6, 0.25, 0.75)
    found["f"] = grid_state(gl)
    gl.glMapGrid1d(1, 5.0, 5.0)  # an empty domain is allowed for grids
    gl.glMapGrid2d(30, 0.0, 0.0, 1, -1.0, -1.0)
    found["d"] = grid_state(gl)
    found["errors"] = errors(gl)
    return found


add_scene("eval_grids", _grids)


def _enables(gl: GLModule) -> JSON:
    for cap in EVAL_ENABLES[::2]:
        gl.glEnable(getattr(gl, cap))
    first = eval_enables(gl)
    for cap in EVAL_ENABLES:
        gl.glEnable(getattr(gl, cap))
    for cap in EVAL_ENABLES[1::3]:
        gl.glDisable(getattr(gl, cap))
    booleans = {cap: get(gl, cap, "glGetBooleanv") for cap in EVAL_ENABLES}
    return {"first": first, "second": eval_enables(gl), "booleans": booleans, "errors": errors(gl)}


add_scene("eval_enables", _enables)


# --- errors ----------------------------------------------------------------------------------------------

def _map1(target: str, u1: float = 0.0, u2: float = 1.0, order: int = 3, stride: int | None = None,
          name: str = "glMap1f", k: int | None = None) -> Call:
    def call(gl: GLModule) -> None:
        target_value = getattr(gl, target) if isinstance(target, str) else target
        width = k if k is not None else (components(target) if isinstance(target, str) else 3)
        stride_value = width if stride is None else stride
        size = max(order, 1) * max(stride_value, width) + 4
        data = np.arange(size, dtype=np.float32) / 8
        c_form(gl, name)(target_value, u1, u2, stride_value, order, data)

    return call


def _map2(target: str, u: tuple[float, float] = (0.0, 1.0), v: tuple[float, float] = (0.0, 1.0),
          orders: tuple[int, int] = (2, 3), strides: tuple[int, int] | None = None,
          name: str = "glMap2f") -> Call:
    def call(gl: GLModule) -> None:
        target_value = getattr(gl, target) if isinstance(target, str) else target
        k = components(target) if isinstance(target, str) and target.startswith("GL_MAP") else 3
        vstride = strides[1] if strides else k
        ustride = strides[0] if strides else k * max(orders[1], 1)
        size = max(orders[0], 1) * max(ustride, 1) + max(orders[1], 1) * max(vstride, 1) + 8
        data = np.arange(size, dtype=np.float32) / 8
        c_form(gl, name)(target_value, u[0], u[1], ustride, orders[0], v[0], v[1], vstride, orders[1], data)

    return call


def _read_after_error(gl: GLModule) -> JSON:
    return {"map1": map_state(gl, "GL_MAP1_VERTEX_3"), "map2": map_state(gl, "GL_MAP2_VERTEX_3"),
            "grid": grid_state(gl, ("glGetFloatv",))}


ERROR_CASES: dict[str, Call] = {
    "map1_u1_eq_u2": _map1("GL_MAP1_VERTEX_3", 0.5, 0.5),
    "map1d_u1_eq_u2_in_float32": _map1("GL_MAP1_VERTEX_3", 1.0, 1.0 + 1e-9, name="glMap1d"),
    "map1_order_0": _map1("GL_MAP1_VERTEX_3", order=0),
    "map1_order_negative": _map1("GL_MAP1_VERTEX_3", order=-2),
    "map1_order_31": _map1("GL_MAP1_VERTEX_3", order=31),
    "map1_order_30": _map1("GL_MAP1_VERTEX_3", order=30),
    "map1_stride_small": _map1("GL_MAP1_VERTEX_3", stride=2),
    "map1_stride_zero": _map1("GL_MAP1_COLOR_4", stride=0, k=4),
    "map1_bad_target": _map1(BAD_ENUM),  # type: ignore[arg-type]
    "map1_map2_target": _map1("GL_MAP2_VERTEX_3"),
    "map1_map2_target_stride_small": _map1("GL_MAP2_VERTEX_3", stride=2),
    "map1_texture_target": _map1("GL_TEXTURE_2D", k=3),
    "map1_bad_target_u1_eq_u2": _map1(BAD_ENUM, 1.0, 1.0),  # type: ignore[arg-type]
    "map1_bad_order_and_stride": _map1("GL_MAP1_VERTEX_3", order=40, stride=1),
    "map2_u1_eq_u2": _map2("GL_MAP2_VERTEX_3", u=(2.0, 2.0)),
    "map2_v1_eq_v2": _map2("GL_MAP2_VERTEX_3", v=(-1.0, -1.0)),
    "map2_uorder_0": _map2("GL_MAP2_VERTEX_3", orders=(0, 3)),
    "map2_vorder_31": _map2("GL_MAP2_VERTEX_3", orders=(2, 31)),
    "map2_orders_30": _map2("GL_MAP2_VERTEX_3", orders=(30, 30)),
    "map2_ustride_small": _map2("GL_MAP2_VERTEX_3", strides=(2, 3)),
    "map2_vstride_small": _map2("GL_MAP2_VERTEX_3", strides=(9, 2)),
    "map2_bad_target": _map2(BAD_ENUM),  # type: ignore[arg-type]
    "map2_map1_target": _map2("GL_MAP1_VERTEX_3"),
    "map2d_v1_eq_v2_in_float32": _map2("GL_MAP2_VERTEX_3", v=(3.0, 3.0 + 1e-9), name="glMap2d"),
    "grid1_zero": lambda gl: gl.glMapGrid1f(0, 0.0, 2.0),
    "grid1_negative": lambda gl: gl.glMapGrid1d(-3, 0.0, 2.0),
    "grid2_un_zero": lambda gl: gl.glMapGrid2f(0, 0.0, 2.0, 3, 0.0, 1.0),
    "grid2_vn_zero": lambda gl: gl.glMapGrid2d(3, 0.0, 2.0, 0, 0.0, 1.0),
    "mesh1_fill": lambda gl: gl.glEvalMesh1(gl.GL_FILL, 0, 1),
    "mesh1_bad_mode": lambda gl: gl.glEvalMesh1(BAD_ENUM, 0, 1),
    "mesh1_primitive_mode": lambda gl: gl.glEvalMesh1(gl.GL_POINTS, 0, 1),
    "mesh2_bad_mode": lambda gl: gl.glEvalMesh2(BAD_ENUM, 0, 1, 0, 1),
    "mesh2_line_strip_mode": lambda gl: gl.glEvalMesh2(gl.GL_LINE_STRIP, 0, 1, 0, 1),
}
for _name, _call in ERROR_CASES.items():
    add_scene(f"eval_error_{_name}", after(_call, _read_after_error))

INSIDE_BEGIN_CASES: dict[str, Call] = {
    "map1": _map1("GL_MAP1_VERTEX_3"),
    "map2": _map2("GL_MAP2_VERTEX_3"),
    "grid1": lambda gl: gl.glMapGrid1f(5, 0.0, 2.0),
    "grid2": lambda gl: gl.glMapGrid2f(5, 0.0, 2.0, 3, 0.0, 1.0),
    "mesh1": lambda gl: gl.glEvalMesh1(gl.GL_POINT, 0, 1),
    "mesh2": lambda gl: gl.glEvalMesh2(gl.GL_FILL, 0, 1, 0, 1),
    "coord1": lambda gl: gl.glEvalCoord1f(0.5),
    "coord2": lambda gl: gl.glEvalCoord2f(0.5, 0.5),
    "point1": lambda gl: gl.glEvalPoint1(1),
    "point2": lambda gl: gl.glEvalPoint2(1, 1),
}
for _name, _call in INSIDE_BEGIN_CASES.items():
    add_scene(f"eval_error_inside_begin_{_name}", after(inside_begin(_call), _read_after_error))


def _get_map_errors(gl: GLModule) -> JSON:
    out = np.zeros(16, np.float32)
    found = []
    for target, query in ((BAD_ENUM, gl.GL_COEFF), (gl.GL_TEXTURE_2D, gl.GL_ORDER),
                          (gl.GL_MAP1_VERTEX_3, BAD_ENUM), (gl.GL_MAP2_NORMAL, gl.GL_MAP2_NORMAL),
                          (gl.GL_MAP1_GRID_DOMAIN, gl.GL_DOMAIN)):
        for getter, dtype in MAP_GETTERS.items():
            getattr(gl, getter)(target, query, out.astype(dtype))
            found.append(errors(gl))
    return found


add_scene("eval_error_get_map", _get_map_errors)


def _texture_unit(gl: GLModule) -> JSON:
    gl.glActiveTexture(gl.GL_TEXTURE1)
    _map1("GL_MAP1_VERTEX_3")(gl)
    first = errors(gl)
    _map2("GL_MAP2_VERTEX_3")(gl)
    second = errors(gl)
    gl.glMapGrid1f(4, 0.0, 1.0)  # the grids are not per unit
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return {"map1": first, "map2": second, "errors": errors(gl), "state": _read_after_error(gl)}


add_scene("eval_error_texture_unit", _texture_unit)


# --- attribute groups --------------------------------------------------------------------------------

def _change_eval_state(gl: GLModule, seed: int) -> None:
    gl.glMapGrid1f(3 + seed, -1.0 * seed, 2.0)
    gl.glMapGrid2f(5, 0.5, 1.5 + seed, 2 + seed, -0.25, 0.25)
    for cap in EVAL_ENABLES[seed % 2::2]:
        gl.glEnable(getattr(gl, cap))
    for cap in EVAL_ENABLES[(seed + 1) % 2::2]:
        gl.glDisable(getattr(gl, cap))
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0 + seed, curve(2 + seed, seed))
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, -1.0, seed + 0.5, np.abs(points((2, 1 + seed, 4), seed)))


def _push_pop(bits: str) -> SceneFunction:
    def run(gl: GLModule) -> JSON:
        _change_eval_state(gl, 1)
        before = eval_state(gl)
        mask = 0
        for bit in bits.split("|"):
            mask |= getattr(gl, bit)
        gl.glPushAttrib(mask)
        _change_eval_state(gl, 2)
        inside = eval_state(gl)
        gl.glPopAttrib()
        return {"before": before, "inside": inside, "after": eval_state(gl),
                "depth": get(gl, "GL_ATTRIB_STACK_DEPTH", "glGetIntegerv"), "errors": errors(gl)}

    return run


for _bits in ("GL_EVAL_BIT", "GL_ENABLE_BIT", "GL_ALL_ATTRIB_BITS", "GL_CURRENT_BIT|GL_LIGHTING_BIT"):
    add_scene(f"eval_push_{_bits.lower().replace('|', '_')}", _push_pop(_bits))


# --- display lists -----------------------------------------------------------------------------------

def _list_compile(mode: str) -> SceneFunction:
    """glMap*, glMapGrid* and enables in a list: nothing changes at compile time (GL_COMPILE),
    the points are copied at compile time, the state is set by glCallList."""

    def run(gl: GLModule) -> JSON:
        pts1 = curve(4, 3)
        net = np.abs(points((3, 2, 4), 4))
        c_points = np.arange(3 * 5, dtype=np.float32) / 4  # stride 5 for a 3-component map
        name = gl.glGenLists(1)
        gl.glNewList(name, getattr(gl, mode))
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, -1.0, 2.0, pts1)
        gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 0.5, 1.0, 3.0, net)
        c_form(gl, "glMap1d")(gl.GL_MAP1_NORMAL, 0.25, 0.75, 5, 3, c_points.astype(np.float64))
        gl.glMapGrid1f(7, 0.0, 3.0)
        gl.glMapGrid2d(2, 1.0, 0.0, 5, -1.0, 1.0)
        gl.glEnable(gl.GL_MAP2_COLOR_4)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEndList()
        pts1[:] = 0.0  # later changes to the caller's arrays do not reach the list
        net[:] = 0.0
        c_points[:] = 0.0
        targets = ("GL_MAP1_VERTEX_3", "GL_MAP2_COLOR_4", "GL_MAP1_NORMAL")
        compiled = eval_state(gl, targets)
        gl.glMapGrid1f(1, 0.0, 1.0)
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((2, 3), np.float32))
        gl.glCallList(name)
        return {"compiled": compiled, "called": eval_state(gl, targets), "errors": errors(gl)}

    return run


add_scene("eval_list_compile", _list_compile("GL_COMPILE"))
add_scene("eval_list_compile_and_execute", _list_compile("GL_COMPILE_AND_EXECUTE"))


def _list_errors(mode: str) -> SceneFunction:
    """Bad glMap* compiled into a list: the errors at compile time (GL_COMPILE_AND_EXECUTE) and
    at each glCallList (Mesa's list keeps packed points with stride = the target's components)."""

    def run(gl: GLModule) -> JSON:
        cases = {
            "stride_small": _map1("GL_MAP1_VERTEX_3", stride=2),
            "order_31": _map1("GL_MAP1_VERTEX_3", order=31),
            "bad_target": _map1(BAD_ENUM),  # type: ignore[arg-type]
            "map2_target_in_map1": _map1("GL_MAP2_VERTEX_3"),
            "u1_eq_u2": _map1("GL_MAP1_VERTEX_3", 2.0, 2.0),
            "map2_bad_target": _map2(BAD_ENUM),  # type: ignore[arg-type]
            "map2_vstride_small": _map2("GL_MAP2_VERTEX_3", strides=(9, 2)),
            "map2_vorder_0": _map2("GL_MAP2_VERTEX_3", orders=(2, 0)),
            "grid_zero": lambda gl: gl.glMapGrid1f(0, 0.0, 1.0),
            "mesh_bad_mode": lambda gl: gl.glEvalMesh1(gl.GL_FILL, 0, 1),
        }
        found = {}
        for case, call in cases.items():
            name = gl.glGenLists(1)
            gl.glNewList(name, getattr(gl, mode))
            call(gl)
            gl.glEndList()
            compiled = errors(gl)
            gl.glCallList(name)
            found[case] = {"compiled": compiled, "called": errors(gl), "state": _read_after_error(gl)}
        return found

    return run


add_scene("eval_list_errors_compile", _list_errors("GL_COMPILE"))
add_scene("eval_list_errors_compile_and_execute", _list_errors("GL_COMPILE_AND_EXECUTE"))


# --- what evaluation draws: feedback --------------------------------------------------------------------

def _curve_setup(gl: GLModule, order: int = 4, vertex4: bool = False, colors: bool = True) -> None:
    pts = curve(order, 1)
    if vertex4:
        w = (1.0 + np.abs(points((order, 1), 2, 0.5))).astype(np.float32)
        gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.concatenate([pts * w, w], axis=1))
        gl.glEnable(gl.GL_MAP1_VERTEX_4)
    else:
        gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, pts)
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
    if colors:
        set_color_maps(gl, 1, order)
        gl.glEnable(gl.GL_MAP1_COLOR_4)
        gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_2)


def _patch_setup(gl: GLModule, uorder: int = 4, vorder: int = 4, k: int = 3, colors: bool = True,
                 domain: tuple[float, float, float, float] = (0.0, 1.0, 0.0, 1.0)) -> None:
    target = "GL_MAP2_VERTEX_3" if k == 3 else "GL_MAP2_VERTEX_4"
    u1, u2, v1, v2 = domain
    gl.glMap2f(getattr(gl, target), u1, u2, v1, v2, patch(uorder, vorder, 1, k))
    gl.glEnable(getattr(gl, target))
    if colors:
        set_color_maps(gl, 2, 3, 2)
        gl.glEnable(gl.GL_MAP2_COLOR_4)
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)


def _current(gl: GLModule) -> JSON:
    return {p: get(gl, p) for p in ("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS")}


def _rendered_current(gl: GLModule, draw: Call) -> JSON:
    """The current values after ``draw`` in GL_RENDER mode (Mesa 22.3 corrupts them when the
    evaluators run in feedback mode: ``eval_mesa_bug_feedback_current``)."""
    draw(gl)
    return _current(gl)


def _feedback_current(gl: GLModule) -> JSON:
    _curve_setup(gl)
    gl.glMapGrid1f(12, 0.0, 1.0)
    feedback(gl, lambda g: g.glEvalMesh1(g.GL_POINT, 0, 12), "GL_3D_COLOR_TEXTURE")
    return {"current": _current(gl), "errors": errors(gl)}


add_scene("eval_mesa_bug_feedback_current", _feedback_current, width=WIDTH, height=HEIGHT, mesa_divergence=(
    "Mesa 22.3: glEvalMesh / glEvalCoord in GL_FEEDBACK mode with a color map enabled leave the current "
    "color (0, 0, 0, 0) (the current normal takes stale values with a normal map or GL_AUTO_NORMAL); "
    "GL 2.1 section 5.1 (and Mesa in GL_RENDER mode, and fixedgl) leave the current values unchanged"))


def _mesh1(mode: str, vertex4: bool = False, order: int = 4,
           second_grid: tuple[float, float] = (1.25, -0.5)) -> SceneFunction:
    """``second_grid``: the domain of the second grid (by default beyond the map's, reversed)."""

    def run(gl: GLModule) -> JSON:
        _curve_setup(gl, order, vertex4)
        gl.glMapGrid1f(12, 0.0, 1.0)
        current = _rendered_current(gl, lambda g: g.glEvalMesh1(getattr(g, mode), 0, 12))
        whole = feedback(gl, lambda g: g.glEvalMesh1(getattr(g, mode), 0, 12), "GL_3D_COLOR_TEXTURE")
        gl.glMapGrid1f(5, *second_grid)
        part = feedback(gl, lambda g: g.glEvalMesh1(getattr(g, mode), 1, 4), "GL_3D_COLOR_TEXTURE")
        empty = feedback(gl, lambda g: g.glEvalMesh1(getattr(g, mode), 3, 2))
        return {"whole": whole, "part": part, "empty": empty, "current": current, "errors": errors(gl)}

    return run


register("eval_fb_mesh1_point", _mesh1("GL_POINT"))
register("eval_fb_mesh1_line", _mesh1("GL_LINE"))
register("eval_fb_mesh1_line_vertex4", _mesh1("GL_LINE", vertex4=True))
# Order 30 within the domain: beyond it the texture coordinates grow to hundreds, and those of
# clipped vertices then differ by more than TEXCOORD_TOL (float32 clipping in Mesa).
register("eval_fb_mesh1_line_order30", _mesh1("GL_LINE", order=30, second_grid=(0.75, 0.0)))
register("eval_fb_mesh1_line_order1", _mesh1("GL_LINE", order=1))


def _mesh2(mode: str, uorder: int = 4, vorder: int = 4, k: int = 3, lit: bool = False,
           auto_normal: bool = False, normal_map: bool = False,
           polygon_mode: str | None = None) -> SceneFunction:
    def run(gl: GLModule) -> JSON:
        _patch_setup(gl, uorder, vorder, k, colors=not lit)
        if lit:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
            gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
            gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.6, 0.9, 1.0))
        if auto_normal:
            gl.glEnable(gl.GL_AUTO_NORMAL)
        if normal_map:
            normals = points((2, 3, 3), 9)
            normals[..., 2] = 1.0
            gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, normals)
            gl.glEnable(gl.GL_MAP2_NORMAL)
        if polygon_mode:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, polygon_mode))
        gl.glMapGrid2f(5, 0.0, 1.0, 4, 0.0, 1.0)
        current = _rendered_current(gl, lambda g: g.glEvalMesh2(getattr(g, mode), 0, 5, 0, 4))
        whole = feedback(gl, lambda g: g.glEvalMesh2(getattr(g, mode), 0, 5, 0, 4), "GL_3D_COLOR_TEXTURE",
                         16384)
        gl.glMapGrid2f(4, 1.0, 0.0, 3, -0.25, 1.25)
        part = feedback(gl, lambda g: g.glEvalMesh2(getattr(g, mode), 1, 3, 2, 3), "GL_3D_COLOR_TEXTURE")
        empty = feedback(gl, lambda g: g.glEvalMesh2(getattr(g, mode), 2, 1, 0, 3))
        return {"whole": whole, "part": part, "empty": empty, "current": current, "errors": errors(gl)}

    return run


for _mode in ("GL_POINT", "GL_LINE", "GL_FILL"):
    _short = _mode[3:].lower()
    register(f"eval_fb_mesh2_{_short}", _mesh2(_mode))
    register(f"eval_fb_mesh2_{_short}_vertex4", _mesh2(_mode, k=4))
    register(f"eval_fb_mesh2_{_short}_3x5", _mesh2(_mode, 3, 5))
register("eval_fb_mesh2_fill_polygon_mode_line", _mesh2("GL_FILL", polygon_mode="GL_LINE"))
register("eval_fb_mesh2_fill_normal_map_lit", _mesh2("GL_FILL", lit=True, normal_map=True))
# GL_AUTO_NORMAL on lit surfaces: every branch of Mesa's de Casteljau (orders 2..5 in u and v).
for _u, _v in ((4, 4), (2, 2), (2, 4), (4, 2), (3, 3), (3, 5), (5, 3), (2, 3), (3, 2), (6, 4)):
    register(f"eval_fb_auto_normal_lit_{_u}x{_v}", _mesh2("GL_FILL", _u, _v, lit=True, auto_normal=True))
register("eval_fb_auto_normal_lit_vertex4", _mesh2("GL_FILL", 4, 3, k=4, lit=True, auto_normal=True))
register("eval_fb_auto_normal_over_normal_map", _mesh2("GL_FILL", 3, 3, lit=True, auto_normal=True,
                                                       normal_map=True))


def _coords(gl: GLModule) -> JSON:
    """glEvalCoord between glBegin and glEnd, mixed with glVertex; the current values stay."""
    _curve_setup(gl)
    _patch_setup(gl, 3, 4)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glNormal3f(0.0, 0.6, 0.8)
    gl.glTexCoord2f(0.5, 0.25)
    # Mesa 22.3 gives the glVertex calls after a glEvalCoord of a texture map, and the current texture
    # coordinates after the primitive, stale values (the spec leaves them unchanged; fixedgl does):
    # texture maps are tested in the glEvalMesh scenes, where no glVertex follows.
    gl.glDisable(gl.GL_MAP1_TEXTURE_COORD_2)
    gl.glDisable(gl.GL_MAP2_TEXTURE_COORD_2)

    def draw(g: GLModule) -> None:
        g.glBegin(g.GL_LINE_STRIP)
        g.glEvalCoord1f(0.0)
        g.glEvalCoord1d(0.3)
        g.glVertex3f(0.1, 0.2, 0.3)  # the current values, not the last evaluated ones
        g.glEvalCoord1fv((0.7,))
        g.glEvalCoord1dv(np.array([1.0]))
        g.glEvalCoord1f(1.5)
        g.glEnd()
        g.glBegin(g.GL_TRIANGLES)
        g.glEvalCoord2f(0.0, 0.0)
        g.glEvalCoord2d(0.5, 0.25)
        g.glEvalCoord2fv((0.75, 1.0))
        g.glColor3f(1.0, 0.0, 0.5)
        g.glEvalCoord2dv([0.25, 0.5])
        g.glVertex2f(-0.5, 0.5)
        g.glEvalCoord2f(-0.5, 1.25)
        g.glEnd()

    current = _rendered_current(gl, draw)
    return {"capture": feedback(gl, draw, "GL_3D_COLOR_TEXTURE"), "current": current, "errors": errors(gl)}


register("eval_fb_coords", _coords)



def _coords_partial_maps(gl: GLModule) -> JSON:
    """Only some maps enabled: without a vertex map glEvalCoord generates nothing; texture maps of
    fewer components are completed with (0, 0, 1); the map of most components wins."""
    _curve_setup(gl, colors=False)
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, np.array([[0.25], [0.75]], np.float32))
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_3, 0.0, 1.0, points((3, 3), 8))
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.array([[0.5, 0.5, 0.0, 2.0], [-0.5, 0.5, 0.0, 1.0]], "f"))
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0.0, 1.0, np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.5]], "f"))
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    found = {}

    def strip(g: GLModule) -> None:
        g.glBegin(g.GL_LINE_STRIP)
        for u in (0.0, 0.25, 0.5, 1.0):
            g.glEvalCoord1f(u)
        g.glEnd()

    gl.glDisable(gl.GL_MAP1_VERTEX_3)
    found["no_vertex_map"] = feedback(gl, strip, "GL_3D_COLOR_TEXTURE")
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_1)
    found["texcoord1"] = feedback(gl, strip, "GL_3D_COLOR_TEXTURE")
    gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_3)
    found["texcoord3_over_1"] = feedback(gl, strip, "GL_3D_COLOR_TEXTURE")
    gl.glEnable(gl.GL_MAP1_VERTEX_4)
    found["vertex4_over_3"] = feedback(gl, strip, "GL_4D_COLOR_TEXTURE")
    found["mesh_no_map2"] = feedback(gl, lambda g: g.glEvalMesh2(g.GL_FILL, 0, 1, 0, 1))
    found["errors"] = errors(gl)
    return found


register("eval_fb_coords_partial_maps", _coords_partial_maps)


def _coords_lit(gl: GLModule) -> JSON:
    """glEvalCoord2 / glEvalPoint2 lit: with the current normal, GL_AUTO_NORMAL's normals (also
    over a normal map's), and a normal map's."""
    _patch_setup(gl, 4, 3, colors=False)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.25, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.75, 0.75, 0.75, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0)
    gl.glNormal3f(0.0, 0.0, -1.0)
    normals = points((3, 2, 3), 12)
    normals[..., 2] = 1.0
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, normals)
    gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)

    def draw(g: GLModule) -> None:
        g.glBegin(g.GL_TRIANGLE_FAN)
        g.glEvalCoord2f(0.5, 0.5)
        for i, j in ((0, 0), (4, 0), (4, 4), (0, 4)):
            g.glEvalPoint2(i, j)
        g.glEvalCoord2d(0.0, 0.25)
        g.glEnd()

    # The current normal first: Mesa's evaluation in feedback mode leaves it stale afterwards
    # (eval_mesa_bug_feedback_current).
    found = {"current_normal": feedback(gl, draw, "GL_3D_COLOR")}
    gl.glEnable(gl.GL_AUTO_NORMAL)
    found["auto_normal"] = feedback(gl, draw, "GL_3D_COLOR")
    gl.glEnable(gl.GL_MAP2_NORMAL)
    found["auto_normal_and_normal_map"] = feedback(gl, draw, "GL_3D_COLOR")
    gl.glDisable(gl.GL_AUTO_NORMAL)
    found["normal_map"] = feedback(gl, draw, "GL_3D_COLOR")
    found["errors"] = errors(gl)
    return found


register("eval_fb_coords_lit", _coords_lit)


def _points(gl: GLModule) -> JSON:
    _curve_setup(gl)
    _patch_setup(gl, 4, 3)
    gl.glMapGrid1f(8, 0.125, 0.875)
    gl.glMapGrid2d(3, 1.0, 0.0, 6, 0.0, 0.75)

    def draw(g: GLModule) -> None:
        g.glBegin(g.GL_POINTS)
        for i in (-1, 0, 3, 8, 9):
            g.glEvalPoint1(i)
        for i, j in ((0, 0), (1, 2), (3, 6), (2, 5), (-1, 7)):
            g.glEvalPoint2(i, j)
        g.glEnd()

    current = _rendered_current(gl, draw)
    return {"capture": feedback(gl, draw, "GL_3D_COLOR_TEXTURE"), "current": current, "errors": errors(gl)}


register("eval_fb_points", _points)


def _mesh_in_list(gl: GLModule) -> JSON:
    """glMap, glMapGrid and glEvalMesh compiled in a list and called in feedback mode."""
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    _patch_setup(gl, 3, 3)
    gl.glMapGrid2f(3, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 3, 0, 2)
    gl.glBegin(gl.GL_LINES)
    gl.glEvalCoord2f(0.5, 0.5)
    gl.glEvalPoint2(1, 1)
    gl.glEnd()
    gl.glEndList()
    capture = feedback(gl, lambda g: g.glCallList(name), "GL_3D_COLOR_TEXTURE")
    return {"capture": capture, "errors": errors(gl)}


register("eval_fb_mesh_in_list", _mesh_in_list)


def _color_material(gl: GLModule) -> JSON:
    """Evaluated colors feed GL_COLOR_MATERIAL per vertex; the material ends with the current color."""
    _patch_setup(gl, 3, 3)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glColor4f(0.5, 0.25, 0.75, 1.0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.0, 1.0, 0.0, 1.0))
    gl.glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 2, 0, 2)
    diffuse, current = gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), _current(gl)
    capture = feedback(gl, lambda g: g.glEvalMesh2(g.GL_FILL, 0, 2, 0, 2), "GL_3D_COLOR")
    return {"capture": capture, "diffuse": diffuse, "current": current, "errors": errors(gl)}


register("eval_fb_color_material", _color_material)


def _selection(gl: GLModule) -> JSON:
    """Evaluated primitives in GL_SELECT: each mesh's hit record (name, depth range)."""
    _curve_setup(gl, colors=False)
    _patch_setup(gl, 3, 4, colors=False)
    gl.glMapGrid1f(6, 0.0, 1.0)
    gl.glMapGrid2f(4, 0.0, 1.0, 3, 0.0, 1.0)

    def draw(g: GLModule) -> None:
        g.glInitNames()
        g.glPushName(1)
        g.glEvalMesh2(g.GL_FILL, 0, 4, 0, 3)
        g.glLoadName(2)
        g.glEvalMesh1(g.GL_LINE, 0, 6)
        g.glLoadName(3)
        g.glBegin(g.GL_POINTS)
        g.glEvalPoint2(2, 1)
        g.glEnd()
        g.glLoadName(4)
        g.glEvalMesh2(g.GL_POINT, 5, 6, 0, 3)  # outside the view volume: no hit
        g.glPopName()

    return {"capture": selection(gl, draw), "errors": errors(gl)}


register("eval_select", _selection)


# --- hostile input ------------------------------------------------------------------------------------

def _nan_points(gl: GLModule) -> JSON:
    """NaN and infinite control points and domains are accepted (GL has no error for them); what
    they evaluate to is drawn or dropped like any other vertex."""
    pts = curve(3, 2)
    pts[1, 1] = math.nan
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, pts)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    net = patch(2, 2)
    net[0, 0, 2] = math.inf
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, net)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, math.nan, 1.0, 0.0, 1.0, np.ones((2, 2, 4), np.float32))
    first = errors(gl)
    gl.glMapGrid1f(4, 0.0, 1.0)
    gl.glMapGrid2f(1, 0.0, 1.0, 1, 0.0, 1.0)
    found = {
        "first": first,
        "coeff": get_map(gl, "GL_MAP1_VERTEX_3", "GL_COEFF"),
        "domain": get_map(gl, "GL_MAP2_COLOR_4", "GL_DOMAIN"),
        "points": feedback(gl, lambda g: g.glEvalMesh1(g.GL_POINT, 0, 4), "GL_3D"),
        "mesh": feedback(gl, lambda g: g.glEvalMesh2(g.GL_POINT, 0, 1, 0, 1), "GL_3D"),
    }
    gl.glMapGrid1d(4, math.nan, 1.0)
    found["nan_grid"] = feedback(gl, lambda g: g.glEvalMesh1(g.GL_POINT, 0, 2), "GL_3D")
    found["grid"] = get(gl, "GL_MAP1_GRID_DOMAIN")
    found["errors"] = errors(gl)
    return found


register("eval_hostile_nan_points", _nan_points)


def _huge_grids(gl: GLModule) -> JSON:
    """Grid indices outside 0..n, negative and reversed ranges."""
    _curve_setup(gl, colors=False)
    gl.glMapGrid1f(2, 0.0, 1.0)
    found = {"outside": feedback(gl, lambda g: g.glEvalMesh1(g.GL_POINT, -2, 4), "GL_3D"),
             "reversed": feedback(gl, lambda g: g.glEvalMesh1(g.GL_LINE, 2, -2), "GL_3D"),
             "single": feedback(gl, lambda g: g.glEvalMesh1(g.GL_LINE, 1, 1), "GL_3D")}
    _patch_setup(gl, 2, 2, colors=False)
    gl.glMapGrid2f(1, 0.0, 1.0, 1, 0.0, 1.0)
    found["fill_one_row"] = feedback(gl, lambda g: g.glEvalMesh2(g.GL_FILL, 0, 1, 1, 1), "GL_3D")
    found["line_one_point"] = feedback(gl, lambda g: g.glEvalMesh2(g.GL_LINE, 1, 1, 0, 0), "GL_3D")
    found["errors"] = errors(gl)
    return found


register("eval_hostile_grids", _huge_grids)
