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


def _stencil_layer(face: StencilFace, stencil: np.ndarray, where: np.ndarray, depth_passed: np.ndarray,
                   stencil_passed: np.ndarray) -> None:
    """Update the stored indices at ``where`` (one fragment per pixel) by the face's operations."""
    stored = stencil[where]
    updated = np.where(~stencil_passed, face.operate(face.fail, stored),
                       np.where(depth_passed, face.operate(face.depth_pass, stored),
                                face.operate(face.depth_fail, stored)))
    stencil[where] = updated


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
        ok = np.ones(len(layer), dtype=bool)
        if stencil is not None:
            assert stencil_buffer is not None
            stored = stencil_buffer[where]
            if front is None or stencil.same_faces:
                faces = [(stencil.front, slice(None))]
            else:
                facing = front[layer]
                faces = [(stencil.front, np.flatnonzero(facing)), (stencil.back, np.flatnonzero(~facing))]
            stencil_ok = np.zeros(len(layer), dtype=bool)
            for face, part in faces:
                stencil_ok[part] = face.passes(stored[part])
            ok = stencil_ok
        if depth is not None:
            assert depth_buffer is not None and depth_values is not None
            depth_ok = ok & depth_stage.passes(depth, depth_values[layer], depth_buffer[where])
            if depth.writes:
                depth_buffer[where[depth_ok]] = depth_values[layer][depth_ok]
        else:
            depth_ok = ok
        if stencil is not None:
            assert stencil_buffer is not None
            for face, part in faces:
                _stencil_layer(face, stencil_buffer, where[part], depth_ok[part], stencil_ok[part])
        passed_parts.append(layer[depth_ok])
    return np.sort(np.concatenate(passed_parts)) if passed_parts else np.zeros(0, dtype=np.intp)
