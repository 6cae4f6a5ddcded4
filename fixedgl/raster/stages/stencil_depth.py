"""The stencil and depth tests together (GL 2.1 sections 4.1.5 and 4.1.6): the stencil test runs
first, the depth test on the fragments it passes, and the stencil operation depends on both
outcomes, so both run in one pass per layer of fragments (:mod:`.ordering`)."""

from __future__ import annotations

import numpy as np

from fixedgl.raster.framebuffer import Framebuffer, depth_to_int
from fixedgl.raster.stages import depth as depth_stage
from fixedgl.raster.stages.depth import DepthTest
from fixedgl.raster.stages.ordering import layers
from fixedgl.raster.stages.stencil import Stencil, StencilFace

FaceParts = list[tuple[StencilFace, np.ndarray | slice]]


def _faces(stencil: Stencil, front: np.ndarray | None) -> FaceParts:
    """Each face's state and the fragments (of one layer) it applies to."""
    if front is None or stencil.same_faces:
        return [(stencil.front, slice(None))]
    return [(stencil.front, np.flatnonzero(front)), (stencil.back, np.flatnonzero(~front))]


def _stencil_test(faces: FaceParts, stored: np.ndarray) -> np.ndarray:
    passed = np.zeros(len(stored), dtype=bool)
    for face, part in faces:
        passed[part] = face.passes(stored[part])
    return passed


def _stencil_update(faces: FaceParts, stored: np.ndarray, stencil_passed: np.ndarray,
                    depth_passed: np.ndarray) -> np.ndarray:
    """The stored indices after each fragment's operation: sfail, dpfail or dppass."""
    updated = stored.copy()
    for face, part in faces:
        old = stored[part]
        updated[part] = np.where(~stencil_passed[part], face.operate(face.fail, old),
                                 np.where(depth_passed[part], face.operate(face.depth_pass, old),
                                          face.operate(face.depth_fail, old)))
    return updated


def passing(stencil: Stencil | None, depth: DepthTest | None, framebuffer: Framebuffer, z: np.ndarray,
            pixels: np.ndarray, front: np.ndarray | None) -> np.ndarray:
    """Indices (in order) of the fragments that pass both tests, updating the stencil and depth
    buffers as they go. ``z``: window z; ``front``: each fragment's facing (None: all front)."""
    depth_values = depth_to_int(z) if depth is not None else None
    depth_buffer = framebuffer.depth.reshape(-1) if depth is not None else None
    stencil_buffer = framebuffer.stencil.reshape(-1) if stencil is not None else None
    passed_parts = []
    for layer in layers(pixels):
        where = pixels[layer]
        passed = np.ones(len(layer), dtype=bool)
        if stencil is not None:
            assert stencil_buffer is not None
            faces = _faces(stencil, None if front is None else front[layer])
            stored = stencil_buffer[where]
            stencil_passed = passed = _stencil_test(faces, stored)
        if depth is not None:
            assert depth_buffer is not None and depth_values is not None
            passed = passed & depth_stage.passes(depth, depth_values[layer], depth_buffer[where])
            if depth.writes:
                depth_buffer[where[passed]] = depth_values[layer][passed]
        if stencil is not None:
            assert stencil_buffer is not None
            stencil_buffer[where] = _stencil_update(faces, stored, stencil_passed, passed)
        passed_parts.append(layer[passed])
    return np.sort(np.concatenate(passed_parts)) if passed_parts else np.zeros(0, dtype=np.intp)
