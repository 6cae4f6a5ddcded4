"""The software rasterizer, fixedgl's embedded default renderer (GL 2.1 chapters 3 and 4).

One small module per stage:

* :mod:`~fixedgl.raster.state`: the state records (clear values, depth, blending, scissor, point
  size, line width, texture environment and bindings, pixel storage);
* :mod:`~fixedgl.raster.framebuffer`: RGBA8 color and 24-bit depth buffers, clears, readback;
* :mod:`~fixedgl.raster.triangles`, :mod:`~fixedgl.raster.lines`, :mod:`~fixedgl.raster.points`:
  coverage, as Mesa llvmpipe decides it, and interpolation weights;
* :mod:`~fixedgl.raster.fragments`: texturing, the color sum, depth test, blending, writes;
* :mod:`~fixedgl.raster.textures`: texture objects, images, sampling, the texture environment;
* :mod:`~fixedgl.raster.rasterizer`: the :class:`Rasterizer` a context draws into.
"""

from fixedgl.raster.framebuffer import Framebuffer
from fixedgl.raster.rasterizer import Rasterizer

__all__ = ["Framebuffer", "Rasterizer"]
