"""Every test runs on a fresh fixedgl context with PyOpenGL-style error checking on."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl  # noqa: F401  (tests import gl from here too)
from fixedgl.demos import lecture_state


@pytest.fixture(autouse=True)
def ctx():
    context = fixedgl.Context()
    fixedgl.make_current(context)
    checking = fixedgl.ERROR_CHECKING
    fixedgl.ERROR_CHECKING = True
    yield context
    fixedgl.ERROR_CHECKING = checking
    fixedgl.make_current(None)


@pytest.fixture
def unchecked():
    """Error checking off: errors are only recorded for glGetError."""
    fixedgl.ERROR_CHECKING = False
    yield
    fixedgl.ERROR_CHECKING = True


def lecture_scene() -> None:
    """The course's example state (the same one the lecture demo renders)."""
    lecture_state()


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)
