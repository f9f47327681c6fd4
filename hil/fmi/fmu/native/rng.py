"""numpy's ``default_rng(seed).normal`` for C: the PCG64 state and the ziggurat tables.

The sensor noise of the closed loop comes from ``numpy.random.default_rng``
(PCG64 bit generator, ziggurat normal sampler). The native MotionControl
FMU draws the same numbers in C, so its GNSS and compass samples equal the
Python core's bit for bit. What C needs:

- the PCG64 state after seeding (128-bit state and increment): read from
  ``np.random.default_rng(seed).bit_generator.state`` at build time;
- the three 256-entry ziggurat tables (``ki`` acceptance thresholds,
  ``wi`` widths, ``fi`` densities) and the tail constants. They are
  measured from the installed numpy by driving its sampler with crafted
  64-bit words (a PCG64 state whose next output is a chosen word): with
  ``rabs = 1`` the sample is ``wi[idx]`` itself, and ``ki[idx]`` is the
  smallest ``rabs`` that is not accepted in one draw (binary search);
  ``fi[i] = exp(-x_i^2 / 2)`` at the layer edges ``x_i = wi[i] 2^52``.

:func:`ziggurat_tables` checks the result: a Python twin of the C sampler
(:func:`normal_twin`) must reproduce ``Generator.normal`` exactly on
100,000 draws (tail and wedge rejections included), or it raises.
"""
from __future__ import annotations

import functools
import math

import numpy as np

__all__ = ["pcg64_state", "ziggurat_tables", "normal_twin", "ZIGGURAT_R", "C_SOURCE"]

_M128 = (1 << 128) - 1
_M64 = (1 << 64) - 1
PCG64_MULT = 0x2360ED051FC65DA44385DF649FCCF645
_MULT_INV = pow(PCG64_MULT, -1, 1 << 128)
#: Right edge of the base layer and its inverse (the tail starts there).
ZIGGURAT_R = 3.6541528853610087963519472518
ZIGGURAT_INV_R = 0.27366123732975827203338247596


def pcg64_state(seed: int) -> tuple[int, int]:
    """(state, increment) of ``np.random.default_rng(seed)``'s PCG64, as 128-bit integers."""
    st = np.random.default_rng(seed).bit_generator.state["state"]
    return int(st["state"]), int(st["inc"])


def _pcg64_output(s: int) -> int:
    hi, lo = s >> 64, s & _M64
    x, rot = hi ^ lo, s >> 122
    return ((x >> rot) | (x << ((-rot) & 63))) & _M64


class _Crafted:
    """A numpy Generator whose next 64-bit word can be chosen."""

    def __init__(self):
        self.bg = np.random.PCG64(0)
        self.gen = np.random.Generator(self.bg)
        self.inc = int(self.bg.state["state"]["inc"])

    def next_is(self, word: int) -> None:
        self.post = word & _M64  # hi = 0, rotation 0: the output of this state is lo = word
        pre = ((self.post - self.inc) * _MULT_INV) & _M128
        st = self.bg.state
        st["state"]["state"] = pre
        st["has_uint32"], st["uinteger"] = 0, 0
        self.bg.state = st

    def one_draw(self) -> bool:
        """True when the sampler took exactly the crafted word since :meth:`next_is`."""
        return int(self.bg.state["state"]["state"]) == self.post


@functools.lru_cache(maxsize=1)
def ziggurat_tables() -> dict:
    """``{"ki": [256 ints], "wi": [256 floats], "fi": [256 floats]}`` of the installed numpy, checked.

    Raises
    ------
    RuntimeError
        When the twin sampler does not reproduce ``Generator.normal`` exactly.
    """
    c = _Crafted()
    wi, ki = [], []
    for idx in range(256):
        c.next_is((1 << 9) | idx)
        w = float(c.gen.standard_normal())
        wi.append(w)
        c.next_is(idx)  # rabs = 0
        c.gen.standard_normal()
        if not c.one_draw():
            ki.append(0)
            continue
        lo, hi = 0, 1 << 52  # accepted at lo: find the first rabs that is not
        c.next_is(((hi - 1) << 9) | idx)
        c.gen.standard_normal()
        if c.one_draw():
            ki.append(hi)
            continue
        while hi - lo > 1:
            mid = (lo + hi) // 2
            c.next_is((mid << 9) | idx)
            c.gen.standard_normal()
            if c.one_draw():
                lo = mid
            else:
                hi = mid
        ki.append(hi)
    x = [w * 2.0 ** 52 for w in wi]
    fi = [1.0] + [math.exp(-0.5 * xi * xi) for xi in x[1:]]
    tables = {"ki": ki, "wi": wi, "fi": fi}
    g = np.random.default_rng(20240611)
    ref = g.normal(0.0, 1.0, 100_000)
    twin = normal_twin(tables, *pcg64_state(20240611), 100_000)
    if not np.array_equal(ref, twin):
        bad = int(np.flatnonzero(ref != twin)[0])
        raise RuntimeError(f"ziggurat twin differs from numpy at draw {bad}: {twin[bad]!r} != {ref[bad]!r}")
    return tables


def normal_twin(tables: dict, state: int, inc: int, n: int) -> np.ndarray:
    """``n`` standard normals exactly as the C sampler draws them (PCG64 + ziggurat)."""
    ki, wi, fi = tables["ki"], tables["wi"], tables["fi"]
    s = state
    out = np.empty(n)

    def u64():
        nonlocal s
        s = (s * PCG64_MULT + inc) & _M128
        return _pcg64_output(s)

    def dbl():
        return (u64() >> 11) * (1.0 / 9007199254740992.0)

    for k in range(n):
        while True:
            r = u64()
            idx = r & 0xFF
            r >>= 8
            sign = r & 1
            rabs = (r >> 1) & 0x000FFFFFFFFFFFFF
            x = rabs * wi[idx]
            if sign:
                x = -x
            if rabs < ki[idx]:
                break
            if idx == 0:
                while True:
                    xx = -ZIGGURAT_INV_R * math.log1p(-dbl())
                    yy = -math.log1p(-dbl())
                    if yy + yy > xx * xx:
                        x = -(ZIGGURAT_R + xx) if (rabs >> 8) & 1 else ZIGGURAT_R + xx
                        break
                break
            if (fi[idx - 1] - fi[idx]) * dbl() + fi[idx] < math.exp(-0.5 * x * x):
                break
        out[k] = x
    return out


def c_tables(tables: dict) -> str:
    """The tables as C definitions (``static const`` arrays ``ZIG_KI``, ``ZIG_WI``, ``ZIG_FI``)."""
    ki = ", ".join(f"{v}ULL" for v in tables["ki"])
    wi = ", ".join(repr(float(v)) for v in tables["wi"])
    fi = ", ".join(repr(float(v)) for v in tables["fi"])
    return (f"static const uint64_t ZIG_KI[256] = {{ {ki} }};\n"
            f"static const double ZIG_WI[256] = {{ {wi} }};\n"
            f"static const double ZIG_FI[256] = {{ {fi} }};\n"
            f"#define ZIG_R {ZIGGURAT_R!r}\n#define ZIG_INV_R {ZIGGURAT_INV_R!r}\n")


#: The C sampler (the twin of :func:`normal_twin`); compiled into the native MotionControl.
C_SOURCE = r"""
typedef struct { unsigned __int128 s, inc; } Pcg64;

static uint64_t pcg64_next(Pcg64 *g) {
    const unsigned __int128 mult = (((unsigned __int128)0x2360ED051FC65DA4ULL) << 64) | 0x4385DF649FCCF645ULL;
    uint64_t hi, lo, x;
    unsigned rot;
    g->s = g->s * mult + g->inc;
    hi = (uint64_t)(g->s >> 64);
    lo = (uint64_t)g->s;
    x = hi ^ lo;
    rot = (unsigned)(g->s >> 122);
    return (x >> rot) | (x << ((-rot) & 63));
}

static double pcg64_double(Pcg64 *g) { return (pcg64_next(g) >> 11) * (1.0 / 9007199254740992.0); }

static double normal_ziggurat(Pcg64 *g) {
    for (;;) {
        uint64_t r = pcg64_next(g), rabs;
        int idx = (int)(r & 0xff), sign;
        double x, xx, yy;
        r >>= 8;
        sign = (int)(r & 1);
        rabs = (r >> 1) & 0x000fffffffffffffULL;
        x = (double)rabs * ZIG_WI[idx];
        if (sign) x = -x;
        if (rabs < ZIG_KI[idx]) return x;
        if (idx == 0) {
            for (;;) {
                xx = -ZIG_INV_R * log1p(-pcg64_double(g));
                yy = -log1p(-pcg64_double(g));
                if (yy + yy > xx * xx)
                    return ((rabs >> 8) & 1) ? -(ZIG_R + xx) : ZIG_R + xx;
            }
        } else if ((ZIG_FI[idx - 1] - ZIG_FI[idx]) * pcg64_double(g) + ZIG_FI[idx] < exp(-0.5 * x * x)) {
            return x;
        }
    }
}
"""
