"""Compatibility tests: fixedgl against real Mesa 22.3 (OSMesa, llvmpipe).

A *scene* is a plain function ``scene(gl) -> data`` that drives a GL module (``OpenGL.GL`` on a
Mesa context, or ``fixedgl.GL``) and returns JSON-able data. :mod:`compat_tests.mesa` runs every
scene on both and the tests compare the results. See ``compat_tests/mesa.py`` for the harness.
"""
