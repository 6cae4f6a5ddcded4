"""Differential tests of per-vertex lit colors: Mesa 22.3 (GL feedback) vs fixedgl.

The harness is the installable package :mod:`fixedgl.conformance` (random states, the Mesa worker
and its runner, the comparison); ``test_lit_colors`` compares the seeded random states and shows
the known Mesa divergences, ``test_mesa_routes`` checks that the OSMesa and EGL routes agree, and
``test_conformance_report`` runs ``python -m fixedgl conformance`` on a few states.
"""
