"""The implementation behind :mod:`fixedgl.GLU`, SGI's libGLU rewritten in Python.

* :mod:`fixedgl.glu.matrix`: gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix, gluProject,
  gluUnProject, gluUnProject4 (libGLU's ``project.c``).
* :mod:`fixedgl.glu.quadrics`: quadric objects, gluSphere, gluCylinder, gluDisk, gluPartialDisk
  (libGLU's ``quad.c``, the same GL calls with the same float arithmetic).
* :mod:`fixedgl.glu.strings`: gluErrorString, gluGetString, gluCheckExtension.
* :mod:`fixedgl.glu.tessellator`: gluNewTess, gluTessCallback, gluTessVertex & co. (libGLU's
  ``tess.c`` interface and fast path, its regions computed by :mod:`fixedgl.glu.tess_regions`).
* :mod:`fixedgl.glu.recording`: :class:`~fixedgl.glu.recording.Recorder`, a stand-in GL module
  that records the calls GLU makes.

GLU is a client of GL: every function here draws or multiplies matrices through the GL module
returned by :func:`target` (``fixedgl.GL`` unless replaced), looked up when the GLU function is
called, so GL's errors and its glBegin/glEnd rules apply and the calls can be recorded::

    from fixedgl.glu import drawing_to
    from fixedgl.glu.recording import Recorder

    with drawing_to(Recorder()) as calls:
        gluSphere(quadric, 1.0, 16, 8)
    calls.primitives()          # what libGLU would have sent to GL, vertex by vertex
"""

from __future__ import annotations

from fixedgl.gl_target import GLTarget

# The GL module GLU calls into: ``target()``; ``drawing_to(module)`` swaps in a stand-in.
target = GLTarget("GLU")
drawing_to = target.drawing_to
