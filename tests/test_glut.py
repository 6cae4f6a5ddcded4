"""fixedgl.GLUT: the session and window state, the main loop and its drivers, the shapes' GL calls.

The shapes are compared with the real freeglut in compat_tests/test_glut_shapes.py; here their
call sequences are checked against freeglut's rules with a recording stand-in. The window driver
runs under Xvfb in a subprocess (test_window_driver_under_xvfb), with real X input events.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
import fixedgl.GLUT as glut
from fixedgl import frames
from fixedgl.glut import GLUTError, drawing_to, events, loop, teapot
from fixedgl.glut.recording import ArrayRecorder
from fixedgl.glut.session import STATE
from fixedgl.glut.xvfb import virtual_display

PROJECT_ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def fresh_glut():
    loop.reset()
    yield
    loop.reset()


DOUBLE_DEPTH = glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH


def session(width: int = 64, height: int = 48, mode: int = DOUBLE_DEPTH, frames_budget: int | None = None,
            **options) -> tuple[loop.HeadlessDriver, int]:
    driver = loop.run_headless(frames=frames_budget, **options)
    glut.glutInit(["prog"])
    glut.glutInitDisplayMode(mode)
    glut.glutInitWindowSize(width, height)
    window = glut.glutCreateWindow(b"test")
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    return driver, window


# --- constants, glutInit, windows -------------------------------------------------------------------

def test_constants_have_freeglut_values():
    assert (glut.GLUT_DOUBLE, glut.GLUT_DEPTH, glut.GLUT_ELAPSED_TIME) == (2, 0x10, 700)
    assert (glut.GLUT_KEY_NUM_LOCK, glut.GLUT_KEY_BEGIN, glut.GLUT_KEY_DELETE) == (0x6D, 0x6E, 0x6F)
    assert (glut.GLUT_FULL_SCREEN, glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_KEY_F1) == (0x1FF, 0x1F9, 1)
    assert repr(glut.GLUT_WINDOW_WIDTH) == "GLUT_WINDOW_WIDTH"
    assert glut.HAVE_FREEGLUT is True


def test_init_consumes_freeglut_options_and_returns_bytes():
    remaining = glut.glutInit(["prog", "-geometry", "120x90+5+6", "-x", "-direct", "-display", ":9", "y"])
    assert remaining == [b"prog", b"-x", b"y"]
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_WIDTH) == 120
    assert glut.glutGet(glut.GLUT_INIT_WINDOW_HEIGHT) == 90
    assert (glut.glutGet(glut.GLUT_INIT_WINDOW_X), glut.glutGet(glut.GLUT_INIT_WINDOW_Y)) == (5, 6)
    assert glut.glutInit(["again"]) == (["again"],)  # PyOpenGL: a second glutInit changes nothing


def test_init_defaults_are_freegluts():
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 0
    glut.glutInit()
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 1
    assert (glut.glutGet(glut.GLUT_INIT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_INIT_WINDOW_X)) == (300, -1)
    assert glut.glutGet(glut.GLUT_INIT_DISPLAY_MODE) == glut.GLUT_RGBA | glut.GLUT_SINGLE | glut.GLUT_DEPTH
    assert glut.glutGet(glut.GLUT_VERSION) == 30400
    assert glut.glutGet(glut.GLUT_ACTION_ON_WINDOW_CLOSE) == glut.GLUT_ACTION_EXIT
    assert glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 0  # no current window


def test_calls_before_init_or_without_window_fail_as_in_freeglut():
    with pytest.raises(GLUTError, match="called without first calling 'glutInit'"):
        glut.glutCreateWindow("x")
    glut.glutInit()
    with pytest.raises(GLUTError, match="with no current window defined"):
        glut.glutPostRedisplay()
    with pytest.raises(GLUTError, match="no windows created"):
        glut.glutMainLoop()
    glut.glutCreateWindow("x")
    with pytest.raises(GLUTError, match="NULL display callback"):
        glut.glutDisplayFunc(None)
    with pytest.raises(GLUTError, match="No display callback registered for window 1"):
        glut.glutMainLoopEvent()


def test_create_window_makes_a_context_of_its_size_current():
    _, first = session(64, 48)
    ctx = fixedgl.current_context()
    assert first == 1 and glut.glutGetWindow() == 1
    assert (ctx.width, ctx.height) == (64, 48)
    assert tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)) == (0, 0, 64, 48)
    glut.glutInitWindowSize(20, 10)
    second = glut.glutCreateWindow("second")
    assert second == 2 and fixedgl.current_context() is not ctx
    glut.glutSetWindow(first)
    assert fixedgl.current_context() is ctx and glut.glutGet(glut.GLUT_WINDOW_WIDTH) == 64
    glut.glutSetWindow(99)            # unknown: ignored, as freeglut does
    assert glut.glutGetWindow() == first


def test_glutget_window_and_buffer_queries():
    session(64, 48, DOUBLE_DEPTH | glut.GLUT_STENCIL, screen=(800, 600))
    values = {name: glut.glutGet(getattr(glut, name)) for name in (
        "GLUT_WINDOW_X", "GLUT_WINDOW_Y", "GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT",
        "GLUT_WINDOW_DOUBLEBUFFER",
        "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_STENCIL_SIZE", "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_RGBA",
        "GLUT_WINDOW_BUFFER_SIZE", "GLUT_SCREEN_WIDTH", "GLUT_SCREEN_HEIGHT", "GLUT_WINDOW_PARENT",
        "GLUT_WINDOW_NUM_CHILDREN", "GLUT_WINDOW_CURSOR", "GLUT_DISPLAY_MODE_POSSIBLE", "GLUT_FULL_SCREEN")}
    assert values == {
        "GLUT_WINDOW_X": 0, "GLUT_WINDOW_Y": 0, "GLUT_WINDOW_WIDTH": 64, "GLUT_WINDOW_HEIGHT": 48,
        "GLUT_WINDOW_DOUBLEBUFFER": 1, "GLUT_WINDOW_DEPTH_SIZE": 24, "GLUT_WINDOW_STENCIL_SIZE": 8,
        "GLUT_WINDOW_ALPHA_SIZE": 0, "GLUT_WINDOW_RGBA": 1, "GLUT_WINDOW_BUFFER_SIZE": 24,
        "GLUT_SCREEN_WIDTH": 800, "GLUT_SCREEN_HEIGHT": 600, "GLUT_WINDOW_PARENT": 0,
        "GLUT_WINDOW_NUM_CHILDREN": 0, "GLUT_WINDOW_CURSOR": glut.GLUT_CURSOR_INHERIT,
        "GLUT_DISPLAY_MODE_POSSIBLE": 1, "GLUT_FULL_SCREEN": 0}
    assert glut.glutGet(0x7777) == -1
    assert glut.glutDeviceGet(glut.GLUT_HAS_KEYBOARD) == 1 and glut.glutDeviceGet(glut.GLUT_HAS_JOYSTICK) == 0
    assert glut.glutLayerGet(glut.GLUT_OVERLAY_POSSIBLE) == 0
    glut.glutFullScreen()             # nothing changes headless but the flag
    assert glut.glutGet(glut.GLUT_FULL_SCREEN) == 1


# --- the main loop --------------------------------------------------------------------------------------

def test_reshape_then_visibility_then_timers_then_display():
    driver, _ = session(64, 48, frames_budget=1)
    log = []
    glut.glutDisplayFunc(lambda: (log.append("display"), glut.glutSwapBuffers()))
    glut.glutReshapeFunc(lambda w, h: log.append(("reshape", w, h)))
    glut.glutVisibilityFunc(lambda state: log.append(("visibility", state)))
    glut.glutTimerFunc(0, lambda value: log.append(("timer", value)), 7)
    glut.glutMainLoop()
    assert log == [("reshape", 64, 48), ("visibility", glut.GLUT_VISIBLE), ("timer", 7), "display"]
    assert driver.stop_reason == "frames" and driver.frame_count == 1
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 1  # a budget stop keeps the session


def test_window_status_replaces_visibility():
    session(frames_budget=1)
    log = []
    glut.glutVisibilityFunc(lambda state: log.append(("visibility", state)))
    glut.glutWindowStatusFunc(lambda state: log.append(("status", state)))
    glut.glutDisplayFunc(glut.glutSwapBuffers)
    glut.glutMainLoop()
    assert log == [("status", glut.GLUT_FULLY_RETAINED)]


def test_default_reshape_sets_the_viewport_and_resizes_the_framebuffer():
    session(64, 48)
    sizes = []

    def display():
        ctx = fixedgl.current_context()
        sizes.append((tuple(gl.glGetIntegerv(gl.GL_VIEWPORT)), ctx.raster.image().shape[:2]))
        if len(sizes) == 1:
            glut.glutReshapeWindow(30, 20)
        else:
            glut.glutLeaveMainLoop()

    glut.glutDisplayFunc(display)
    glut.glutMainLoop()
    assert sizes == [((0, 0, 64, 48), (48, 64)), ((0, 0, 30, 20), (20, 30))]


def test_timers_fire_in_due_order_on_the_virtual_clock():
    driver, _ = session()
    fired = []

    def timer(value):
        fired.append((value, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        if value == 1:
            glut.glutLeaveMainLoop()

    glut.glutDisplayFunc(lambda: None)
    glut.glutTimerFunc(300, timer, 1)
    glut.glutTimerFunc(100, timer, 2)
    glut.glutTimerFunc(100, timer, 3)
    glut.glutMainLoop()
    assert fired == [(2, 100), (3, 100), (1, 300)]   # virtual time jumps to each timer
    assert driver.stop_reason == "leave"


def test_animation_timer_and_frame_budget():
    driver, _ = session(frames_budget=5)
    stamps = []

    def display():
        stamps.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
        glut.glutSwapBuffers()

    def tick(value):
        glut.glutPostRedisplay()
        glut.glutTimerFunc(40, tick, value + 1)

    glut.glutDisplayFunc(display)
    glut.glutTimerFunc(40, tick, 0)
    glut.glutMainLoop()
    assert len(stamps) == 5 and driver.frame_count == 5
    assert stamps == [0, 40, 80, 120, 160]


def test_idle_runs_between_frames_and_frames_reach_on_frame():
    seen = []
    driver, window = session(frames_budget=4, on_frame=seen.append)
    counts = {"idle": 0, "display": 0}

    def display():
        counts["display"] += 1
        gl.glClearColor(0.0, counts["display"] / 4, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()

    def idle():
        counts["idle"] += 1
        glut.glutPostRedisplay()

    glut.glutDisplayFunc(display)
    glut.glutIdleFunc(idle)
    glut.glutMainLoop()
    assert counts == {"display": 4, "idle": 3}
    assert [(f.index, f.window, f.how) for f in seen] == [(i, window, "glutSwapBuffers") for i in range(1, 5)]
    assert seen[-1].context.raster.image()[0, 0].tolist() == [0, 255, 0, 255]
    assert glut.glutMainLoop() is None and driver.frame_count == 4   # the budget is spent


def test_leave_main_loop_exits_with_freeglut_default_action():
    session()
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_EXIT)
    glut.glutDisplayFunc(glut.glutLeaveMainLoop)
    with pytest.raises(SystemExit) as exited:
        glut.glutMainLoop()
    assert exited.value.code == 0
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 0   # the session is over, glutInit may run again


def test_leave_main_loop_returns_when_asked_and_ends_the_session():
    driver, _ = session()
    glut.glutDisplayFunc(glut.glutLeaveMainLoop)
    glut.glutMainLoop()
    assert driver.stop_reason == "leave" and glut.glutGet(glut.GLUT_INIT_STATE) == 0
    glut.glutInit()                                   # a new session
    assert glut.glutGet(glut.GLUT_INIT_STATE) == 1 and glut.glutGet(glut.GLUT_ELAPSED_TIME) == 0


def test_loop_returns_when_nothing_can_happen_and_when_stalled():
    driver, _ = session()
    displays = []
    glut.glutDisplayFunc(lambda: displays.append(1))
    glut.glutMainLoop()
    assert displays == [1] and driver.stop_reason == "idle"
    loop.reset()
    driver, _ = session(stall_limit=50)
    glut.glutDisplayFunc(lambda: None)
    glut.glutIdleFunc(lambda: None)                   # busy, never draws
    glut.glutMainLoop()
    assert driver.stop_reason == "stalled"


def test_budget_can_raise_for_programs_with_their_own_loop():
    session(frames_budget=2, on_budget="raise")
    glut.glutDisplayFunc(lambda: (glut.glutPostRedisplay(), glut.glutSwapBuffers()))
    with pytest.raises(loop.FrameBudgetReached) as reached:
        for _ in range(100):
            glut.glutMainLoopEvent()
    assert reached.value.frame.index == 2


def test_flushes_count_as_frames_only_in_single_buffered_windows():
    driver, _ = session(mode=glut.GLUT_RGBA | glut.GLUT_DOUBLE)
    ctx = fixedgl.current_context()
    frames.frame_finished(ctx, "glFlush")
    assert driver.frame_count == 0
    glut.glutSwapBuffers()
    assert driver.frame_count == 1
    glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_SINGLE)
    glut.glutCreateWindow("single")
    gl.glFlush()
    assert driver.frame_count == 2


def test_input_events_reach_the_callbacks_with_modifiers():
    _, window = session()
    record = STATE.windows[window]
    log = []
    glut.glutDisplayFunc(lambda: None)
    glut.glutKeyboardFunc(lambda key, x, y: log.append(("key", key, x, y, glut.glutGetModifiers())))
    glut.glutKeyboardUpFunc(lambda key, x, y: log.append(("key up", key, x, y)))
    glut.glutSpecialFunc(lambda key, x, y: log.append(("special", key, x, y)))
    glut.glutMouseFunc(lambda button, state, x, y: log.append(("mouse", button, state, x, y)))
    glut.glutMotionFunc(lambda x, y: log.append(("motion", x, y)))
    glut.glutPassiveMotionFunc(lambda x, y: log.append(("passive", x, y)))
    events.post_event(record, "keyboard", b"a", 3, 4, modifiers=glut.GLUT_ACTIVE_SHIFT)
    events.post_event(record, "keyboard_up", b"a", 3, 4)
    events.post_event(record, "special", glut.GLUT_KEY_LEFT, 5, 6)
    events.post_event(record, "mouse", glut.GLUT_LEFT_BUTTON, glut.GLUT_DOWN, 7, 8)
    events.post_event(record, "motion", 9, 10)
    events.post_event(record, "passive_motion", 11, 12)
    glut.glutCreateMenu(lambda value: None)
    glut.glutAddMenuEntry("entry", 1)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    events.post_event(record, "mouse", glut.GLUT_RIGHT_BUTTON, glut.GLUT_DOWN, 1, 1)   # opens the menu
    glut.glutMainLoopEvent()
    assert log == [("key", b"a", 3, 4, glut.GLUT_ACTIVE_SHIFT), ("key up", b"a", 3, 4),
                   ("special", glut.GLUT_KEY_LEFT, 5, 6), ("mouse", 0, 0, 7, 8), ("motion", 9, 10),
                   ("passive", 11, 12)]
    assert glut.glutGetModifiers() == 0
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 1


def test_destroyed_windows_lose_their_callbacks_and_end_the_loop():
    driver, window = session()
    closed, displays = [], []
    glut.glutDisplayFunc(lambda: (displays.append(1), glut.glutDestroyWindow(window)))
    glut.glutCloseFunc(lambda: closed.append(glut.glutGetWindow()))
    glut.glutMainLoop()
    assert displays == [1] and closed == [window]
    assert driver.stop_reason == "no windows"


def test_display_runs_with_its_window_current_and_restores_the_previous():
    session(frames_budget=2)
    current = []
    glut.glutDisplayFunc(lambda: (current.append(glut.glutGetWindow()), glut.glutSwapBuffers()))
    second = glut.glutCreateWindow("second")
    glut.glutDisplayFunc(lambda: (current.append(glut.glutGetWindow()), glut.glutSwapBuffers()))
    glut.glutMainLoop()
    assert current == [1, 2] and glut.glutGetWindow() == second


def test_a_legacy_program_draws_a_lit_teapot_headless():
    """The usual GLUT program shape, through the frame hook the runner uses."""
    images = []
    loop.run_headless(frames=1, on_frame=lambda frame: images.append(frame.context.raster.image()))
    glut.glutInit()
    glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(80, 60)
    glut.glutCreateWindow(b"teapot")

    def reshape(w, h):
        gl.glViewport(0, 0, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1.6, 1.6, -1.2, 1.2, -5, 5)
        gl.glMatrixMode(gl.GL_MODELVIEW)

    def display():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        glut.glutSolidTeapot(0.8)
        glut.glutSwapBuffers()

    glut.glutReshapeFunc(reshape)
    glut.glutDisplayFunc(display)
    glut.glutMainLoop()
    image = images[0]
    assert image.shape == (60, 80, 4)
    lit = image[..., :3].max(axis=2) > 0
    assert lit[30, 40] and not lit[2, 2] and 0.2 < lit.mean() < 0.6


# --- shapes: freeglut's call sequences -------------------------------------------------------------------

GL_ARRAYS = [("glEnableClientState", gl.GL_VERTEX_ARRAY), ("glEnableClientState", gl.GL_NORMAL_ARRAY),
             ("glVertexPointer", 3, gl.GL_FLOAT, 0), ("glNormalPointer", gl.GL_FLOAT, 0)]
GL_DONE = [("glDisableClientState", gl.GL_VERTEX_ARRAY), ("glDisableClientState", gl.GL_NORMAL_ARRAY)]


def record(draw) -> ArrayRecorder:
    with drawing_to(ArrayRecorder()) as recorder:
        draw()
    return recorder


def draw_calls(recorder: ArrayRecorder) -> list[tuple]:
    return [call[:3] if call[0] == "glDrawElements" else call[:4] for call in recorder.draws()]


def test_solid_sphere_is_one_strip_per_stack():
    recorder = record(lambda: glut.glutSolidSphere(2.0, 8, 4))
    calls = recorder.calls
    assert [c[:4] if c[0] == "glVertexPointer" else c[:3] for c in calls[:4]] == GL_ARRAYS
    assert calls[-2:] == GL_DONE
    assert draw_calls(recorder) == [("glDrawElements", gl.GL_TRIANGLE_STRIP, 18)] * 4
    first = recorder.draws()[0]
    assert first[4][:4].tolist() == [1, 0, 2, 0]         # (j + 1, top) pairs
    positions, normals = first[5]["vertex"], first[5]["normal"]
    np.testing.assert_allclose(np.linalg.norm(positions, axis=1), 2.0, rtol=1e-6)
    np.testing.assert_allclose(positions, 2.0 * normals, rtol=1e-6)


def test_wire_shapes_draw_freeglut_loops_and_strips():
    assert draw_calls(record(lambda: glut.glutWireSphere(1, 6, 3))) == (
        [("glDrawElements", gl.GL_LINE_STRIP, 4)] * 6 + [("glDrawElements", gl.GL_LINE_LOOP, 6)] * 2)
    assert draw_calls(record(lambda: glut.glutWireTorus(0.2, 1, 5, 7))) == (
        [("glDrawElements", gl.GL_LINE_LOOP, 5)] * 7 + [("glDrawElements", gl.GL_LINE_LOOP, 7)] * 5)
    assert draw_calls(record(lambda: glut.glutWireCone(1, 1, 6, 2))) == (
        [("glDrawElements", gl.GL_LINES, 12)] + [("glDrawElements", gl.GL_LINE_LOOP, 6)] * 2)
    assert draw_calls(record(glut.glutWireTetrahedron)) == [
        ("glDrawArrays", gl.GL_LINE_LOOP, 3 * i, 3) for i in range(4)]
    wire_teapot = draw_calls(record(lambda: glut.glutWireTeapot(1)))
    assert wire_teapot == [("glDrawElements", gl.GL_LINE_STRIP, 10)] * 640


def test_polyhedra_are_triangles_or_triangulated_faces():
    assert draw_calls(record(glut.glutSolidIcosahedron)) == [("glDrawArrays", gl.GL_TRIANGLES, 0, 60)]
    assert draw_calls(record(lambda: glut.glutSolidCube(1))) == [("glDrawElements", gl.GL_TRIANGLES, 36)]
    assert draw_calls(record(glut.glutSolidDodecahedron)) == [("glDrawElements", gl.GL_TRIANGLES, 108)]
    cube = record(lambda: glut.glutSolidCube(3)).draws()[0][5]
    assert np.abs(cube["vertex"]).max() == 1.5 and set(np.abs(cube["normal"]).sum(axis=1)) == {1.0}


def test_solid_teapot_uses_texture_coordinates_and_disables_them():
    recorder = record(lambda: glut.glutSolidTeapot(1))
    names = [c for c in recorder.calls if c[0] in ("glEnableClientState", "glDisableClientState")]
    assert ("glEnableClientState", gl.GL_TEXTURE_COORD_ARRAY) in names
    assert names[-1] == ("glDisableClientState", gl.GL_TEXTURE_COORD_ARRAY)
    (draw,) = recorder.draws()
    assert draw[1:3] == (gl.GL_TRIANGLES, 32 * 49 * 6)
    assert set(draw[5]) == {"vertex", "normal", "texcoord"}
    np.testing.assert_allclose(np.linalg.norm(draw[5]["normal"], axis=1), 1.0, rtol=1e-5)


def test_teapot_keeps_the_first_calls_normals_as_freeglut_does():
    teapot.reset_caches()
    first = record(lambda: glut.glutSolidTeapot(1.0)).draws()[0][5]
    smaller = record(lambda: glut.glutSolidTeapot(0.5)).draws()[0][5]
    np.testing.assert_array_equal(smaller["vertex"], first["vertex"] * np.float32(0.5))
    assert smaller["normal"] is not first["normal"]
    np.testing.assert_array_equal(smaller["normal"], first["normal"])


def test_degenerate_arguments_draw_nothing():
    for draw in (lambda: glut.glutSolidSphere(1, 0, 4), lambda: glut.glutWireSphere(1, 4, 1),
                 lambda: glut.glutSolidCone(1, 1, 4, 0), lambda: glut.glutSolidTorus(1, 2, 1, 4),
                 lambda: glut.glutSolidCylinder(1, 1, -3, 2),
                 lambda: glut.glutSolidSierpinskiSponge(-1, (0, 0, 0), 1)):
        assert record(draw).calls == []


def test_shapes_leave_the_client_arrays_disabled(ctx):
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    glut.glutSolidTorus(0.3, 1.0, 6, 8)
    assert not ctx.arrays.vertex.enabled and not ctx.arrays.normal.enabled
    assert ctx.arrays.color.enabled            # freeglut touches only the arrays it uses


def test_normal_visualisation_draws_the_normals_in_the_inverse_color():
    session()
    glut.glutSetOption(glut.GLUT_GEOMETRY_VISUALIZE_NORMALS, 1)
    with drawing_to(ArrayRecorder(current_color=(0.25, 0.5, 0.75, 1.0))) as recorder:
        glut.glutSolidTetrahedron()
    tail = recorder.calls[-7:]
    assert [c[0] for c in tail] == ["glGetFloatv", "glColor4f", "glEnableClientState", "glVertexPointer",
                                    "glDrawArrays", "glDisableClientState", "glColor4f"]
    assert tail[0] == ("glGetFloatv", gl.GL_CURRENT_COLOR)
    assert tail[1] == ("glColor4f", 0.75, 0.5, 0.25, 1.0)
    assert tail[4][:4] == ("glDrawArrays", gl.GL_LINES, 0, 24)
    lines = tail[4][4]["vertex"]
    np.testing.assert_allclose(np.linalg.norm(lines[1::2] - lines[0::2], axis=1), 0.25, rtol=1e-6)
    assert tail[6] == ("glColor4f", 0.25, 0.5, 0.75, 1.0)


# --- fonts ------------------------------------------------------------------------------------------------

def test_font_metrics_are_freeglut_s():
    glut.glutInit()
    assert glut.glutBitmapWidth(glut.GLUT_BITMAP_HELVETICA_18, ord("W")) == 18   # measured on freeglut
    assert glut.glutStrokeWidth(glut.GLUT_STROKE_ROMAN, ord("W")) == 101
    assert glut.glutBitmapWidth(glut.GLUT_BITMAP_8_BY_13, "x") == 8
    assert glut.glutBitmapLength(glut.GLUT_BITMAP_9_BY_15, b"abc\nde") == 27
    assert glut.glutBitmapHeight(glut.GLUT_BITMAP_TIMES_ROMAN_24) == 29
    assert glut.glutStrokeHeight(glut.GLUT_STROKE_MONO_ROMAN) == pytest.approx(152.381, abs=1e-3)
    assert glut.glutBitmapWidth(glut.GLUT_STROKE_ROMAN, ord("W")) == 0           # wrong kind of font


def test_stroke_characters_are_line_strips_then_an_advance():
    glut.glutInit()
    with drawing_to(ArrayRecorder()) as recorder:
        glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, ord("A"))
    names = recorder.names()
    assert names.count("glBegin") == 3 and names[-1] == "glTranslatef"
    assert recorder.calls[-1][1] == pytest.approx(glut.glutStrokeWidthf(glut.GLUT_STROKE_ROMAN, ord("A")))
    with drawing_to(ArrayRecorder()) as recorder:
        glut.glutStrokeString(glut.GLUT_STROKE_ROMAN, "A\nB")
    translations = [c for c in recorder.calls if c[0] == "glTranslatef"]
    assert translations[1][1:] == pytest.approx((-translations[0][1], -152.381, 0.0), abs=1e-3)


# --- the window driver, under Xvfb ------------------------------------------------------------------------

WINDOW_PROGRAM = textwrap.dedent("""
    import ctypes, json, sys, time
    import numpy as np
    import fixedgl.GL as gl
    import fixedgl.GLUT as glut
    import glfw
    from fixedgl.glut import loop
    from fixedgl.glut import session
    from fixedgl.glut.glfw_driver import GlfwDriver

    driver = loop.use_driver(GlfwDriver(capture=True))
    log = []
    glut.glutInit(sys.argv)
    glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_DOUBLE)
    glut.glutInitWindowSize(64, 48)
    glut.glutInitWindowPosition(40, 30)
    window = glut.glutCreateWindow(b"fixedgl window test")

    def display():
        gl.glClearColor(1.0, 0.0, 0.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glEnable(gl.GL_SCISSOR_TEST)              # the top rows blue: the image is not upside down
        w, h = glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT)
        gl.glScissor(0, h - 8, w, 8)
        gl.glClearColor(0.0, 0.0, 1.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDisable(gl.GL_SCISSOR_TEST)
        log.append(["display", w, h])
        glut.glutSwapBuffers()

    glut.glutDisplayFunc(display)
    glut.glutReshapeFunc(lambda w, h: (log.append(["reshape", w, h]), gl.glViewport(0, 0, w, h)))
    glut.glutKeyboardFunc(lambda k, x, y: log.append(["key", k.decode("latin-1"), glut.glutGetModifiers()]))
    glut.glutKeyboardUpFunc(lambda k, x, y: log.append(["key up", k.decode("latin-1")]))
    glut.glutSpecialFunc(lambda k, x, y: log.append(["special", k]))
    glut.glutMouseFunc(lambda b, s, x, y: log.append(["mouse", b, s, x, y]))
    glut.glutMotionFunc(lambda x, y: log.append(["motion", x, y]))

    x11 = ctypes.CDLL("libX11.so.6")
    xtest = ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    x11.XFlush.argtypes = [ctypes.c_void_p]
    for f in (xtest.XTestFakeKeyEvent, xtest.XTestFakeButtonEvent):
        f.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    xtest.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                           ctypes.c_ulong]
    dpy = x11.XOpenDisplay(None)

    def pump(seconds):
        end = time.time() + seconds
        while time.time() < end:
            glut.glutMainLoopEvent()
            time.sleep(0.01)

    def key(keysym, press):
        xtest.XTestFakeKeyEvent(dpy, x11.XKeysymToKeycode(dpy, keysym), press, 0)
        x11.XFlush(dpy)

    pump(0.5)
    wx, wy = glfw.get_window_pos(session.STATE.windows[window].native)
    xtest.XTestFakeMotionEvent(dpy, -1, wx + 10, wy + 12, 0); x11.XFlush(dpy); pump(0.2)
    key(0x61, True); key(0x61, False); pump(0.2)                      # 'a'
    key(0xFFE1, True); key(0x62, True); key(0x62, False); key(0xFFE1, False); pump(0.2)   # shift+b
    key(0xFFBE, True); key(0xFFBE, False); pump(0.2)                  # F1
    xtest.XTestFakeButtonEvent(dpy, 1, True, 0); x11.XFlush(dpy); pump(0.1)
    xtest.XTestFakeMotionEvent(dpy, -1, wx + 20, wy + 22, 0); x11.XFlush(dpy); pump(0.1)
    xtest.XTestFakeButtonEvent(dpy, 1, False, 0); x11.XFlush(dpy); pump(0.2)
    glut.glutReshapeWindow(80, 60)
    pump(0.5)
    shot = driver.presented[window]
    result = {"log": log, "shot": list(shot.shape), "top": shot[2, 5].tolist(),
              "bottom": shot[-3, 5].tolist()}
    print(json.dumps(result))
""")


def test_window_driver_under_xvfb(tmp_path):
    program = tmp_path / "window_program.py"
    program.write_text(WINDOW_PROGRAM)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(PROJECT_ROOT), env.get("PYTHONPATH")]))
    with virtual_display(1024, 768) as display:
        env["DISPLAY"] = display
        done = subprocess.run([sys.executable, str(program)], capture_output=True, text=True, env=env,
                              timeout=120, check=False)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    log = result["log"]
    assert log[:2] == [["reshape", 64, 48], ["display", 64, 48]]
    assert ["key", "a", 0] in log and ["key up", "a"] in log
    assert ["key", "B", glut.GLUT_ACTIVE_SHIFT] in log
    assert ["special", glut.GLUT_KEY_F1] in log
    assert ["mouse", glut.GLUT_LEFT_BUTTON, glut.GLUT_DOWN, 10, 12] in log
    assert ["motion", 20, 22] in log
    assert ["mouse", glut.GLUT_LEFT_BUTTON, glut.GLUT_UP, 20, 22] in log
    assert ["reshape", 80, 60] in log and log[-1] == ["display", 80, 60]
    assert result["shot"] == [60, 80, 4]                      # what the glfw window showed last
    assert result["top"][:3] == [0, 0, 255] and result["bottom"][:3] == [255, 0, 0]


@pytest.mark.parametrize(("mode", "expected"), [
    # (GL_STENCIL_BITS, GL_ACCUM_RED_BITS, GL_DOUBLEBUFFER, GL_DRAW_BUFFER): what Mesa 22.3 + freeglut
    # 3.4 under Xvfb give for these display modes (measured).
    (glut.GLUT_DOUBLE | glut.GLUT_RGB | glut.GLUT_DEPTH, (0, 0, 1, gl.GL_BACK)),
    (glut.GLUT_SINGLE | glut.GLUT_RGB | glut.GLUT_DEPTH | glut.GLUT_STENCIL | glut.GLUT_ACCUM,
     (8, 16, 0, gl.GL_FRONT)),
    (glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_STENCIL, (8, 0, 1, gl.GL_BACK)),
])
def test_a_window_has_the_buffers_its_display_mode_asks_for(mode, expected):
    session(mode=mode)
    got = tuple(int(gl.glGetIntegerv(p)) for p in (gl.GL_STENCIL_BITS, gl.GL_ACCUM_RED_BITS,
                                                    gl.GL_DOUBLEBUFFER, gl.GL_DRAW_BUFFER))
    assert got == expected
