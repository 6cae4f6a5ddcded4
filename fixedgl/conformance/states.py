"""Random fixed-function lighting states as plain data, and one function that applies a state to
either GL module (``OpenGL.GL`` or ``fixedgl.GL``).

A state is a JSON-serialisable dict (so it crosses the pipe to the Mesa subprocess unchanged):

    {
      "lights": [{"index", "ambient", "diffuse", "specular", "position", "spot_direction",
                  "spot_exponent", "spot_cutoff", "attenuation"}, ...],   # the enabled lights
      "light_model": {"ambient", "local_viewer", "two_side", "color_control"},
      "material": {"ambient", "diffuse", "specular", "emission", "shininess"},   # both faces
      "color_material": None or {"face", "mode"},                       # GL enum names
      "normalize": bool,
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


def random_modelview(rng: np.random.Generator, max_translation: float = 3.0) -> list[float]:
    """Rotation, uniform scale (1 in a third of the cases: a rigid matrix) and translation,
    as 16 float32 values in GL's column-major order."""
    scale = 1.0 if rng.random() < 1 / 3 else rng.uniform(0.5, 2.0)
    m = np.eye(4)
    m[:3, :3] = _rotation(rng) * scale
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


def random_state(rng: np.random.Generator, n_vertices: int = 16) -> dict[str, Any]:
    """A random lighting state with ``n_vertices`` random vertices, normals and colors."""
    n_lights = int(rng.integers(1, MAX_LIGHTS + 1))
    indices = sorted(rng.choice(MAX_LIGHTS, size=n_lights, replace=False).tolist())
    # Keep many channels below the clamp: with many bright lights everything saturates at 1.
    brightness = 1.0 if rng.random() < 0.3 else 1.0 / n_lights
    color_material = None
    if rng.random() < 0.5:
        color_material = {"face": str(rng.choice(COLOR_MATERIAL_FACES)),
                          "mode": str(rng.choice(COLOR_MATERIAL_MODES))}
    normals = np.array([_unit_vector(rng) * rng.uniform(0.2, 5.0) for _ in range(n_vertices)])
    light_modelview, draw_modelview = random_modelview(rng), random_modelview(rng)
    vertices = f32(rng.uniform(-2.0, 2.0, (n_vertices, 3)))
    lights = [random_light(rng, i, brightness) for i in indices]
    for light in lights:
        if light["spot_cutoff"] != 180.0 and rng.random() < 0.6:
            _aim_spot(rng, light, light_modelview, draw_modelview, vertices)
    return {
        "lights": lights,
        "light_model": {
            "ambient": _color(rng, 0.5),
            "local_viewer": bool(rng.random() < 0.5),
            "two_side": False,
            "color_control": "GL_SEPARATE_SPECULAR_COLOR" if rng.random() < 0.3 else "GL_SINGLE_COLOR",
        },
        "material": {
            "ambient": _color(rng),
            "diffuse": _color(rng),
            "specular": _color(rng, 1.0, 0.1),
            "emission": _color(rng, 0.3, 0.5),
            "shininess": random_shininess(rng),
        },
        "color_material": color_material,
        "normalize": True,
        "light_modelview": light_modelview,
        "draw_modelview": draw_modelview,
        "vertices": vertices,
        "normals": f32(normals),
        "colors": f32(rng.uniform(0.0, 1.0, (n_vertices, 4))),
    }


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
    GL.glDisable(GL.GL_RESCALE_NORMAL)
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

    material = state["material"]
    for key, pname in MATERIAL_COLOR_PNAMES:
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, enum(pname), material[key])
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, material["shininess"])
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
    shininess = state["material"]["shininess"]
    margins = {key: np.full(count, np.inf) for key in ("n_dot_l", "spot_cutoff", "n_dot_h")}
    for light, eye_light in zip(state["lights"], eye["lights"], strict=True):
        vp, _ = vertex_to_light(eye_v, eye_light["position"])
        np.minimum(margins["n_dot_l"], np.abs(np.sum(eye_n * vp, axis=-1)), out=margins["n_dot_l"])
        if light["spot_cutoff"] != 180.0:
            cosine = -vp @ eye_light["spot_direction"]
            edge = np.abs(cosine - np.cos(np.radians(light["spot_cutoff"])))
            np.minimum(margins["spot_cutoff"], edge, out=margins["spot_cutoff"])
        if 0.0 < shininess < 1.0:
            h = _normalize(vp + to_eye)
            np.minimum(margins["n_dot_h"], np.abs(np.sum(eye_n * h, axis=-1)), out=margins["n_dot_h"])
    return margins


def _nonzero(rgb: list[float]) -> bool:
    return any(c != 0.0 for c in rgb[:3])


def mesa_bug_a_applies(state: dict[str, Any]) -> bool:
    """Known Mesa bug A (REFERENCE section 2): with shininess 0, a light that is attenuated
    (positional, attenuation other than (1, 0, 0)) or a spot light gets specular att*NL^NL
    instead of att*f_i. True when the state has such a light with a live specular term."""
    material = state["material"]
    if material["shininess"] != 0.0:
        return False
    if not (_nonzero(material["specular"]) or "specular" in tracked_front_terms(state)):
        return False
    for light in state["lights"]:
        if not _nonzero(light["specular"]):
            continue
        positional = light["position"][3] != 0.0
        attenuated = positional and list(light["attenuation"]) != [1.0, 0.0, 0.0]
        if attenuated or light["spot_cutoff"] != 180.0:
            return True
    return False
