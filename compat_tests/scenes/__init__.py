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
)


def load_all() -> list[Scene]:
    """Import every scene module and return all registered scenes, in registration order."""
    for module in MODULES:
        importlib.import_module(module)
    return list(SCENES.values())
