"""The geometry pipeline through feedback and selection: assembly, clipping, facing, lists, arrays."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl

WIDTHS = {gl.GL_2D: 2, gl.GL_3D: 3, gl.GL_3D_COLOR: 7, gl.GL_3D_COLOR_TEXTURE: 11, gl.GL_4D_COLOR_TEXTURE: 12}


def feedback(draw, size=4096, kind=gl.GL_3D_COLOR):
    """Run ``draw`` in feedback mode on a 100x100 viewport; return (raw stream, parsed records)."""
    gl.glViewport(0, 0, 100, 100)
    buffer = gl.glFeedbackBuffer(size, kind)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    records = gl.glRenderMode(gl.GL_RENDER)
    width = WIDTHS[kind]
    count = sum(2 if r[0] == gl.GL_PASS_THROUGH_TOKEN
                else 1 + (r[0] == gl.GL_POLYGON_TOKEN) + (len(r) - 1) * width for r in records)
    return buffer[:count], records


def vertex_ids(records):
    """Each record as (token, [vertex ids]) where a vertex's id is stored in its red channel * 16."""
    return [(int(r[0]), [int(round(v.color[0] * 16)) for v in r[1:]]) for r in records]


def ring(n, radius=0.5):
    """n vertices on a circle (counter-clockwise), each tagged with its index in the red channel."""
    def draw_vertices():
        for i in range(n):
            angle = 2 * np.pi * i / n
            gl.glColor3f(i / 16, 0, 0)
            gl.glVertex2f(radius * np.cos(angle), radius * np.sin(angle))
    return draw_vertices


P, L, T = gl.GL_POINT_TOKEN, gl.GL_LINE_TOKEN, gl.GL_POLYGON_TOKEN
DECOMPOSITION = {  # expected records by primitive for 6 vertices (GL 2.1 2.6.1, Mesa's order)
    gl.GL_POINTS: [(P, [i]) for i in range(6)],
    gl.GL_LINES: [(L, [0, 1]), (L, [2, 3]), (L, [4, 5])],
    gl.GL_LINE_STRIP: [(L, [i, i + 1]) for i in range(5)],
    gl.GL_LINE_LOOP: [(L, [i, i + 1]) for i in range(5)] + [(L, [5, 0])],
    gl.GL_TRIANGLES: [(T, [0, 1, 2]), (T, [3, 4, 5])],
    gl.GL_TRIANGLE_STRIP: [(T, [0, 1, 2]), (T, [2, 1, 3]), (T, [2, 3, 4]), (T, [4, 3, 5])],
    gl.GL_TRIANGLE_FAN: [(T, [0, 1, 2]), (T, [0, 2, 3]), (T, [0, 3, 4]), (T, [0, 4, 5])],
    gl.GL_QUADS: [(T, [0, 1, 3]), (T, [1, 2, 3])],
    gl.GL_QUAD_STRIP: [(T, [2, 0, 3]), (T, [0, 1, 3]), (T, [4, 2, 5]), (T, [2, 3, 5])],
    gl.GL_POLYGON: [(T, [1, 2, 0]), (T, [2, 3, 0]), (T, [3, 4, 0]), (T, [4, 5, 0])],
}


@pytest.mark.parametrize("mode", list(DECOMPOSITION), ids=lambda m: repr(m))
def test_primitive_decomposition(mode):
    def draw():
        gl.glBegin(mode)
        ring(6)()
        gl.glEnd()
    _, records = feedback(draw)
    assert vertex_ids(records) == [(int(t), ids) for t, ids in DECOMPOSITION[mode]]


def test_incomplete_primitives_draw_what_is_complete():
    def draw():
        for mode, n in ((gl.GL_TRIANGLES, 2), (gl.GL_QUADS, 7), (gl.GL_LINES, 3), (gl.GL_POLYGON, 2)):
            gl.glBegin(mode)
            ring(n)()
            gl.glEnd()
    _, records = feedback(draw)
    assert vertex_ids(records) == [(T, [0, 1, 3]), (T, [1, 2, 3]), (L, [0, 1])]


def test_window_coordinates_and_raw_layout():
    def draw():
        gl.glDepthRange(0.25, 0.75)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(0.1, 0.2, 0.3, 0.4)
        gl.glVertex4f(0.5, -0.5, 0.5, 2.0)  # ndc (0.25, -0.25, 0.25)
        gl.glEnd()
    raw, _ = feedback(draw, kind=gl.GL_4D_COLOR_TEXTURE)
    # window z = 0.25 + (0.75 - 0.25) * (z_ndc + 1) / 2; the 4th coordinate is the clip w
    expected = [gl.GL_POINT_TOKEN, 62.5, 37.5, 0.5 + 0.25 * 0.25, 2.0, 0.1, 0.2, 0.3, 0.4, 0, 0, 0, 1]
    np.testing.assert_allclose(raw, expected, rtol=1e-6)
    assert raw.dtype == np.float32


def test_clipped_triangle_interpolates_in_clip_space():
    def draw():
        gl.glBegin(gl.GL_TRIANGLES)
        for k, (x, y) in enumerate([(-0.5, -0.5), (1.5, -0.5), (0.0, 0.5)]):
            gl.glColor3f(k / 16, 0, 0)
            gl.glVertex2f(x, y)
        gl.glEnd()
    _, records = feedback(draw)
    # Edge v0-v1 leaves at x = 1 (t = 3/4), edge v1-v2 comes back at x = 1 (t = 1/3).
    assert [len(r) - 1 for r in records] == [3, 3]
    first = records[0]
    np.testing.assert_allclose(first[1].vertex, (100, 25, 0.5), atol=1e-4)
    np.testing.assert_allclose(first[1].color[0], 0.75 / 16, atol=1e-6)
    np.testing.assert_allclose(first[2].vertex, (100, 125 / 3, 0.5), atol=1e-4)  # y_ndc = -1/6
    np.testing.assert_allclose(first[3].vertex, (25, 25, 0.5), atol=1e-4)


def test_points_and_lines_clip():
    def draw():
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glVertex2f(1.5, 0)  # outside: vanishes
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(0, 0)
        gl.glVertex2f(2, 0)  # clipped at x = 1
        gl.glEnd()
    _, records = feedback(draw)
    assert [int(r[0]) for r in records] == [P, L]
    np.testing.assert_allclose(records[1][2].vertex[:2], (100, 50))


def test_user_clip_plane_is_stored_in_eye_space():
    gl.glTranslatef(0.25, 0, 0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (-1, 0, 0, 0))  # keep object x <= 0, i.e. eye x <= 0.25
    np.testing.assert_allclose(gl.glGetClipPlane(gl.GL_CLIP_PLANE0), (-1, 0, 0, 0.25))
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_CLIP_PLANE0)

    def draw():
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0.2, 0)
        gl.glVertex2f(0.3, 0)
        gl.glEnd()
    _, records = feedback(draw)
    assert len(records) == 1
    np.testing.assert_allclose(records[0][1].vertex[0], 60)


def quad(winding):
    def draw():
        gl.glBegin(gl.GL_TRIANGLES)
        for x, y in ([(0, 0), (0.5, 0), (0, 0.5)] if winding == "ccw" else [(0, 0), (0, 0.5), (0.5, 0)]):
            gl.glNormal3f(0, 0, 1)
            gl.glVertex2f(x, y)
        gl.glEnd()
    return draw


@pytest.mark.parametrize("front_face", [gl.GL_CCW, gl.GL_CW])
@pytest.mark.parametrize("winding", ["ccw", "cw"])
def test_two_sided_color_by_window_winding(front_face, winding):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (1, 0, 0, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0, 0, 1, 1))
    gl.glFrontFace(front_face)
    _, records = feedback(quad(winding))
    front = (winding == "ccw") == (front_face == gl.GL_CCW)
    np.testing.assert_allclose(records[0][1].color[:3], (1, 0, 0) if front else (0, 0, 1))


@pytest.mark.parametrize("cull, winding, drawn", [
    (gl.GL_BACK, "ccw", True), (gl.GL_BACK, "cw", False), (gl.GL_FRONT, "ccw", False),
    (gl.GL_FRONT_AND_BACK, "ccw", False),
])
def test_culling(cull, winding, drawn):
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(cull)
    _, records = feedback(quad(winding))
    assert bool(records) == drawn


def test_flat_shading_uses_the_provoking_vertex():
    gl.glShadeModel(gl.GL_FLAT)

    def draw():
        gl.glBegin(gl.GL_QUADS)
        ring(4)()
        gl.glEnd()
        gl.glBegin(gl.GL_POLYGON)
        ring(4)()
        gl.glEnd()
    _, records = feedback(draw)
    assert [ids for _, ids in vertex_ids(records)] == [[3, 3, 3]] * 2 + [[0, 0, 0]] * 2


def test_polygon_mode_line_emits_boundary_edges():
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)

    def draw():
        gl.glBegin(gl.GL_QUADS)
        ring(4)()
        gl.glEnd()
    _, records = feedback(draw)
    assert vertex_ids(records) == [(gl.GL_LINE_RESET_TOKEN, [3, 0]), (L, [0, 1]), (L, [1, 2]), (L, [2, 3])]


def test_per_vertex_material_inside_begin_end():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (1, 1, 1, 1))

    def draw():
        gl.glBegin(gl.GL_POINTS)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (1, 0, 0, 1))
        gl.glVertex2f(0, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0, 1, 0, 1))
        gl.glVertex2f(0.1, 0)
        gl.glVertex2f(0.2, 0)
        gl.glEnd()
    _, records = feedback(draw)
    colors = [tuple(np.round(r[1].color[:3], 6)) for r in records]
    assert colors == [(1, 0, 0), (0, 1, 0), (0, 1, 0)]
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), (0, 1, 0, 1))


def test_color_material_inside_begin_end_follows_each_vertex():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 0, 1))

    def draw():
        gl.glBegin(gl.GL_POINTS)
        for value in (0.25, 0.5):
            gl.glColor3f(value, 0, 0)
            gl.glVertex2f(0, 0)
        gl.glEnd()
    _, records = feedback(draw)
    assert [round(float(r[1].color[0]), 6) for r in records] == [0.25, 0.5]
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT), (0.5, 0, 0, 1))


def arrays_of_ring(n):
    angles = 2 * np.pi * np.arange(n) / n
    vertices = np.stack([0.5 * np.cos(angles), 0.5 * np.sin(angles)], axis=1).astype(np.float32)
    colors = np.stack([np.arange(n) / 16, np.zeros(n), np.zeros(n)], axis=1).astype(np.float32)
    return vertices, colors


@pytest.mark.parametrize("mode", list(DECOMPOSITION), ids=lambda m: repr(m))
def test_arrays_elements_and_lists_match_immediate_mode(mode):
    def immediate():
        gl.glBegin(mode)
        ring(6)()
        gl.glEnd()
    expected = feedback(immediate)[0]
    vertices, colors = arrays_of_ring(6)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
    np.testing.assert_allclose(feedback(lambda: gl.glDrawArrays(mode, 0, 6))[0], expected, atol=1e-5)
    indices = np.arange(6, dtype=np.uint16)
    np.testing.assert_allclose(
        feedback(lambda: gl.glDrawElements(mode, 6, gl.GL_UNSIGNED_SHORT, indices))[0], expected, atol=1e-5)

    def elements():
        gl.glBegin(mode)
        for i in range(6):
            gl.glArrayElement(i)
        gl.glEnd()
    np.testing.assert_allclose(feedback(elements)[0], expected, atol=1e-5)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDrawArrays(mode, 0, 6)
    gl.glEndList()
    vertices[:] = 0  # arrays are read when the list is compiled, not when it is called
    np.testing.assert_allclose(feedback(lambda: gl.glCallList(name))[0], expected, atol=1e-5)


def test_interleaved_arrays():
    data = np.array([[1, 0, 0, 0, 0, 0], [0, 1, 0, 0.5, 0, 0]], dtype=np.float32)  # C3F_V3F
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, data)
    _, records = feedback(lambda: gl.glDrawArrays(gl.GL_POINTS, 0, 2))
    np.testing.assert_allclose([r[1].color[:3] for r in records], [[1, 0, 0], [0, 1, 0]])
    np.testing.assert_allclose(records[1][1].vertex[:2], (75, 50))


def test_display_list_records_state_and_respects_modes():
    gl.glEnable(gl.GL_LIGHTING)
    name = gl.glGenLists(2)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1))
    gl.glEndList()
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), (0.2, 0.2, 0.2, 1), rtol=1e-6)
    gl.glCallList(name)
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), (0.5, 0.5, 0.5, 1))
    gl.glNewList(name + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glCallList(name)
    gl.glEndList()
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_FLAT
    assert gl.glIsList(name + 1) and not gl.glIsList(name + 2)
    gl.glListBase(name)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glCallLists([1])
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_FLAT
    gl.glDeleteLists(name, 2)
    assert not gl.glIsList(name)
    assert gl.glGenLists(0) == 0


def test_list_errors():
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glEndList()
    assert caught.value.err == gl.GL_INVALID_OPERATION
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glNewList(0, gl.GL_COMPILE)
    assert caught.value.err == gl.GL_INVALID_VALUE
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glNewList(1, gl.GL_RENDER)
    assert caught.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glGenLists(-1)
    assert caught.value.err == gl.GL_INVALID_VALUE
    gl.glNewList(1, gl.GL_COMPILE)
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glNewList(2, gl.GL_COMPILE)
    assert caught.value.err == gl.GL_INVALID_OPERATION
    gl.glEndList()


def test_draw_errors():
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glDrawArrays(0x20, 0, 3)
    assert caught.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glDrawArrays(gl.GL_POINTS, 0, -1)
    assert caught.value.err == gl.GL_INVALID_VALUE
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glVertexPointer(5, gl.GL_FLOAT, 0, [0.0] * 10)
    assert caught.value.err == gl.GL_INVALID_VALUE
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glDrawElements(gl.GL_POINTS, 1, gl.GL_FLOAT, [0])
    assert caught.value.err == gl.GL_INVALID_ENUM
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glRenderMode(gl.GL_FEEDBACK)  # no feedback buffer yet
    assert caught.value.err == gl.GL_INVALID_OPERATION


def test_feedback_overflow_raises_like_pyopengl():
    def draw():
        gl.glBegin(gl.GL_POINTS)
        ring(4)()
        gl.glEnd()
    with pytest.raises(fixedgl.GLError) as caught:
        feedback(draw, size=10)
    assert caught.value.err == gl.GL_STACK_OVERFLOW
    assert gl.glGetIntegerv(gl.GL_RENDER_MODE) == gl.GL_RENDER


def test_pass_through_keeps_its_place():
    def draw():
        gl.glPassThrough(7)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(0, 0)
        gl.glEnd()
        gl.glPassThrough(8)
    _, records = feedback(draw)
    assert [int(r[0]) for r in records] == [gl.GL_PASS_THROUGH_TOKEN, P, gl.GL_PASS_THROUGH_TOKEN]
    assert records[0][1] == 7 and records[2][1] == 8


def test_selection_hit_records():
    gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0, 0, 0.5)  # window z 0.25
    gl.glVertex3f(0, 0, -0.5)  # window z 0.75
    gl.glEnd()
    gl.glLoadName(2)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(5, 0, 0)  # clipped: no hit for name 2
    gl.glEnd()
    gl.glPushName(3)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)
    hits = gl.glRenderMode(gl.GL_RENDER)
    assert [h.names for h in hits] == [[1], [2, 3]]
    np.testing.assert_allclose((hits[0].near, hits[0].far), (0.75, 0.25)[::-1], atol=1e-9)
    np.testing.assert_allclose((hits[1].near, hits[1].far), (0.5, 0.5), atol=1e-9)


def test_name_stack_errors_in_select_mode():
    gl.glSelectBuffer(16)
    gl.glRenderMode(gl.GL_SELECT)
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glPopName()
    assert caught.value.err == gl.GL_STACK_UNDERFLOW
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glLoadName(1)
    assert caught.value.err == gl.GL_INVALID_OPERATION
    for i in range(64):
        gl.glPushName(i)
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glPushName(64)
    assert caught.value.err == gl.GL_STACK_OVERFLOW
    gl.glRenderMode(gl.GL_RENDER)


def test_rect_is_one_quad_like_mesa():
    _, records = feedback(lambda: gl.glRectf(-0.5, -0.5, 0.5, 0.5))
    assert [int(r[0]) for r in records] == [T, T]
    np.testing.assert_allclose([v.vertex[:2] for v in records[0][1:]], [[25, 25], [75, 25], [25, 75]])


def test_lists_record_ctypes_and_array_arguments_as_they_were():
    import array
    import ctypes

    fixedgl.make_current(fixedgl.Context(8, 8))
    color = (ctypes.c_float * 4)(0.25, 0.5, 0.75, 1.0)
    normal = array.array("f", (0.0, 1.0, 0.0))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glColor4fv(color)
    gl.glNormal3fv(normal)
    gl.glEndList()
    color[0], normal[1] = 0.0, -1.0  # edits after compiling do not reach the list
    gl.glCallList(1)
    assert np.allclose(gl.glGetFloatv(gl.GL_CURRENT_COLOR), (0.25, 0.5, 0.75, 1.0))
    assert np.allclose(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), (0.0, 1.0, 0.0))


def _immediate_scene(defer: bool, polygon_mode: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Strips, fans, quads and polygons in immediate mode, with attribute and state changes between
    them; the frame, the feedback stream, and how many batches reached the pipeline."""
    from fixedgl.api import immediate
    from fixedgl.pipeline import output

    drawn = []
    real_draw = output.draw_batch

    def counting_draw(ctx, batch):
        drawn.append(len(batch))
        real_draw(ctx, batch)

    was = immediate.DEFER_POLYGONS
    immediate.DEFER_POLYGONS = defer
    immediate.draw_batch, output.draw_batch = counting_draw, counting_draw
    try:
        ctx = fixedgl.Context(40, 40)
        fixedgl.make_current(ctx)
        gl.glOrtho(-2, 2, -2, 2, -2, 2)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, polygon_mode)

        def draw() -> None:
            for k, mode in enumerate((gl.GL_TRIANGLE_STRIP, gl.GL_QUADS, gl.GL_TRIANGLE_FAN, gl.GL_POLYGON,
                                      gl.GL_QUAD_STRIP, gl.GL_TRIANGLES)):
                gl.glColor3f(0.2 * k, 1.0 - 0.15 * k, 0.5)  # outside glBegin/glEnd: no flush
                gl.glNormal3f(0.0, 0.3 * k, 1.0)
                gl.glBegin(mode)
                for j, (x, y) in enumerate(((-1.8, -1.0), (-0.5, 1.7), (0.4, -1.6), (2.3, 0.9), (1.0, 2.2),
                                            (-2.2, 1.9))):
                    gl.glTexCoord2f(x, y)
                    gl.glVertex3f(x + 0.1 * k, y - 0.1 * k, 0.2 * j - 0.5)
                gl.glEnd()
                if k == 3:
                    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)  # a state change: the queue is drawn

        draw()
        frame = fixedgl.image(ctx).copy()
        gl.glFeedbackBuffer(20000, gl.GL_3D_COLOR)
        gl.glRenderMode(gl.GL_FEEDBACK)
        draw()
        records = gl.glRenderMode(gl.GL_RENDER)
        assert len(records) > 0
        stream = ctx.feedback.buffer.copy()
    finally:
        immediate.DEFER_POLYGONS = was
        immediate.draw_batch, output.draw_batch = real_draw, real_draw
        fixedgl.make_current(None)
    return frame, stream, len(drawn)


@pytest.mark.parametrize("polygon_mode", [gl.GL_FILL, gl.GL_LINE])
def test_immediate_primitives_drawn_together_draw_what_they_draw_alone(polygon_mode):
    alone_frame, alone_stream, alone_batches = _immediate_scene(False, polygon_mode)
    frame, stream, batches = _immediate_scene(True, polygon_mode)
    assert alone_batches == 12 and batches == 4  # per pass: 4 + 2 primitives, split by glMaterial
    assert (alone_frame[..., :3] != 0).any() and np.array_equal(alone_frame, frame)
    assert alone_stream.any() and np.array_equal(alone_stream.view(np.uint32), stream.view(np.uint32))


def test_per_vertex_shortcuts_store_what_the_general_path_stores():
    """glColor/glNormal/glTexCoord/glVertex given Python floats (the shortcut) and numpy floats
    (the general path) leave the same state and record the same vertices."""
    results = []
    for number in (float, np.float64):
        fixedgl.make_current(fixedgl.Context(8, 8))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(number(0.25), number(0.5), number(0.75))  # outside: the material follows
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(number(0.0), number(0.6), number(0.8))
        gl.glTexCoord2d(number(0.5), number(0.25))
        gl.glColor4f(number(0.1), number(0.2), number(0.3), number(0.4))
        gl.glVertex2f(number(1.0), number(2.0))
        gl.glVertex3d(number(1.0), number(2.0), number(3.0))
        gl.glVertex4f(number(1.0), number(2.0), number(3.0), number(2.0))
        ctx = fixedgl.current_context()
        batch = ctx.immediate.to_batch(ctx.immediate_materials)
        gl.glEnd()
        results.append((batch.positions.tolist(), batch.colors.tolist(), batch.normals.tolist(),
                        batch.texcoords.tolist(), gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE).tolist(),
                        gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist(), ctx.version > 0))
    fixedgl.make_current(None)
    assert results[0] == results[1]
    assert results[0][0] == [[1, 2, 0, 1], [1, 2, 3, 1], [1, 2, 3, 2]]
    assert np.allclose(results[0][4], (0.1, 0.2, 0.3, 0.4))  # glEnd: tracking the last color
