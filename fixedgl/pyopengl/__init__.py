"""fixedgl's stand-ins for PyOpenGL's modules beyond GL, GLU and GLUT.

The import hook (:mod:`fixedgl.pyopengl_hook`) puts them in place of PyOpenGL's:
:mod:`.error` (``OpenGL.error``), :mod:`.constants`, :mod:`._bytes`, :mod:`.extensions`,
:mod:`.arrays` (``ArrayDatatype``, the typed array classes, ``vbo.VBO``), and :mod:`.modules`,
which builds ``OpenGL.GL.ARB.*`` / ``EXT.*`` / ``MESA.*`` / ``SGIS.*`` / ``VERSION.GL_1_x`` (also
importable as ``fixedgl.GL.ARB.multitexture`` ...) from :mod:`.extension_table`, generated from
PyOpenGL's declarations by ``tools/gen_pyopengl_extensions.py``. :mod:`.types` holds the ctypes
GL types; :mod:`.glu_names` / :mod:`.glut_names` the extra names of PyOpenGL's GLU and GLUT.
"""
