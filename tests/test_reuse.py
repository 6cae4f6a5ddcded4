"""Reuse of unchanged work (fixedgl.pipeline.reuse): the lighting version, bit-identical frames with
and without reuse, invalidation by every relevant change, client arrays modified in place, the
memory bound, and display lists recording glBegin/glEnd blocks as batches."""

from __future__ import annotations

import gc
import pickle

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.api import recorded
from fixedgl.pipeline import reuse
from fixedgl.state import LIGHTING_INPUT_CAPABILITIES

L0 = gl.GL_LIGHT0


@pytest.fixture(autouse=True)
def fresh_cache():
    reuse.clear()
    was = reuse.enabled, reuse.max_bytes, recorded.RECORD_PRIMITIVES
    yield
    reuse.enabled, reuse.max_bytes, recorded.RECORD_PRIMITIVES = was
    reuse.clear()


def lighting_inputs(ctx) -> bytes:
    """Everything outside a batch its lit colors read, except the modelview (exactly, as bytes)."""
    return pickle.dumps((ctx.lighting, [ctx.enabled[c] for c in LIGHTING_INPUT_CAPABILITIES],
                         ctx.current.color, ctx.current.normal, ctx.current.secondary_color))


# --- the version -------------------------------------------------------------------------------

def _push_change_pop(bit, change):
    def setup():
        gl.glPushAttrib(bit)
        change()
    return setup, gl.glPopAttrib


def _in_primitive(call):
    def run():
        gl.glBegin(gl.GL_POINTS)
        call()
        gl.glEnd()
    return run


def _list_calling(call):
    def setup():
        gl.glNewList(1, gl.GL_COMPILE)
        call()
        gl.glEndList()
    return setup, lambda: gl.glCallList(1)


def _with_color_material(call):
    def setup():
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.5, 0.5, 0.5)
    return setup, call


def _nothing():
    pass


def _toggle(cap):
    return lambda: (gl.glDisable if gl.glIsEnabled(cap) else gl.glEnable)(cap)


LIGHT_PARAMS = {
    "ambient": (gl.GL_AMBIENT, (0.1, 0.2, 0.3, 1.0)), "diffuse": (gl.GL_DIFFUSE, (0.3, 0.2, 0.1, 1.0)),
    "specular": (gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0)), "position": (gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0)),
    "spot direction": (gl.GL_SPOT_DIRECTION, (0.0, 1.0, 0.0)), "spot exponent": (gl.GL_SPOT_EXPONENT, (5.0,)),
    "spot cutoff": (gl.GL_SPOT_CUTOFF, (45.0,)), "constant attenuation": (gl.GL_CONSTANT_ATTENUATION, (2.0,)),
    "linear attenuation": (gl.GL_LINEAR_ATTENUATION, (0.5,)),
    "quadratic attenuation": (gl.GL_QUADRATIC_ATTENUATION, (0.25,)),
    "attenuation radius (extension)": (gl.FIXEDGL_ATTENUATION_RADIUS, (3.0,)),
}
MATERIAL_PARAMS = {
    "ambient": (gl.GL_AMBIENT, (0.1, 0.2, 0.3, 1.0)), "diffuse": (gl.GL_DIFFUSE, (0.3, 0.2, 0.1, 0.5)),
    "specular": (gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0)), "emission": (gl.GL_EMISSION, (0.1, 0.0, 0.0, 1.0)),
    "shininess": (gl.GL_SHININESS, (20.0,)),
    "ambient and diffuse": (gl.GL_AMBIENT_AND_DIFFUSE, (0.4, 0.5, 0.6, 1)),
}
FACES = {"front": gl.GL_FRONT, "back": gl.GL_BACK, "both": gl.GL_FRONT_AND_BACK}

# name: (setup, change). Each change alters what the per-vertex lighting reads.
CHANGES = {
    **{f"glLightfv {light} {name}": (_nothing, lambda light=light, p=p, v=v: gl.glLightfv(light, p, v))
       for name, (p, v) in LIGHT_PARAMS.items() for light in (L0, gl.GL_LIGHT7)},
    "glLightf spot cutoff": (_nothing, lambda: gl.glLightf(L0, gl.GL_SPOT_CUTOFF, 30.0)),
    "glLighti attenuation model (extension)": (
        _nothing, lambda: gl.glLighti(L0, gl.FIXEDGL_ATTENUATION_MODEL, gl.FIXEDGL_ATTENUATION_SMOOTH)),
    **{f"glMaterialfv {face} {name}": (_nothing, lambda f=f, p=p, v=v: gl.glMaterialfv(f, p, v))
       for name, (p, v) in MATERIAL_PARAMS.items() for face, f in FACES.items()},
    "glMateriali shininess": (_nothing, lambda: gl.glMateriali(gl.GL_FRONT, gl.GL_SHININESS, 7)),
    "glMaterialfv inside glBegin/glEnd": (_nothing, _in_primitive(
        lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0)))),
    "glLightModelfv ambient": (_nothing, lambda: gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (.5, 0, 0, 1))),
    "glLightModeli local viewer": (_nothing, lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)),
    "glLightModeli two side": (_nothing, lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)),
    "glLightModeli color control": (_nothing, lambda: gl.glLightModeli(
        gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)),
    "glLightModeli specular model (extension)": (_nothing, lambda: gl.glLightModeli(
        gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)),
    "glColorMaterial": (_nothing, lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)),
    "glColorMaterial while enabled": _with_color_material(
        lambda: gl.glColorMaterial(gl.GL_BACK, gl.GL_EMISSION)),
    **{f"glEnable/glDisable {cap!r}": (_nothing, _toggle(cap)) for cap in LIGHTING_INPUT_CAPABILITIES},
    "glColor4f": (_nothing, lambda: gl.glColor4f(0.1, 0.2, 0.3, 0.4)),
    "glColor3ub": (_nothing, lambda: gl.glColor3ub(10, 20, 30)),
    "glColor3f with color material": _with_color_material(lambda: gl.glColor3f(0.9, 0.1, 0.1)),
    "glColor inside glBegin/glEnd with color material": _with_color_material(
        _in_primitive(lambda: gl.glColor3f(0.2, 0.9, 0.1))),
    "glNormal3f": (_nothing, lambda: gl.glNormal3f(0.0, 1.0, 0.0)),
    "glNormal3b": (_nothing, lambda: gl.glNormal3b(0, 0, -128)),
    "glNormal3f to -0.0": (lambda: gl.glNormal3f(0.0, 0.0, 1.0), lambda: gl.glNormal3f(-0.0, 0.0, 1.0)),
    "glPopAttrib GL_LIGHTING_BIT (material)": _push_change_pop(
        gl.GL_LIGHTING_BIT, lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 9.0)),
    "glPopAttrib GL_LIGHTING_BIT (light)": _push_change_pop(
        gl.GL_LIGHTING_BIT, lambda: gl.glLightfv(L0, gl.GL_POSITION, (0, 1, 0, 0))),
    "glPopAttrib GL_LIGHTING_BIT (enable)": _push_change_pop(
        gl.GL_LIGHTING_BIT, lambda: gl.glEnable(gl.GL_LIGHT3)),
    "glPopAttrib GL_ENABLE_BIT": _push_change_pop(gl.GL_ENABLE_BIT, lambda: gl.glEnable(gl.GL_LIGHTING)),
    "glPopAttrib GL_TRANSFORM_BIT (normalize)": _push_change_pop(
        gl.GL_TRANSFORM_BIT, lambda: gl.glEnable(gl.GL_NORMALIZE)),
    "glPopAttrib GL_CURRENT_BIT": _push_change_pop(gl.GL_CURRENT_BIT, lambda: gl.glColor3f(0, 1, 0)),
    "glPopAttrib GL_ALL_ATTRIB_BITS": _push_change_pop(
        gl.GL_ALL_ATTRIB_BITS, lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)),
    "glCallList setting a material": _list_calling(lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 3.0)),
    "glCallList of a block setting the normal": _list_calling(_in_primitive(lambda: gl.glNormal3f(1, 0, 0))),
    "glArrayElement with a normal array": (
        lambda: (gl.glEnableClientState(gl.GL_NORMAL_ARRAY),
                 gl.glNormalPointer(gl.GL_FLOAT, 0, np.array([[0, 1, 0]], np.float32))),
        _in_primitive(lambda: gl.glArrayElement(0))),
}


@pytest.mark.parametrize("name", list(CHANGES))
def test_every_relevant_change_bumps_the_version(ctx, name):
    setup, change = CHANGES[name]
    setup()
    before, version = lighting_inputs(ctx), ctx.version
    token, attributes = reuse.state_token(ctx), pickle.dumps(ctx.current[:3])
    change()
    assert lighting_inputs(ctx) != before, "the table entry must change what lighting reads"
    assert ctx.version != version
    if pickle.dumps(ctx.current[:3]) == attributes:  # (current color and normal: in array keys)
        assert reuse.state_token(ctx) != token  # the colors of static geometry are relit


def test_redundant_and_unrelated_calls_leave_the_lighting_state_token():
    """A frame loop reloads the modelview and sets the same lights every frame."""
    ctx = fixedgl.current_context()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(L0, gl.GL_POSITION, (1, 1, 1, 0))
    token, version = reuse.state_token(ctx), ctx.version
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(30, 0, 1, 0)
    gl.glPushMatrix()
    gl.glPopMatrix()
    gl.glTexCoord2f(0.5, 0.5)
    gl.glEdgeFlag(0)
    gl.glViewport(0, 0, 10, 10)
    assert ctx.version == version  # the modelview is compared by value, not versioned
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(L0, gl.GL_POSITION, (1, 1, 1, 0))
    assert reuse.state_token(ctx) == token


def test_a_random_walk_never_changes_the_state_without_the_version():
    ctx = fixedgl.current_context()
    rng = np.random.default_rng(7)
    calls = [change for _, change in CHANGES.values()] + [
        gl.glLoadIdentity, lambda: gl.glRotatef(10, 1, 0, 0), lambda: gl.glTexCoord2f(1, 1),
        lambda: gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS), lambda: gl.glShadeModel(gl.GL_FLAT)]
    for step in rng.integers(0, len(calls), 400):
        before, version = lighting_inputs(ctx), ctx.version
        try:
            calls[step]()
        except fixedgl.GLError:
            pass  # attribute stack full / empty
        if lighting_inputs(ctx) != before:
            assert ctx.version != version


# --- bit-identical frames with and without reuse ------------------------------------------------

def sphere(stacks: int, slices: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (and normals) of a unit sphere, and triangle indices."""
    theta, phi = np.meshgrid(np.linspace(0, np.pi, stacks + 1), np.linspace(0, 2 * np.pi, slices + 1),
                             indexing="ij")
    positions = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta), np.sin(theta) * np.sin(phi)], -1)
    i = (np.arange(stacks)[:, None] * (slices + 1) + np.arange(slices)[None, :]).reshape(-1)
    triangles = np.stack([i, i + slices + 1, i + 1, i + 1, i + slices + 1, i + slices + 2], -1).reshape(-1)
    return positions.reshape(-1, 3).astype(np.float32), triangles.astype(np.uint32)


VERTICES, TRIANGLES = sphere(64, 80)  # 5265 vertices: the array draws are large enough to reuse
TRIANGLES = TRIANGLES[:4200]  # a band of 1400 triangles (4200 >= MIN_ARRAY_VERTICES indices)
SMALL, SMALL_TRIANGLES = sphere(6, 8)


def build_scene() -> None:
    """Lights, a list compiled from immediate mode, a list of an array draw, the client arrays."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2, 2, -2, 2, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for i, position in enumerate([(1, 1, 2, 1), (-2, 0, 1, 0), (0, -3, 1, 1)]):
        gl.glEnable(gl.GL_LIGHT0 + i)
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION, position)
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_DIFFUSE, (0.6, 0.5 + 0.1 * i, 0.4, 1))
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    gl.glLightf(gl.GL_LIGHT2, gl.GL_SPOT_CUTOFF, 60.0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 40.0)
    gl.glNewList(1, gl.GL_COMPILE)  # immediate mode: recorded as a batch
    gl.glPushMatrix()
    gl.glTranslatef(-1, 0.5, 0)
    gl.glScalef(0.6, 0.6, 0.6)
    gl.glBegin(gl.GL_TRIANGLES)
    for index in SMALL_TRIANGLES:
        gl.glColor3f(*(0.5 + 0.5 * SMALL[index]))
        gl.glNormal3fv(SMALL[index])
        gl.glVertex3fv(SMALL[index])
    gl.glEnd()
    gl.glPopMatrix()
    gl.glEndList()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, VERTICES)
    gl.glNormalPointer(gl.GL_FLOAT, 0, VERTICES)
    gl.glNewList(2, gl.GL_COMPILE)  # an array draw: the list keeps the vertices
    gl.glDrawElements(gl.GL_TRIANGLES, len(TRIANGLES), gl.GL_UNSIGNED_INT, TRIANGLES)
    gl.glEndList()


def draw_frame() -> None:
    gl.glCallList(1)
    gl.glPushMatrix()
    gl.glTranslatef(0.8, 0, 0)
    gl.glCallList(2)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0, -1, 0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))  # client arrays, drawn directly
    gl.glDrawElements(gl.GL_TRIANGLES, len(TRIANGLES), gl.GL_UNSIGNED_INT, TRIANGLES)
    gl.glPopMatrix()


REUSABLE = 4  # batches per frame: the two lists' and the two array draws


def _rotate():
    gl.glRotatef(25, 0.3, 1, 0)


def _push_material():
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.2, 0.2, 1))


# (what happens before the frame, whether the lit colors may be reused)
STEPS = [
    ("first frame", _nothing, False),
    ("nothing", _nothing, True),
    ("light moved", lambda: gl.glLightfv(L0, gl.GL_POSITION, (2, 1, 1, 1)), False),
    ("nothing", _nothing, True),
    ("material changed", lambda: gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.3, 0.1, 0.1, 1)),
     False),
    ("modelview rotated", _rotate, False),
    ("nothing", _nothing, True),
    ("glPushAttrib, material", _push_material, False),
    ("glPopAttrib", gl.glPopAttrib, False),
    ("nothing", _nothing, True),
    ("normalize", lambda: gl.glEnable(gl.GL_NORMALIZE), False),
    ("two-sided, separate specular", lambda: (
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1),
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)), False),
    ("color material", lambda: gl.glEnable(gl.GL_COLOR_MATERIAL), False),
    ("nothing", _nothing, True),
    ("current normal and color", lambda: (gl.glNormal3f(0, 1, 0), gl.glColor3f(0.2, 0.4, 0.8)), None),
    ("light disabled", lambda: gl.glDisable(gl.GL_LIGHT1), False),
    ("local viewer", lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1), False),
    ("lighting off", lambda: gl.glDisable(gl.GL_LIGHTING), False),
    ("nothing", _nothing, True),
    ("lighting on", lambda: gl.glEnable(gl.GL_LIGHTING), False),
]


def run_steps(reusing: bool, size: int = 48):
    """Each step's frame (rendered) and feedback stream, and the reuse counts of its render pass."""
    ctx = fixedgl.Context(size, size)
    fixedgl.make_current(ctx)
    reuse.enabled = reusing
    build_scene()
    frames = []
    for _, step, _ in STEPS:
        step()
        hits, misses = reuse.REUSE_STATS.hits, reuse.REUSE_STATS.misses
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        draw_frame()
        counts = (reuse.REUSE_STATS.hits - hits, reuse.REUSE_STATS.misses - misses)
        gl.glFeedbackBuffer(200_000, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        draw_frame()
        gl.glRenderMode(gl.GL_RENDER)
        frames.append((fixedgl.image(ctx), ctx.feedback.buffer.copy(), counts))
    return frames


def test_reuse_gives_bit_identical_frames_and_feedback_and_each_change_invalidates():
    without = run_steps(False)
    with_reuse = run_steps(True)
    for (name, _, reusable), (image, stream, _), (image2, stream2, (hits, misses)) in zip(
            STEPS, without, with_reuse):
        assert np.array_equal(image, image2), name
        assert np.array_equal(stream.view(np.uint32), stream2.view(np.uint32)), name
        if reusable:
            assert (hits, misses) == (REUSABLE, 0), name
        elif reusable is False:
            assert (hits, misses) == (0, REUSABLE), name
    assert sum(h for *_, (h, _) in without) == 0
    assert any(image.any() for image, *_ in without)


def test_toggling_between_two_materials_keeps_hitting():
    """glMaterial per object every frame: each object's colors are reused (states are compared by
    value, not by when they were set)."""
    build_scene()
    for frame in range(3):
        hits = reuse.REUSE_STATS.hits
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
        gl.glCallList(2)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 1, 1))
        gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))
        assert reuse.REUSE_STATS.hits - hits == (0 if frame == 0 else 2)


def test_evaluator_switch_relights():
    from fixedgl.lighting import kernels

    build_scene()
    gl.glCallList(2)
    before, choice = kernels.kernels_in_use(), kernels._choice
    try:
        kernels.use_kernels("numpy")
        misses = reuse.REUSE_STATS.misses
        gl.glCallList(2)
        assert reuse.REUSE_STATS.misses == misses + (before != "numpy")
    finally:
        kernels.use_kernels(choice)


# --- client arrays -----------------------------------------------------------------------------

def feedback_colors(draw) -> np.ndarray:
    gl.glFeedbackBuffer(8 * len(VERTICES) + 16, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    gl.glRenderMode(gl.GL_RENDER)
    return fixedgl.current_context().feedback.buffer.copy()


def relit(draw) -> np.ndarray:
    """The same draw lit afresh."""
    reuse.enabled = False
    try:
        return feedback_colors(draw)
    finally:
        reuse.enabled = True


@pytest.mark.parametrize("draw", ["arrays", "elements"])
def test_client_arrays_modified_in_place_are_relit(draw):
    build_scene()
    vertices, normals = VERTICES.copy(), VERTICES.copy()
    colors = np.full((len(VERTICES), 4), 0.5, np.float32)
    indices = np.arange(len(VERTICES), dtype=np.uint32)[::-1].copy()
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnable(gl.GL_COLOR_MATERIAL)

    def do_draw():
        if draw == "arrays":
            gl.glDrawArrays(gl.GL_POINTS, 0, len(vertices))
        else:
            gl.glDrawElements(gl.GL_POINTS, len(indices), gl.GL_UNSIGNED_INT, indices)

    first = feedback_colors(do_draw)
    hits = reuse.REUSE_STATS.hits
    assert np.array_equal(feedback_colors(do_draw), first)
    assert reuse.REUSE_STATS.hits == hits + 1
    modifications = [lambda: normals.__setitem__(slice(100, 101), (0, 1, 0)),
                     lambda: colors.__setitem__(-1, (1, 0, 0, 1)),
                     lambda: vertices.__setitem__(0, (0.5, 0.5, 0.5))]
    if draw == "elements":
        modifications.append(lambda: indices.__setitem__(1, 7))  # (the range of elements read stays)
    for modify in modifications:
        modify()
        stale, hits = reuse.REUSE_STATS.stale_arrays, reuse.REUSE_STATS.hits
        changed = feedback_colors(do_draw)
        assert reuse.REUSE_STATS.stale_arrays == stale + 1 and reuse.REUSE_STATS.hits == hits
        assert not np.array_equal(changed, first)
        assert np.array_equal(changed, relit(do_draw))
        first = changed


def test_disabled_arrays_take_the_current_values_into_the_key():
    build_scene()
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)

    def draw():
        gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))

    first = feedback_colors(draw)
    gl.glNormal3f(0, 1, 0)
    second = feedback_colors(draw)
    assert not np.array_equal(first, second)
    assert np.array_equal(second, relit(draw))


def test_new_pointer_and_small_draws():
    build_scene()
    gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))
    other = VERTICES.copy()
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, other)
    misses = reuse.REUSE_STATS.misses
    gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))
    assert reuse.REUSE_STATS.misses == misses + 1  # another array: looked up afresh
    entries = reuse.REUSE_STATS.entries
    gl.glDrawArrays(gl.GL_POINTS, 0, reuse.MIN_ARRAY_VERTICES - 1)
    assert reuse.REUSE_STATS.entries == entries  # too small to be worth checking


# --- the cache's bound, switch and lifetime ----------------------------------------------------

def test_memory_is_bounded_least_recently_used_first():
    build_scene()
    one = len(VERTICES) * 64 + len(VERTICES) * 24  # colors and the copies of two arrays
    reuse.max_bytes = int(2.5 * one)
    for first in range(4):
        gl.glDrawArrays(gl.GL_POINTS, first, len(VERTICES) - first)
        assert reuse.REUSE_STATS.bytes <= reuse.max_bytes
    assert reuse.REUSE_STATS.entries == 2 and reuse.REUSE_STATS.evictions == 2
    hits = reuse.REUSE_STATS.hits
    gl.glDrawArrays(gl.GL_POINTS, 3, len(VERTICES) - 3)
    assert reuse.REUSE_STATS.hits == hits + 1
    gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))
    assert reuse.REUSE_STATS.hits == hits + 1  # evicted
    reuse.max_bytes = 1000
    gl.glCallList(2)
    assert reuse.REUSE_STATS.bytes <= 1000


def test_switched_off_nothing_is_kept():
    reuse.enabled = False
    build_scene()
    for _ in range(2):
        draw_frame()
    assert reuse.REUSE_STATS.hits == reuse.REUSE_STATS.misses == reuse.REUSE_STATS.entries == 0


def test_deleted_lists_release_their_colors():
    build_scene()
    gl.glCallList(2)
    held = reuse.REUSE_STATS.bytes
    assert held > 0
    gl.glDeleteLists(2, 1)
    gc.collect()
    gl.glDrawArrays(gl.GL_POINTS, 0, len(VERTICES))  # the next store drops freed entries
    assert reuse.REUSE_STATS.entries == 1


def test_reused_colors_are_read_only():
    from fixedgl.pipeline.vertices import process_vertices

    build_scene()
    ctx = fixedgl.current_context()
    batch = ctx.lists.lists[2].commands[0][1][0]
    first = process_vertices(ctx, batch, [])
    again = process_vertices(ctx, batch, [])
    assert again.colors is first.colors and not again.colors.flags.writeable


# --- display lists record glBegin/glEnd blocks ---------------------------------------------------

def _blocks():
    """Blocks exercising what a recorded block must reproduce."""
    gl.glBegin(gl.GL_TRIANGLES)  # color and normal from the call's current values at first
    gl.glVertex3f(0, 0, 0)
    gl.glNormal3f(0, 1, 0)
    gl.glVertex3f(0.5, 0, 0)
    gl.glColor3f(1, 0, 0)
    gl.glTexCoord2f(0.5, 0.25)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glVertex3f(0, 0.5, 0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)  # every attribute given first
    gl.glColor4ub(10, 200, 30, 255)
    gl.glNormal3b(0, 0, 127)
    gl.glTexCoord4f(1, 2, 3, 4)
    gl.glEdgeFlag(gl.GL_TRUE)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glVertex2f(x - 0.5, y - 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)  # a glMaterial inside: stays commands
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.2, 0, 0, 1))
    gl.glVertex2f(-0.5, 0.5)
    gl.glVertex2f(0.5, -0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)  # empty
    gl.glEnd()


def _list_result(record: bool, color_material: bool, call_inside_primitive: bool = False):
    """The list's feedback, current state, lighting state and errors on three calls."""
    ctx = fixedgl.Context(32, 32)
    fixedgl.make_current(ctx)
    recorded.RECORD_PRIMITIVES = record
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    if color_material:
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNewList(5, gl.GL_COMPILE)
    _blocks()
    gl.glEndList()
    kinds = [type(command).__name__ for command, _ in ctx.lists.lists[5].commands]
    results = []
    for color, normal in (((0.3, 0.6, 0.9, 1.0), (1.0, 0.0, 0.0)), ((0.1, 0.1, 0.1, 1.0), (0.0, 0.0, -1.0)),
                          ((0.3, 0.6, 0.9, 1.0), (1.0, 0.0, 0.0))):
        gl.glColor4fv(color)
        gl.glNormal3fv(normal)
        gl.glFeedbackBuffer(4096, gl.GL_3D_COLOR_TEXTURE)
        gl.glRenderMode(gl.GL_FEEDBACK)
        if call_inside_primitive:  # the first block's glBegin fails, its glEnd ends this primitive
            gl.glBegin(gl.GL_POINTS)
            gl.glVertex2f(0.25, 0.25)
            gl.glCallList(5)
            gl.glEnd()  # GL_INVALID_OPERATION: no primitive is open any more
        else:
            gl.glCallList(5)
        records = gl.glRenderMode(gl.GL_RENDER)
        results.append((len(records), ctx.feedback.buffer.copy(), tuple(ctx.current), repr(ctx.lighting),
                        gl.glGetError(), gl.glGetError()))
    return kinds, results


@pytest.mark.parametrize("color_material", [False, True])
@pytest.mark.parametrize("inside", [False, True])
def test_recorded_blocks_draw_and_leave_what_the_commands_do(color_material, inside, unchecked):
    kinds, replayed = _list_result(False, color_material, inside)
    kinds_recorded, results = _list_result(True, color_material, inside)
    assert "RecordedPrimitive" not in kinds
    # The triangles and the quads draw as one run; the block with glMaterial stays commands.
    assert kinds_recorded.count("RecordedRun") == 1 and kinds_recorded.count("RecordedPrimitive") == 1
    for a, b in zip(replayed, results):
        assert a[0] > 0 and a[0] == b[0] and a[2:] == b[2:]
        assert np.array_equal(a[1].view(np.uint32), b[1].view(np.uint32))
    assert replayed[0][4] == (gl.GL_INVALID_OPERATION if inside else gl.GL_NO_ERROR)


def test_blocks_with_errors_stay_commands_and_fail_on_each_call(unchecked):
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glBegin(0x1234)  # invalid mode
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glEndList()
    commands = fixedgl.current_context().lists.lists[3].commands
    assert [type(c).__name__ for c, _ in commands] == ["EntryPoint"] * 3 + ["RecordedPrimitive"]
    for _ in range(2):
        gl.glCallList(3)
        assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_recorded_blocks_are_reused():
    build_scene()
    gl.glCallList(1)
    hits = reuse.REUSE_STATS.hits
    gl.glCallList(1)
    assert reuse.REUSE_STATS.hits == hits + 1


# --- consecutive recorded primitives drawn as one batch ----------------------------------------

def _strips_list(name: int) -> None:
    """A sphere of quad strips and triangle fans (GLU's), a few polygons and quads crossing the
    view volume, all consecutive in one list."""
    import fixedgl.GLU as glu

    gl.glNewList(name, gl.GL_COMPILE)
    quadric = glu.gluNewQuadric()
    glu.gluSphere(quadric, 1.2, 12, 9)
    for k, mode in enumerate((gl.GL_QUADS, gl.GL_POLYGON, gl.GL_TRIANGLE_STRIP)):
        gl.glBegin(mode)
        gl.glColor3f(0.2 * k, 0.5, 1.0 - 0.3 * k)
        for x, y in ((1.5, 1.5), (2.6, 1.4), (2.5, 2.5), (1.4, 2.6)):  # partly outside the view
            gl.glVertex3f(x - 0.3 * k, y - 0.2 * k, 0.5)
        gl.glEnd()
    gl.glEndList()


def _list_frames(merge: bool, polygon_mode: int, shade_model: int) -> tuple[np.ndarray, list, int]:
    ctx = fixedgl.Context(48, 48)
    fixedgl.make_current(ctx)
    recorded.MERGE_PRIMITIVES = merge
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2, 2, -2, 2, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glShadeModel(shade_model)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, polygon_mode)
    _strips_list(1)
    batches = [type(command).__name__ for command, _ in ctx.lists.lists[1].commands]
    gl.glRotatef(30, 1, 1, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glCallList(1)
    gl.glCallList(1)  # drawn again: reused colors must draw the same
    frame = fixedgl.image(ctx)
    gl.glFeedbackBuffer(200000, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glCallList(1)
    count = len(gl.glRenderMode(gl.GL_RENDER))
    stream = ctx.feedback.buffer.copy()
    fixedgl.make_current(None)
    return frame, [batches, tuple(ctx.current)], (count, stream)


@pytest.mark.parametrize("polygon_mode", [gl.GL_FILL, gl.GL_LINE])
@pytest.mark.parametrize("shade_model", [gl.GL_SMOOTH, gl.GL_FLAT])
def test_consecutive_blocks_draw_as_one_batch_with_the_same_result(polygon_mode, shade_model):
    was = recorded.MERGE_PRIMITIVES
    try:
        alone, (alone_kinds, alone_current), alone_feedback = _list_frames(False, polygon_mode, shade_model)
        merged, (merged_kinds, merged_current), merged_feedback = _list_frames(True, polygon_mode,
                                                                               shade_model)
    finally:
        recorded.MERGE_PRIMITIVES = was
    assert alone_kinds.count("RecordedPrimitive") > 10 and "RecordedRun" not in alone_kinds
    # The sphere (its normal changes between the caps and the strips included) and the polygons:
    # one batch, after the list's first glNormal.
    assert merged_kinds == ["EntryPoint", "RecordedRun"]
    assert (alone != 0).any() and np.array_equal(alone, merged)
    assert alone_current == merged_current
    assert alone_feedback[0] > 0 and alone_feedback[0] == merged_feedback[0]
    assert alone_feedback[1].any()
    assert np.array_equal(alone_feedback[1].view(np.uint32), merged_feedback[1].view(np.uint32))
