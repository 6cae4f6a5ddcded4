"""``fixedgl.GLUT``: the drop-in for ``OpenGL.GLUT`` (``from fixedgl.GLUT import *`` works as with PyOpenGL).

freeglut 3.4 reimplemented on top of fixedgl (see :mod:`fixedgl.glut`):

* windows and the main loop: glutInit, glutInitDisplayMode/WindowSize/WindowPosition,
  glutCreateWindow (a fixedgl context of the window's size, made current), the window and
  callback functions, glutTimerFunc, glutIdleFunc, glutPostRedisplay, glutSwapBuffers,
  glutMainLoop/glutMainLoopEvent/glutLeaveMainLoop, glutGet/glutSetOption/glutDeviceGet, menus
  (kept, never shown). Headless by default; ``FIXEDGL_GLUT_DRIVER=window`` shows real windows.
* the shapes, with freeglut's tessellation, normals, vertex arrays and draw calls: sphere, cone,
  cylinder, torus, cube, the platonic solids, the rhombic dodecahedron, the Sierpinski sponge,
  the teapot, teacup and teaspoon (solid and wire);
* fonts: the GLUT_BITMAP_* / GLUT_STROKE_* handles, stroke text drawn as freeglut draws it,
  bitmap and stroke metrics;
* every GLUT enum with freeglut's value.
"""

from fixedgl.glut import GLUTError as GLUTError
from fixedgl.glut.callbacks import *  # noqa: F403
from fixedgl.glut.colormap import *  # noqa: F403
from fixedgl.glut.constants import *  # noqa: F403
from fixedgl.glut.extensions import *  # noqa: F403
from fixedgl.glut.fonts import *  # noqa: F403
from fixedgl.glut.game_mode import *  # noqa: F403
from fixedgl.glut.init import *  # noqa: F403
from fixedgl.glut.input_settings import *  # noqa: F403
from fixedgl.glut.loop import *  # noqa: F403
from fixedgl.glut.menus import *  # noqa: F403
from fixedgl.glut.options import *  # noqa: F403
from fixedgl.glut.overlays import *  # noqa: F403
from fixedgl.glut.queries import *  # noqa: F403
from fixedgl.glut.redisplay import *  # noqa: F403
from fixedgl.glut.shapes import *  # noqa: F403
from fixedgl.glut.teapot import *  # noqa: F403
from fixedgl.glut.vertex_attributes import *  # noqa: F403
from fixedgl.glut.window_operations import *  # noqa: F403
from fixedgl.glut.windows import *  # noqa: F403
from fixedgl.pyopengl.glut_names import *  # noqa: F403  (PyOpenGL's ctypes types and GL type enums)

HAVE_FREEGLUT = True           # PyOpenGL's flags: the freeglut extensions are there,
GLUT_GUARD_CALLBACKS = False   # and callbacks are not wrapped (PyOpenGL's Linux default)
