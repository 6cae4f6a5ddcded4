"""Run time of the lighting evaluator against Mesa llvmpipe, side by side in one run.

The three scenes of issue 7, on N vertices: (a) one directional diffuse light, (b) the lecture
state (local light, local viewer, shininess 50), (c) eight attenuated spot lights, local viewer,
two-sided. fixedgl is timed through ``fixedgl.light``; Mesa 22.3 llvmpipe through OSMesa with
GL_RASTERIZER_DISCARD (vertex processing only), in a subprocess, in the same run: the machine is
shared, so only ratios measured together mean something. Like for like, fixedgl's own
glDrawArrays(GL_POINTS) with GL_RASTERIZER_DISCARD is timed against Mesa's same draw.
"""
