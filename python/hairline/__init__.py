"""hairline: exact ray vs hair-segment intersection.

A hair segment is a cubic Bezier centre curve p(u) with a radius r(u), both in the Bernstein
basis, u in [0, 1]. Arrays used throughout:

curves  (N, 4, 4) float64: ``curves[i, k] = (x, y, z, r)``, control point k of segment i.
        r is a RADIUS. HAIR thickness, pbrt ``width`` and USD ``widths`` are DIAMETERS: halve
        them. (Mitsuba curve files and Embree float4 vertices hold radii.) A control radius may
        be negative as long as r(u) >= 0 on [0, 1]; r(u) < 0 anywhere is an error.
rays    (N, 8) float64: ``(ox, oy, oz, tmin, dx, dy, dz, tmax)``; the ray is x(t) = o + t d for
        t in [tmin, tmax]. d need not be unit length: t is in units of |d|. tmax may be inf.

Ray i is intersected with segment i ("pairs"); a Scene traces every ray against every strand. A miss has t = inf (and u, v, normal NaN,
entering False). Two solids: "round" (union of balls, always closed) and "disc" (union of
normal-plane discs; caps "closed" or "open" at the segment ends). See SOLIDS.md.

Inputs may be lists or any numeric dtype (float32 is converted to float64). Invalid input raises
ValueError naming the argument and, for bad values, the first bad row.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import os as _os

import numpy as np

from . import _core as _core_portable


def _pick_core():
    """The compiled core this process uses: _core_avx2 (the scene batches in ray packets) where
    the CPU has AVX2 and FMA, else the portable _core; both give the same answers bit for bit.
    HAIRLINE_ISA=portable or avx2 forces one (auto, the default, picks)."""
    want = (_os.environ.get("HAIRLINE_ISA") or "auto").strip().lower()
    if want not in ("auto", "portable", "avx2"):
        raise ImportError(f"HAIRLINE_ISA={want!r}: expected auto, portable or avx2")
    if want == "portable":
        return _core_portable
    if not _core_portable.cpu_has_avx2_fma():
        if want == "avx2":
            raise ImportError("HAIRLINE_ISA=avx2, but this CPU does not run AVX2 and FMA code")
        return _core_portable
    try:
        from . import _core_avx2
    except ImportError:
        if want == "avx2":
            raise
        return _core_portable  # a build without it (not x86-64, or another compiler)
    return _core_avx2


_lib = _pick_core()
# The instruction set of the compiled core in use: "avx2" or "portable".
ISA: str = _lib.isa

__all__ = [
    "ISA",
    "Scene",
    "SceneHits",
    "SceneCrossings",
    "Hits",
    "FirstHits",
    "AllCrossings",
    "StrandSegments",
    "intersect_pairs",
    "sampling_pairs",
    "time_pairs",
    "strands_to_segments",
    "slides_width_to_radii",
    "diameters_to_radii",
    "check_segments",
    "check_rays",
    "BASES",
    "SOLIDS",
]

__version__ = "0.1.0"

BASES = ("bezier", "bspline", "catmull_rom", "linear")
SOLIDS = ("round", "disc")

try:  # hairline.io is optional: it is written separately and may not be there yet.
    from . import io  # noqa: F401
except ImportError as _e:  # pragma: no cover - depends on the checkout
    if getattr(_e, "name", None) != __name__ + ".io":
        raise


# --------------------------------------------------------------------------- #
# results
# --------------------------------------------------------------------------- #


@dataclass(frozen=True, eq=False)  # element-wise array equality makes a generated __eq__ useless
class Hits:
    """Hits, one per entry.

    t         (K,)   ray parameter in units of |d|; inf on a miss
    u         (K,)   curve parameter of the crossed piece; NaN on a miss
    v         (K,)   angle in (-pi, pi] around the tangent, 0 facing the ray; NaN on a miss
    normal    (K, 3) outward unit normal; NaN on a miss
    entering  (K,)   bool: the ray goes from outside to inside here
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    normal: np.ndarray
    entering: np.ndarray

    def __len__(self) -> int:
        return int(self.t.shape[0])

    @property
    def hit(self) -> np.ndarray:
        """(K,) bool: whether entry k is a hit (t finite)."""
        return np.isfinite(self.t)


@dataclass(frozen=True, eq=False)
class FirstHits(Hits):
    """The first crossing of ray i with segment i at or after tmin (the exit when the ray starts
    inside), one entry per pair; t = inf where there is none in [tmin, tmax]."""


class _Ragged:
    """Flat arrays of crossings with offsets: entries offsets[i]:offsets[i+1] belong to ray i."""

    def __len__(self) -> int:
        """The number of rays (not of crossings)."""
        return int(self.offsets.shape[0]) - 1

    @property
    def counts(self) -> np.ndarray:
        """(N,) int64: crossings per ray."""
        return np.diff(self.offsets)

    def _span(self, i: int) -> slice:
        n = len(self)
        i = int(i)
        if i < 0:
            i += n
        if not 0 <= i < n:
            raise IndexError(f"ray index out of range for {n} rays")
        return slice(int(self.offsets[i]), int(self.offsets[i + 1]))


@dataclass(frozen=True, eq=False)
class AllCrossings(_Ragged):
    """Every crossing of ray i with segment i in [tmin, tmax], in increasing t.

    offsets   (N+1,) int64: the crossings of pair i are entries offsets[i]:offsets[i+1]
    t, u, v, normal, entering: flat arrays over all crossings, as in Hits
    """

    offsets: np.ndarray
    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    normal: np.ndarray
    entering: np.ndarray

    def crossings_of(self, i: int) -> Hits:
        """The crossings of pair i, in increasing t."""
        k = self._span(i)
        return Hits(self.t[k], self.u[k], self.v[k], self.normal[k], self.entering[k])


class StrandSegments(NamedTuple):
    """Bezier segments converted from strands (unpacks as a 3-tuple).

    segments                (M, 4, 4) float64 curves rows (x, y, z, r), r a radius
    strand_of_segment       (M,) int64: the strand each segment comes from
    segment_index_in_strand (M,) int64: its index within that strand
    """

    segments: np.ndarray
    strand_of_segment: np.ndarray
    segment_index_in_strand: np.ndarray


# --------------------------------------------------------------------------- #
# argument conversion
# --------------------------------------------------------------------------- #


def _as_array(x, name: str, dtype=np.float64) -> np.ndarray:
    """x as a C-contiguous array of dtype, refusing what is not numbers (strings, objects,
    complex) instead of letting numpy coerce or truncate it."""
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name} must be an array of numbers ({e})") from None
    kinds = "iu" if np.dtype(dtype).kind in "iu" else "fiu"
    if a.dtype.kind not in kinds and not (a.dtype.kind == "b" and kinds == "fiu"):
        want = "integers" if kinds == "iu" else "real numbers"
        raise ValueError(f"{name} must be an array of {want}, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=dtype)


def _shape_str(shape) -> str:
    return "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"


def _check_shape(a: np.ndarray, name: str, tail: tuple, expected: str) -> None:
    if a.ndim != 1 + len(tail) or a.shape[1:] != tail:
        raise ValueError(f"{name} must have shape {expected}, got {_shape_str(a.shape)}")


def _curves(curves) -> np.ndarray:
    c = _as_array(curves, "curves")
    _check_shape(c, "curves", (4, 4), "(N, 4, 4)")
    return c


def _rays(rays) -> np.ndarray:
    r = _as_array(rays, "rays")
    _check_shape(r, "rays", (8,), "(N, 8)")
    return r


def _pairs(curves, rays):
    c, r = _curves(curves), _rays(rays)
    if c.shape[0] != r.shape[0]:
        raise ValueError(
            f"curves has {c.shape[0]} rows but rays has {r.shape[0]}; ray i is intersected with segment i"
        )
    return c, r


def _check_choice(value, name: str, choices) -> str:
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(repr(c) for c in choices)}, got {value!r}")
    return value


def _wrap(query: str, out):
    if query == "any":
        return out
    if query == "first":
        return FirstHits(*out)
    return AllCrossings(*out)


# --------------------------------------------------------------------------- #
# API
# --------------------------------------------------------------------------- #


def intersect_pairs(curves, rays, solid: str = "round", caps: str = "closed", query: str = "first"):
    """Intersect ray i with segment i, exactly.

    curves: (N, 4, 4) rows (x, y, z, r) per control point, r a RADIUS (halve HAIR thickness,
        pbrt width, USD widths: those are diameters).
    rays: (N, 8) rows (ox, oy, oz, tmin, dx, dy, dz, tmax); t is in units of |d|.
    solid: "round" (union of balls) or "disc" (union of normal-plane discs).
    caps: "closed" or "open" end discs, for the disc solid ("start"/"end" close one end only);
        the round solid is always closed and takes only "closed".
    query: "first" -> FirstHits (t = inf on a miss); "any" -> (N,) bool, whether the ray meets
        the solid in [tmin, tmax] (open caps: whether it crosses the surface there);
        "all" -> AllCrossings.

    Raises ValueError naming the first invalid row, e.g.
    "curves[12]: the radius r(u) is negative somewhere on [0, 1]".
    """
    c, r = _pairs(curves, rays)
    _check_choice(solid, "solid", SOLIDS)
    _check_choice(caps, "caps", ("closed", "open", "start", "end"))
    _check_choice(query, "query", ("first", "any", "all"))
    return _wrap(query, _lib.intersect_pairs(c, r, solid, caps, query))


def _int_arg(value, name: str) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    if not -(2**31) <= int(value) < 2**31:
        raise ValueError(f"{name} is out of range, got {value!r}")
    return int(value)


def _sampling_args(n, n1, levels, eps):
    n, n1, levels = _int_arg(n, "n"), _int_arg(n1, "n1"), _int_arg(levels, "levels")
    try:
        eps = float(eps)
    except (TypeError, ValueError):
        raise ValueError(f"eps must be a number, got {eps!r}") from None
    return n, n1, levels, eps


def sampling_pairs(curves, rays, n: int = 32, n1: int = 8, levels: int = 4, eps: float = 0.0, query: str = "first"):
    """The slides' sampling method (the baseline the exact solvers are compared with): ray i
    against the disc solid of segment i, probed at n samples, each bracket re-sampled with n1
    points for `levels` levels; eps > 0 also re-samples near-misses 0 < g < eps. It can miss hits.

    n >= 1, n1 >= 2, 0 <= levels <= 12, eps >= 0 finite (ValueError naming the argument).
    query: "first" -> FirstHits, "any" -> (N,) bool, "all" -> AllCrossings. Layouts as in
    intersect_pairs (r a RADIUS; t in units of |d|, inf on a miss).
    """
    c, r = _pairs(curves, rays)
    _check_choice(query, "query", ("first", "any", "all"))
    n, n1, levels, eps = _sampling_args(n, n1, levels, eps)
    return _wrap(query, _lib.sampling_pairs(c, r, n, n1, levels, eps, query))


def time_pairs(
    curves,
    rays,
    solid: str = "round",
    caps: str = "closed",
    query: str = "first",
    repeats: int = 5,
    n: int = 32,
    n1: int = 8,
    levels: int = 4,
    eps: float = 0.0,
) -> float:
    """Best of `repeats` runs of all pairs on one thread, in nanoseconds per query.

    solid: "round", "disc" or "sampling" (then n, n1, levels, eps are its parameters).
    """
    c, r = _pairs(curves, rays)
    _check_choice(solid, "solid", SOLIDS + ("sampling",))
    _check_choice(caps, "caps", ("closed", "open", "start", "end"))
    _check_choice(query, "query", ("first", "any", "all"))
    repeats = _int_arg(repeats, "repeats")
    n, n1, levels, eps = _sampling_args(n, n1, levels, eps)
    return float(_lib.time_pairs(c, r, solid, caps, query, repeats, n, n1, levels, eps))


def strands_to_segments(points, radii=None, offsets=None, basis: str | None = None) -> StrandSegments:
    """Convert strands to Bezier segments, exactly (radii with the same matrix as the points).

    points (P, 3), radii (P,) RADII (halve diameters), offsets (S+1,) int: strand s is
    points[offsets[s]:offsets[s+1]]; basis "bezier" (3k+1 vertices, shared ends), "bspline"
    (uniform, >= 4 vertices), "catmull_rom" (uniform, through every vertex, >= 2) or "linear".
    An object with .points, .radii, .offsets and .basis (hairline.io.Strands) may be passed
    alone. A converted segment whose r(u) < 0 somewhere is an error naming strand and segment.

    Returns StrandSegments(segments (M, 4, 4), strand_of_segment (M,), segment_index_in_strand (M,)).
    """
    if radii is None and offsets is None and hasattr(points, "offsets"):
        s = points
        points, radii, offsets = s.points, s.radii, s.offsets
        basis = getattr(s, "basis", None) if basis is None else basis
    if radii is None or offsets is None:
        raise ValueError("strands_to_segments needs points, radii and offsets (or one Strands object)")
    if basis is None:
        basis = "catmull_rom"
    _check_choice(basis, "basis", BASES)
    p = _as_array(points, "points")
    _check_shape(p, "points", (3,), "(P, 3)")
    rad = _as_array(radii, "radii")
    if rad.shape != (p.shape[0],):
        raise ValueError(f"radii must have shape ({p.shape[0]},) to match points, got {_shape_str(rad.shape)}")
    off = _as_array(offsets, "offsets", dtype=np.int64)
    if off.ndim != 1 or off.shape[0] < 1:
        raise ValueError(f"offsets must have shape (S+1,), got {_shape_str(off.shape)}")
    return StrandSegments(*_lib.strands_to_segments(p, rad, off, basis))


def slides_width_to_radii(w) -> np.ndarray:
    """The slides' width polynomial w3 u^3 + w2 u^2(1-u) + w1 u(1-u)^2 + w0 (1-u)^3 (no binomial
    3s) as Bernstein radii (w0, w1/3, w2/3, w3). w has shape (..., 4); so has the result.
    If the slides' w is a width (diameter) rather than a radius, halve the result as well."""
    a = _as_array(w, "w")
    if a.ndim < 1 or a.shape[-1] != 4:
        raise ValueError(f"w must have shape (..., 4), got {_shape_str(a.shape)}")
    flat = np.ascontiguousarray(a.reshape(-1, 4))
    return _lib.slides_width_to_radii(flat).reshape(a.shape)


def diameters_to_radii(widths) -> np.ndarray:
    """HAIR thickness, pbrt ``width`` and USD ``widths`` are diameters; hairline takes radii.
    Returns widths / 2 as float64 (any shape); negative or non-finite widths are an error."""
    a = _as_array(widths, "widths")
    bad = ~(np.isfinite(a) & (a >= 0))
    if bad.any():
        first = tuple(int(i) for i in np.unravel_index(np.argmax(bad), a.shape)) if a.ndim else ()
        raise ValueError(f"widths{list(first)}: a width must be finite and >= 0, got {float(a[first])!r}")
    return a * 0.5


def check_segments(curves) -> None:
    """Raise ValueError naming the first invalid segment (non-finite value, or r(u) < 0 somewhere)."""
    _lib.check_segments(_curves(curves))


def check_rays(rays) -> None:
    """Raise ValueError naming the first invalid ray (non-finite origin, zero/NaN/inf direction,
    tmin not finite or tmin > tmax, tmax NaN)."""
    _lib.check_rays(_rays(rays))


# --------------------------------------------------------------------------- #
# scenes
# --------------------------------------------------------------------------- #


@dataclass(frozen=True, eq=False)
class SceneHits(Hits):
    """Hits of rays against a Scene, one per ray (or per crossing in SceneCrossings.crossings_of).

    t, u, v, normal, entering as in Hits (t = inf, u = v = normal = NaN, entering False on a miss)
    segment   (K,) int32: the segment's row in the scene's curves; -1 on a miss
    strand    (K,) int32: its strand id (as given to the Scene); -1 on a miss
    """

    segment: np.ndarray
    strand: np.ndarray


@dataclass(frozen=True, eq=False)
class SceneCrossings(_Ragged):
    """Every crossing of ray i with the scene's strands in [tmin, tmax], in increasing t.

    Per strand the intervals of all its segments are merged first: a ray that runs along a strand
    sees one entry and one exit, not one pair per segment.

    offsets   (M+1,) int64: the crossings of ray i are entries offsets[i]:offsets[i+1]
    t, segment, strand, u, v, normal, entering: flat arrays over all crossings, as in SceneHits
    """

    offsets: np.ndarray
    t: np.ndarray
    segment: np.ndarray
    strand: np.ndarray
    u: np.ndarray
    v: np.ndarray
    normal: np.ndarray
    entering: np.ndarray

    def crossings_of(self, i: int) -> SceneHits:
        """The crossings of ray i, in increasing t."""
        k = self._span(i)
        return SceneHits(self.t[k], self.u[k], self.v[k], self.normal[k], self.entering[k], self.segment[k], self.strand[k])


def _threads_arg(threads) -> int:
    if threads is None:
        return 0
    t = _int_arg(threads, "threads")
    if t < 0:
        raise ValueError(f"threads must be >= 0 (0 or None = all cores), got {threads!r}")
    return t


class Scene:
    """Hair strands in a BVH: every ray against every strand, on all cores.

    curves: (N, 4, 4) Bezier segments, rows (x, y, z, r) per control point, r a RADIUS.
    solid: "round" (union of balls) or "disc" (union of normal-plane discs).
    caps: "closed" or "open" ("start"/"end" close one end only): the disc solid's caps at STRAND
        ends (inner joints are joined); the round solid is always closed and takes only "closed".
    strand: (N,) int strand id of each segment; the segments of one strand must be consecutive
        rows, in order along it. Default: every segment is its own strand.
    threads: threads for the build (None or 0 = all cores).

    A strand's solid is the union of its segments' solids; its crossings are the ends of the
    union's t-intervals, so a ray that runs along a strand sees one entry and one exit. A ray
    that starts on a surface (tmin = 0 at a hit point) does not find that surface again:
    crossings within ~1e-9 of the strand's radius (or a few dozen ulps of the coordinates, if
    larger) after tmin count as at the origin, so a ray sent into the strand gets its exit, and
    one sent away from it gets nothing of it.

    Queries (rays (M, 8) as in intersect_pairs; invalid rays raise ValueError naming the row):
    intersect -> SceneHits (first crossing at or after tmin), occluded -> (M,) bool,
    intersect_all -> SceneCrossings. Results do not depend on `threads`. reference=True answers
    the same queries by solving every segment (no BVH): slow, for tests and checks.
    """

    def __init__(self, curves, solid: str = "round", caps: str = "closed", strand=None, threads=None):
        c = _curves(curves)
        _check_choice(solid, "solid", SOLIDS)
        _check_choice(caps, "caps", ("closed", "open", "start", "end"))
        if solid == "round" and caps != "closed":
            raise ValueError(f"caps={caps!r} applies to the disc solid only; the round solid is closed by its end balls")
        ids = None
        if strand is not None:
            a = _as_array(strand, "strand", dtype=np.int64)
            if a.shape != (c.shape[0],):
                raise ValueError(f"strand must have shape ({c.shape[0]},) to match curves, got {_shape_str(a.shape)}")
            if a.size and (a.min() < -(2**31) or a.max() >= 2**31):
                raise ValueError("strand ids must fit in int32")
            ids = np.ascontiguousarray(a, dtype=np.int32)
        self._core = _lib.Scene(c, solid, caps, ids, _threads_arg(threads))

    @classmethod
    def from_strands(cls, points, radii=None, offsets=None, basis: str | None = None, solid: str = "round",
                     caps: str = "closed", threads=None) -> "Scene":
        """A scene from strands: points (P, 3), radii (P,) RADII, offsets (S+1,), basis (see
        strands_to_segments; a hairline.io.Strands may be passed alone). Strand ids are the strand
        indices 0..S-1."""
        seg = strands_to_segments(points, radii, offsets, basis)
        return cls(seg.segments, solid=solid, caps=caps, strand=seg.strand_of_segment, threads=threads)

    @classmethod
    def load(cls, path, solid: str = "round", caps: str = "closed", basis: str | None = None, threads=None) -> "Scene":
        """A scene from a hair file (.hair .ply .pbrt .txt/.mitsuba .npy .npz .usd*; see hairline.io.load).
        basis overrides the file's default basis for the formats that do not fix it (HAIR, PLY,
        Mitsuba); formats that store their own basis (pbrt, npy, npz, USD) refuse it."""
        strands = _load_strands(path, basis)
        return cls.from_strands(strands, solid=solid, caps=caps, threads=threads)

    # queries ------------------------------------------------------------------------------

    def intersect(self, rays, threads=None, reference: bool = False) -> SceneHits:
        """First crossing of each ray at or after tmin (the exit when it starts inside a strand)."""
        t, seg, st, u, v, n, e = self._core.intersect(_rays(rays), _threads_arg(threads), bool(reference))
        return SceneHits(t, u, v, n, e, seg, st)

    def occluded(self, rays, threads=None, reference: bool = False) -> np.ndarray:
        """(M,) bool. Closed solids: whether some point of [tmin, tmax] is inside a strand. With an
        open cap: whether intersect would find a crossing there."""
        return self._core.occluded(_rays(rays), _threads_arg(threads), bool(reference))

    def intersect_all(self, rays, threads=None, reference: bool = False) -> SceneCrossings:
        """Every crossing in [tmin, tmax], strand intervals merged, sorted by t per ray."""
        return SceneCrossings(*self._core.intersect_all(_rays(rays), _threads_arg(threads), bool(reference)))

    # properties ---------------------------------------------------------------------------

    @property
    def curves(self) -> np.ndarray:
        """(N, 4, 4) the segments the scene was built from (a new copy on every access; the scene
        keeps only its own compact copy)."""
        return self._core.curves()

    @property
    def n_segments(self) -> int:
        return int(self._core.n_segments)

    @property
    def n_strands(self) -> int:
        return int(self._core.n_strands)

    @property
    def memory_bytes(self) -> int:
        """Bytes the scene holds: segments, per-segment data, strands, BVH nodes and references."""
        return int(self._core.memory_bytes)

    @property
    def bytes_per_segment(self) -> float:
        return self.memory_bytes / max(1, self.n_segments)

    @property
    def build_ms(self) -> float:
        """Milliseconds the build took (validation, bounds and BVH)."""
        return float(self._core.build_ms)

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64: lower and upper corner of a box holding every solid (NaN when empty)."""
        return self._core.bounds

    @property
    def solid(self) -> str:
        return self._core.solid

    @property
    def caps(self) -> str:
        return self._core.caps

    def __repr__(self) -> str:
        return (
            f"Scene({self.n_segments} segments, {self.n_strands} strands, solid={self.solid!r}, caps={self.caps!r}, "
            f"{self.bytes_per_segment:.0f} bytes/segment, built in {self.build_ms:.1f} ms)"
        )


def _load_strands(path, basis):
    """hairline.io.load(path), passing basis to the loaders that take one."""
    import inspect
    import os

    from . import io as _io

    if basis is None:
        return _io.load(path)
    _check_choice(basis, "basis", BASES)
    ext = os.path.splitext(os.fspath(path))[1].lower()
    loader = _io._LOADERS.get(ext)
    if loader is not None and "basis" not in inspect.signature(loader).parameters:
        raise ValueError(f"{os.fspath(path)}: the {ext} format stores its own basis; basis={basis!r} cannot override it")
    return _io.load(path, basis=basis)
