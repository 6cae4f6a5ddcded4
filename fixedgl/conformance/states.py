"""Random fixed-function lighting states as plain data, and one function that applies a state to
either GL module (``OpenGL.GL`` or ``fixedgl.GL``).

A state is a JSON-serialisable dict (so it crosses the pipe to the Mesa subprocess unchanged):

    {
      "lights": [{"index", "ambient", "diffuse", "specular", "position", "spot_direction",
                  "spot_exponent", "spot_cutoff", "attenuation"}, ...],   # the enabled lights
      "light_model": {"ambient", "local_viewer", "two_side", "color_control"},
      "material": {"ambient", "diffuse", "specular", "emission", "shininess"},   # both faces
      "back_material": None (the back face gets "material") or a second material for GL_BACK,
      "color_material": None or {"face", "mode"},                       # GL enum names
      "normalize": bool, "rescale_normal": bool (absent: False),
      "primitive": "GL_POINTS" (absent: the same) or "GL_TRIANGLES",
      "triangles": (T, 3) vertex indices, drawn for GL_TRIANGLES; every vertex is in one at least,
                   and its color is read from the first triangle that holds it,
      "light_modelview": 16 floats, column-major: current at glLightfv(GL_POSITION/SPOT_DIRECTION)
      "draw_modelview": 16 floats, column-major: current while the vertices are lit
      "vertices": (N, 3), "normals": (N, 3), "colors": (N, 4)
    }

Every number is rounded to float32 when generated, so both implementations receive identical
inputs. GL enums are stored by name and resolved on the module the state is applied to.

This module needs only numpy (no GL module is imported: the Mesa worker imports it before it
chooses PyOpenGL's platform). Also here: the float64 analysis the comparison needs (eye space,
the distance of each vertex to a discontinuity of the lit color) and the detection of states under
known Mesa bug A.
"""

from __future__ import annotations

from typing import Any

import numpy as np

MAX_LIGHTS = 8
# The projection is glOrtho of this half-extent: eye-space points within it are not clipped, so
# every point reaches the feedback buffer. Lighting never reads the projection.
ORTHO_EXTENT = 64.0

COLOR_MATERIAL_FACES = ("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK")
COLOR_MATERIAL_MODES = ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE")
TRACKED_TERMS = {
    "GL_AMBIENT": ("ambient",),
    "GL_DIFFUSE": ("diffuse",),
    "GL_SPECULAR": ("specular",),
    "GL_EMISSION": ("emission",),
    "GL_AMBIENT_AND_DIFFUSE": ("ambient", "diffuse"),
}
LIGHT_COLOR_PNAMES = (("ambient", "GL_AMBIENT"), ("diffuse", "GL_DIFFUSE"), ("specular", "GL_SPECULAR"))
MATERIAL_COLOR_PNAMES = LIGHT_COLOR_PNAMES + (("emission", "GL_EMISSION"),)
ATTENUATION_PNAMES = ("GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION")


def f32(values: Any) -> Any:
    """``values`` rounded to float32, as Python floats (nested lists for arrays)."""
    array = np.asarray(values, dtype=np.float32).astype(np.float64)
    return array.tolist() if array.ndim else float(array)


# --- generation --------------------------------------------------------------------------------

def _color(rng: np.random.Generator, scale: float = 1.0, zero_chance: float = 0.0) -> list[float]:
    """RGBA in [0, 1]; RGB scaled by ``scale``; sometimes black (a term the key can drop)."""
    rgba = rng.uniform(0.0, 1.0, 4)
    rgba[:3] *= scale
    if rng.random() < zero_chance:
        rgba[:3] = 0.0
    return f32(rgba)


def _rotation(rng: np.random.Generator) -> np.ndarray:
    """A uniformly random rotation (from a random unit quaternion)."""
    w, x, y, z = (q := rng.normal(size=4)) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


MODELVIEW_KINDS = ("rigid", "uniform", "non-uniform")


def random_modelview(rng: np.random.Generator, max_translation: float = 3.0, kind: str | None = None,
                     scales: tuple[float, float] = (0.5, 2.0)) -> list[float]:
    """A modelview of ``kind``: "rigid" (rotation and translation), "uniform" (times a uniform
    scale in ``scales``) or "non-uniform" (rotation * diag(3 scales in ``scales``) * rotation, so the
    axes of the scale are random); None: rigid in a third of the cases, else uniform. As 16 float32
    values in GL's column-major order."""
    if kind is None:
        kind = "rigid" if rng.random() < 1 / 3 else "uniform"
    m = np.eye(4)
    if kind == "rigid":
        m[:3, :3] = _rotation(rng)
    elif kind == "uniform":
        m[:3, :3] = _rotation(rng) * rng.uniform(*scales)
    else:
        m[:3, :3] = _rotation(rng) @ np.diag(rng.uniform(*scales, 3)) @ _rotation(rng)
    m[:3, 3] = rng.uniform(-max_translation, max_translation, 3)
    return f32(m.T.reshape(-1))


def _unit_vector(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def random_light(rng: np.random.Generator, index: int, brightness: float) -> dict[str, Any]:
    if rng.random() < 0.4:  # directional
        position = [*(_unit_vector(rng) * rng.uniform(0.3, 3.0)), 0.0]
    else:
        w = 1.0 if rng.random() < 0.7 else rng.uniform(0.5, 2.0)
        position = [*(rng.uniform(-5.0, 5.0, 3) * w), w]
    if rng.random() < 0.4:  # a spot light
        cutoff = 90.0 if rng.random() < 0.1 else rng.uniform(0.0, 90.0)
        u = rng.random()
        exponent = 0.0 if u < 0.15 else rng.uniform(0.0, 8.0) if u < 0.55 else rng.uniform(0.0, 128.0)
    else:
        cutoff, exponent = 180.0, rng.uniform(0.0, 128.0)
    direction = _unit_vector(rng) * rng.uniform(0.2, 4.0)  # GL normalizes the spot direction
    if rng.random() < 0.5:
        attenuation = [1.0, 0.0, 0.0]
    else:
        attenuation = [rng.uniform(0.0, 2.0), rng.uniform(0.0, 1.0), rng.uniform(0.0, 0.5)]
        if sum(attenuation) < 0.05:
            attenuation[0] = 1.0
    return {
        "index": index,
        "ambient": _color(rng, brightness, 0.2),
        "diffuse": _color(rng, brightness, 0.15),
        "specular": _color(rng, brightness, 0.2),
        "position": f32(position),
        "spot_direction": f32(direction),
        "spot_exponent": f32(exponent),
        "spot_cutoff": f32(cutoff),
        "attenuation": f32(attenuation),
    }


def _aim_spot(rng: np.random.Generator, light: dict[str, Any], light_modelview: list[float],
              draw_modelview: list[float], vertices: list[list[float]]) -> None:
    """Point a spot light at the vertices (give or take), so its cone covers some of them: a random
    direction mostly misses a narrow cone. The direction is set in object coordinates, so that
    ``light_modelview`` carries it to the wanted eye-space direction."""
    light_mv, draw_mv = _matrix(light_modelview), _matrix(draw_modelview)
    position = light_mv @ np.asarray(light["position"], dtype=np.float64)
    target = draw_mv @ np.array([*np.mean(vertices, axis=0), 1.0])
    if position[3] == 0:  # directional: the cone's axis against the light's direction
        wanted = -position[:3]
    else:
        wanted = target[:3] - position[:3] / position[3]
    wanted = wanted / np.linalg.norm(wanted) + rng.normal(scale=0.15, size=3)
    light["spot_direction"] = f32(np.linalg.solve(light_mv[:3, :3], wanted) * rng.uniform(0.2, 4.0))


def random_shininess(rng: np.random.Generator) -> float:
    u = rng.random()
    if u < 0.15:
        return 0.0
    if u < 0.25:
        return f32(rng.uniform(0.0, 2.0))
    return f32(rng.uniform(0.0, 128.0))


def random_material(rng: np.random.Generator) -> dict[str, Any]:
    return {
        "ambient": _color(rng),
        "diffuse": _color(rng),
        "specular": _color(rng, 1.0, 0.1),
        "emission": _color(rng, 0.3, 0.5),
        "shininess": random_shininess(rng),
    }


def _weighted_kind(rng: np.random.Generator) -> str:
    u = rng.random()
    return "rigid" if u < 0.25 else "uniform" if u < 0.65 else "non-uniform"


def triangle_list(count: int) -> list[list[int]]:
    """Triangles that hold every one of ``count`` (>= 3) vertices: consecutive triples, and when
    ``count`` is not a multiple of 3, one more triangle of the last vertices and the first ones."""
    triangles = [[i, i + 1, i + 2] for i in range(0, count - 2, 3)]
    rest = list(range(3 * len(triangles), count))
    if rest:
        triangles.append(rest + list(range(3 - len(rest))))
    return triangles


def alternate_windings(triangles: list[list[int]], eye_vertices: np.ndarray) -> list[list[int]]:
    """Reorder each triangle so that they alternate counter-clockwise, clockwise, ... in window
    space (the orthographic projection keeps eye x, y: their winding is the window's)."""
    wound = []
    for k, (a, b, c) in enumerate(triangles):
        e1, e2 = eye_vertices[b, :2] - eye_vertices[a, :2], eye_vertices[c, :2] - eye_vertices[a, :2]
        ccw = e1[0] * e2[1] - e1[1] * e2[0] > 0
        wound.append([a, b, c] if ccw == (k % 2 == 0) else [a, c, b])
    return wound


def random_state(rng: np.random.Generator, n_vertices: int = 16) -> dict[str, Any]:
    """A random lighting state with ``n_vertices`` random vertices, normals and colors.

    Normals: 60 % of the states GL_NORMALIZE on, any normal lengths, modelviews rigid, uniformly
    or non-uniformly scaled (at light time and at draw time independently); 20 % GL_NORMALIZE off
    with unit object normals and a rigid or uniformly scaled draw modelview (scale >= 0.7: a
    shorter normal cannot overflow (N.H)^128 in float32); 20 % GL_RESCALE_NORMAL with unit object
    normals under a rigid or uniformly scaled draw modelview (where rescaling is exact).
    A third of the states light two-sided, drawn as GL_TRIANGLES of alternating window-space
    winding, with a separate back material in most; a few one-sided states draw triangles too."""
    n_lights = int(rng.integers(1, MAX_LIGHTS + 1))
    indices = sorted(rng.choice(MAX_LIGHTS, size=n_lights, replace=False).tolist())
    # Keep many channels below the clamp: with many bright lights everything saturates at 1.
    brightness = 1.0 if rng.random() < 0.3 else 1.0 / n_lights
    color_material = None
    if rng.random() < 0.5:
        color_material = {"face": str(rng.choice(COLOR_MATERIAL_FACES)),
                          "mode": str(rng.choice(COLOR_MATERIAL_MODES))}
    u = rng.random()
    normal_mode = "normalize" if u < 0.6 else "off" if u < 0.8 else "rescale"
    light_modelview = random_modelview(rng, kind=_weighted_kind(rng))
    if normal_mode == "normalize":
        normals = np.array([_unit_vector(rng) * rng.uniform(0.2, 5.0) for _ in range(n_vertices)])
        draw_modelview = random_modelview(rng, kind=_weighted_kind(rng))
    else:
        normals = np.array([_unit_vector(rng) for _ in range(n_vertices)])
        kind = "rigid" if rng.random() < 0.4 else "uniform"
        scales = (0.7, 2.0) if normal_mode == "off" else (0.5, 2.0)
        draw_modelview = random_modelview(rng, kind=kind, scales=scales)
    vertices = f32(rng.uniform(-2.0, 2.0, (n_vertices, 3)))
    lights = [random_light(rng, i, brightness) for i in indices]
    for light in lights:
        if light["spot_cutoff"] != 180.0 and rng.random() < 0.6:
            _aim_spot(rng, light, light_modelview, draw_modelview, vertices)
    two_side = bool(rng.random() < 1 / 3) and n_vertices >= 3
    triangles = two_side or (n_vertices >= 3 and rng.random() < 0.1)
    material = random_material(rng)
    back_material = random_material(rng) if two_side and rng.random() < 0.75 else None
    state = {
        "lights": lights,
        "light_model": {
            "ambient": _color(rng, 0.5),
            "local_viewer": bool(rng.random() < 0.5),
            "two_side": two_side,
            "color_control": "GL_SEPARATE_SPECULAR_COLOR" if rng.random() < 0.3 else "GL_SINGLE_COLOR",
        },
        "material": material,
        "back_material": back_material,
        "color_material": color_material,
        "normalize": normal_mode == "normalize",
        "rescale_normal": normal_mode == "rescale",
        "light_modelview": light_modelview,
        "draw_modelview": draw_modelview,
        "vertices": vertices,
        "normals": f32(normals),
        "colors": f32(rng.uniform(0.0, 1.0, (n_vertices, 4))),
        "primitive": "GL_TRIANGLES" if triangles else "GL_POINTS",
    }
    if triangles:
        state["triangles"] = alternate_windings(triangle_list(n_vertices), eye_space(state)["vertices"])
    return state


def random_states(seed: int, count: int, n_vertices: int = 16) -> list[dict[str, Any]]:
    rng = np.random.default_rng(seed)
    return [random_state(rng, n_vertices) for _ in range(count)]


# --- applying a state to a GL module -------------------------------------------------------------

def apply_state(GL: Any, state: dict[str, Any]) -> None:
    """Set ``state`` on the current context of ``GL`` (``OpenGL.GL`` or ``fixedgl.GL``).

    Everything the state names is set explicitly, so a context that lit a previous state is
    reused safely. Leaves the draw-time modelview current, ready for the vertices.
    """
    def enum(name: str) -> int:
        return getattr(GL, name)

    extent = ORTHO_EXTENT
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-extent, extent, -extent, extent, -extent, extent)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadMatrixf(np.asarray(state["light_modelview"], dtype=np.float32))

    GL.glDisable(GL.GL_COLOR_MATERIAL)  # first, so the glMaterial calls below are not ignored
    GL.glEnable(GL.GL_LIGHTING)
    (GL.glEnable if state["normalize"] else GL.glDisable)(GL.GL_NORMALIZE)
    (GL.glEnable if state.get("rescale_normal") else GL.glDisable)(GL.GL_RESCALE_NORMAL)
    for i in range(MAX_LIGHTS):
        GL.glDisable(GL.GL_LIGHT0 + i)
    for light in state["lights"]:
        name = GL.GL_LIGHT0 + light["index"]
        GL.glEnable(name)
        for key, pname in LIGHT_COLOR_PNAMES:
            GL.glLightfv(name, enum(pname), light[key])
        GL.glLightfv(name, GL.GL_POSITION, light["position"])  # through light_modelview
        GL.glLightfv(name, GL.GL_SPOT_DIRECTION, light["spot_direction"])
        GL.glLightf(name, GL.GL_SPOT_EXPONENT, light["spot_exponent"])
        GL.glLightf(name, GL.GL_SPOT_CUTOFF, light["spot_cutoff"])
        for value, pname in zip(light["attenuation"], ATTENUATION_PNAMES, strict=True):
            GL.glLightf(name, enum(pname), value)

    model = state["light_model"]
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, model["ambient"])
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(model["local_viewer"]))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(model["two_side"]))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, enum(model["color_control"]))

    back = state.get("back_material")
    faces = [(GL.GL_FRONT_AND_BACK, state["material"])] if back is None else \
        [(GL.GL_FRONT, state["material"]), (GL.GL_BACK, back)]
    for face, material in faces:
        for key, pname in MATERIAL_COLOR_PNAMES:
            GL.glMaterialfv(face, enum(pname), material[key])
        GL.glMaterialf(face, GL.GL_SHININESS, material["shininess"])
    tracking = state["color_material"]
    if tracking is not None:
        GL.glColorMaterial(enum(tracking["face"]), enum(tracking["mode"]))
        GL.glEnable(GL.GL_COLOR_MATERIAL)

    GL.glLoadMatrixf(np.asarray(state["draw_modelview"], dtype=np.float32))


# --- float64 analysis of a state ---------------------------------------------------------------

def _matrix(column_major: list[float]) -> np.ndarray:
    return np.asarray(column_major, dtype=np.float64).reshape(4, 4).T


def _normalize(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def materials(state: dict[str, Any]) -> list[dict[str, Any]]:
    """The materials that light some vertex: the front one, and the back one when two-sided."""
    back = state.get("back_material")
    return [state["material"]] + ([back] if back is not None and state["light_model"]["two_side"] else [])


def tracked_terms(state: dict[str, Any]) -> tuple[str, ...]:
    """The terms color material tracks on a face that lights some vertex."""
    tracking = state["color_material"]
    if tracking is None or (tracking["face"] == "GL_BACK" and not state["light_model"]["two_side"]):
        return ()
    return TRACKED_TERMS[tracking["mode"]]


def tracked_front_terms(state: dict[str, Any]) -> tuple[str, ...]:
    tracking = state["color_material"]
    if tracking is None or tracking["face"] == "GL_BACK":
        return ()
    return TRACKED_TERMS[tracking["mode"]]


def eye_space(state: dict[str, Any]) -> dict[str, Any]:
    """Eye-space vertices (N, 3), unit normals (N, 3), and per light its eye-space position (4,)
    and unit spot direction (3,), all in float64."""
    light_mv, draw_mv = _matrix(state["light_modelview"]), _matrix(state["draw_modelview"])
    v = np.asarray(state["vertices"], dtype=np.float64)
    n = np.asarray(state["normals"], dtype=np.float64)
    eye_v = v @ draw_mv[:3, :3].T + draw_mv[:3, 3]
    eye_n = n @ np.linalg.inv(draw_mv[:3, :3])  # (M^-T n) as rows
    if state["normalize"]:
        eye_n = _normalize(eye_n)
    elif state.get("rescale_normal"):
        eye_n = eye_n / np.linalg.norm(np.linalg.inv(draw_mv[:3, :3])[2])  # GL 2.1 2.11.3
    lights = []
    for light in state["lights"]:
        position = light_mv @ np.asarray(light["position"], dtype=np.float64)
        direction = light_mv[:3, :3] @ np.asarray(light["spot_direction"], dtype=np.float64)
        lights.append({"position": position, "spot_direction": _normalize(direction)})
    return {"vertices": eye_v, "normals": eye_n, "lights": lights}


def vertex_to_light(eye_v: np.ndarray, position: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Unit VP per vertex and the distance (None for a directional light)."""
    if position[3] == 0:
        return np.broadcast_to(_normalize(position[:3]), eye_v.shape), None
    offset = position[:3] / position[3] - eye_v
    distance = np.linalg.norm(offset, axis=-1)
    return offset / distance[:, None], distance


def discontinuity_margins(state: dict[str, Any]) -> dict[str, np.ndarray]:
    """Per vertex, the distance (float64) to each place where the lit color jumps, over all
    enabled lights: ``n_dot_l`` (the specular gate f_i), ``spot_cutoff`` (the cone's edge), and
    ``n_dot_h`` where 0 < shininess < 1 (x^s has an unbounded slope at x = 0)."""
    eye = eye_space(state)
    eye_v, eye_n = eye["vertices"], eye["normals"]
    count = len(eye_v)
    local_viewer = state["light_model"]["local_viewer"]
    to_eye = _normalize(-eye_v) if local_viewer else np.array([0.0, 0.0, 1.0])
    shininess = [m["shininess"] for m in materials(state)]
    margins = {key: np.full(count, np.inf) for key in ("n_dot_l", "spot_cutoff", "n_dot_h")}
    for light, eye_light in zip(state["lights"], eye["lights"], strict=True):
        vp, _ = vertex_to_light(eye_v, eye_light["position"])
        np.minimum(margins["n_dot_l"], np.abs(np.sum(eye_n * vp, axis=-1)), out=margins["n_dot_l"])
        if light["spot_cutoff"] != 180.0:
            cosine = -vp @ eye_light["spot_direction"]
            edge = np.abs(cosine - np.cos(np.radians(light["spot_cutoff"])))
            np.minimum(margins["spot_cutoff"], edge, out=margins["spot_cutoff"])
        if any(0.0 < s < 1.0 for s in shininess):
            h = _normalize(vp + to_eye)
            np.minimum(margins["n_dot_h"], np.abs(np.sum(eye_n * h, axis=-1)), out=margins["n_dot_h"])
    return margins


def _nonzero(rgb: list[float]) -> bool:
    return any(c != 0.0 for c in rgb[:3])


def mesa_bug_a_applies(state: dict[str, Any]) -> bool:
    """Known Mesa bug A (REFERENCE section 2): with shininess 0, a light that is attenuated
    (positional, attenuation other than (1, 0, 0)) or a spot light gets specular att*NL^NL
    instead of att*f_i. True when the state has such a light with a live specular term (on the
    front material, or on the back one under two-sided lighting)."""
    lit = [m for m in materials(state) if m["shininess"] == 0.0]
    if not lit:
        return False
    if not (any(_nonzero(m["specular"]) for m in lit) or "specular" in tracked_terms(state)):
        return False
    for light in state["lights"]:
        if not _nonzero(light["specular"]):
            continue
        positional = light["position"][3] != 0.0
        attenuated = positional and list(light["attenuation"]) != [1.0, 0.0, 0.0]
        if attenuated or light["spot_cutoff"] != 180.0:
            return True
    return False


def mesa_bug_b_applies(state: dict[str, Any]) -> bool:
    """Known Mesa bug B (REFERENCE section 2, fixed in Mesa 23.1): two-sided lighting with
    per-vertex back materials (color material on the back face) leaves the back color's G, B, A
    stale. True for two-sided states with color material on GL_BACK or GL_FRONT_AND_BACK."""
    tracking = state["color_material"]
    return bool(state["light_model"]["two_side"]) and tracking is not None \
        and tracking["face"] in ("GL_BACK", "GL_FRONT_AND_BACK")


def mesa_bug_c_applies(state: dict[str, Any]) -> bool:
    """Known Mesa divergence C (found by this harness, Mesa 22.3.6): under two-sided lighting
    Mesa's shininess-0 shortcut (specular f_i where N.L > 0) is taken only when both materials have
    shininess 0. When exactly one has, that face runs the general power, and llvmpipe's
    pow(0, 0) = 0: a vertex lit by that face with N.L > 0 and N.H <= 0 gets specular 0 instead of
    the specification's (N.H)^0 = 1 (GL 2.1 section 2.14.1). True for two-sided states with a back
    material where exactly one of the two shininesses is 0."""
    back = state.get("back_material")
    return bool(state["light_model"]["two_side"]) and back is not None \
        and (back["shininess"] == 0.0) != (state["material"]["shininess"] == 0.0)
