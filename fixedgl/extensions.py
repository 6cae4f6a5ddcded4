"""fixedgl's opt-in lighting extensions: the lecture's illumination models (issue 8).

GL 1.x has one specular model (Blinn-Phong, ``(n . h)^s``) and one attenuation
(``1 / (k0 + k1 d + k2 d^2)``). The course notes teach a few more; these enums select them. They
are off by default, so a program that never names them gets GL's results bit for bit, and the
fast evaluator's state keys (and so its code paths) are those of plain GL.

The enum values live in a private range, ``0x1F0000`` and up (``EXTENSION_ENUM_BASE``), which no
GL enum can take: the Khronos registry assigns enums below ``0x20000`` (the highest, vendor
blocks such as PGI's, are near ``0x1A200``), and ``0x1F0000 + k`` for small k is no attribute
bit mask either. ``tests/test_extensions.py`` checks that no value in :mod:`fixedgl.constants`
collides.

Specular model (``glLightModeli(FIXEDGL_SPECULAR_MODEL, value)``, queried with ``glGetIntegerv``):

* ``FIXEDGL_BLINN_PHONG`` (default): GL's ``f_i (n . h_i)^s_rm``.
* ``FIXEDGL_PHONG``: ``f_i (R . E)^s_rm`` with ``R = 2 (L . n) n - L`` (``L = VP_i``) and ``E``
  the unit vector to the eye: (0, 0, 1) for the infinite viewer, ``normalize(-V)`` for the local
  one. Gated on ``n . VP_i > 0`` like GL's ``f_i``; ``(R . E)`` is clamped at 0 and ``0^0 = 1``.

Attenuation model, per light (``glLighti(light, FIXEDGL_ATTENUATION_MODEL, value)``), with a
radius ``r`` (``glLightf(light, FIXEDGL_ATTENUATION_RADIUS, r)``, ``r > 0``, default 1); ``d`` is
the distance from the vertex to the light:

* ``FIXEDGL_ATTENUATION_GL`` (default): ``1 / (k0 + k1 d + k2 d^2)``.
* ``FIXEDGL_ATTENUATION_LINEAR``: ``max(0, 1 - d/r)``.
* ``FIXEDGL_ATTENUATION_QUADRATIC``: ``max(0, 1 - d/r)^2``. The notes print this variant with the
  linear formula; squaring the linear ramp is the reading taken here (it reaches 0 at ``r`` like
  the others and falls off faster near the light, which is what "quadratic" suggests).
* ``FIXEDGL_ATTENUATION_SMOOTH``: ``max(0, 1 - d^2/r^2)^2``.
* ``FIXEDGL_ATTENUATION_GAUSSIAN``: ``exp(-d^2/r^2)``.

A directional light (w = 0) is not attenuated under any model, as in GL. A radius that is not
``> 0`` (NaN included) is GL_INVALID_VALUE, a model value not listed GL_INVALID_ENUM; a failing
call changes no state. The values are in the lighting records, so ``glPushAttrib(GL_LIGHTING_BIT)``
saves them.

:func:`energy_check` reports materials that reflect more than they receive.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from fixedgl.context import Context

EXTENSION_ENUM_BASE = 0x1F0000

FIXEDGL_SPECULAR_MODEL = 0x1F0000
FIXEDGL_BLINN_PHONG = 0x1F0001
FIXEDGL_PHONG = 0x1F0002

FIXEDGL_ATTENUATION_MODEL = 0x1F0010
FIXEDGL_ATTENUATION_RADIUS = 0x1F0011
FIXEDGL_ATTENUATION_GL = 0x1F0012
FIXEDGL_ATTENUATION_LINEAR = 0x1F0013
FIXEDGL_ATTENUATION_QUADRATIC = 0x1F0014
FIXEDGL_ATTENUATION_SMOOTH = 0x1F0015
FIXEDGL_ATTENUATION_GAUSSIAN = 0x1F0016

SPECULAR_MODELS = (FIXEDGL_BLINN_PHONG, FIXEDGL_PHONG)
ATTENUATION_MODELS = (FIXEDGL_ATTENUATION_GL, FIXEDGL_ATTENUATION_LINEAR, FIXEDGL_ATTENUATION_QUADRATIC,
                      FIXEDGL_ATTENUATION_SMOOTH, FIXEDGL_ATTENUATION_GAUSSIAN)
DEFAULT_ATTENUATION_RADIUS = 1.0

__all__ = [
    "EXTENSION_ENUM_BASE",
    "FIXEDGL_ATTENUATION_GAUSSIAN", "FIXEDGL_ATTENUATION_GL", "FIXEDGL_ATTENUATION_LINEAR",
    "FIXEDGL_ATTENUATION_MODEL", "FIXEDGL_ATTENUATION_QUADRATIC", "FIXEDGL_ATTENUATION_RADIUS",
    "FIXEDGL_ATTENUATION_SMOOTH", "FIXEDGL_BLINN_PHONG", "FIXEDGL_PHONG", "FIXEDGL_SPECULAR_MODEL",
    "energy_check",
]

_CHANNELS = ("red", "green", "blue")


def energy_check(ctx: Context | None = None) -> list[str]:
    """Materials that reflect more light than they receive: per face and channel, each place
    where ``k_a + k_d + k_s > 1`` (the material's ambient, diffuse and specular reflectances),
    as the course notes advise. Returns readable findings, an empty list when all is well.

    It only reads the state of ``ctx`` (default: the current context) and never changes results.
    The materials are those of the state, as ``glGetMaterialfv`` reports them; under
    GL_COLOR_MATERIAL the tracked terms are the last color applied.
    """
    from fixedgl.context import current_context

    lighting = (ctx or current_context()).lighting
    faces = [("front", lighting.front)]
    if lighting.back != lighting.front or lighting.model.two_side:
        faces.append(("back", lighting.back))
    findings = []
    for face, m in faces:
        for channel, name in enumerate(_CHANNELS):
            ka, kd, ks = m.ambient[channel], m.diffuse[channel], m.specular[channel]
            total = ka + kd + ks
            if total > 1:
                findings.append(f"{face} material, {name}: k_a + k_d + k_s = {ka:g} + {kd:g} + {ks:g}"
                                f" = {total:g} > 1 (reflects more than it receives)")
    return findings
