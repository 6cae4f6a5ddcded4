"""Tools for porting legacy PyOpenGL programs to fixedgl.

* :mod:`fixedgl.porting.compare`: ``python -m fixedgl compare PROGRAM.py``, the program's frame on
  fixedgl against the frame real Mesa + freeglut draws under Xvfb, with pixel statistics;
* :mod:`fixedgl.porting.mesa_frame`: the Mesa side, a script run under Xvfb with real PyOpenGL
  (it also counts the program's GL/GLU/GLUT calls for ``--calls``);
* :mod:`fixedgl.porting.frame_diff`: the statistics of two frames and the diff images;
* :mod:`fixedgl.porting.namespaces`: which GL/GLU/GLUT names fixedgl provides, resolved through
  fixedgl's modules and the PyOpenGL import hook (``tools/api_coverage.py`` counts them).
"""
