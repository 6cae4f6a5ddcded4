"""fixedgl.GLUT's shapes against the real freeglut 3.4 (see compat_tests/test_glut_shapes.py)."""
