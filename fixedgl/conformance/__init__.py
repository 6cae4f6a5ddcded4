"""Conformance of fixedgl's lit colors against real Mesa (llvmpipe) fixed-function OpenGL.

- :mod:`~fixedgl.conformance.states`: random lighting states as plain data, applied identically to
  ``OpenGL.GL`` and ``fixedgl.GL``; the float64 analysis (discontinuity margins, known Mesa bug A).
- :mod:`~fixedgl.conformance.worker`: the Mesa subprocess (``python -m fixedgl.conformance.worker``),
  OSMesa or EGL (surfaceless llvmpipe), reading lit colors back through GL feedback.
- :mod:`~fixedgl.conformance.mesa`: :func:`run_mesa`, which fans states out to worker processes.
- :mod:`~fixedgl.conformance.compare`: the comparison and its statistics per feature.
- :mod:`~fixedgl.conformance.cli`: ``python -m fixedgl conformance``.

Needs only numpy and PyOpenGL (for the Mesa side); nothing here is imported by ``import fixedgl``.
"""
