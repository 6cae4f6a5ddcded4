"""Feedback and selection captures that run alike on Mesa and on fixedgl, and their comparison.

A capture enters GL_FEEDBACK (or GL_SELECT), calls ``draw(gl)``, leaves the mode and returns what
GL wrote, raw: ``{"kind": "feedback", "type", "entered", "returned", "stream", "parsed"}`` or
``{"kind": "selection", "entered", "returned", "words", "parsed"}``. ``entered`` and ``returned``
are glRenderMode's values entering and leaving the mode (the float count, the hit count, or -1
on overflow); ``stream``/``words`` are the buffer's first ``returned`` values (all ``size`` of
them on overflow).

* Mesa (``OpenGL.GL`` on OSMesa): PyOpenGL's glRenderMode wrapper fails leaving these modes on
  OSMesa (docs/mesa-feedback.md section 11), so the raw entry points fill a ctypes buffer.
* fixedgl: PyOpenGL's API as it behaves with a working context (GLX, EGL): glFeedbackBuffer /
  glSelectBuffer return the buffer, glRenderMode(GL_RENDER) returns the parsed records or raises
  GLError GL_STACK_OVERFLOW. The count GL would return is recovered from the parsed records, and
  ``parsed`` says whether the records agree with the raw buffer (always True on Mesa).

:func:`compare_captures` is the scenes' ``compare``: token sequences, counts, hit-record
layouts and names exactly; floats with the tolerances below. Anything that is not a capture is
compared by :func:`compat_tests.mesa.differences`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from compat_tests.mesa import JSON, GLModule, differences

Draw = Callable[[GLModule], Any]

# Tolerances. Mesa runs the whole vertex pipeline in float32; fixedgl may use float64.
# Window x, y: 1e-3 pixels. A float32 ulp at 100 px is 7.6e-6, and the chain modelview ->
# projection -> divide -> viewport (-> clip-space lerp) is a few dozen ulps at most.
WINDOW_XY_TOL = 1e-3
# Window z lies in [0, 1] (glDepthRange): 1e-5 is ~100 float32 ulps near 1, room for a clipped
# vertex's divide by a small w, still far below any depth difference a test means.
WINDOW_Z_TOL = 1e-5
# Clip w (GL_4D_COLOR_TEXTURE), relative.
CLIP_W_REL_TOL = 1e-5
# Colors: lit colors of Mesa differ from a float64 evaluation by up to 1.1e-5 (llvmpipe's
# polynomial pow, REFERENCE.md section 3); 2e-5 is the bar the lighting tests use. Unlit colors
# are exact; a clipped vertex adds one float32 lerp (~1e-7).
COLOR_TOL = 2e-5
# Texture coordinates pass through unlit (exact in float32) plus one lerp when clipped.
TEXCOORD_TOL = 1e-6
# Hit-record depths are window z as unsigned ints: Mesa stores trunc(float32(z) * 2^32), the spec
# (2^32 - 1) * z; both are compared as z within 1e-6.
DEPTH_WORD_TOL = 1e-6 * 2.0**32

TOKENS = {
    0x0700: "PASS_THROUGH", 0x0701: "POINT", 0x0702: "LINE", 0x0703: "POLYGON",
    0x0704: "BITMAP", 0x0705: "DRAW_PIXEL", 0x0706: "COPY_PIXEL", 0x0707: "LINE_RESET",
}
PASS_THROUGH, POLYGON = 0x0700, 0x0703
VERTEX_COUNTS = {"POINT": 1, "BITMAP": 1, "DRAW_PIXEL": 1, "COPY_PIXEL": 1, "LINE": 2, "LINE_RESET": 2}
# Values per vertex, by feedback type: x y z w, r g b a (color), s t r q (texture).
VERTEX_FIELDS = {
    "GL_2D": ("x", "y"),
    "GL_3D": ("x", "y", "z"),
    "GL_3D_COLOR": ("x", "y", "z", "r", "g", "b", "a"),
    "GL_3D_COLOR_TEXTURE": ("x", "y", "z", "r", "g", "b", "a", "s", "t", "r_tex", "q"),
    "GL_4D_COLOR_TEXTURE": ("x", "y", "z", "w", "r", "g", "b", "a", "s", "t", "r_tex", "q"),
}
FIELD_TOLERANCE = {"x": WINDOW_XY_TOL, "y": WINDOW_XY_TOL, "z": WINDOW_Z_TOL, "r": COLOR_TOL,
                   "g": COLOR_TOL, "b": COLOR_TOL, "a": COLOR_TOL, "s": TEXCOORD_TOL,
                   "t": TEXCOORD_TOL, "r_tex": TEXCOORD_TOL, "q": TEXCOORD_TOL}
# How a vertex's fields are grouped in reports.
FIELD_GROUP = {"x": "window", "y": "window", "z": "window", "w": "window", "r": "color", "g": "color",
               "b": "color", "a": "color", "s": "texcoord", "t": "texcoord", "r_tex": "texcoord",
               "q": "texcoord"}
MAX_REPORTED = 16


def on_mesa(gl: GLModule) -> bool:
    return gl.__name__.startswith("OpenGL")


def _raw() -> Any:
    from OpenGL.raw.GL.VERSION import GL_1_0  # only ever called inside the Mesa runner

    return GL_1_0


def _overflowed(gl: GLModule, exc: Exception) -> bool:
    return getattr(exc, "err", None) == gl.GL_STACK_OVERFLOW


# --- feedback --------------------------------------------------------------------------------------

def feedback(gl: GLModule, draw: Draw, type: str = "GL_3D_COLOR", size: int = 4096) -> dict[str, JSON]:
    """Run ``draw`` in feedback mode with a ``size``-float buffer of ``type``: the raw stream."""
    kind = getattr(gl, type)
    if on_mesa(gl):
        import ctypes

        raw = _raw()
        buffer = (ctypes.c_float * size)()
        raw.glFeedbackBuffer(size, kind, buffer)
        entered = raw.glRenderMode(gl.GL_FEEDBACK)
        draw(gl)
        returned = raw.glRenderMode(gl.GL_RENDER)
        stream = [float(v) for v in buffer[:size if returned < 0 else returned]]
        parsed: JSON = True
    else:
        buffer = gl.glFeedbackBuffer(size, kind)
        entered = gl.glRenderMode(gl.GL_FEEDBACK)
        draw(gl)
        try:
            records = gl.glRenderMode(gl.GL_RENDER)
        except Exception as exc:
            if not _overflowed(gl, exc):
                raise
            returned, stream, parsed = -1, [float(v) for v in buffer[:size]], True
        else:
            from_records = serialize_feedback(records)
            returned = len(from_records)
            stream = [float(v) for v in buffer[:returned]]
            parsed = True if _float32_equal(from_records, stream) else (
                f"the parsed records {from_records} are not the buffer's values {stream}")
    return {"kind": "feedback", "type": type, "entered": int(entered), "returned": int(returned),
            "stream": stream, "parsed": parsed}


def serialize_feedback(records: Any) -> list[float]:
    """PyOpenGL-style parsed feedback records (``OpenGL.GL.feedback.parseFeedback``) as the raw
    float stream they were parsed from."""
    out: list[float] = []
    for record in records:
        token = int(record[0])
        out.append(float(token))
        if token == PASS_THROUGH:
            out.append(float(record[1]))
            continue
        vertices = record[1:]
        if token == POLYGON:
            out.append(float(len(vertices)))
        for vertex in vertices:
            for part in (vertex.vertex, vertex.color, vertex.texture):
                if part is not None:
                    out.extend(float(v) for v in part)
    return out


def _float32_equal(a: list[float], b: list[float]) -> bool:
    import numpy as np

    return len(a) == len(b) and bool(np.array_equal(np.float32(a), np.float32(b)))


def feedback_layout(stream: list[float], type: str) -> tuple[list[str], list[tuple[str, int, int]]]:
    """The records of a stream (``"POLYGON(3)"``, ``"LINE"``, ...; a record cut short by an
    overflow is marked ``"..."``) and, per value, (field, record index, vertex index); field is
    ``token``, ``count``, ``value`` (pass-through) or a vertex field of :data:`VERTEX_FIELDS`."""
    fields = VERTEX_FIELDS[type]
    records: list[str] = []
    labels: list[tuple[str, int, int]] = []
    i = 0
    while i < len(stream):
        record = len(records)
        value = stream[i]
        name = TOKENS.get(int(value)) if float(value).is_integer() else None
        labels.append(("token", record, -1))
        i += 1
        if name is None:
            records.append(f"?{value!r}")
            labels += [("unparsed", record, -1)] * (len(stream) - i)
            break
        label = name
        if name == "PASS_THROUGH":
            wanted = 1
            labels += [("value", record, -1)][:len(stream) - i]
        else:
            vertices = VERTEX_COUNTS.get(name)
            if vertices is None:  # POLYGON: a vertex count follows
                if i >= len(stream):
                    records.append(name + "...")
                    break
                vertices = int(stream[i])
                labels.append(("count", record, -1))
                i += 1
                label = f"{name}({vertices})"
            wanted = vertices * len(fields)
            labels += [(fields[k % len(fields)], record, k // len(fields))
                       for k in range(min(wanted, len(stream) - i))]
        records.append(label if i + wanted <= len(stream) else label + "...")
        i += wanted
    return records, labels


def compare_feedback_streams(mesa: list[float], fixed: list[float], type: str,
                             path: str = "stream") -> list[str]:
    """Tokens and counts exactly, then each value within its field's tolerance."""
    mesa_records, labels = feedback_layout(mesa, type)
    fixed_records, _ = feedback_layout(fixed, type)
    if mesa_records != fixed_records:
        first = next((k for k, (m, f) in enumerate(zip(mesa_records, fixed_records)) if m != f),
                     min(len(mesa_records), len(fixed_records)))
        return [f"{path}: the records differ from record #{first} on "
                f"({len(mesa_records)} in Mesa, {len(fixed_records)} in fixedgl):\n"
                f"    Mesa    {_window(mesa_records, first)}\n    fixedgl {_window(fixed_records, first)}\n"
                f"    Mesa's stream {_short(mesa)}\n    fixedgl's     {_short(fixed)}"]
    # Differences by (record, vertex, group): one line per differing position, color or texcoord.
    bad: dict[tuple[int, int, str], list[int]] = {}
    for i, (m, f, (field, record, vertex)) in enumerate(zip(mesa, fixed, labels)):
        if field == "w":
            tol = CLIP_W_REL_TOL * max(1.0, abs(m))
        else:
            tol = FIELD_TOLERANCE.get(field, 0.0)
        if not (abs(m - f) <= tol or (math.isnan(m) and math.isnan(f))):
            bad.setdefault((record, vertex, FIELD_GROUP.get(field, field)), []).append(i)
    found = []
    for record, vertex, group in bad:
        span = [k for k, label in enumerate(labels) if label[1:] == (record, vertex)
                and FIELD_GROUP.get(label[0], label[0]) == group]
        where = f"record #{record} {mesa_records[record]}" + (f" vertex {vertex}" if vertex >= 0 else "")
        found.append(f"{path}[{span[0]}:{span[-1] + 1}] ({where} {group}): Mesa {_values(mesa, span)}, "
                     f"fixedgl {_values(fixed, span)}")
    return _capped(found)


def _values(values: list[float], span: list[int]) -> str:
    shown = ", ".join(f"{values[k]:.7g}" for k in span)
    return f"({shown})" if len(span) > 1 else shown


def _window(records: list[str], at: int, before: int = 2, after: int = 4) -> str:
    start = max(0, at - before)
    shown = " ".join(records[start:at + after])
    return ("... " if start else "") + (shown or "(nothing)") + (" ..." if at + after < len(records) else "")


def _short(values: list[float], limit: int = 60) -> str:
    text = "[" + ", ".join(f"{v:.6g}" for v in values[:limit]) + ("" if len(values) <= limit else ", ...")
    return text + "]"


def _capped(found: list[str]) -> list[str]:
    if len(found) > MAX_REPORTED:
        return found[:MAX_REPORTED] + [f"... and {len(found) - MAX_REPORTED} more"]
    return found


# --- selection -------------------------------------------------------------------------------------

def selection(gl: GLModule, draw: Draw, size: int = 256) -> dict[str, JSON]:
    """Run ``draw`` in selection mode with a ``size``-word buffer: the raw hit records."""
    if on_mesa(gl):
        import ctypes

        raw = _raw()
        buffer = (ctypes.c_uint * size)()
        raw.glSelectBuffer(size, buffer)
        entered = raw.glRenderMode(gl.GL_SELECT)
        draw(gl)
        returned = raw.glRenderMode(gl.GL_RENDER)
        words = [int(v) for v in buffer[:size if returned < 0 else hit_words(list(buffer), returned)]]
        parsed: JSON = True
    else:
        buffer = gl.glSelectBuffer(size)
        entered = gl.glRenderMode(gl.GL_SELECT)
        draw(gl)
        try:
            records = gl.glRenderMode(gl.GL_RENDER)
        except Exception as exc:
            if not _overflowed(gl, exc):
                raise
            returned, words, parsed = -1, [int(v) for v in buffer[:size]], True
        else:
            returned = len(records)
            words = [int(v) for v in buffer[:hit_words([int(v) for v in buffer], returned)]]
            parsed = _records_match_words(records, words)
    return {"kind": "selection", "entered": int(entered), "returned": int(returned), "words": words,
            "parsed": parsed}


def hit_words(buffer: list[int], hits: int) -> int:
    """How many words ``hits`` hit records take at the start of ``buffer``."""
    i = 0
    for _ in range(hits):
        if i >= len(buffer):
            break
        i += 3 + int(buffer[i])
    return min(i, len(buffer))


def _records_match_words(records: Any, words: list[int]) -> JSON:
    """True if PyOpenGL-style hit records (``near``, ``far`` = word / (2^32 - 1), ``names``)
    say what the raw words say; else what differs."""
    i = 0
    for k, record in enumerate(records):
        count = words[i]
        near, far = (w / float(2**32 - 1) for w in words[i + 1:i + 3])
        names = words[i + 3:i + 3 + count]
        got = (float(record.near), float(record.far), [int(n) for n in record.names])
        if abs(got[0] - near) > 1e-9 or abs(got[1] - far) > 1e-9 or got[2] != names:
            return f"hit record #{k} parses as {got}, the buffer holds {(near, far, names)}"
        i += 3 + count
    return True


def selection_layout(words: list[int]) -> tuple[list[str], list[str]]:
    """Per hit record ``"hit(n names)"`` (``"..."`` if cut short), and per word its field."""
    records: list[str] = []
    labels: list[str] = []
    i = 0
    while i < len(words):
        count = words[i]
        wanted = 3 + count
        labels += (["count", "z_min", "z_max"] + ["name"] * count)[:len(words) - i]
        records.append(f"hit({count} names)" + ("" if i + wanted <= len(words) else "..."))
        i += wanted
    return records, labels


def compare_hit_words(mesa: list[int], fixed: list[int], path: str = "words") -> list[str]:
    mesa_records, labels = selection_layout(mesa)
    fixed_records, _ = selection_layout(fixed)
    if mesa_records != fixed_records:
        return [f"{path}: hit records differ: Mesa {mesa_records} {mesa}, fixedgl {fixed_records} {fixed}"]
    found = []
    for i, (m, f, field) in enumerate(zip(mesa, fixed, labels)):
        ok = abs(m - f) <= DEPTH_WORD_TOL if field.startswith("z_") else m == f
        if not ok:
            found.append(f"{path}[{i}] ({field}): Mesa {m:#x}, fixedgl {f:#x}")
    return _capped(found)


# --- comparison ------------------------------------------------------------------------------------

def compare_captures(mesa: JSON, fixed: JSON, path: str = "result") -> list[str]:
    """A scene's result: captures (anywhere in dicts and lists) by their own rules, the rest by
    :func:`compat_tests.mesa.differences`."""
    if isinstance(mesa, dict) and isinstance(fixed, dict):
        kind = mesa.get("kind")
        if kind in ("feedback", "selection") and fixed.get("kind") == kind:
            raw_key = "stream" if kind == "feedback" else "words"
            found = differences({k: v for k, v in mesa.items() if k != raw_key},
                                {k: v for k, v in fixed.items() if k != raw_key}, path=path)
            if kind == "feedback":
                return found + compare_feedback_streams(mesa[raw_key], fixed[raw_key], mesa["type"],
                                                        f"{path}.{raw_key}")
            return found + compare_hit_words(mesa[raw_key], fixed[raw_key], f"{path}.{raw_key}")
        found = [f"{path}.{k}: missing in fixedgl" for k in mesa if k not in fixed]
        found += [f"{path}.{k}: not in Mesa's result" for k in fixed if k not in mesa]
        for key in (k for k in mesa if k in fixed):
            found += compare_captures(mesa[key], fixed[key], f"{path}.{key}")
        return found
    if isinstance(mesa, list) and isinstance(fixed, list) and len(mesa) == len(fixed):
        found = []
        for i, (m, f) in enumerate(zip(mesa, fixed, strict=True)):
            found += compare_captures(m, f, f"{path}[{i}]")
        return found
    return differences(mesa, fixed, path=path)
