"""The scenes, by topic. Importing a module registers its scenes in ``compat_tests.mesa.SCENES``."""

from __future__ import annotations

import importlib

from compat_tests.mesa import SCENES, Scene

MODULES = (
    "compat_tests.scenes.defaults",
    "compat_tests.scenes.errors",
    "compat_tests.scenes.conversions",
    "compat_tests.scenes.transforms",
    "compat_tests.scenes.color_material",
    "compat_tests.scenes.attrib",
    "compat_tests.scenes.feedback",
    "compat_tests.scenes.selection",
    "compat_tests.scenes.fragment_state",
    "compat_tests.scenes.fragment_ops",
    "compat_tests.scenes.evaluators",
    "compat_tests.scenes.texture_state",
    "compat_tests.scenes.arrays_state",
    "compat_tests.scenes.implementation",
    "compat_tests.scenes.pixel_store",
    "compat_tests.scenes.pixels_state",
    "compat_tests.scenes.glu_mipmaps",
    "compat_tests.scenes.glu_tess",
    "compat_tests.scenes.rasterizer_discard",
)


def load_all() -> list[Scene]:
    """Import every scene module and return their scenes, in registration order (scenes other
    modules registered, such as the pixel and stability scenes, have tests of their own)."""
    for module in MODULES:
        importlib.import_module(module)
    return [s for s in SCENES.values() if s.module in MODULES]
