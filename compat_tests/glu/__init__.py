"""fixedgl.GLU against the real libGLU (Mesa's libGLU.so.1, SGI's code).

* :mod:`.cases`: the quadric calls compared, as plain data, and how to make them on a GLU module;
* :mod:`.libglu_trace`: a script that calls the real libGLU with its GL calls routed (through
  libglvnd's dispatch table) to Python callbacks, recording every call and argument exactly;
  it also runs libGLU's projections and strings;
* :mod:`.mesa_feedback`: a script that draws the quadrics with PyOpenGL's ``OpenGL.GLU`` on an
  OSMesa context in GL_FEEDBACK mode, with lighting set up so that the colors reveal the normals;
* :mod:`.runner`: starts either script in a subprocess with a timeout.

``compat_tests/test_glu_quadrics.py`` compares.
"""
