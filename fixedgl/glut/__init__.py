"""The implementation behind :mod:`fixedgl.GLUT`, freeglut 3.4 rewritten in Python.

* :mod:`fixedgl.glut.shapes`: the solids and wireframes of ``fg_geometry.c`` (sphere, cone,
  cylinder, torus, the platonic solids, the rhombic dodecahedron, the Sierpinski sponge), built
  with freeglut's float32 arithmetic and drawn with the same vertex arrays and draw calls.
* :mod:`fixedgl.glut.teapot`: the teapot, teacup and teaspoon (Newell's Bezier patches,
  ``fg_teapot.c``), data in :mod:`fixedgl.glut.teapot_data`.
* :mod:`fixedgl.glut.session`: the session record (freeglut's ``fgState``), the window, menu and
  timer records, and the current-window helpers the GLUT functions share; the functions by concern:
  :mod:`~fixedgl.glut.init` (glutInit, glutInit*), :mod:`~fixedgl.glut.windows` (create, destroy,
  current window, window data), :mod:`~fixedgl.glut.window_operations` (titles, size, position,
  full screen, show/hide, cursor), :mod:`~fixedgl.glut.redisplay` (glutPostRedisplay,
  glutSwapBuffers), :mod:`~fixedgl.glut.callbacks` (glut*Func, timers), :mod:`~fixedgl.glut.menus`,
  :mod:`~fixedgl.glut.options` (glutSetOption), :mod:`~fixedgl.glut.queries` (glutGet,
  glutDeviceGet, glutLayerGet), :mod:`~fixedgl.glut.input_settings` (key repeat, modifiers,
  pointer), :mod:`~fixedgl.glut.overlays`, :mod:`~fixedgl.glut.colormap`,
  :mod:`~fixedgl.glut.extensions`, :mod:`~fixedgl.glut.game_mode`,
  :mod:`~fixedgl.glut.vertex_attributes`; :mod:`~fixedgl.glut.framebuffer` (a window's context and
  its resizing) and :mod:`~fixedgl.glut.events` (events into callbacks, each window's pending work).
* :mod:`fixedgl.glut.loop`: glutMainLoop and its *drivers*: :class:`~fixedgl.glut.loop.HeadlessDriver`
  (the default; no display needed) and the glfw window of :mod:`fixedgl.glut.glfw_driver`.
* :mod:`fixedgl.glut.fonts`: the font handles and the text functions (accepted, not drawn).
* :mod:`fixedgl.glut.recording`: :class:`~fixedgl.glut.recording.ArrayRecorder`, a stand-in GL
  module that records the vertex-array calls the shapes make.

GLUT is a client of GL: the shapes (and the default reshape's glViewport) call the GL module
returned by :func:`target` (``fixedgl.GL`` unless replaced), looked up at each call, so the calls
can be recorded::

    from fixedgl.glut import drawing_to
    from fixedgl.glut.recording import ArrayRecorder

    with drawing_to(ArrayRecorder()) as gl:
        glutSolidTorus(0.3, 1.0, 8, 16)
    gl.draws()          # what freeglut would have sent to GL: arrays and draw calls
"""

from __future__ import annotations

from fixedgl.gl_target import GLTarget


class GLUTError(RuntimeError):
    """A call freeglut rejects with ``fgError`` (and then exits the process): glutCreateWindow
    before glutInit, a window function with no current window, a window without display
    callback. fixedgl raises instead of exiting; the message is freeglut's."""


# The GL module GLUT calls into: ``target()``; ``drawing_to(module)`` swaps in a stand-in.
target = GLTarget("GLUT")
drawing_to = target.drawing_to
