"""The source of a fused lighting kernel, generated from its key (see :mod:`fixedgl.lighting.fused`).

As in Mesa's ``ffvertex_prog.c``, the key decides which statements exist: a term the key rules
out is not in the source, so it costs nothing. The generated function lights one vertex per
iteration of a plain loop over flat arrays, which LLVM vectorizes.

Precision: the eye-space position and the offset ``P - V`` to each positional light are formed in
float64 (no cancellation however far the scene is from the origin); the offset, once formed, is
exact enough in float32, and everything after it (lengths, attenuation, the cone, half vectors,
dot products, powers, sums) is float32. Where float32 can decide a discontinuity differently from
float64 (a vertex within ``MARGIN`` of the cone's edge, of ``n . VP = 0`` while specular is on, a
half vector near zero) the vertex is *flagged*; so is a vertex outside the kernel's range (a
non-finite or huge input, w != 1, a vertex on a light or at the eye). Flagged vertices are relit
by the float64 reference.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from fixedgl.lighting.key import LightingKey, LightKey
from fixedgl.lighting.result import CONTRIBUTION_LIMIT

RGB = "rgb"
# Positions (and the modelview) up to this size stay in the kernel, in float64.
POSITION_LIMIT = 1e15
# Other state values (colors, attenuation, the normal matrix) up to this size stay in the
# kernel: products of a few of them and CONTRIBUTION_LIMIT stay finite in float32, and a
# factor flushed to 0 below TINY_FACTOR changes no color by more than 1e-7.
VALUE_LIMIT = 1e4
TINY_FACTOR = 2.0**-50
# A vertex whose attenuation denominator is below this (a light within 1e-6 of it without constant
# attenuation, say) is flagged: attenuations stay below 2^40, so a weight times n . VP <= 1 is
# never near the cap.
SMALLEST_DENOMINATOR = 2.0**-40
# Flag a vertex whose spot cosine or n . VP is this close to a discontinuity, or whose squared
# half-vector (or light-vector, eye-vector, normal) length is below TINY_SQUARED.
MARGIN = 2e-6
TINY_SQUARED = 1e-12


@dataclass(frozen=True)
class KernelKey:
    """What one generated kernel is specialised on: the lighting key and how vertices arrive."""

    lighting: LightingKey
    normal_mode: str  # "normalize", "rescale" or "none"
    eye_input: bool  # the positions are already in eye space
    position_width: int  # 3 or 4
    object_space: bool  # every light directional, infinite viewer: lit in object space
    one_normal: bool  # one normal for every vertex
    one_color: bool
    identity_modelview: bool = False  # no position or normal transform

    @property
    def needs_position(self) -> bool:
        return self.lighting.local_viewer or self.lighting.positional

    @property
    def faces(self) -> tuple[str, ...]:
        return ("f", "b") if self.lighting.two_side else ("f",)

    @property
    def outputs(self) -> tuple[str, ...]:
        """The per-vertex colors the kernel writes, in the order of its ``out`` tuple."""
        faces = ("front", "back")[:len(self.faces)]
        colors = ("primary", "secondary") if self.lighting.separate_specular else ("primary",)
        return tuple(f"{face}_{color}" for face in faces for color in colors)


Vector = tuple[str, str, str]


class KernelSource:
    """A kernel's source under construction: state loads before the loops, then the passes.

    A kernel walks the vertices in blocks of ``BLOCK``; each block runs a vertex pass (eye
    position, normal, eye vector into scratch arrays), one pass per light (adding into the sums,
    also scratch) and an output pass. Every pass is a short loop over flat arrays that LLVM
    vectorizes; a single loop holding every light is too large for it to vectorize.

    State values are float32 up to ``VALUE_LIMIT``; a ``kind`` of "position" allows float32 values
    up to ``POSITION_LIMIT``, "wide" float64 ones up to it (the modelview)."""

    def __init__(self, sums: list[str]) -> None:
        self.uniforms: list[tuple[str, str]] = []
        # (group index or None, lines): a light group's pass runs once per light of its kind
        self.passes: list[tuple[int | None, list[str]]] = []
        self.group_uniforms: list[list[tuple[str, str]]] = []
        self.sums = set(sums)
        self.rows: dict[str, int] = {}  # scratch rows, by name

    def uniform(self, name: str, kind: str = "value") -> str:
        """The local holding state value ``name``. Names starting ``lt_`` (in a light kind's
        pass) are values of the light the pass is running for, loaded per light."""
        group = self.passes[-1][0] if self.passes else None
        if group is not None and name.startswith("lt_"):
            names = self.group_uniforms[group]
            if (name, kind) not in names:
                names.append((name, kind))
            return f"g{group}_{name}"
        if (name, kind) not in self.uniforms:
            self.uniforms.append((name, kind))
        return f"u_{name}"

    def vector_uniform(self, name: str, kind: str = "value") -> Vector:
        return tuple(self.uniform(f"{name}_{c}", kind) for c in "xyz")  # type: ignore[return-value]

    def begin_pass(self, group: int | None = None) -> None:
        if group is not None:
            self.group_uniforms.append([])
        self.passes.append((group, []))

    def line(self, text: str) -> None:
        self.passes[-1][1].append(text)

    def flag(self, condition: str) -> None:
        self.line(f"bad |= {condition}")

    def scratch(self, row: str) -> str:
        """This vertex's element of scratch row ``row``. Rows are ``ROW_STRIDE`` floats apart, not a
        power of two: rows 4 KiB apart would alias in the store buffer and stall every load."""
        index = self.rows.setdefault(row, len(self.rows))
        return f"scratch[{index * ROW_STRIDE} + i]"

    def sum(self, name: str) -> str:
        """The scratch element holding accumulator ``name`` for this vertex."""
        return self.scratch(f"sum_{name}")

    @staticmethod
    def dot(a: Vector, b: Vector) -> str:
        return f"({a[0]} * {b[0]} + {a[1]} * {b[1]} + {a[2]} * {b[2]})"

    def normalized(self, name: str, vector: Vector) -> Vector:
        """Emit ``name_x..z``, the unit vector along ``vector`` (0 for a zero vector), and its
        squared length ``name_2`` and length ``name_len``; flag a tiny one. (``vector`` comes from
        checked inputs: it is finite, and its square is within float32.)"""
        x, y, z = (f"{name}_{c}" for c in "xyz")
        self.line(f"{x} = {vector[0]}; {y} = {vector[1]}; {z} = {vector[2]}")
        self.line(f"{name}_2 = {self.dot((x, y, z), (x, y, z))}")
        self.flag(f"{name}_2 < TINY_SQUARED")
        self.line(f"{name}_inv = ONE / np.sqrt({name}_2) if {name}_2 > ZERO else ZERO")
        self.line(f"{name}_len = {name}_2 * {name}_inv")
        self.line(f"{x} *= {name}_inv; {y} *= {name}_inv; {z} *= {name}_inv")
        return x, y, z

    def store(self, array: str, vector: Vector) -> None:
        for c, value in enumerate(vector):
            self.line(f"{self.scratch(f'{array}{c}')} = {value}")

    def load(self, array: str, names: Vector) -> Vector:
        self.line("; ".join(f"{name} = {self.scratch(f'{array}{c}')}" for c, name in enumerate(names)))
        return names


# Vertices per block: the scratch arrays of a block stay in the L1 cache.
BLOCK = 256
ROW_STRIDE = BLOCK + 16
POSITION = ("px", "py", "pz")
POSITION_HIGH = ("qx", "qy", "qz")
POSITION_LOW = ("rx", "ry", "rz")
NORMAL = ("nx", "ny", "nz")
TO_EYE = ("ex", "ey", "ez")


def generate(key: KernelKey) -> tuple[str, list[tuple[str, str]], list[list[tuple[str, str]]]]:
    """The kernel source of ``key``, the state values it reads, as (name, kind), in order, and for
    each light kind (:func:`light_kinds`) the values it reads per light.

    The values start with, per light kind, its light count and the offset of its lights'
    values in ``u``; each light's values follow in the order given."""
    lk = key.lighting
    sums = _sums(key)
    src = KernelSource(sums)
    kinds = light_kinds(lk)
    for group in range(len(kinds)):
        src.uniform(f"group{group}_count", "wide")
        src.uniform(f"group{group}_offset", "wide")
    src.begin_pass()  # the vertex pass
    src.line("bad = False")
    if key.needs_position:
        position = _emit_position(src, key)
        # Stored as float32 pairs (high part, remainder): P - V then is float32 arithmetic,
        # still accurate to float32 of the offset itself however large V is.
        high = tuple(f"np.float32({p})" for p in position)
        src.line("; ".join(f"{h} = {v}" for h, v in zip(POSITION_HIGH, high)))
        src.store("eye_high", POSITION_HIGH)
        src.store("eye_low", tuple(f"np.float32({p} - np.float64({h}))"
                                   for p, h in zip(position, POSITION_HIGH)))
    src.store("normal", _emit_normal(src, key))
    if lk.local_viewer:
        src.store("to_eye", src.normalized("e", tuple(f"np.float32(-{p})" for p in POSITION)))  # type: ignore[arg-type]
    for name in sums:
        src.line(f"{src.sum(name)} = ZERO")
    src.line("flags[i] = bad")
    for group, light in enumerate(kinds):
        src.begin_pass(group)  # once per light of this kind, its values loaded first
        src.line("bad = False")
        position = None
        if not light.directional:
            position = (src.load("eye_high", POSITION_HIGH), src.load("eye_low", POSITION_LOW))
        normal = src.load("normal", NORMAL)
        to_eye = src.load("to_eye", TO_EYE) if lk.local_viewer and light.specular else None
        _emit_light(src, key, "lt", light, position, normal, to_eye)
        src.line("flags[i] |= bad")
    src.begin_pass()  # the output pass
    for k, face in enumerate(key.faces):
        _emit_face_output(src, key, face, k)
    src.line("flagged += flags[i]")
    return _assemble(key, src), src.uniforms, src.group_uniforms


def light_kind(light: LightKey) -> LightKey:
    """What a light pass is specialised on: the light's key without its index."""
    return replace(light, index=0)


def light_kinds(key: LightingKey) -> list[LightKey]:
    """The distinct kinds of light in ``key`` (a LightKey with index 0), in first-seen order.
    The kernel has one pass per kind, run for each light of it: its source does not depend on
    how many lights there are, so one compiled kernel serves one light or eight."""
    kinds: list[LightKey] = []
    for light in key.lights:
        kind = light_kind(light)
        if kind not in kinds:
            kinds.append(kind)
    return kinds


def weighted(light: LightKey) -> bool:
    """Whether a light's contribution varies with distance or cone (``att_i spot_i`` != 1)."""
    return light.attenuated or light.spot


def _sums(key: KernelKey) -> list[str]:
    """The accumulators the lights of ``key`` add into (only those some light feeds)."""
    lights = key.lighting.lights
    sums = [f"amb_{c}" for c in RGB if any(light.ambient and weighted(light) for light in lights)]
    for kind, used in (("dif", any(light.diffuse for light in lights)),
                       ("spec", any(light.specular for light in lights))):
        sums += [f"{kind}{face}_{c}" for face in key.faces for c in RGB if used]
    return sums


def _emit_position(src: KernelSource, key: KernelKey) -> Vector:
    """The float64 eye-space position ``(px, py, pz)``; w must come out 1."""
    width = key.position_width
    w = f"np.float64(pos[{width} * i + 3])" if width == 4 else "1.0"
    src.line(f"x = np.float64(pos[{width} * i]); y = np.float64(pos[{width} * i + 1]); "
             f"z = np.float64(pos[{width} * i + 2]); w = {w}")
    if key.eye_input or key.identity_modelview:
        src.line("px = x; py = y; pz = z; pw = w")
    else:
        for r, name in enumerate(("px", "py", "pz", "pw")):
            m = [src.uniform(f"mv{r}{c}", "wide") for c in range(4)]
            src.line(f"{name} = {m[0]} * x + {m[1]} * y + {m[2]} * z + {m[3]} * w")
    src.line("size_p = abs(px) + abs(py) + abs(pz)")
    src.flag("(size_p >= POSITION_LIMIT) | (size_p != size_p) | (pw != 1.0)")
    return "px", "py", "pz"


def _emit_normal(src: KernelSource, key: KernelKey) -> Vector:
    row = "0" if key.one_normal else "3 * i"
    src.line(f"a = np.float32(nrm[{row}]); b = np.float32(nrm[{row} + 1]); c = np.float32(nrm[{row} + 2])")
    if key.object_space or key.identity_modelview:  # lights carried to object space, or it is eye space
        src.line("nx = a; ny = b; nz = c")
    else:
        for r, name in enumerate(("nx", "ny", "nz")):
            m = [src.uniform(f"nm{r}{c}") for c in range(3)]
            src.line(f"{name} = {m[0]} * a + {m[1]} * b + {m[2]} * c")
    src.line("n2 = nx * nx + ny * ny + nz * nz")
    src.flag("((n2 < TINY_SQUARED) & (n2 != ZERO)) | (n2 >= HUGE_SQUARED) | (n2 != n2)")
    if key.normal_mode == "normalize":
        src.line("n_inv = ONE / np.sqrt(n2) if n2 > ZERO else ZERO")
        src.line("nx *= n_inv; ny *= n_inv; nz *= n_inv")
    elif key.normal_mode == "rescale" and not (key.object_space or key.identity_modelview):
        s = src.uniform("rescale")
        src.line(f"nx *= {s}; ny *= {s}; nz *= {s}")
    return "nx", "ny", "nz"


def _emit_light(src: KernelSource, key: KernelKey, p: str, light: LightKey,
                position: tuple[Vector, Vector] | None,
                normal: Vector, to_eye: Vector | None) -> None:
    """One light's contribution, added into the sums; ``p`` prefixes its names."""
    if light.directional:
        vp = src.vector_uniform(f"{p}_dir")
    else:
        high = src.vector_uniform(f"{p}_pos_high", "position")
        low = src.vector_uniform(f"{p}_pos_low", "position")
        offset = tuple(f"(({lh} - {vh}) + ({ll} - {vl}))"
                       for lh, ll, vh, vl in zip(high, low, *position))  # type: ignore[misc]
        vp = src.normalized(f"{p}_v", offset)  # type: ignore[arg-type]
    weight = _emit_weight(src, key, p, light, vp)
    if light.ambient and weight:  # unweighted, it is a constant: in "scene_" (see ambient_values)
        for c in RGB:
            src.line(f"{src.sum(f'amb_{c}')} += {src.uniform(f'{p}_amb_{c}')} * {p}_w")
    src.line(f"{p}_ndl = {src.dot(normal, vp)}")
    unit = key.normal_mode == "normalize"  # then n . VP and n . h are at most 1
    if light.diffuse:
        if unit and weight:  # w >= 0: max(+-ndl, 0) w = max(+-(ndl w), 0)
            src.line(f"{p}_ndlw = {p}_ndl * {p}_w")
            factors = {face: f"max({sign}{p}_ndlw, ZERO)" for face, sign in zip(key.faces, ("", "-"))}
        elif weight:  # n . VP may be large: multiplied as its exponent and mantissa
            src.line(f"{p}_ne, {p}_nm = split_exponent(max(abs({p}_ndl), SMALLEST_NORMAL))")
            src.line(f"{p}_dl = scaled_exp2_wide({weight[1]} * {p}_nm, {weight[0]} + {p}_ne, k)")
            factors = {face: f"{p}_dl if {sign}{p}_ndl > ZERO else ZERO"
                       for face, sign in zip(key.faces, ("", "-"))}
        else:
            factors = {face: f"max({sign}{p}_ndl, ZERO)" if unit else f"min(max({sign}{p}_ndl, ZERO), LIMIT)"
                       for face, sign in zip(key.faces, ("", "-"))}
        for face in key.faces:
            src.line(f"{p}_d{face} = {factors[face]}")
            for c in RGB:
                src.line(f"{src.sum(f'dif{face}_{c}')} += {p}_d{face} * {src.uniform(f'{p}_dif_{c}')}")
    if light.specular:
        _emit_specular(src, key, p, light, vp, normal, to_eye, weight)


def _emit_weight(src: KernelSource, key: KernelKey, p: str, light: LightKey,
                 vp: Vector) -> tuple[str, str] | None:
    """``w_i = att_i spot_i`` as (log2 part, mantissa) names, None when it is 1; ``{p}_w`` is
    the weight itself where the ambient or the unit-normal diffuse term multiplies by it.

    The factors multiply as exponents and log2 (the attenuation's mantissa apart): the terms
    multiply them by ``n . VP`` or the specular power the same way, so a factor beyond float32
    or the cap times one below its reciprocal is their product (only that is capped). A vertex
    whose attenuation exceeds ``1 / SMALLEST_DENOMINATOR`` is flagged. Without GL_NORMALIZE the
    log2 are float64 (``wide``): a steep power of a base far from 1 is a large log2, whose
    fraction float32 would not keep."""
    wide = key.normal_mode != "normalize"
    logs, mantissa = [], "ONE"
    if light.attenuated:
        k0, k1, k2 = (src.uniform(f"{p}_k{n}") for n in range(3))
        src.line(f"{p}_den = {k0} + {k1} * {p}_v_len + {k2} * {p}_v_2")
        src.flag(f"{p}_den < SMALLEST_DENOMINATOR")
        src.line(f"{p}_att = ONE / max({p}_den, SMALLEST_DENOMINATOR)")
        src.line(f"{p}_ae, {p}_am = split_exponent({p}_att)")
        logs.append(f"{p}_ae")
        mantissa = f"{p}_am"
    if light.spot:
        direction = src.vector_uniform(f"{p}_spot")
        cutoff, exponent = src.uniform(f"{p}_cutoff"), src.uniform(f"{p}_exponent")
        src.line(f"{p}_cos = -{src.dot(vp, direction)}")
        src.flag(f"abs({p}_cos - {cutoff}) < MARGIN")
        # Computed everywhere, then selected: a power under a condition stays a branch.
        # cos^e with a large e magnifies every rounding of cos near 1: the power takes
        # cos - 1 = -|VP + s|^2 / 2 as well (VP and s are unit vectors), exact to float32.
        offset = _half_squared_distance(src, f"{p}_sd", vp, direction, "+")
        log2_power = "log2_power_wide" if wide else "log2_power_near_one"
        src.line(f"{p}_ls = {log2_power}({p}_cos, -{offset}, {exponent}, k)")  # cos < 0: below
        src.line(f"{p}_ls = {p}_ls if {p}_cos >= {cutoff} else {'NO_FACTOR_WIDE' if wide else 'NO_FACTOR'}")
        logs.append(f"{p}_ls")
    if not logs:
        return None
    src.line(f"{p}_lw = {' + '.join(logs)}")
    if light.ambient or (light.diffuse and key.normal_mode == "normalize"):
        if light.spot:
            src.line(f"{p}_w = {'scaled_exp2_wide' if wide else 'scaled_exp2'}({mantissa}, {p}_lw, k)")
        else:  # at most 1 / SMALLEST_DENOMINATOR; flushed below TINY_FACTOR (no float32 denormals)
            src.line(f"{p}_w = {p}_att if {p}_att >= TINY_FACTOR else ZERO")
    return f"{p}_lw", mantissa


def _emit_specular(src: KernelSource, key: KernelKey, p: str, light: LightKey, vp: Vector, normal: Vector,
                   to_eye: Vector | None, weight: tuple[str, str] | None) -> None:
    """``f_i (n . h_i)^s s_cli``, for each face; ``f_i`` is ``n . VP_i > 0`` (a discontinuity:
    flagged near 0)."""
    if light.directional and to_eye is None:
        h = src.vector_uniform(f"{p}_half")  # constant: VP and the eye direction both are
    else:
        eye = to_eye or ("ZERO", "ZERO", "ONE")
        h = src.normalized(f"{p}_h", tuple(f"{a} + {b}" for a, b in zip(vp, eye)))  # type: ignore[arg-type]
    src.flag(f"abs({p}_ndl) < MARGIN")
    src.line(f"{p}_ndh = {src.dot(normal, h)}")
    shininess = {face: src.uniform(f"{face}_shininess") for face in key.faces}
    unit = key.normal_mode == "normalize"
    # With unit n and h, n . h - 1 = -|n - h|^2 / 2 (for the back face, -n: -|n + h|^2 / 2),
    # exact to float32 where the power is steepest.
    if len(key.faces) == 2:  # one face at most is lit: one power serves both
        src.line(f"{p}_lit = {p}_ndl > ZERO")
        src.line(f"{p}_base = {p}_ndh if {p}_lit else -{p}_ndh")
        exponent = f"({shininess['f']} if {p}_lit else {shininess['b']})"
        if unit:  # the lit face's normal: n or -n
            facing = tuple(f"{p}_fn{c}" for c in "xyz")
            src.line("; ".join(f"{f} = {n} if {p}_lit else -{n}" for f, n in zip(facing, normal)))
            offset = f"-{_half_squared_distance(src, f'{p}_hd', facing, h, '-')}"
    else:
        src.line(f"{p}_base = {p}_ndh")
        exponent = shininess["f"]
        if unit:
            offset = f"-{_half_squared_distance(src, f'{p}_hd', normal, h, '-')}"
    if unit:
        src.line(f"{p}_lp = log2_power_near_one(max({p}_base, ZERO), {offset}, {exponent}, k)")
    else:  # n . h may exceed 1, its power the cap or float32: only the product is capped
        src.line(f"{p}_hb = max({p}_base, ZERO)")
        src.line(f"{p}_lp = log2_power_wide({p}_hb, {p}_hb - ONE, {exponent}, k)")
    scaled_exp2 = "scaled_exp2" if unit else "scaled_exp2_wide"
    if weight:
        src.line(f"{p}_pow = {scaled_exp2}({weight[1]}, {p}_lp + {weight[0]}, k)")
    else:
        src.line(f"{p}_pow = {scaled_exp2}(ONE, {p}_lp, k)")
    for face, gate in zip(key.faces, (f"{p}_ndl > ZERO", f"{p}_ndl < ZERO")):
        src.line(f"{p}_s{face} = {p}_pow if {gate} else ZERO")
        for c in RGB:
            src.line(f"{src.sum(f'spec{face}_{c}')} += {p}_s{face} * {src.uniform(f'{p}_spec_{c}')}")


def _half_squared_distance(src: KernelSource, name: str, a: Vector, b: Vector, sign: str) -> str:
    """Emit ``|a - b|^2 / 2`` (``sign`` "-") or ``|a + b|^2 / 2`` ("+") as ``name``."""
    src.line("; ".join(f"{name}_{c} = {x} {sign} {y}" for c, x, y in zip("xyz", a, b)))
    src.line(f"{name} = HALF * {src.dot(*(tuple(f'{name}_{c}' for c in 'xyz'),) * 2)}")
    return name


def _material_term(src: KernelSource, key: KernelKey, face: str, term: str, channel: int) -> str:
    tracked = key.lighting.tracked_front if face == "f" else key.lighting.tracked_back
    if term in tracked:
        return f"np.float32(col[{'0' if key.one_color else '4 * i'} + {channel}])"
    return src.uniform(f"{face}_{term}_{channel}")


def _emit_face_output(src: KernelSource, key: KernelKey, face: str, k: int) -> None:
    """Combine one face's sums with its material and write its clamped colors.

    ``e_cm + a_cm a_cs`` is one state value unless color material tracks either term."""
    separate = key.lighting.separate_specular
    tracked = key.lighting.tracked_front if face == "f" else key.lighting.tracked_back
    primary = k * (2 if separate else 1)
    for ch, c in enumerate(RGB):
        ambient = _material_term(src, key, face, "ambient", ch)
        if "ambient" in tracked or "emission" in tracked:
            emission = _material_term(src, key, face, "emission", ch)
            terms = [f"{emission} + {ambient} * {src.uniform(f'scene_{c}')}"]
        else:
            terms = [src.uniform(f"{face}_base_{c}")]
        if f"amb_{c}" in src.sums:
            terms.append(f"{ambient} * {src.sum(f'amb_{c}')}")
        if f"dif{face}_{c}" in src.sums:
            terms.append(f"{_material_term(src, key, face, 'diffuse', ch)} * {src.sum(f'dif{face}_{c}')}")
        specular = None
        if f"spec{face}_{c}" in src.sums:
            specular = f"{_material_term(src, key, face, 'specular', ch)} * {src.sum(f'spec{face}_{c}')}"
            if not separate:
                terms.append(specular)
        if separate:
            src.line(f"out{primary + 1}[4 * i + {ch}] = {f'clamp({specular})' if specular else 'ZERO'}")
        src.line(f"out{primary}[4 * i + {ch}] = clamp({' + '.join(terms)})")
    src.line(f"out{primary}[4 * i + 3] = clamp({_material_term(src, key, face, 'diffuse', 3)})")
    if separate:
        src.line(f"out{primary + 1}[4 * i + 3] = ONE")


HEADER = '''"""Generated by fixedgl.lighting.codegen; do not edit. Named after the hash of this text."""
import numpy as np
from numba import njit

from fixedgl.lighting.simd_math import (log2_power_near_one, log2_power_wide, power_constants,
                                        prefer_wide_vectors, scaled_exp2, scaled_exp2_wide, split_exponent)

ZERO = np.float32(0.0)
ONE = np.float32(1.0)
HALF = np.float32(0.5)
LIMIT = np.float32({limit!r})
MARGIN = np.float32({margin!r})
TINY_SQUARED = np.float32({tiny!r})
TINY_FACTOR = np.float32({tiny_factor!r})
SMALLEST_DENOMINATOR = np.float32({smallest_denominator!r})
SMALLEST_NORMAL = np.float32(1.17549435e-38)
NO_FACTOR = np.float32(-np.inf)  # the log2 of a zero factor
NO_FACTOR_WIDE = -np.inf
HUGE_SQUARED = np.float32(1e30)
POSITION_LIMIT = {position_limit!r}


@njit(inline="always", error_model="numpy")
def clamp(value):
    return min(max(value, ZERO), ONE)


@njit(nogil=True, cache=True, error_model="numpy", fastmath={{"contract"}})
def kernel(all_pos, all_nrm, all_col, u, constants, out, all_flags):
'''


def _assemble(key: KernelKey, src: KernelSource) -> str:
    """The kernel: state loads, scratch arrays, and per block, views of the inputs and outputs
    (so every pass indexes from 0: LLVM then knows the indices are in range and vectorizes)."""
    head = HEADER.format(limit=CONTRIBUTION_LIMIT, margin=MARGIN, tiny=TINY_SQUARED,
                         tiny_factor=TINY_FACTOR, smallest_denominator=SMALLEST_DENOMINATOR,
                         position_limit=POSITION_LIMIT)
    width = key.position_width
    lines = [f"u_{name} = u[{slot}]" if kind == "wide" else f"u_{name} = np.float32(u[{slot}])"
             for slot, (name, kind) in enumerate(src.uniforms)]
    lines += ["prefer_wide_vectors()", "k = power_constants(constants)",
              f"scratch = np.empty({max(1, len(src.rows)) * ROW_STRIDE}, np.float32)",
              "count = all_flags.shape[0]",
              "flagged = 0",
              f"for start in range(0, count, {BLOCK}):",
              f"    stop = min(start + {BLOCK}, count)",
              f"    pos = all_pos[{width} * start:{width} * stop]",
              "    nrm = all_nrm" if key.one_normal else "    nrm = all_nrm[3 * start:3 * stop]",
              "    col = all_col" if key.one_color else "    col = all_col[4 * start:4 * stop]",
              "    flags = all_flags[start:stop]"]
    lines += [f"    out{n} = out[{n}][4 * start:4 * stop]" for n in range(len(key.outputs))]
    for group, body in src.passes:
        indent = "    "
        if group is not None:
            names = src.group_uniforms[group]
            lines += [f"    for light in range(int(u_group{group}_count)):",
                      f"        at = int(u_group{group}_offset) + {len(names)} * light"]
            lines += [f"        g{group}_{name} = np.float32(u[at + {slot}])"
                      for slot, (name, _) in enumerate(names)]
            indent = "        "
        lines += [f"{indent}for i in range(stop - start):"] + [f"{indent}    {line}" for line in body]
    lines.append("return flagged")
    return head + "".join(f"    {line}\n" for line in lines)
