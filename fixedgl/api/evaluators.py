"""Evaluators (GL 2.1 section 5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
glEvalMesh1/2 and glGetMap{f,d,i}v.

A map's control points are copied when glMap is called (and when it is compiled into a display
list: the list keeps the packed points, as Mesa's does). Evaluation follows Mesa 22.3's float32
arithmetic (:mod:`fixedgl.pipeline.evaluators`). glEvalCoord between glBegin and glEnd is a
glVertex whose color, normal and texture coordinates come from the enabled maps (the others from
the current values), and it leaves the current values unchanged; without an enabled vertex map it
generates nothing. glEvalMesh draws the primitives Mesa's vbo_exec_EvalMesh draws, in its order:
one GL_POINTS, GL_LINE_STRIPs (rows, then columns) or one GL_TRIANGLE_STRIP per row.

PyOpenGL's forms are accepted: ``glMap1f(target, u1, u2, points)`` with ``points`` shaped
(order, stride) and ``glMap2f(target, u1, u2, v1, v2, points)`` with (uorder, vorder, vstride),
and the C forms with explicit strides and orders. ``glGetMapfv(target, query, v)`` fills ``v``
as PyOpenGL does; without ``v`` it returns the values (a numpy scalar for one, else an array).
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline import evaluators as arithmetic
from fixedgl.pipeline.batch import VertexBatch
from fixedgl.pipeline.evaluator_state import (
    MAP1_TARGETS,
    MAP2_TARGETS,
    MAP_TARGETS,
    MAX_EVAL_ORDER,
    Map,
    priority,
)
from fixedgl.pipeline.output import draw_batch

__all__ = [
    "glMap1f", "glMap1d", "glMap2f", "glMap2d", "glMapGrid1f", "glMapGrid1d", "glMapGrid2f", "glMapGrid2d",
    "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord1fv", "glEvalCoord1dv", "glEvalCoord2f", "glEvalCoord2d",
    "glEvalCoord2fv", "glEvalCoord2dv", "glEvalPoint1", "glEvalPoint2", "glEvalMesh1", "glEvalMesh2",
    "glGetMapfv", "glGetMapdv", "glGetMapiv",
]

Reader = Callable[[Context], Any]
F32 = np.float32
PRIORITIES = {1: priority(1), 2: priority(2)}
# What each attribute is padded with up to 4 components (normals have 3).
PADDING = {"position": (0.0, 0.0, 0.0, 1.0), "texture_coords": (0.0, 0.0, 0.0, 1.0),
           "color": (0.0, 0.0, 0.0, 1.0), "normal": (0.0, 0.0, 0.0)}
MESH1_MODES = {gl.GL_POINT: gl.GL_POINTS, gl.GL_LINE: gl.GL_LINE_STRIP}
MESH2_MODES = (gl.GL_POINT, gl.GL_LINE, gl.GL_FILL)
QUERY_NAMES = (gl.GL_COEFF, gl.GL_ORDER, gl.GL_DOMAIN)


# --- glMap1 / glMap2 -------------------------------------------------------------------------------

def _points_array(call: str, points: Any) -> np.ndarray | None:
    """The caller's points as a flat float64 array (None: a NULL pointer)."""
    if points is None:
        return None
    return convert.numeric_array(call, points, "control points").reshape(-1)


def _packed(call: str, flat: np.ndarray, components: int, orders: tuple[int, ...],
            strides: tuple[int, ...]) -> np.ndarray:
    """The control points read from ``flat`` as C reads the caller's memory (point (i, j) starts at
    i * ustride + j * vstride), packed as float32 (orders..., components)."""
    index = np.arange(components)
    for axis, (order, stride) in enumerate(zip(orders, strides)):
        shape = [1] * (len(orders) + 1)
        shape[axis] = order
        index = index + (np.arange(order) * stride).reshape(shape)
    if index.size and (index.min() < 0 or index.max() >= flat.size):
        raise ValueError(f"{call}: the orders and strides read {index.max() + 1} values, "
                         f"points holds {flat.size}")
    with np.errstate(over="ignore"):  # beyond float32's range GL holds infinity
        return flat[index].astype(np.float32)


Map1Arguments = tuple[Any, float, float, int, int, "np.ndarray | None"]


def _map1_arguments(call: str, args: tuple[Any, ...]) -> Map1Arguments:
    """(target, u1, u2, stride, order, flat points) from PyOpenGL's form or the C form."""
    if len(args) == 4:
        target, u1, u2, points = args
        array = convert.numeric_array(call, points, "control points")
        if array.ndim < 2:
            raise ValueError(f"{call}(target, u1, u2, points): points must be shaped (order, stride), "
                             f"got shape {array.shape}")
        order, stride = array.shape[:2]
        flat: np.ndarray | None = array.reshape(-1)
    elif len(args) == 6:
        target, u1, u2, stride, order, points = args
        stride, order = convert.integer(call, stride), convert.integer(call, order)
        flat = _points_array(call, points)
    else:
        raise TypeError(f"{call} takes (target, u1, u2, points) or (target, u1, u2, stride, order, points), "
                        f"got {len(args)} arguments")
    u1, u2 = (convert.as_gl_float(convert.scalar(call, u)) for u in (u1, u2))
    return target, u1, u2, int(stride), int(order), flat


def _map2_arguments(call: str, args: tuple[Any, ...]) -> tuple[Any, tuple[float, ...], tuple[int, int],
                                                                tuple[int, int], np.ndarray | None]:
    """(target, (u1, u2, v1, v2), (ustride, vstride), (uorder, vorder), flat points)."""
    if len(args) == 6:
        target, u1, u2, v1, v2, points = args
        array = convert.numeric_array(call, points, "control points")
        if array.ndim < 3:
            raise ValueError(f"{call}(target, u1, u2, v1, v2, points): points must be shaped "
                             f"(uorder, vorder, vstride), got shape {array.shape}")
        uorder, vorder, vstride = array.shape[:3]
        strides, orders = (vstride * vorder, vstride), (uorder, vorder)
        flat: np.ndarray | None = array.reshape(-1)
    elif len(args) == 10:
        target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points = args
        strides = (convert.integer(call, ustride), convert.integer(call, vstride))
        orders = (convert.integer(call, uorder), convert.integer(call, vorder))
        flat = _points_array(call, points)
    else:
        raise TypeError(f"{call} takes (target, u1, u2, v1, v2, points) or (target, u1, u2, ustride, uorder, "
                        f"v1, v2, vstride, vorder, points), got {len(args)} arguments")
    domain = tuple(convert.as_gl_float(convert.scalar(call, x)) for x in (u1, u2, v1, v2))
    return target, domain, (int(strides[0]), int(strides[1])), (int(orders[0]), int(orders[1])), flat


def _components(target: Any) -> int:
    """Values per control point of any glMap target, 0 for other values (Mesa checks this before
    whether the target has the call's dimension)."""
    spec = MAP_TARGETS.get(target)
    return spec.components if spec is not None else 0


def _check_order(call: str, order: int) -> None:
    if not 1 <= order <= MAX_EVAL_ORDER:
        raise invalid_value(f"{call}: order {order} is not in [1, {MAX_EVAL_ORDER}]")


def _check_texture_unit(call: str, ctx: Context) -> None:
    if getattr(ctx, "active_texture", 0) != 0:  # GL 2.1 section 5.1: maps belong to unit 0
        raise invalid_operation(f"{call}: the active texture unit is not GL_TEXTURE0")


def _map1(call: str, ctx: Context, args: tuple[Any, ...]) -> None:
    target, u1, u2, stride, order, flat = _map1_arguments(call, args)
    if u1 == u2:
        raise invalid_value(f"{call}: u1 == u2 ({u1})")
    _check_order(call, order)
    if flat is None:
        raise invalid_value(f"{call}: no control points")
    k = _components(target)
    if k == 0:
        raise invalid_enum(f"{target!r} is not a glMap1 target")
    if stride < k:
        raise invalid_value(f"{call}: stride {stride} is less than the target's {k} components")
    _check_texture_unit(call, ctx)
    if target not in MAP1_TARGETS:
        raise invalid_enum(f"{target!r} is not a glMap1 target")
    points = _packed(call, flat, k, (order,), (stride,))
    ctx.eval_maps = ctx.eval_maps.with_map(convert.named(target, MAP1_TARGETS), Map.make(points, (u1, u2)))


def _map2(call: str, ctx: Context, args: tuple[Any, ...]) -> None:
    target, domain, strides, orders, flat = _map2_arguments(call, args)
    u1, u2, v1, v2 = domain
    if u1 == u2:
        raise invalid_value(f"{call}: u1 == u2 ({u1})")
    if v1 == v2:
        raise invalid_value(f"{call}: v1 == v2 ({v1})")
    _check_order(call, orders[0])
    _check_order(call, orders[1])
    k = _components(target)
    if k == 0:
        raise invalid_enum(f"{target!r} is not a glMap2 target")
    if strides[0] < k or strides[1] < k:
        raise invalid_value(f"{call}: strides {strides} are less than the target's {k} components")
    _check_texture_unit(call, ctx)
    if target not in MAP2_TARGETS:
        raise invalid_enum(f"{target!r} is not a glMap2 target")
    if flat is None:
        raise invalid_value(f"{call}: no control points")
    points = _packed(call, flat, k, orders, strides)
    ctx.eval_maps = ctx.eval_maps.with_map(convert.named(target, MAP2_TARGETS), Map.make(points, domain))


def _recorded_map1(call: str) -> Callable[[tuple[Any, ...]], tuple[Any, ...]]:
    """What a display list keeps of glMap1: the points packed at compile time, with stride = the
    target's components (Mesa's save_Map1f; a target it does not know keeps no points)."""

    def record(args: tuple[Any, ...]) -> tuple[Any, ...]:
        target, u1, u2, stride, order, flat = _map1_arguments(call, args)
        k = _components(target)
        if k == 0 or flat is None or not 1 <= order <= MAX_EVAL_ORDER:
            return (target, u1, u2, k, order, None)
        return (target, u1, u2, k, order, _packed(call, flat, k, (order,), (stride,)))

    return record


def _recorded_map2(call: str) -> Callable[[tuple[Any, ...]], tuple[Any, ...]]:
    """As :func:`_recorded_map1`, for glMap2 (strides k * vorder and k, Mesa's save_Map2f)."""

    def record(args: tuple[Any, ...]) -> tuple[Any, ...]:
        target, (u1, u2, v1, v2), strides, (uorder, vorder), flat = _map2_arguments(call, args)
        k = _components(target)
        valid = all(1 <= order <= MAX_EVAL_ORDER for order in (uorder, vorder))
        readable = k and valid and flat is not None
        points = _packed(call, flat, k, (uorder, vorder), strides) if readable else None
        return (target, u1, u2, k * vorder, uorder, v1, v2, k, vorder, points)

    return record


def _map_function(name: str, dimensions: int) -> Callable[..., None]:
    run = _map1 if dimensions == 1 else _map2

    def impl(ctx: Context, *args: Any) -> None:
        run(name, ctx, args)

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = (f"Define a {dimensions}D evaluator map: PyOpenGL's (target, u1, u2, "
                    f"{'v1, v2, ' * (dimensions == 2)}points) or the C form with strides and orders.")
    record = (_recorded_map1 if dimensions == 1 else _recorded_map2)(name)
    return entry_point(record=record)(impl)


glMap1f = _map_function("glMap1f", 1)
glMap1d = _map_function("glMap1d", 1)
glMap2f = _map_function("glMap2f", 2)
glMap2d = _map_function("glMap2d", 2)


# --- glMapGrid ---------------------------------------------------------------------------------------

def _segments(call: str, value: Any, which: str) -> int:
    count = convert.integer(call, value)
    if count < 1:
        raise invalid_value(f"{call}: {which} = {count} segments (at least 1)")
    return count


def _float(call: str, value: Any) -> float:
    return convert.as_gl_float(convert.scalar(call, value))


def _grid1(name: str) -> Callable[..., None]:
    def impl(ctx: Context, un: Any, u1: Any, u2: Any) -> None:
        segments = _segments(name, un, "un")
        ctx.eval_grid = ctx.eval_grid.with_grid1(segments, _float(name, u1), _float(name, u2))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "Define the grid glEvalMesh1 / glEvalPoint1 walk: un segments from u1 to u2."
    return entry_point()(impl)


def _grid2(name: str) -> Callable[..., None]:
    def impl(ctx: Context, un: Any, u1: Any, u2: Any, vn: Any, v1: Any, v2: Any) -> None:
        segments = (_segments(name, un, "un"), _segments(name, vn, "vn"))
        domain = tuple(_float(name, x) for x in (u1, u2, v1, v2))
        ctx.eval_grid = ctx.eval_grid.with_grid2(segments, domain)  # type: ignore[arg-type]

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = "Define the grid glEvalMesh2 / glEvalPoint2 walk: un x vn segments of [u1, u2] x [v1, v2]."
    return entry_point()(impl)


glMapGrid1f = _grid1("glMapGrid1f")
glMapGrid1d = _grid1("glMapGrid1d")
glMapGrid2f = _grid2("glMapGrid2f")
glMapGrid2d = _grid2("glMapGrid2d")


# --- evaluation ------------------------------------------------------------------------------------

def _active_maps(ctx: Context, dimensions: int) -> dict[str, Map]:
    """The map evaluated for each attribute: the enabled one of highest priority."""
    active = {}
    for attribute, targets in PRIORITIES[dimensions].items():
        enabled = next((t for t in targets if ctx.enabled[t]), None)
        if enabled is not None:
            active[attribute] = ctx.eval_maps[enabled]
    return active


def _padded(values: np.ndarray, attribute: str) -> np.ndarray:
    """Evaluated components completed with the attribute's defaults, as float64."""
    out = np.tile(np.asarray(PADDING[attribute], dtype=np.float64), (values.shape[0], 1))
    out[:, :values.shape[1]] = values
    return out


def evaluate(ctx: Context, u: np.ndarray, v: np.ndarray | None = None) -> dict[str, np.ndarray] | None:
    """The attributes the enabled maps give at parameters ``u`` (1D) or (``u``, ``v``) (2D), each
    (N, 4) (normals (N, 3)) float64; None when no vertex map is enabled (nothing is generated)."""
    dimensions = 1 if v is None else 2
    maps = _active_maps(ctx, dimensions)
    position = maps.pop("position", None)
    if position is None:
        return None
    out = {}
    for attribute, bezier in maps.items():
        if v is None:
            values = arithmetic.evaluate_curve(bezier, u)
        else:
            values, _ = arithmetic.evaluate_surface(bezier, u, v)
        out[attribute] = _padded(values, attribute)
    if v is None:
        out["position"] = _padded(arithmetic.evaluate_curve(position, u), "position")
    else:
        # GL_AUTO_NORMAL's normal replaces the normal map's (Mesa evaluates it last).
        auto_normal = bool(ctx.enabled[gl.GL_AUTO_NORMAL])
        points, normals = arithmetic.evaluate_surface(position, u, v, with_normal=auto_normal)
        out["position"] = _padded(points, "position")
        if normals is not None:
            out["normal"] = normals.astype(np.float64)
    return out


def _eval_coord(ctx: Context, u: float, v: float | None = None) -> None:
    """glEvalCoord: a vertex with the evaluated attributes, inside glBegin/glEnd only (outside,
    like glVertex, it draws nothing)."""
    if ctx.immediate is None:
        return
    evaluated = evaluate(ctx, np.array([u], np.float32), None if v is None else np.array([v], np.float32))
    if evaluated is None:
        return
    position = tuple(float(x) for x in evaluated.pop("position")[0])
    attributes = {name: tuple(float(x) for x in values[0]) for name, values in evaluated.items()}
    ctx.immediate.add_vertex(position, ctx.current._replace(**attributes))  # type: ignore[arg-type]


def _coord_function(name: str, size: int, vector_form: bool) -> Callable[..., None]:
    def impl(ctx: Context, *args: Any) -> None:
        values = convert.components(name, args, size, vector_form)
        _eval_coord(ctx, *(convert.as_gl_float(x) for x in values))

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = f"Evaluate the enabled {size}D maps at {'(u, v)' if size == 2 else 'u'} (a vertex)."
    return entry_point(inside_begin=True)(impl)


glEvalCoord1f = _coord_function("glEvalCoord1f", 1, False)
glEvalCoord1d = _coord_function("glEvalCoord1d", 1, False)
glEvalCoord1fv = _coord_function("glEvalCoord1fv", 1, True)
glEvalCoord1dv = _coord_function("glEvalCoord1dv", 1, True)
glEvalCoord2f = _coord_function("glEvalCoord2f", 2, False)
glEvalCoord2d = _coord_function("glEvalCoord2d", 2, False)
glEvalCoord2fv = _coord_function("glEvalCoord2fv", 2, True)
glEvalCoord2dv = _coord_function("glEvalCoord2dv", 2, True)

def _grid_point(index: int, segments: int, low: float, high: float) -> float:
    """Grid parameter ``index`` as Mesa's glEvalPoint computes it: i * ((high - low) / n) + low."""
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        step = F32(F32(F32(high) - F32(low)) / F32(segments))
        return float(F32(F32(F32(index) * step) + F32(low)))


@entry_point(inside_begin=True)
def glEvalPoint1(ctx: Context, i: int) -> None:
    """glEvalCoord1 at point ``i`` of the glMapGrid1 grid."""
    grid = ctx.eval_grid
    _eval_coord(ctx, _grid_point(convert.integer("glEvalPoint1", i), grid.segments1, *grid.domain1))


@entry_point(inside_begin=True)
def glEvalPoint2(ctx: Context, i: int, j: int) -> None:
    """glEvalCoord2 at point (``i``, ``j``) of the glMapGrid2 grid."""
    grid = ctx.eval_grid
    u1, u2, v1, v2 = grid.domain2
    u = _grid_point(convert.integer("glEvalPoint2", i), grid.segments2[0], u1, u2)
    _eval_coord(ctx, u, _grid_point(convert.integer("glEvalPoint2", j), grid.segments2[1], v1, v2))


def _step(segments: int, low: float, high: float) -> float:
    """Mesa's MapGrid du: (high - low) / n in float32."""
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        return float(F32(F32(F32(high) - F32(low)) / F32(segments)))


def _draw(ctx: Context, mode: int, evaluated: dict[str, np.ndarray], index: np.ndarray,
          runs: tuple[tuple[int, int, int], ...] = ()) -> None:
    """The primitive of glEvalMesh of the evaluated vertices ``index`` (with ``runs``: the several
    polygon primitives (mode, first, count) they make, drawn as one batch, each as drawn alone);
    attributes no map gives take the current values."""
    if index.size == 0:
        return
    current = ctx.current
    count = index.size

    def column(name: str, value: tuple[float, ...]) -> np.ndarray:
        if name in evaluated:
            return evaluated[name][index]
        return np.broadcast_to(np.asarray(value, dtype=np.float64), (count, len(value))).copy()

    batch = VertexBatch(
        mode=mode, positions=evaluated["position"][index], normals=column("normal", current.normal),
        colors=column("color", current.color), texcoords=column("texture_coords", current.texture_coords),
        edge_flags=np.full(count, bool(current.edge_flag)), runs=runs)
    draw_batch(ctx, batch)
    if ctx.enabled[gl.GL_COLOR_MATERIAL]:
        ctx.apply_color_material()  # as glEnd does


@entry_point()
def glEvalMesh1(ctx: Context, mode: int, i1: int, i2: int) -> None:
    """Evaluate the 1D grid points i1..i2 as GL_POINTS (GL_POINT) or one GL_LINE_STRIP (GL_LINE)."""
    if mode not in MESH1_MODES:
        raise invalid_enum(f"glEvalMesh1: {mode!r} is not GL_POINT or GL_LINE")
    first, last = convert.integer("glEvalMesh1", i1), convert.integer("glEvalMesh1", i2)
    grid = ctx.eval_grid
    u1, u2 = grid.domain1
    u = arithmetic.grid_parameters(u1, _step(grid.segments1, u1, u2), first, last)
    evaluated = evaluate(ctx, u) if u.size else None
    if evaluated is not None:
        _draw(ctx, MESH1_MODES[convert.named(mode, MESH1_MODES)], evaluated, np.arange(u.size))


@entry_point()
def glEvalMesh2(ctx: Context, mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
    """Evaluate the 2D grid points (i1..i2) x (j1..j2): GL_POINT, GL_LINE (rows then columns, each
    a line strip) or GL_FILL (one triangle strip per row, as Mesa's vbo_exec_EvalMesh2)."""
    if mode not in MESH2_MODES:
        raise invalid_enum(f"glEvalMesh2: {mode!r} is not GL_POINT, GL_LINE or GL_FILL")
    name = "glEvalMesh2"
    i1, i2, j1, j2 = (convert.integer(name, x) for x in (i1, i2, j1, j2))
    grid = ctx.eval_grid
    u1, u2, v1, v2 = grid.domain2
    u = arithmetic.grid_parameters(u1, _step(grid.segments2[0], u1, u2), i1, i2)
    v = arithmetic.grid_parameters(v1, _step(grid.segments2[1], v1, v2), j1, j2)
    if u.size == 0 or v.size == 0:
        return
    # Every grid point once: point (i, j) is row j, column i of the flattened grid.
    evaluated = evaluate(ctx, np.tile(u, v.size), np.repeat(v, u.size))
    if evaluated is None:
        return
    grid_index = np.arange(u.size * v.size).reshape(v.size, u.size)
    if mode == gl.GL_POINT:
        _draw(ctx, gl.GL_POINTS, evaluated, grid_index.reshape(-1))
    elif mode == gl.GL_LINE:
        for row in grid_index:
            _draw(ctx, gl.GL_LINE_STRIP, evaluated, row)
        for column in grid_index.T:
            _draw(ctx, gl.GL_LINE_STRIP, evaluated, column)
    elif v.size > 1:
        # One triangle strip per row: (u_i, v_j), (u_i, v_j+1), (u_i+1, v_j), ...
        strips = np.stack([grid_index[:-1], grid_index[1:]], axis=2).reshape(-1)
        length = 2 * u.size
        runs = tuple((gl.GL_TRIANGLE_STRIP, j * length, length) for j in range(v.size - 1))
        _draw(ctx, gl.GL_TRIANGLE_STRIP, evaluated, strips, runs)


# --- glGetMap ------------------------------------------------------------------------------------

def _map_values(target: Any, query: Any, ctx: Context) -> np.ndarray:
    spec = MAP_TARGETS.get(target)
    if spec is None:
        raise invalid_enum(f"{target!r} is not a map target")
    if query not in QUERY_NAMES:
        raise invalid_enum(f"{query!r} is not GL_COEFF, GL_ORDER or GL_DOMAIN")
    bezier = ctx.eval_maps[convert.named(target, MAP_TARGETS)]
    if query == gl.GL_COEFF:
        return bezier.points.reshape(-1).astype(np.float64)
    if query == gl.GL_ORDER:
        return np.array(bezier.order, dtype=np.float64)
    return np.array(bezier.domain, dtype=np.float64)


def _fill(call: str, out: Any, values: np.ndarray) -> None:
    """Write ``values`` into the caller's buffer (a numpy array, ctypes array or list)."""
    if isinstance(out, np.ndarray):
        flat = out.reshape(-1)
        if flat.size < values.size:
            raise ValueError(f"{call}: the output holds {flat.size} values, {values.size} are returned")
        if not np.shares_memory(flat, out):
            raise ValueError(f"{call}: the output array must be contiguous")
        flat[:values.size] = values.astype(out.dtype)
        return
    if isinstance(out, (ctypes.Array, list)):
        if len(out) < values.size:
            raise ValueError(f"{call}: the output holds {len(out)} values, {values.size} are returned")
        for i, value in enumerate(values.tolist()):
            out[i] = value
        return
    raise TypeError(f"{call}: the output must be a numpy array, ctypes array or list, "
                    f"got {type(out).__name__}")


def _get_map(name: str, dtype: type,
             to_output: Callable[[np.ndarray, Any], np.ndarray]) -> Callable[..., Any]:
    def impl(ctx: Context, target: int, query: int, v: Any = None) -> Any:
        values = to_output(_map_values(target, query, ctx), query)
        if v is not None:
            _fill(name, v, values)
            return None
        values = values.astype(dtype)
        return values[0] if values.size == 1 else values

    impl.__name__ = impl.__qualname__ = name
    impl.__doc__ = ("A map's GL_COEFF (control points), GL_ORDER or GL_DOMAIN: written into ``v`` as "
                    "PyOpenGL does, or returned when ``v`` is omitted.")
    return entry_point(listable=False)(impl)


def _as_integers(values: np.ndarray, query: Any) -> np.ndarray:
    """glGetMapiv: orders as they are; control points and domains as Mesa converts them: C's
    lroundf (half away from zero, to a 64-bit long) stored in a GLint (the low 32 bits). Beyond the
    long's range and for NaN, lroundf gives LONG_MIN on x86, whose low 32 bits are 0."""
    if query == gl.GL_ORDER:
        return values.astype(np.int64)
    v = values.astype(np.float32).astype(np.float64)
    rounded = np.where(v >= 0, np.floor(v + 0.5), np.ceil(v - 0.5))
    fits = np.isfinite(rounded) & (np.abs(rounded) < 2.0**63)
    longs = np.where(fits, rounded, 0.0).astype(np.int64)
    return (longs & 0xFFFFFFFF).astype(np.uint32).view(np.int32).astype(np.int64)


glGetMapfv = _get_map("glGetMapfv", np.float32, lambda values, query: values.astype(np.float32))
glGetMapdv = _get_map("glGetMapdv", np.float64, lambda values, query: values)
glGetMapiv = _get_map("glGetMapiv", np.int32, _as_integers)


# --- glGet ------------------------------------------------------------------------------------------

QUERIES: dict[int, tuple[Reader, str]] = {
    gl.GL_MAX_EVAL_ORDER: (lambda c: MAX_EVAL_ORDER, "exact"),
    gl.GL_MAP1_GRID_DOMAIN: (lambda c: c.eval_grid.domain1, "rounded"),
    gl.GL_MAP1_GRID_SEGMENTS: (lambda c: c.eval_grid.segments1, "exact"),
    gl.GL_MAP2_GRID_DOMAIN: (lambda c: c.eval_grid.domain2, "rounded"),
    gl.GL_MAP2_GRID_SEGMENTS: (lambda c: c.eval_grid.segments2, "exact"),
}
