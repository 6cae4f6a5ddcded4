"""Numerical stability: degenerate cases, the float64 equations they are measured against, and
the error-growth sweeps (``python -m fixedgl stability``; docs/stability.md).

* :mod:`~fixedgl.stability.scene`: a lighting scene as data, and the GL calls that apply and
  draw it on any GL module (``OpenGL.GL`` on Mesa, ``fixedgl.GL``).
* :mod:`~fixedgl.stability.equations`: GL 2.1 2.14.1 on a scene, literally, in IEEE float64.
* :mod:`~fixedgl.stability.catalogue`: the named degenerate cases.
* :mod:`~fixedgl.stability.measure`: fixedgl's colors and feedback for a scene.
* :mod:`~fixedgl.stability.growth`: error against world offset, exponent and normal length.
"""
