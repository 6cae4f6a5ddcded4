"""The material each vertex is lit with: the face's state, with GL_COLOR_MATERIAL's tracked terms
replaced by the vertex colors (GL 2.1 section 2.14.3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fixedgl.state import ColorMaterialState, MaterialState


@dataclass(frozen=True)
class FaceMaterial:
    """Material terms as float64 arrays: (4,) when uniform, (N, 4) when they follow vertex colors."""

    ambient: np.ndarray
    diffuse: np.ndarray
    specular: np.ndarray
    emission: np.ndarray
    shininess: float


def face_material(material: MaterialState, face: str, tracking: ColorMaterialState | None,
                  colors: np.ndarray | None) -> FaceMaterial:
    """``tracking`` is None while GL_COLOR_MATERIAL is disabled."""
    tracked = tracking.tracked(face) if tracking is not None and colors is not None else ()

    def term(name: str) -> np.ndarray:
        return colors if name in tracked else np.asarray(getattr(material, name), dtype=np.float64)

    return FaceMaterial(term("ambient"), term("diffuse"), term("specular"), term("emission"),
                        material.shininess)
