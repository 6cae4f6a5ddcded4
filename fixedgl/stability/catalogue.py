"""The named degenerate cases: each a :class:`Scene` whose vertices probe one place where the
lighting equation (or float32 arithmetic) breaks down.

Groups (``GROUPS``): normals (zero, denormal, tiny, huge, NaN, Inf; plain, GL_NORMALIZE,
GL_RESCALE_NORMAL), singular and near-singular modelviews, a light at or 1e-7 from a vertex,
attenuation coefficients 0 and 1e30, spot cutoffs 0 / 90 / 89.9999 with exponents 0 and 128,
shininess 0 (0^0) and 128 with N.H just below 1, far-from-origin scenes under a rotated camera,
the drift of 1e5 glRotate calls, vertex and light positions with w != 1 and w -> 0, colors and
materials outside [0, 1], and nearly degenerate triangles whose facing flips.

Unless a case says otherwise a vertex is lit by LIGHT0 (white diffuse and specular, ambient
1/8) with the material below, whose terms weigh differently per channel: emission and ambient
most in red, diffuse in green, specular in blue.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl.stability.scene import BLACK, Light, Material, MatrixOp, Scene

BASE_MATERIAL = Material(ambient=(0.5, 0.25, 0.25, 1.0), diffuse=(0.25, 0.5, 0.25, 1.0),
                         specular=(0.25, 0.25, 0.5, 1.0), emission=(0.0625, 0.0, 0.0, 1.0), shininess=16.0)
BASE_LIGHT = Light(ambient=(0.125, 0.125, 0.125, 1.0), position=(0.0, 0.0, 1.0, 0.0))
MODEL_AMBIENT = np.array([0.2, 0.2, 0.2])  # the default light model ambient


def _rgb(values: np.ndarray) -> tuple[float, float, float]:
    r, g, b = (float(v) for v in values)
    return (r, g, b)


_EMISSION, _AMBIENT = np.array(BASE_MATERIAL.emission[:3]), np.array(BASE_MATERIAL.ambient[:3])
# The base scene's colors (RGB) with no normal-dependent term, fully lit (N.L = N.H = 1), and
# with the light contributing nothing.
NORMAL_FREE = _rgb(_EMISSION + _AMBIENT * (MODEL_AMBIENT + BASE_LIGHT.ambient[:3]))
FULLY_LIT = _rgb(np.array(NORMAL_FREE) + BASE_MATERIAL.diffuse[:3] + BASE_MATERIAL.specular[:3])
LIGHT_OFF = _rgb(_EMISSION + _AMBIENT * MODEL_AMBIENT)
ORIGIN = (0.0, 0.0, 0.0)
UP = (0.0, 0.0, 1.0)
TILTED = (0.6, 0.0, 0.8)


def _scene(name: str, note: str, vertices: list, normals: list | None = None, colors: list | None = None,
           **options: Any) -> Scene:
    """A points scene with the base material and light unless ``options`` say otherwise."""
    options.setdefault("material", BASE_MATERIAL)
    options.setdefault("lights", (BASE_LIGHT,))
    return Scene(name=name, vertices=tuple(vertices), normals=tuple(normals or ()),
                 colors=tuple(colors or ()), note=note, **options)


# --- normals ------------------------------------------------------------------------------------

ODD_NORMALS = {
    "zero": (0.0, 0.0, 0.0),
    "denormal 1e-40": (0.0, 0.0, 1e-40),
    "tiny 1e-20": (0.0, 0.0, 1e-20),
    "huge 1e30": (0.0, 0.0, 1e30),
    "float32 max 3e38": (0.0, 0.0, 3e38),
    "NaN": (0.0, 0.0, math.nan),
    "+Inf": (0.0, 0.0, math.inf),
    "Inf, Inf": (math.inf, 0.0, math.inf),
}


def normal_cases() -> list[Scene]:
    """One vertex per odd normal at the origin, the light straight above (N.L = N.H = the
    normal's z over its length), under glScalef(2, 2, 2) so GL_RESCALE_NORMAL has work to do."""
    cases = []
    for mode, options in (("plain", {}), ("GL_NORMALIZE", {"normalize": True}),
                          ("GL_RESCALE_NORMAL", {"rescale_normal": True})):
        cases.append(_scene(
            f"normals, {mode}", f"odd normals under glScalef(2, 2, 2), {mode}",
            [ORIGIN] * len(ODD_NORMALS), list(ODD_NORMALS.values()), labels=tuple(ODD_NORMALS),
            draw_ops=(("scale", 2.0, 2.0, 2.0),), **options))
    return cases


def _mult(rows: list[list[float]]) -> MatrixOp:
    """glMultMatrixf of a row-major 3x3 (as the upper-left of a 4x4)."""
    m = np.eye(4)
    m[:3, :3] = rows
    return ("mult", *m.T.reshape(-1).tolist())


SINGULAR = {
    "glScalef(0, 1, 1)": ("scale", 0.0, 1.0, 1.0),
    "glScalef(0, 0, 0)": ("scale", 0.0, 0.0, 0.0),
    "rank 2 (row 3 = row 1 + row 2)": _mult([[1.0, 0.5, 0.0], [0.0, 1.0, 0.5], [1.0, 1.5, 0.5]]),
    "glScalef(1e-10, 1, 1)": ("scale", 1e-10, 1.0, 1.0),
    "glScalef(1e-20, 1, 1)": ("scale", 1e-20, 1.0, 1.0),
    "glScalef(1e-30, 1, 1)": ("scale", 1e-30, 1.0, 1.0),
    "glScalef(1e-40, 1, 1)": ("scale", 1e-40, 1.0, 1.0),
    "nearly rank 2 (1e-7)": _mult([[1.0, 0.5, 0.0], [0.0, 1.0, 0.5], [1.0, 1.5, 0.5 + 1e-7]]),
}


def singular_cases() -> list[Scene]:
    """Normals (0, 0, 1) and (0.6, 0, 0.8) under (near-)singular modelviews, GL_NORMALIZE on."""
    return [_scene(f"modelview {name}", f"normals under the modelview {name}, GL_NORMALIZE",
                   [ORIGIN, ORIGIN], [UP, TILTED], labels=("normal (0, 0, 1)", "normal (0.6, 0, 0.8)"),
                   normalize=True, draw_ops=(op,))
            for name, op in SINGULAR.items()]


# --- lights at the vertex, attenuation ----------------------------------------------------------

def light_at_vertex_cases() -> list[Scene]:
    """A positional light at the origin; vertices at it, 1e-7 below it (along the normal) and
    1e-7 beside it, for each kind of attenuation."""
    cases = []
    for label, attenuation in (("constant (1, 0, 0)", (1.0, 0.0, 0.0)), ("(1, 0, 1)", (1.0, 0.0, 1.0)),
                               ("linear only (0, 1, 0)", (0.0, 1.0, 0.0)),
                               ("quadratic only (0, 0, 1)", (0.0, 0.0, 1.0))):
        light = replace(BASE_LIGHT, position=(0.0, 0.0, 0.0, 1.0), attenuation=attenuation)
        cases.append(_scene(
            f"light at the vertex, attenuation {label}", "a positional light on or 1e-7 from the vertex",
            [ORIGIN, (0.0, 0.0, -1e-7), (1e-7, 0.0, 0.0)],
            labels=("at the light", "1e-7 below", "1e-7 beside"),
            lights=(light,), normalize=True))
    eye_light = replace(BASE_LIGHT, position=(0.0, 0.0, 1.0, 1.0))
    cases.append(_scene("vertex at the eye, local viewer", "the local viewer's VP_e from a vertex on the eye",
                        [ORIGIN, (0.0, 0.0, -1e-7)], labels=("at the eye", "1e-7 in front"),
                        lights=(eye_light,), local_viewer=True, normalize=True))
    return cases


def attenuation_cases() -> list[Scene]:
    """A light 2 above the vertex with extreme attenuation coefficients."""
    cases = []
    for label, attenuation in (("(0, 0, 0)", (0.0, 0.0, 0.0)), ("(1e30, 0, 0)", (1e30, 0.0, 0.0)),
                               ("(0, 1e30, 0)", (0.0, 1e30, 0.0)), ("(0, 0, 1e30)", (0.0, 0.0, 1e30)),
                               ("(0, 0, 1e-30)", (0.0, 0.0, 1e-30)), ("(0, 0, 3e38)", (0.0, 0.0, 3e38))):
        light = replace(BASE_LIGHT, position=(0.0, 0.0, 2.0, 1.0), attenuation=attenuation)
        cases.append(_scene(f"attenuation {label}", "attenuation coefficients of 0 and 1e30",
                            [ORIGIN, ORIGIN], [UP, TILTED], labels=("normal up", "normal tilted"),
                            lights=(light,), normalize=True))
    return cases


# --- spot lights ---------------------------------------------------------------------------------

def _spot_vertices(angles: dict[str, float]) -> tuple[list, list, tuple[str, ...]]:
    """Vertices at the given angles (degrees) from the axis of a spot light at (0, 0, 1) that
    points down, on the unit sphere around it, each with its normal towards the light."""
    vertices, normals = [], []
    for angle in angles.values():
        direction = (math.sin(math.radians(angle)), 0.0, -math.cos(math.radians(angle)))
        vertices.append((direction[0], 0.0, 1.0 + direction[2]))
        normals.append((-direction[0], 0.0, -direction[2]))
    return vertices, normals, tuple(angles)


SPOTS = {
    # name: (cutoff, exponent, {label: angle from the axis})
    "cutoff 0": (0.0, 0.0, {"on the axis": 0.0, "1e-5 deg off": 1e-5, "0.01 deg off": 0.01}),
    "cutoff 90, exponent 0": (90.0, 0.0, {"45 deg": 45.0, "89.999 deg": 89.999, "90 deg": 90.0,
                                          "90.001 deg": 90.001}),
    "cutoff 90, exponent 128": (90.0, 128.0, {"1 deg": 1.0, "45 deg": 45.0, "89.999 deg": 89.999,
                                              "90 deg": 90.0}),
    "cutoff 89.9999, exponent 0": (89.9999, 0.0, {"89.9998 deg": 89.9998, "89.99989 deg": 89.99989,
                                                  "89.99991 deg": 89.99991, "89.9999 deg": 89.9999,
                                                  "89.99995 deg": 89.99995}),
    "cutoff 89.9999, exponent 128": (89.9999, 128.0, {"0.5 deg": 0.5, "10 deg": 10.0,
                                                      "89.9998 deg": 89.9998}),
}


def spot_cases() -> list[Scene]:
    cases = []
    for name, (cutoff, exponent, angles) in SPOTS.items():
        vertices, normals, labels = _spot_vertices(angles)
        light = replace(BASE_LIGHT, position=(0.0, 0.0, 1.0, 1.0), spot_direction=(0.0, 0.0, -1.0),
                        spot_cutoff=cutoff, spot_exponent=exponent)
        cases.append(_scene(f"spot {name}", "spot cone edges and exponents with bases near 0 and 1",
                            vertices, normals, labels=labels, lights=(light,)))
    cases.append(steep_spot_on_a_steep_power())
    return cases


def steep_spot_on_a_steep_power() -> Scene:
    """A directional spot light along +z, its factor 0.39^44.6 ~ 6e-19, on normals of length 2.2
    (a modelview scaling by 0.45, no GL_NORMALIZE) with shininess 96: ``(n . h)^96`` reaches 1e33,
    beyond any cap, and only the product of the two is finite and moderate (or saturates)."""
    cosine = 0.39
    light = replace(BASE_LIGHT, position=(0.0, 0.0, 1.0, 0.0), spot_cutoff=79.7, spot_exponent=44.6,
                    spot_direction=(math.sqrt(1 - cosine**2), 0.0, -cosine))
    # untilted, spot * power ~ 2^50; tilted by 0.8 rad, cos^96 takes 2^-50 off: ~1
    tilts = {"untilted": 0.0, "tilted 0.78": 0.78, "tilted 0.8": 0.8, "tilted 0.82": 0.82,
             "tilted 0.85": 0.85}
    normals = [(math.sin(t), 0.0, math.cos(t)) for t in tilts.values()]
    return _scene("spot exponent 44.6 on shininess 96, normals of length 2.2",
                  "a spot factor of 6e-19 times a specular power of up to 1e33", [ORIGIN] * len(tilts),
                  normals, labels=tuple(tilts), lights=(light,),
                  material=replace(BASE_MATERIAL, shininess=96.0), draw_ops=(("scale", 0.45, 0.45, 0.45),))


# --- shininess -----------------------------------------------------------------------------------

def shininess_cases() -> list[Scene]:
    """Shininess 0 where N.H is exactly 0 (0^0 = 1) and where N.L <= 0, and shininess 128 with
    N.H just below 1 (normal tilted by a from H = (0, 0, 1): N.H = cos a)."""
    light = replace(BASE_LIGHT, position=(1.0, 0.0, 0.0, 0.0))  # VP = +x, H = (1, 0, 1)/sqrt 2
    perpendicular_to_h = (1.0 / math.sqrt(2), 0.0, -1.0 / math.sqrt(2))  # N.H = 0, N.L > 0
    zero = _scene("shininess 0", "0^0 = 1: specular is f_i s_cm s_cli even where N.H = 0",
                  [ORIGIN] * 3, [perpendicular_to_h, (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0)],
                  labels=("N.H = 0, N.L > 0", "N.H = 0.71, N.L = 1", "N.L < 0"), lights=(light,),
                  material=replace(BASE_MATERIAL, shininess=0.0), normalize=True)
    gaps = {"N.H = 1": 0.0, "1 - 1e-8": 1e-8, "1 - 1e-7": 1e-7, "1 - 1e-6": 1e-6, "1 - 1e-5": 1e-5,
            "1 - 1e-3": 1e-3}
    tilted = [(math.sin(math.acos(1 - gap)), 0.0, 1 - gap) for gap in gaps.values()]
    high = _scene("shininess 128, N.H near 1", "(N.H)^128 just below N.H = 1",
                  [ORIGIN] * len(gaps), tilted, labels=tuple(gaps),
                  material=replace(BASE_MATERIAL, shininess=128.0))
    return [zero, high]


# --- far from the origin, drift ------------------------------------------------------------------

FAR_CAMERA: tuple[MatrixOp, ...] = (("rotate", 23.0, 1.0, 0.0, 0.0), ("rotate", -38.0, 0.0, 1.0, 0.0),
                                    ("rotate", 12.0, 0.0, 0.0, 1.0))
CAMERAS = ("near", "at the origin")


def far_world(offset: float, camera: str = "near") -> Scene:
    """A 5x5 patch of vertices around ``offset * (1, 0.5, -0.25)`` in world coordinates, lit by a
    positional light 1.2 units above it (attenuated, shininess 100, local viewer), seen by a
    rotated camera. ``camera`` "near": the camera is 5.5 units from the patch, so the eye-space
    scene is the same at every offset and only the world coordinates grow; "at the origin": the
    camera stays at the world origin, so the scene is ``offset`` away in eye space too.
    Positions are integers and halves, exact in float32 up to 8e6 (to 1 at 1e7)."""
    center = np.array([offset, offset / 2, -offset / 4])
    rng = np.random.default_rng(7)
    grid = [(i, j, (i * j) % 3 - 1) for i in range(-2, 3) for j in range(-2, 3)]
    vertices = [tuple(center + g) for g in grid]
    normals = [tuple(n / np.linalg.norm(n)) for n in rng.normal([0.3, 0.4, 1.0], 0.4, (len(grid), 3))]
    light = Light(ambient=(0.125, 0.125, 0.125, 1.0), diffuse=(0.7, 0.7, 0.7, 1.0),
                  specular=(0.8, 0.8, 0.8, 1.0), position=(*(center + (0.5, 0.5, 1.0)), 1.0),
                  attenuation=(1.0, 0.1, 0.05))
    view = (("translate", *(-(center + (1.0, -2.0, 5.0)))),) if camera == "near" else ()
    material = Material(ambient=(0.3, 0.3, 0.3, 1.0), diffuse=(0.6, 0.5, 0.4, 1.0),
                        specular=(0.5, 0.5, 0.5, 1.0), shininess=100.0)
    return Scene(name=f"far world, offset {offset:g}, camera {camera}", vertices=tuple(vertices),
                 normals=tuple(normals), lights=(light,), material=material, local_viewer=True,
                 light_ops=FAR_CAMERA + view, draw_ops=FAR_CAMERA + view,
                 labels=tuple(f"grid {g[:2]}" for g in grid),
                 note="a scene at world offset o seen by a rotated camera")


FAR_OFFSETS = (1e2, 1e4, 1e6, 1e7)
DRIFT_CALLS = 100_000


def drift_case() -> Scene:
    """1e5 calls of glRotatef(0.0123, 1, 2, 3) as the modelview; the lights are in eye space.
    The float64 equations use the one rotation by the total angle."""
    rng = np.random.default_rng(11)
    vertices = [tuple(v) for v in rng.uniform(-3, 3, (8, 3))]
    normals = [tuple(n / np.linalg.norm(n)) for n in rng.normal(size=(8, 3))]
    light = Light(ambient=(0.125, 0.125, 0.125, 1.0), diffuse=(0.7, 0.7, 0.7, 1.0),
                  position=(1.0, 2.0, 4.0, 1.0))
    return _scene("drift after 1e5 glRotatef", "accumulated rounding of 1e5 small rotations", vertices,
                  normals, lights=(light,), local_viewer=True,
                  draw_ops=(("repeat", DRIFT_CALLS, ("rotate", 0.0123, 1.0, 2.0, 3.0)),))


# --- w != 1 --------------------------------------------------------------------------------------

W_VALUES = {"w = 1": 1.0, "w = 2": 2.0, "w = -1": -1.0, "w = 1e-3": 1e-3, "w = 1e-20": 1e-20,
            "w = 1e-38": 1e-38, "w = 0": 0.0}


def w_cases() -> list[Scene]:
    """The same vertex, (0.5, 0.25, -1) in eye space, written with several w (w = 0: the point at
    infinity in that direction), lit by a positional light with local viewer; and a light at
    (1, 0, 2) written with several w (w = 0: the directional light along (1, 0, 2)) lighting
    vertices at (0, 0, -1) and (0.5, 0, -1)."""
    point = np.array([0.5, 0.25, -1.0])
    below = (0.0, 0.0, -1.0)
    light = replace(BASE_LIGHT, position=(0.0, 0.0, 2.0, 1.0))
    vertices = [(*(point * w if w else point), w) for w in W_VALUES.values()]
    vertex_w = _scene("vertex w", "one vertex written with w != 1 and w -> 0", vertices,
                      [(-0.25, 0.0, 1.0)] * len(vertices), labels=tuple(W_VALUES), lights=(light,),
                      local_viewer=True, normalize=True)
    cases = [vertex_w]
    for label, w in W_VALUES.items():
        position = (1.0 * w, 0.0, 2.0 * w, w) if w else (1.0, 0.0, 2.0, 0.0)
        for attenuation in ((1.0, 0.0, 0.0), (1.0, 0.5, 0.0)):
            lit = replace(BASE_LIGHT, position=position, attenuation=attenuation)
            cases.append(_scene(f"light {label}, attenuation {attenuation}",
                                "a light at (1, 0, 2) written with w != 1 and w -> 0",
                                [below, (0.5, 0.0, -1.0)], [UP, TILTED],
                                labels=("(0, 0, -1)", "(0.5, 0, -1)"),
                                lights=(lit,), local_viewer=True, normalize=True))
    return cases


# --- colors outside [0, 1] -----------------------------------------------------------------------

def color_cases() -> list[Scene]:
    """Material, light and vertex colors outside [0, 1] (GL 2.1 allows them; only the result
    is clamped), and NaN / Inf among them."""
    lit, unlit = (0.6, 0.0, 0.8), (0.0, 0.0, -1.0)
    labels = ("lit", "facing away")
    odd_material = Material(ambient=(-1.0, 2.0, 0.5, 1.0), diffuse=(2.0, -0.5, 0.25, 1.5),
                            specular=(-3.0, 4.0, 0.25, 1.0), emission=(0.5, -2.0, 0.25, 1.0), shininess=16.0)
    odd_light = replace(BASE_LIGHT, ambient=(2.0, -2.0, 0.0, 1.0), diffuse=(-1.0, 3.0, 0.5, 1.0),
                        specular=(1e30, -1e30, 0.0, 1.0))
    return [
        _scene("material outside [0, 1]", "negative and > 1 material colors, diffuse alpha 1.5",
               [ORIGIN] * 2, [lit, unlit], labels=labels, material=odd_material, normalize=True),
        _scene("light colors outside [0, 1]", "negative, > 1 and +-1e30 light colors", [ORIGIN] * 2,
               [lit, unlit], labels=labels, lights=(odd_light,), normalize=True),
        _scene("vertex colors outside [0, 1]", "glColor4f(3, -2, 0.5, -1) through GL_AMBIENT_AND_DIFFUSE",
               [ORIGIN] * 2, [lit, unlit], [(3.0, -2.0, 0.5, -1.0)] * 2, labels=labels,
               color_material="GL_AMBIENT_AND_DIFFUSE", normalize=True),
        _scene("NaN and Inf in the material", "diffuse (NaN, 0.5, 0.25), specular (0.25, Inf, 0.5)",
               [ORIGIN] * 2, [lit, unlit], labels=labels, normalize=True,
               material=replace(BASE_MATERIAL, diffuse=(math.nan, 0.5, 0.25, 1.0),
                                specular=(0.25, math.inf, 0.5, 1.0))),
    ]


# --- facing --------------------------------------------------------------------------------------

FACING_HEIGHTS = (1e-2, 1e-5, 1e-7, 3e-8, 1e-8, 0.0, -1e-8, -3e-8, -1e-7, -1e-5, -1e-2)


def facing_case(rotated: bool) -> Scene:
    """Slivers (-0.5, 0), (0.5, 0), (0.1, e): counter-clockwise (front) for e > 0, clockwise for
    e < 0; two-sided lighting, front emission red, back emission blue. ``rotated`` turns the
    whole picture by 33 degrees with glRotatef (so the window coordinates are rounded)."""
    front = Material(ambient=BLACK, diffuse=(0.0, 0.0, 0.0, 1.0), emission=(1.0, 0.0, 0.0, 1.0))
    back = Material(ambient=BLACK, diffuse=(0.0, 0.0, 0.0, 1.0), emission=(0.0, 0.0, 1.0, 1.0))
    vertices = [v for e in FACING_HEIGHTS for v in ((-0.5, 0.0, 0.0), (0.5, 0.0, 0.0), (0.1, e, 0.0))]
    return Scene(name="facing of slivers" + (", rotated 33 deg" if rotated else ""), vertices=tuple(vertices),
                 lights=(replace(BASE_LIGHT, diffuse=BLACK, specular=BLACK, ambient=BLACK),),
                 material=front, back_material=back, model_ambient=BLACK, two_side=True,
                 draw_ops=(("rotate", 33.0, 0.0, 0.0, 1.0),) if rotated else (), primitive="triangles",
                 labels=tuple(f"e = {e:g}" for e in FACING_HEIGHTS),
                 note="nearly degenerate triangles whose facing flips with the sign of e")


# --- the catalogue -------------------------------------------------------------------------------

def _groups() -> dict[str, list[Scene]]:
    return {
        "normals": normal_cases(),
        "singular modelviews": singular_cases(),
        "light at the vertex": light_at_vertex_cases(),
        "attenuation": attenuation_cases(),
        "spot lights": spot_cases(),
        "shininess": shininess_cases(),
        "far from the origin": [far_world(offset, camera) for camera in CAMERAS for offset in FAR_OFFSETS],
        "matrix drift": [drift_case()],
        "w != 1": w_cases(),
        "colors outside [0, 1]": color_cases(),
        "facing": [facing_case(False), facing_case(True)],
    }


GROUPS: dict[str, list[Scene]] = _groups()
CASES: dict[str, Scene] = {s.name: s for group in GROUPS.values() for s in group}
if len(CASES) != sum(len(group) for group in GROUPS.values()):
    raise RuntimeError("two stability cases share a name")
