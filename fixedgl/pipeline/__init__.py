"""The geometry pipeline, one module per stage (GL 2.1 sections 2.6-2.15, 5.2-5.3).

batch -> vertices (lighting, eye/clip coordinates) -> assembly (primitives) -> clipping ->
output (window coordinates, facing, culling, two-sided colors, flat shading) -> the render mode's
sink: the rasterizer, the feedback buffer or the selection buffer.
"""
