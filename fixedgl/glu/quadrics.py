"""GLU quadrics: spheres, cylinders (and cones), disks and partial disks.

A reimplementation of SGI's ``quad.c`` (the libGLU Mesa ships as ``libGLU.so.1``) that makes the
same GL calls in the same order: the same glBegin modes, vertex order, normals (GLU_SMOOTH and
the GLU_FLAT face normals), texture coordinates and glNormal3f/glTexCoord2f/glVertex3f calls.
The arithmetic is libGLU's too. libGLU keeps its sine/cosine tables and most intermediates in
``GLfloat``: angles are rounded to float32, their sine and cosine taken in double precision and
rounded to float32, and products such as ``radius * sin`` are float32 products. Each step is
reproduced with :func:`_f` (round a double to float32); sums and products of float32 values are
formed in float64 and rounded once, which gives exactly the float32 result. The values passed to
GL are therefore bit-identical to libGLU's (checked against the real library by
``compat_tests/test_glu_quadrics.py``).

libGLU's quirks are kept: GLU_INSIDE negates only the x and y of a cylinder's normals (the
normals of a cone drawn inside keep their z, so they are not perpendicular to its surface);
gluPartialDisk turns a sweep below -360 degrees into +360; the sphere's GLU_SILHOUETTE is its
GLU_LINE; the sphere's GLU_FLAT normals are issued once per face, before the face's last vertex,
so the first vertices of each strip or fan keep whatever normal was current before.

Known differences, where libGLU reads memory it never wrote (its output there is not defined):

* GLU_FLAT normals with GLU_POINT (sphere, cylinder) or GLU_SILHOUETTE (sphere; the cylinder's
  lines along its length) use libGLU's vertex-normal table, which it fills only for GLU_SMOOTH
  and GLU_LINE. fixedgl fills it in every case, so these normals are the GLU_SMOOTH ones.
* gluSphere with GLU_SMOOTH, GLU_FILL and no texture coordinates sets the normal of the lower
  pole from the slice table at index ``stacks``; libGLU filled that entry only if
  ``stacks <= slices`` (otherwise it multiplies whatever that memory holds by sin(pi) ~ -8.7e-8).
  fixedgl continues the table periodically, so that normal's x and y stay of the order of 1e-7.

Errors follow libGLU: invalid arguments (e.g. ``slices < 2``) draw nothing and call the
quadric's GLU_ERROR callback, if one is set with :func:`gluQuadricCallback`, with
GLU_INVALID_VALUE (GLU_INVALID_ENUM for a bad enum in a gluQuadric* setter). Slices (and the
sphere's stacks) are clamped to 239 as libGLU's caches are. GL errors (a quadric drawn between
glBegin and glEnd, say) are GL's and reported by GL.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.glu import constants as glu
from fixedgl.glu import target

CACHE_SIZE = 240  # libGLU's table size: slices (and sphere stacks) are clamped to CACHE_SIZE - 1
PI = math.pi


class GLUQuadric:
    """A quadric object: how gluSphere & co. draw (normals, orientation, style, texcoords)."""

    def __init__(self) -> None:
        self.normals: int = glu.GLU_SMOOTH
        self.texture: bool = False
        self.orientation: int = glu.GLU_OUTSIDE
        self.draw_style: int = glu.GLU_FILL
        self.error_callback: Callable[[int], Any] | None = None
        self.deleted = False

    def __repr__(self) -> str:
        state = "deleted" if self.deleted else (
            f"normals={self.normals!r}, texture={self.texture}, orientation={self.orientation!r}, "
            f"draw_style={self.draw_style!r}")
        return f"<GLUQuadric {state}>"

    def error(self, code: int) -> None:
        """Report a GLU error as libGLU does: to the GLU_ERROR callback, if any."""
        if self.error_callback is not None:
            self.error_callback(int(code))


GLUquadric = GLUQuadric  # PyOpenGL exports both spellings


def _quadric(call: str, quad: Any) -> GLUQuadric:
    if not isinstance(quad, GLUQuadric):
        raise TypeError(f"{call}: expected a quadric from gluNewQuadric, got {quad!r}")
    if quad.deleted:
        raise ValueError(f"{call}: the quadric was deleted with gluDeleteQuadric")
    return quad


def gluNewQuadric() -> GLUQuadric:
    """A new quadric: GLU_SMOOTH normals, GLU_OUTSIDE, GLU_FILL, no texture coordinates."""
    return GLUQuadric()


def gluDeleteQuadric(quad: Any) -> None:
    """Delete ``quad``; using it afterwards raises ``ValueError`` (C would use freed memory)."""
    _quadric("gluDeleteQuadric", quad).deleted = True


def gluQuadricCallback(quad: Any, which: int = glu.GLU_ERROR, function: Callable[[int], Any] | None = None
                       ) -> Callable[[int], Any] | None:
    """Set the GLU_ERROR callback (called with the GLU error code); ``None`` removes it.

    GLU_ERROR is the only callback; another ``which`` raises ``ValueError``, as in PyOpenGL.
    """
    quadric = _quadric("gluQuadricCallback", quad)
    if which != glu.GLU_ERROR:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"gluQuadricCallback: expected a callable, got {function!r}")
    quadric.error_callback = function
    return function


def _set_enum(call: str, quad: Any, value: Any, choices: tuple[int, ...], attribute: str) -> None:
    quadric = _quadric(call, quad)
    value = convert.integer(call, value)
    if value not in choices:
        quadric.error(glu.GLU_INVALID_ENUM)
        return
    setattr(quadric, attribute, convert.named(value, choices))


def gluQuadricNormals(quad: Any, normal: int) -> None:
    """GLU_NONE (no normals), GLU_FLAT (one per face) or GLU_SMOOTH (one per vertex)."""
    _set_enum("gluQuadricNormals", quad, normal, (glu.GLU_SMOOTH, glu.GLU_FLAT, glu.GLU_NONE),
              "normals")


def gluQuadricOrientation(quad: Any, orientation: int) -> None:
    """GLU_OUTSIDE (normals point outwards) or GLU_INSIDE (inwards, with reversed winding)."""
    _set_enum("gluQuadricOrientation", quad, orientation, (glu.GLU_OUTSIDE, glu.GLU_INSIDE),
              "orientation")


def gluQuadricDrawStyle(quad: Any, draw: int) -> None:
    """GLU_FILL, GLU_LINE, GLU_SILHOUETTE (outline edges only) or GLU_POINT."""
    _set_enum("gluQuadricDrawStyle", quad, draw,
              (glu.GLU_POINT, glu.GLU_LINE, glu.GLU_FILL, glu.GLU_SILHOUETTE), "draw_style")


def gluQuadricTexture(quad: Any, texture: Any) -> None:
    """Whether to generate texture coordinates (a GLboolean)."""
    _quadric("gluQuadricTexture", quad).texture = convert.integer("gluQuadricTexture", texture) != 0


# --- float32 arithmetic as libGLU does it --------------------------------------------------------

def _f(x: float) -> float:
    """``x`` rounded to float32 (C's conversion of a double to GLfloat), as a Python float."""
    return float(np.float32(x))


def _fdiv(a: int, b: int) -> float:
    """``(float) a / b`` for C ints: both operands converted to float, a float32 quotient."""
    return _f(_f(a) / _f(b))


def _sin(angle: float) -> float:
    """``(GLfloat) sin(angle)``: the double sine of a float angle, rounded to float32."""
    return _f(math.sin(angle)) if math.isfinite(angle) else math.nan


def _cos(angle: float) -> float:
    return _f(math.cos(angle)) if math.isfinite(angle) else math.nan


def _slice_angle(i: float, slices: int) -> float:
    """``angle = 2 * PI * i / slices`` stored in a GLfloat."""
    return _f(2 * PI * i / slices)


def _arguments(call: str, quad: Any, doubles: tuple[Any, ...], ints: tuple[Any, ...]
               ) -> tuple[GLUQuadric, list[float], list[int]]:
    quadric = _quadric(call, quad)
    return (quadric, [convert.scalar(call, v) for v in doubles],
            [convert.integer(call, v) for v in ints])


class _Calls:
    """The GL entry points one quadric draws with, looked up once per GLU call."""

    def __init__(self, quadric: GLUQuadric) -> None:
        module = target()
        self.begin = module.glBegin
        self.end = module.glEnd
        self.vertex = module.glVertex3f
        self.normal = module.glNormal3f
        self.texcoord = module.glTexCoord2f if quadric.texture else None


# --- gluCylinder ---------------------------------------------------------------------------------

def gluCylinder(quad: Any, base: float, top: float, height: float, slices: int, stacks: int) -> None:
    """A cylinder (a cone if one radius is 0) along +z from z = 0 to z = ``height``.

    ``slices`` subdivisions around z (from +y, clockwise seen from +z), ``stacks`` along it.
    Texture s runs 1 to 0 around, t 0 to 1 along z.
    """
    quadric, (base, top, height), (slices, stacks) = _arguments(
        "gluCylinder", quad, (base, top, height), (slices, stacks))
    with np.errstate(all="ignore"):
        _cylinder(quadric, base, top, height, slices, stacks)


def _cylinder(q: GLUQuadric, base: float, top: float, height: float, slices: int, stacks: int) -> None:
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        q.error(glu.GLU_INVALID_VALUE)
        return
    delta_radius = _f(base - top)
    length = _f(math.sqrt(_f(delta_radius * delta_radius) + height * height))
    if length == 0.0:
        q.error(glu.GLU_INVALID_VALUE)
        return
    z_normal = _f(delta_radius / length)
    xy_ratio = _f(height / length)
    if q.orientation == glu.GLU_INSIDE:
        xy_ratio = -xy_ratio

    # Vertex directions, vertex normals (cache 2) and face normals (cache 3, half a slice back).
    sin1, cos1, sin2, cos2, sin3, cos3 = ([0.0] * (slices + 1) for _ in range(6))
    for i in range(slices):
        angle = _slice_angle(i, slices)
        sin2[i], cos2[i] = _f(xy_ratio * math.sin(angle)), _f(xy_ratio * math.cos(angle))
        sin1[i], cos1[i] = _sin(angle), _cos(angle)
        angle = _slice_angle(i - 0.5, slices)
        sin3[i], cos3[i] = _f(xy_ratio * math.sin(angle)), _f(xy_ratio * math.cos(angle))
    for cache in (sin1, cos1, sin2, cos2, sin3, cos3):
        cache[slices] = cache[0]

    calls = _Calls(q)
    normal, vertex, texcoord = calls.normal, calls.vertex, calls.texcoord
    flat, smooth = q.normals == glu.GLU_FLAT, q.normals == glu.GLU_SMOOTH

    def ring(j: int) -> tuple[float, float]:
        """z and radius of the ring ``j`` (of ``stacks + 1``)."""
        return _f(j * height / stacks), _f(base - _f(delta_radius * _fdiv(j, stacks)))

    def s_coord(i: int) -> float:
        return _f(1 - _fdiv(i, slices))

    def point(i: int, j: int, radius: float, z: float) -> None:
        if texcoord:
            texcoord(s_coord(i), _fdiv(j, stacks))
        vertex(_f(radius * sin1[i]), _f(radius * cos1[i]), z)

    def face_normal(i: int) -> None:
        if flat:
            normal(sin3[i], cos3[i], z_normal)
        elif smooth:
            normal(sin2[i], cos2[i], z_normal)

    def circle(j: int) -> None:
        z, radius = ring(j)
        calls.begin(gl.GL_LINE_STRIP)
        for i in range(slices + 1):
            face_normal(i)
            point(i, j, radius, z)
        calls.end()

    style = q.draw_style
    if style == glu.GLU_FILL:
        for j in range(stacks):
            z_low, r_low = ring(j)
            z_high, r_high = ring(j + 1)
            calls.begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                face_normal(i)
                if q.orientation == glu.GLU_OUTSIDE:
                    point(i, j, r_low, z_low)
                    point(i, j + 1, r_high, z_high)
                else:
                    point(i, j + 1, r_high, z_high)
                    point(i, j, r_low, z_low)
            calls.end()
    elif style == glu.GLU_POINT:
        calls.begin(gl.GL_POINTS)
        for i in range(slices):
            if flat or smooth:
                normal(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                z, radius = ring(j)
                point(i, j, radius, z)
        calls.end()
    elif style in (glu.GLU_LINE, glu.GLU_SILHOUETTE):
        if style == glu.GLU_LINE:  # the inner rings, then everything the silhouette draws
            for j in range(1, stacks):
                circle(j)
        circle(0)
        circle(stacks)
        for i in range(slices):
            if flat or smooth:
                normal(sin2[i], cos2[i], 0.0)
            calls.begin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                z, radius = ring(j)
                point(i, j, radius, z)
            calls.end()


# --- gluDisk, gluPartialDisk ---------------------------------------------------------------------

def gluDisk(quad: Any, inner: float, outer: float, slices: int, loops: int) -> None:
    """A disk (an annulus if ``inner > 0``) in the z = 0 plane: gluPartialDisk from 0 to 360."""
    quadric, (inner, outer), (slices, loops) = _arguments(
        "gluDisk", quad, (inner, outer), (slices, loops))
    with np.errstate(all="ignore"):
        _partial_disk(quadric, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad: Any, inner: float, outer: float, slices: int, loops: int, start: float,
                   sweep: float) -> None:
    """A sector of a disk in z = 0 from ``start`` degrees (0 = +y, clockwise from +z) over ``sweep``.

    ``slices`` subdivisions around, ``loops`` concentric rings. Texture coordinates map the disk
    of radius ``outer`` onto the unit square (s along x, t along y).
    """
    quadric, (inner, outer, start, sweep), (slices, loops) = _arguments(
        "gluPartialDisk", quad, (inner, outer, start, sweep), (slices, loops))
    with np.errstate(all="ignore"):
        _partial_disk(quadric, inner, outer, slices, loops, start, sweep)


def _partial_disk(q: GLUQuadric, inner: float, outer: float, slices: int, loops: int, start: float,
                  sweep: float) -> None:
    slices = min(slices, CACHE_SIZE - 1)
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        q.error(glu.GLU_INVALID_VALUE)
        return
    if sweep < -360.0:  # sic: libGLU turns a sweep below -360 into a full turn
        sweep = 360.0
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1  # spokes (GLU_POINT, GLU_LINE)
    delta_radius = _f(outer - inner)

    angle_offset = _f(start / 180.0 * PI)
    sin1, cos1 = [0.0] * (slices + 1), [0.0] * (slices + 1)
    for i in range(slices + 1):
        angle = _f(angle_offset + ((PI * sweep) / 180.0) * i / slices)
        sin1[i], cos1[i] = _sin(angle), _cos(angle)
    if full:
        sin1[slices], cos1[slices] = sin1[0], cos1[0]

    calls = _Calls(q)
    vertex, texcoord = calls.vertex, calls.texcoord
    if q.normals in (glu.GLU_FLAT, glu.GLU_SMOOTH):
        calls.normal(0.0, 0.0, 1.0 if q.orientation == glu.GLU_OUTSIDE else -1.0)

    def radius_of(j: int) -> float:
        """The radius of ring ``j``; ring 0 is the outer edge, ring ``loops`` the inner one."""
        return _f(outer - _f(delta_radius * _fdiv(j, loops)))

    def tex_scale(radius: float) -> float:
        return _f(radius / outer / 2)

    def point(i: int, radius: float, scale: float) -> None:
        if texcoord:
            texcoord(_f(_f(scale * sin1[i]) + 0.5), _f(_f(scale * cos1[i]) + 0.5))
        vertex(_f(radius * sin1[i]), _f(radius * cos1[i]), 0.0)

    def spoke(i: int) -> None:
        for j in range(loops + 1):
            radius = radius_of(j)
            point(i, radius, tex_scale(radius) if texcoord else 0.0)

    def circle(j: int) -> None:
        radius = radius_of(j)
        scale = tex_scale(radius) if texcoord else 0.0
        calls.begin(gl.GL_LINE_STRIP)
        for i in range(slices + 1):
            point(i, radius, scale)
        calls.end()

    outside = q.orientation == glu.GLU_OUTSIDE
    style = q.draw_style
    if style == glu.GLU_FILL:
        finish = loops
        if inner == 0.0:  # the innermost ring is a fan around the centre
            finish = loops - 1
            calls.begin(gl.GL_TRIANGLE_FAN)
            if texcoord:
                texcoord(0.5, 0.5)
            vertex(0.0, 0.0, 0.0)
            r_low = _f(outer - _f(delta_radius * _fdiv(loops - 1, loops)))
            scale = tex_scale(r_low) if texcoord else 0.0
            for i in (range(slices, -1, -1) if outside else range(slices + 1)):
                point(i, r_low, scale)
            calls.end()
        for j in range(finish):
            r_low, r_high = radius_of(j), radius_of(j + 1)
            s_low, s_high = (tex_scale(r_low), tex_scale(r_high)) if texcoord else (0.0, 0.0)
            calls.begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    point(i, r_low, s_low)
                    point(i, r_high, s_high)
                else:
                    point(i, r_high, s_high)
                    point(i, r_low, s_low)
            calls.end()
    elif style == glu.GLU_POINT:
        calls.begin(gl.GL_POINTS)
        for i in range(slices2):
            spoke(i)
        calls.end()
    elif style == glu.GLU_LINE:
        if inner == outer:  # a single circle
            calls.begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if texcoord:
                    texcoord(_f(_f(sin1[i] / 2) + 0.5), _f(_f(cos1[i] / 2) + 0.5))
                vertex(_f(inner * sin1[i]), _f(inner * cos1[i]), 0.0)
            calls.end()
            return
        for j in range(loops + 1):
            circle(j)
        for i in range(slices2):
            calls.begin(gl.GL_LINE_STRIP)
            spoke(i)
            calls.end()
    elif style == glu.GLU_SILHOUETTE:
        if sweep < 360.0:  # the two straight edges
            for i in (0, slices):
                calls.begin(gl.GL_LINE_STRIP)
                spoke(i)
                calls.end()
        circle(0)
        if inner != outer:
            circle(loops)


# --- gluSphere -----------------------------------------------------------------------------------

def gluSphere(quad: Any, radius: float, slices: int, stacks: int) -> None:
    """A sphere centred on the origin: ``slices`` around z, ``stacks`` from +z (t = 1) to -z."""
    quadric, (radius,), (slices, stacks) = _arguments("gluSphere", quad, (radius,), (slices, stacks))
    with np.errstate(all="ignore"):
        _sphere(quadric, radius, slices, stacks)


def _sphere(q: GLUQuadric, radius: float, slices: int, stacks: int) -> None:
    slices = min(slices, CACHE_SIZE - 1)
    stacks = min(stacks, CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0.0:
        q.error(glu.GLU_INVALID_VALUE)
        return
    sign = 1.0 if q.orientation == glu.GLU_OUTSIDE else -1.0
    # "a" tables go around z (slices), "b" tables from the +z pole down (stacks). 1: vertices
    # (1b scaled by the radius), 2: vertex normals, 3: face normals (half a step back).
    size = max(slices, stacks) + 1
    sin1a, cos1a, sin3a, cos3a = ([0.0] * size for _ in range(4))
    for i in range(size):  # entries past `slices` only serve the lower pole's normal (see above)
        angle = _slice_angle(i, slices)
        sin1a[i], cos1a[i] = _sin(angle), _cos(angle)
        angle = _slice_angle(i - 0.5, slices)
        sin3a[i], cos3a[i] = _sin(angle), _cos(angle)
    for cache in (sin1a, cos1a, sin3a, cos3a):
        cache[slices] = cache[0]
    sin2a, cos2a = sin1a, cos1a
    sin1b, cos1b, sin2b, cos2b, sin3b, cos3b = ([0.0] * (stacks + 1) for _ in range(6))
    for j in range(stacks + 1):
        angle = _f(PI * j / stacks)
        sin2b[j], cos2b[j] = sign * _sin(angle), sign * _cos(angle)
        sin1b[j], cos1b[j] = _f(radius * math.sin(angle)), _f(radius * math.cos(angle))
        angle = _f(PI * (j - 0.5) / stacks)
        sin3b[j], cos3b[j] = sign * _sin(angle), sign * _cos(angle)
    sin1b[0] = sin1b[stacks] = 0.0  # "make sure it comes to a point"

    calls = _Calls(q)
    normal, vertex, texcoord = calls.normal, calls.vertex, calls.texcoord
    flat, smooth = q.normals == glu.GLU_FLAT, q.normals == glu.GLU_SMOOTH
    outside = q.orientation == glu.GLU_OUTSIDE

    def tex(i: int, j: int) -> None:
        if texcoord:
            texcoord(_f(1 - _fdiv(i, slices)), _f(1 - _fdiv(j, stacks)))

    style = q.draw_style
    if style == glu.GLU_FILL:
        start, finish = 0, stacks
        if not texcoord:  # the caps are fans (texture coordinates would differ per triangle)
            start, finish = 1, stacks - 1
            for pole in (0, stacks):
                ring = 1 if pole == 0 else stacks - 1
                ring_radius, z = sin1b[ring], cos1b[ring]
                if flat:
                    nxy, nz = sin3b[1 if pole == 0 else stacks], cos3b[1 if pole == 0 else stacks]
                elif smooth:
                    nxy, nz = sin2b[ring], cos2b[ring]
                    normal(_f(sin2a[pole] * sin2b[pole]), _f(cos2a[pole] * sin2b[pole]), cos2b[pole])
                calls.begin(gl.GL_TRIANGLE_FAN)
                vertex(0.0, 0.0, _f(radius) if pole == 0 else _f(-radius))
                # Seen from outside both fans wind counter-clockwise: the upper one runs
                # backwards around z. GLU_FLAT normals are per triangle, so they lag by one.
                backwards = (pole == 0) == outside
                for i in (range(slices, -1, -1) if backwards else range(slices + 1)):
                    if smooth:
                        normal(_f(sin2a[i] * nxy), _f(cos2a[i] * nxy), nz)
                    elif flat and backwards:
                        if i != slices:
                            normal(_f(sin3a[i + 1] * nxy), _f(cos3a[i + 1] * nxy), nz)
                    elif flat:
                        normal(_f(sin3a[i] * nxy), _f(cos3a[i] * nxy), nz)
                    vertex(_f(ring_radius * sin1a[i]), _f(ring_radius * cos1a[i]), z)
                calls.end()
        for j in range(start, finish):
            z_low, z_high = cos1b[j], cos1b[j + 1]
            r_low, r_high = sin1b[j], sin1b[j + 1]
            if flat:
                nxy2, nz2 = sin3b[j + 1], cos3b[j + 1]
            elif smooth:  # the first vertex of each pair is the upper one seen from outside
                first, second = (j + 1, j) if outside else (j, j + 1)
                nxy1, nz1 = sin2b[first], cos2b[first]
                nxy2, nz2 = sin2b[second], cos2b[second]
            calls.begin(gl.GL_QUAD_STRIP)
            for i in range(slices + 1):
                if smooth:
                    normal(_f(sin2a[i] * nxy1), _f(cos2a[i] * nxy1), nz1)
                if outside:
                    tex(i, j + 1)
                    vertex(_f(r_high * sin1a[i]), _f(r_high * cos1a[i]), z_high)
                else:
                    tex(i, j)
                    vertex(_f(r_low * sin1a[i]), _f(r_low * cos1a[i]), z_low)
                if smooth:
                    normal(_f(sin2a[i] * nxy2), _f(cos2a[i] * nxy2), nz2)
                elif flat:
                    normal(_f(sin3a[i] * nxy2), _f(cos3a[i] * nxy2), nz2)
                if outside:
                    tex(i, j)
                    vertex(_f(r_low * sin1a[i]), _f(r_low * cos1a[i]), z_low)
                else:
                    tex(i, j + 1)
                    vertex(_f(r_high * sin1a[i]), _f(r_high * cos1a[i]), z_high)
            calls.end()
    elif style == glu.GLU_POINT:
        calls.begin(gl.GL_POINTS)
        for j in range(stacks + 1):
            for i in range(slices):
                if flat or smooth:
                    normal(_f(sin2a[i] * sin2b[j]), _f(cos2a[i] * sin2b[j]), cos2b[j])
                tex(i, j)
                vertex(_f(sin1b[j] * sin1a[i]), _f(sin1b[j] * cos1a[i]), cos1b[j])
        calls.end()
    elif style in (glu.GLU_LINE, glu.GLU_SILHOUETTE):  # libGLU draws the silhouette as lines
        for j in range(1, stacks):  # parallels
            calls.begin(gl.GL_LINE_STRIP)
            for i in range(slices + 1):
                if flat:
                    normal(_f(sin3a[i] * sin2b[j]), _f(cos3a[i] * sin2b[j]), cos2b[j])
                elif smooth:
                    normal(_f(sin2a[i] * sin2b[j]), _f(cos2a[i] * sin2b[j]), cos2b[j])
                tex(i, j)
                vertex(_f(sin1b[j] * sin1a[i]), _f(sin1b[j] * cos1a[i]), cos1b[j])
            calls.end()
        for i in range(slices):  # meridians
            calls.begin(gl.GL_LINE_STRIP)
            for j in range(stacks + 1):
                if flat:
                    normal(_f(sin2a[i] * sin3b[j]), _f(cos2a[i] * sin3b[j]), cos3b[j])
                elif smooth:
                    normal(_f(sin2a[i] * sin2b[j]), _f(cos2a[i] * sin2b[j]), cos2b[j])
                tex(i, j)
                vertex(_f(sin1a[i] * sin1b[j]), _f(cos1a[i] * sin1b[j]), cos1b[j])
            calls.end()
