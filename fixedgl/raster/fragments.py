"""Fragments: what rasterization produces, how they are colored, and how they reach the
framebuffer (GL 2.1 sections 3.8-3.11 and 4.1).

A :class:`Fragments` batch holds, for each fragment, its window position, window z, the index
of the primitive it came from and perspective-correct weights of that primitive's vertices
(attribute = sum of weight_k * vertex_k attribute). Fragments are in primitive order.

Coloring (:func:`shade`): interpolated primary color, texturing (GL_TEXTURE_2D with a complete
texture, through the texture environment), then the color sum (the secondary color is added
after texturing when lighting or GL_COLOR_SUM is enabled). Per-fragment operations
(:func:`process`, :func:`write`): the alpha test, the depth test (all eight functions,
glDepthMask), blending (glBlendFuncSeparate, glBlendEquationSeparate) or the color logic op,
the color mask, the draw buffer (GL_NONE writes no color). The scissor test is applied by the
rasterizers, which only produce fragments inside the scissor box.

Fragments of one batch that land on the same pixel must be applied in primitive order. They are
resolved in *layers*: the k-th fragment of every pixel is in layer k, and each layer is applied
to the buffers at once (one read-modify-write per pixel), layer after layer.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster.framebuffer import Framebuffer, color_to_unorm8, depth_to_int
from fixedgl.raster.state import ColorBufferState
from fixedgl.raster.textures import TextureObject, apply_env, combine, sample

if TYPE_CHECKING:
    from fixedgl.context import Context


# Perspective-correct weights of a primitive's vertices at pixel-center positions:
# (x, y, primitive index) -> (n, k).
Weigher = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


class Fragments:
    """Fragments in primitive order: window position, window z, primitive index, and the
    vertex weights, given or computed on first use by ``weigher`` (so fragments the depth test
    rejects never pay for them). ``quad_height``: the framebuffer's height when the texture's
    level of detail is needed (derivatives are taken per 2x2 quad, see :meth:`lod_weights`)."""

    def __init__(self, x: np.ndarray, y: np.ndarray, z: np.ndarray, prim: np.ndarray,
                 weights: np.ndarray | None = None, weigher: Weigher | None = None,
                 quad_height: int | None = None) -> None:
        if weights is None and weigher is None:
            raise ValueError("Fragments need weights or a weigher")
        self.x, self.y, self.z, self.prim = x, y, z, prim
        self._weights = weights
        self.weigher = weigher
        self.quad_height = quad_height

    def __len__(self) -> int:
        return len(self.x)

    @property
    def weights(self) -> np.ndarray:
        """(n, k) perspective-correct vertex weights at the pixel centers."""
        if self._weights is None:
            assert self.weigher is not None
            self._weights = self.weigher(self.x + 0.5, self.y + 0.5, self.prim)
        return self._weights

    def lod_weights(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Weights at the top-left pixel of each fragment's 2x2 quad and at its neighbours to the
        right and below: llvmpipe shades quads (aligned in its y-down rows) and takes each
        quad's derivatives there. None when not requested."""
        if self.quad_height is None or self.weigher is None:
            return None
        top = self.quad_height - 1
        quad_x = (self.x - (self.x & 1)) + 0.5
        quad_y = (top - ((top - self.y) & ~1)) + 0.5
        return (self.weigher(quad_x, quad_y, self.prim), self.weigher(quad_x + 1.0, quad_y, self.prim),
                self.weigher(quad_x, quad_y - 1.0, self.prim))

    def take(self, index: np.ndarray) -> Fragments:
        """The fragments ``index`` (in that order)."""
        weights = None if self._weights is None else self._weights[index]
        return Fragments(self.x[index], self.y[index], self.z[index], self.prim[index], weights,
                         self.weigher, self.quad_height)


def interpolate(fragments: Fragments, values: np.ndarray, weights: np.ndarray | None = None,
                gathered: np.ndarray | None = None) -> np.ndarray:
    """Per-fragment attribute from per-vertex ``values`` (M, k, c): (n, c) float64.
    ``weights``: other weights than the fragments' own; ``gathered``: ``values[fragments.prim]``
    if the caller already has it."""
    if values.strides[0] == 0 and values.strides[1] == 0:  # one constant for every vertex
        return np.broadcast_to(np.asarray(values[0, 0], dtype=np.float64), (len(fragments), values.shape[2]))
    weights = fragments.weights if weights is None else weights
    if gathered is None:
        gathered = values[fragments.prim]
    return np.einsum("nk,nkc->nc", weights, gathered)


# Unit 0's targets in GL's precedence (GL 2.1 section 3.8.15): the cube map over 3D over 2D over
# 1D. 2D and 1D textures are drawn; an enabled 3D or cube map texture is state only (nothing drawn).
TARGET_PRECEDENCE = (gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D)
DRAWN_TARGETS = (gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D)


def sampled_texture(ctx: Context) -> tuple[TextureObject, int] | None:
    """The texture unit 0 samples and its target, or None (no target enabled, the enabled one is
    incomplete, or it is a 3D or cube map texture). The other units are state only."""
    for target in TARGET_PRECEDENCE:
        if ctx.enabled[(0, target)]:
            if target not in DRAWN_TARGETS:
                return None
            texture = ctx.textures.get(target, ctx.texture_units[0].bindings.name(target))
            return (texture, target) if texture.complete() else None
    return None


def active_texture(ctx: Context) -> TextureObject | None:
    """The texture unit 0 samples (see :func:`sampled_texture`), or None."""
    sampled = sampled_texture(ctx)
    return None if sampled is None else sampled[0]


def needs_lod(texture: TextureObject | None) -> bool:
    """Whether sampling depends on the level of detail (minification differs from magnification)."""
    if texture is None:
        return False
    params = texture.params
    return params.min_filter != params.mag_filter


def _lod(fragments: Fragments, texcoords: np.ndarray, gathered: np.ndarray | None,
         texture: TextureObject) -> np.ndarray | None:
    """The level of detail log2(rho) per fragment (GL 2.1 eq. 3.20, with the approximation
    rho = the largest |derivative| that GL allows and llvmpipe uses); None where the rasterizer
    gives no derivatives (points, lines: magnification)."""
    lod_weights = fragments.lod_weights() if needs_lod(texture) else None
    if lod_weights is None:
        return None
    base = texture.base_image()
    assert base is not None
    scale = np.array([base.width, base.height], dtype=np.float64)
    coords = []
    for weights in lod_weights:
        at = interpolate(fragments, texcoords, weights, gathered)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(at[:, 2] == 0, 1.0, at[:, 2])
            coords.append(np.stack([at[:, 0] / q, at[:, 1] / q], axis=1) * scale)
    here, right, below = coords
    rho = np.maximum(np.abs(right - here).max(axis=1), np.abs(below - here).max(axis=1))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.nan_to_num(np.log2(rho), nan=0.0, neginf=-1e9, posinf=1e9)


def shade(ctx: Context, fragments: Fragments, primitives: WindowPrimitives) -> np.ndarray:
    """The color of each fragment after texturing and the color sum: (n, 4) float32 in [0, 1]."""
    color = interpolate(fragments, primitives.primary).astype(np.float32)
    sampled = sampled_texture(ctx)
    if sampled is not None:
        texture, target = sampled
        source = primitives.texcoords
        if source.strides[0] == 0 and source.strides[1] == 0:  # one constant coordinate
            texcoords, gathered = np.broadcast_to(source[0, 0, [0, 1, 3]], (*source.shape[:2], 3)), None
        else:  # s, t, q, gathered once for the coordinates and their derivatives
            texcoords = source[..., [0, 1, 3]]
        if target == gl.GL_TEXTURE_1D:  # one row: t at its middle (t / q = 0.5), no t derivative
            texcoords = texcoords.copy()
            texcoords[..., 1] = 0.5 * texcoords[..., 2]
        gathered = None if source.strides[0] == 0 and source.strides[1] == 0 else texcoords[fragments.prim]
        coords = interpolate(fragments, texcoords, gathered=gathered)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(coords[:, 2] == 0, 1.0, coords[:, 2])
            s, t = coords[:, 0] / q, coords[:, 1] / q
        env = ctx.texture_units[0].env
        texel = sample(texture, s, t, _lod(fragments, texcoords, gathered, texture),
                       env.lod_bias + texture.params.lod_bias)
        if env.mode == gl.GL_COMBINE:
            color = combine(env, color, texel, color)
        else:
            base = texture.base_image()
            assert base is not None
            color = apply_env(env.mode, base.base_format, color, texel, env.color)
    if ctx.enabled[gl.GL_LIGHTING] or ctx.enabled[gl.GL_COLOR_SUM]:
        secondary = interpolate(fragments, primitives.secondary)
        color = color.copy()
        color[:, :3] += secondary[:, :3].astype(np.float32)
    return np.clip(color, 0.0, 1.0).astype(np.float32, copy=False)


# --- per-fragment operations -------------------------------------------------------------------

DEPTH_TESTS: dict[int, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    gl.GL_NEVER: lambda z, d: np.zeros(z.shape, dtype=bool),
    gl.GL_LESS: np.less,
    gl.GL_EQUAL: np.equal,
    gl.GL_LEQUAL: np.less_equal,
    gl.GL_GREATER: np.greater,
    gl.GL_NOTEQUAL: np.not_equal,
    gl.GL_GEQUAL: np.greater_equal,
    gl.GL_ALWAYS: lambda z, d: np.ones(z.shape, dtype=bool),
}


def _blend_factor(factor: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    """One glBlendFunc factor for every fragment, (n, 4)."""
    if factor == gl.GL_ZERO:
        return np.zeros_like(src)
    if factor == gl.GL_ONE:
        return np.ones_like(src)
    if factor == gl.GL_SRC_COLOR:
        return src
    if factor == gl.GL_ONE_MINUS_SRC_COLOR:
        return 1 - src
    if factor == gl.GL_DST_COLOR:
        return dst
    if factor == gl.GL_ONE_MINUS_DST_COLOR:
        return 1 - dst
    if factor in (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_ALPHA, gl.GL_ONE_MINUS_DST_ALPHA):
        alpha = (src if factor in (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA) else dst)[:, 3:4]
        alpha = np.repeat(alpha, 4, axis=1)
        return alpha if factor in (gl.GL_SRC_ALPHA, gl.GL_DST_ALPHA) else 1 - alpha
    if factor == gl.GL_SRC_ALPHA_SATURATE:
        f = np.minimum(src[:, 3:4], 1 - dst[:, 3:4])
        return np.concatenate([f, f, f, np.ones_like(f)], axis=1)
    if factor == gl.GL_CONSTANT_COLOR:
        return np.broadcast_to(constant, src.shape)
    if factor == gl.GL_ONE_MINUS_CONSTANT_COLOR:
        return np.broadcast_to(1 - constant, src.shape)
    if factor == gl.GL_CONSTANT_ALPHA:
        return np.broadcast_to(constant[3], src.shape)
    return np.broadcast_to(1 - constant[3], src.shape)  # GL_ONE_MINUS_CONSTANT_ALPHA


def _layers(pixels: np.ndarray) -> list[np.ndarray]:
    """Fragment indices split into layers: layer k holds the k-th fragment (in order) of each pixel."""
    order = np.argsort(pixels, kind="stable")
    sorted_pixels = pixels[order]
    starts = np.flatnonzero(np.r_[True, sorted_pixels[1:] != sorted_pixels[:-1]])
    counts = np.diff(np.r_[starts, len(pixels)])
    if counts.max(initial=0) <= 1:
        return [order]
    rank = np.arange(len(pixels)) - np.repeat(starts, counts)
    by_rank = np.argsort(rank, kind="stable")
    bounds = np.searchsorted(rank[by_rank], np.arange(counts.max() + 1))
    return [order[by_rank[bounds[k]:bounds[k + 1]]] for k in range(len(bounds) - 1)]


def _alpha_test(ctx: Context, colors: np.ndarray) -> np.ndarray:
    state = ctx.color_buffer
    return np.flatnonzero(DEPTH_TESTS[state.alpha_func](colors[:, 3], np.float32(state.alpha_ref)))


def _depth_stage(ctx: Context, framebuffer: Framebuffer, fragments: Fragments,
                 pixels: np.ndarray) -> np.ndarray:
    """Run the depth test (and depth writes) over ``fragments`` in order; the ones that pass."""
    z = depth_to_int(fragments.z)
    depth = framebuffer.depth.reshape(-1)
    test = DEPTH_TESTS[ctx.depth_buffer.func]
    writes = ctx.depth_buffer.mask
    passed_parts = []
    for layer in _layers(pixels):
        passed = layer[test(z[layer], depth[pixels[layer]])]
        if writes:
            depth[pixels[passed]] = z[passed]
        passed_parts.append(passed)
    return np.sort(np.concatenate(passed_parts)) if passed_parts else np.zeros(0, dtype=np.intp)


BlendEquation = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
# glBlendEquation's modes: (source, destination, source factor, destination factor) -> result.
BLEND_EQUATIONS: dict[int, BlendEquation] = {
    gl.GL_FUNC_ADD: lambda s, d, sf, df: s * sf + d * df,
    gl.GL_FUNC_SUBTRACT: lambda s, d, sf, df: s * sf - d * df,
    gl.GL_FUNC_REVERSE_SUBTRACT: lambda s, d, sf, df: d * df - s * sf,
    gl.GL_MIN: lambda s, d, sf, df: np.minimum(s, d),
    gl.GL_MAX: lambda s, d, sf, df: np.maximum(s, d),
}
# glLogicOp's operations on 8-bit source and destination components.
LOGIC_OPS: dict[int, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    gl.GL_CLEAR: lambda s, d: np.zeros_like(d),
    gl.GL_AND: lambda s, d: s & d,
    gl.GL_AND_REVERSE: lambda s, d: s & ~d,
    gl.GL_COPY: lambda s, d: s,
    gl.GL_AND_INVERTED: lambda s, d: ~s & d,
    gl.GL_NOOP: lambda s, d: d,
    gl.GL_XOR: lambda s, d: s ^ d,
    gl.GL_OR: lambda s, d: s | d,
    gl.GL_NOR: lambda s, d: ~(s | d),
    gl.GL_EQUIV: lambda s, d: ~(s ^ d),
    gl.GL_INVERT: lambda s, d: ~d,
    gl.GL_OR_REVERSE: lambda s, d: s | ~d,
    gl.GL_COPY_INVERTED: lambda s, d: ~s,
    gl.GL_OR_INVERTED: lambda s, d: ~s | d,
    gl.GL_NAND: lambda s, d: ~(s & d),
    gl.GL_SET: lambda s, d: np.full_like(d, 255),
}


def _blend_is_identity(state: ColorBufferState) -> bool:
    """Whether blending writes the source color unchanged (ONE, ZERO with an adding equation)."""
    terms = ((state.blend_equation_rgb, state.blend_src_rgb, state.blend_dst_rgb),
             (state.blend_equation_alpha, state.blend_src_alpha, state.blend_dst_alpha))
    return all(eq in (gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT) and src == gl.GL_ONE and dst == gl.GL_ZERO
               for eq, src, dst in terms)


def _writes_color(state: ColorBufferState) -> bool:
    """Whether any color reaches the buffer: a channel of the color mask on, a draw buffer selected."""
    return any(state.color_mask) and state.draw_buffer != gl.GL_NONE


def _reads_destination(ctx: Context) -> bool:
    """Whether the color written depends on the one in the buffer: a logic op other than GL_COPY
    (which replaces blending when enabled, GL 2.1 section 4.1.10), or blending other than the identity."""
    state = ctx.color_buffer
    if ctx.enabled[gl.GL_COLOR_LOGIC_OP]:
        return state.logic_op != gl.GL_COPY
    return ctx.enabled[gl.GL_BLEND] and not _blend_is_identity(state)


def blend(state: ColorBufferState, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Source colors blended with destination colors, (n, 4) in [0, 1], with the RGB and the alpha
    equations and factors (glBlendEquationSeparate, glBlendFuncSeparate)."""
    constant = np.asarray(state.blend_color, dtype=np.float32)

    def blended(equation: int, src_factor: int, dst_factor: int) -> np.ndarray:
        return BLEND_EQUATIONS[equation](src, dst, _blend_factor(src_factor, src, dst, constant),
                                         _blend_factor(dst_factor, src, dst, constant))

    rgb = blended(state.blend_equation_rgb, state.blend_src_rgb, state.blend_dst_rgb)
    alpha_terms = (state.blend_equation_alpha, state.blend_src_alpha, state.blend_dst_alpha)
    if alpha_terms == (state.blend_equation_rgb, state.blend_src_rgb, state.blend_dst_rgb):
        return rgb
    return np.concatenate([rgb[:, :3], blended(*alpha_terms)[:, 3:]], axis=1)


def _last_per_pixel(pixels: np.ndarray) -> np.ndarray:
    """Index of the last fragment on each pixel (the one whose color remains without blending)."""
    return np.sort(len(pixels) - 1 - np.unique(pixels[::-1], return_index=True)[1])


def _color_stage(ctx: Context, framebuffer: Framebuffer, pixels: np.ndarray, colors: np.ndarray) -> None:
    """Blend or apply the logic op (in order) and store colors that passed every test, through
    the color mask."""
    state = ctx.color_buffer
    if len(pixels) == 0 or not _writes_color(state):
        return
    mask = np.array(state.color_mask, dtype=bool)
    if not _reads_destination(ctx):
        last = _last_per_pixel(pixels)
        _store(framebuffer, pixels[last], color_to_unorm8(colors[last]), mask)
        return
    color = framebuffer.color.reshape(-1, 4)
    logic_op = LOGIC_OPS[state.logic_op] if ctx.enabled[gl.GL_COLOR_LOGIC_OP] else None
    for layer in _layers(pixels):
        where = pixels[layer]
        if logic_op is not None:
            values = logic_op(color_to_unorm8(colors[layer]), color[where])
        else:
            values = color_to_unorm8(blend(state, colors[layer], color[where].astype(np.float32) / 255.0))
        _store(framebuffer, where, values, mask)


def process(ctx: Context, framebuffer: Framebuffer, fragments: Fragments,
            primitives: WindowPrimitives) -> None:
    """Color ``fragments`` and apply the per-fragment operations, in primitive order.

    Without the alpha test, a fragment's color cannot change whether it passes, so the depth
    test runs first and only the fragments whose color can reach the framebuffer are shaded
    (all that pass when blending, else the last one per pixel)."""
    if len(fragments) == 0:
        return
    pixels = fragments.y * framebuffer.width + fragments.x
    depth_test = ctx.enabled[gl.GL_DEPTH_TEST]
    if ctx.enabled[gl.GL_ALPHA_TEST]:
        colors = shade(ctx, fragments, primitives)
        keep = _alpha_test(ctx, colors)
        fragments, colors, pixels = fragments.take(keep), colors[keep], pixels[keep]
        if depth_test:
            keep = _depth_stage(ctx, framebuffer, fragments, pixels)
            colors, pixels = colors[keep], pixels[keep]
        ctx.queries.count_samples(len(pixels))
        _color_stage(ctx, framebuffer, pixels, colors)
        return
    if depth_test:
        keep = _depth_stage(ctx, framebuffer, fragments, pixels)
        fragments, pixels = fragments.take(keep), pixels[keep]
    ctx.queries.count_samples(len(pixels))  # an active occlusion query counts what passed
    if len(fragments) == 0 or not _writes_color(ctx.color_buffer):
        return
    if not _reads_destination(ctx):
        keep = _last_per_pixel(pixels)
        fragments, pixels = fragments.take(keep), pixels[keep]
    _color_stage(ctx, framebuffer, pixels, shade(ctx, fragments, primitives))


def write(ctx: Context, framebuffer: Framebuffer, fragments: Fragments, colors: np.ndarray) -> None:
    """The per-fragment operations for already colored ``fragments`` (alpha test, depth test,
    blending, color mask), in primitive order."""
    if len(fragments) == 0:
        return
    pixels = fragments.y * framebuffer.width + fragments.x
    if ctx.enabled[gl.GL_ALPHA_TEST]:
        keep = _alpha_test(ctx, colors)
        fragments, colors, pixels = fragments.take(keep), colors[keep], pixels[keep]
    if ctx.enabled[gl.GL_DEPTH_TEST]:
        keep = _depth_stage(ctx, framebuffer, fragments, pixels)
        colors, pixels = colors[keep], pixels[keep]
    ctx.queries.count_samples(len(pixels))
    _color_stage(ctx, framebuffer, pixels, colors)


def _store(framebuffer: Framebuffer, pixels: np.ndarray, values: np.ndarray, mask: np.ndarray) -> None:
    color = framebuffer.color.reshape(-1, 4)
    if mask.all():
        color[pixels] = values
    elif mask.any():
        channels = np.flatnonzero(mask)
        color[pixels[:, None], channels[None, :]] = values[:, channels]
