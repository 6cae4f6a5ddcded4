"""The lighting state key: what the current state needs computed, separate from how.

As in Mesa's ``ffvertex_prog.c``, the state is reduced to a small hashable key (which lights
are live, which of their terms can be non-zero, which features are on). The fast evaluator
builds one plan per key and caches it; a term whose inputs are zero is not in the key and is
never computed. Colors, positions and exponents are values, not part of the key.
"""

from __future__ import annotations

from dataclasses import dataclass

from fixedgl import extensions as ext
from fixedgl.state import LightingState, LightState, MaterialState


def _nonzero_rgb(color: tuple[float, ...]) -> bool:
    return any(c != 0 for c in color[:3])  # NaN counts as non-zero: it must reach the clamp


@dataclass(frozen=True)
class LightKey:
    """What one enabled light contributes."""

    index: int
    directional: bool
    spot: bool
    attenuated: bool  # positional with attenuation other than (1, 0, 0)
    ambient: bool
    diffuse: bool
    specular: bool
    # Extension (fixedgl.extensions): the radius falloff of a positional light, None for GL's
    # attenuation (and always for a directional light), so GL states keep their keys.
    falloff: int | None = None

    @property
    def contributes(self) -> bool:
        return self.ambient or self.diffuse or self.specular


@dataclass(frozen=True)
class LightingKey:
    lights: tuple[LightKey, ...]
    local_viewer: bool
    two_side: bool
    separate_specular: bool
    tracked_front: tuple[str, ...]  # material terms taken from vertex colors
    tracked_back: tuple[str, ...]
    shininess_zero: tuple[bool, bool]  # (front, back): specular is just f_i s_cm s_cli
    phong: bool = False  # extension: (R . E)^s instead of (n . h)^s

    @property
    def positional(self) -> bool:
        return any(not light.directional for light in self.lights)


def _specular_possible(material: MaterialState, tracked: tuple[str, ...]) -> bool:
    return "specular" in tracked or _nonzero_rgb(material.specular)


def light_key(index: int, light: LightState, specular_material: bool) -> LightKey:
    gl_attenuation = light.attenuation_model == ext.FIXEDGL_ATTENUATION_GL
    falloff = None if light.directional or gl_attenuation else light.attenuation_model
    return LightKey(
        index=index,
        directional=light.directional,
        spot=light.is_spot,
        attenuated=not light.directional and (light.attenuation != (1.0, 0.0, 0.0) or not gl_attenuation),
        falloff=falloff,
        ambient=_nonzero_rgb(light.ambient),
        diffuse=_nonzero_rgb(light.diffuse),
        specular=specular_material and _nonzero_rgb(light.specular),
    )


def lighting_key(lighting: LightingState, enabled_lights: list[int], color_material_on: bool) -> LightingKey:
    """The key of ``lighting`` with the given lights enabled."""
    model = lighting.model
    tracking = lighting.color_material
    tracked_front = tracking.tracked("front") if color_material_on else ()
    tracked_back = tracking.tracked("back") if color_material_on else ()
    specular_material = _specular_possible(lighting.front, tracked_front) or (
        model.two_side and _specular_possible(lighting.back, tracked_back))
    keys = (light_key(i, lighting.lights[i], specular_material) for i in enabled_lights)
    return LightingKey(
        lights=tuple(k for k in keys if k.contributes),
        local_viewer=model.local_viewer,
        two_side=model.two_side,
        separate_specular=model.separate_specular,
        tracked_front=tracked_front,
        tracked_back=tracked_back,
        shininess_zero=(lighting.front.shininess == 0, lighting.back.shininess == 0),
        phong=model.phong,
    )
