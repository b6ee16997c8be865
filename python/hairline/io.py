"""Hair strand files: loaders, writers and procedural generators.

Everything here uses numpy and the standard library only (no other part of
``hairline``), so the module can be imported on its own.

Radius vs diameter: ``Strands.radii`` are RADII.  HAIR ``thickness`` and pbrt
``width`` are diameters and are halved on load (doubled on save); Mitsuba curve
files already hold radii.  PLY: a vertex property ``radius`` is a radius,
``width`` / ``thickness`` / ``diameter`` are diameters.

Every loader raises ``ValueError`` naming the file (and the strand, point, row
or line where it applies) for a truncated, inconsistent or unparsable file.
Missing files raise the usual ``OSError``.
"""

from __future__ import annotations

import io as _pyio
import os
import re
import tempfile
import zipfile
from dataclasses import dataclass

import numpy as np

__all__ = [
    "BASES",
    "Strands",
    "load",
    "load_hair",
    "load_ply",
    "load_pbrt",
    "load_mitsuba",
    "load_npy",
    "load_usd",
    "save_hair",
    "save_npz",
    "generate_head",
    "generate_furball",
]

BASES = ("linear", "catmull_rom", "bspline", "bezier")
_MIN_VERTS = {"linear": 2, "catmull_rom": 2, "bspline": 4, "bezier": 4}


def _check_basis(basis):
    if basis not in BASES:
        raise ValueError(f"unknown basis {basis!r}; expected one of {', '.join(BASES)}")


def _strand_of(offsets, row):
    return int(np.searchsorted(offsets, row, side="right") - 1)


# --------------------------------------------------------------------------- #
# Strands
# --------------------------------------------------------------------------- #


@dataclass(eq=False)  # element-wise array equality makes a dataclass __eq__ useless
class Strands:
    """Hair strands as vertex chains.

    points  (P, 3) float64   vertex positions
    radii   (P,)   float64   RADIUS per vertex (not diameter)
    offsets (S+1,) int64     strand s is points[offsets[s]:offsets[s+1]]
    basis   "linear" | "catmull_rom" | "bspline" | "bezier": how each strand's
            vertices are read as a curve (bezier: 3k+1 vertices, shared ends)
    source  where the strands came from (a path, or a generator name)
    """

    points: np.ndarray
    radii: np.ndarray
    offsets: np.ndarray
    basis: str = "catmull_rom"
    source: str = ""

    def __post_init__(self):
        where = self.source or "Strands"
        if self.basis not in BASES:
            raise ValueError(f"{where}: unknown basis {self.basis!r}; expected one of {', '.join(BASES)}")
        try:
            pts = np.ascontiguousarray(self.points, dtype=np.float64)
            rad = np.ascontiguousarray(self.radii, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise ValueError(f"{where}: points/radii are not numeric arrays ({e})") from None
        off = np.asarray(self.offsets)
        if off.dtype.kind not in "iu":
            raise ValueError(f"{where}: offsets must be integers, got dtype {off.dtype}")
        off = np.ascontiguousarray(off, dtype=np.int64)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ValueError(f"{where}: points must have shape (P, 3), got {pts.shape}")
        n = pts.shape[0]
        if rad.shape != (n,):
            raise ValueError(f"{where}: radii must have shape ({n},) to match points, got {rad.shape}")
        if off.ndim != 1 or off.size < 1:
            raise ValueError(f"{where}: offsets must have shape (S+1,), got {off.shape}")
        if off[0] != 0:
            raise ValueError(f"{where}: offsets[0] is {off[0]}, must be 0")
        if off[-1] != n:
            raise ValueError(f"{where}: offsets[-1] is {off[-1]} but there are {n} points")
        dec = np.flatnonzero(np.diff(off) < 0)
        if dec.size:
            i = int(dec[0])
            raise ValueError(f"{where}: offsets decrease at row {i + 1} ({off[i]} -> {off[i + 1]})")
        bad = np.flatnonzero(~np.isfinite(pts).all(axis=1))
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"{where}: point {i} (strand {_strand_of(off, i)}) has a non-finite coordinate "
                f"{pts[i].tolist()} ({bad.size} such points)"
            )
        bad = np.flatnonzero(~(rad >= 0) | ~np.isfinite(rad))  # catches NaN too
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"{where}: radius at point {i} (strand {_strand_of(off, i)}) is {rad[i]!r}; "
                f"radii must be finite and >= 0 ({bad.size} such points)"
            )
        counts = np.diff(off)
        need = _MIN_VERTS[self.basis]
        badc = counts < need
        if self.basis == "bezier":
            badc |= (counts - 1) % 3 != 0
        bad = np.flatnonzero(badc)
        if bad.size:
            s = int(bad[0])
            rule = "3k+1 vertices (k >= 1)" if self.basis == "bezier" else f">= {need} vertices"
            raise ValueError(
                f"{where}: strand {s} has {counts[s]} vertices; basis {self.basis!r} needs {rule} "
                f"({bad.size} such strands)"
            )
        self.points, self.radii, self.offsets = pts, rad, off
        self.source = str(self.source)

    @property
    def n_strands(self) -> int:
        return int(self.offsets.size - 1)

    @property
    def n_points(self) -> int:
        return int(self.points.shape[0])

    @property
    def counts(self) -> np.ndarray:
        """Vertices per strand, (S,) int64."""
        return np.diff(self.offsets)

    @property
    def n_segments(self) -> int:
        """Number of cubic (Bezier) segments these strands convert to."""
        c = self.counts
        if self.basis == "bezier":
            return int(((c - 1) // 3).sum())
        if self.basis == "bspline":
            return int((c - 3).sum())
        return int((c - 1).sum())

    def __repr__(self):
        return (
            f"Strands(n_strands={self.n_strands}, n_points={self.n_points}, "
            f"basis={self.basis!r}, source={self.source!r})"
        )


# --------------------------------------------------------------------------- #
# helpers
# --------------------------------------------------------------------------- #


def _read(path):
    with open(path, "rb") as f:
        return f.read()


def _fail(path, msg):
    return ValueError(f"{os.fspath(path)}: {msg}")


def _first_nonfinite(path, arr, what, offsets=None):
    """Raise if arr (rows x k) has a non-finite entry; names the row (and strand)."""
    bad = ~np.isfinite(arr)
    if arr.ndim > 1:
        bad = bad.any(axis=tuple(range(1, arr.ndim)))
    idx = np.flatnonzero(bad)
    if idx.size:
        i = int(idx[0])
        st = f" (strand {_strand_of(offsets, i)})" if offsets is not None else ""
        raise _fail(path, f"{what} {i}{st} is not finite: {np.asarray(arr[i]).tolist()} ({idx.size} such)")


def _umask():
    m = os.umask(0)
    os.umask(m)
    return m


_UMASK = _umask()


def _atomic_write(path, write):
    """Write via a temp file in the target's directory, then os.replace.

    A crash or exception never leaves a half-written file at ``path``.
    """
    path = os.fspath(path)
    d = os.path.dirname(os.path.abspath(path))
    try:
        mode = os.stat(path).st_mode & 0o7777
    except FileNotFoundError:
        mode = 0o666 & ~_UMASK
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)  # mkstemp makes 0600 files
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


# --------------------------------------------------------------------------- #
# Cem Yuksel HAIR
# --------------------------------------------------------------------------- #

_HAIR_HEADER = np.dtype(
    [
        ("magic", "S4"),
        ("hair_count", "<u4"),
        ("point_count", "<u4"),
        ("flags", "<u4"),
        ("default_segments", "<u4"),
        ("default_thickness", "<f4"),
        ("default_transparency", "<f4"),
        ("default_color", "<f4", (3,)),
        ("info", "S88"),
    ]
)
assert _HAIR_HEADER.itemsize == 128

_HAIR_SEGMENTS, _HAIR_POINTS, _HAIR_THICKNESS, _HAIR_TRANSPARENCY, _HAIR_COLORS = 1, 2, 4, 8, 16


def load_hair(path, basis="catmull_rom") -> Strands:
    """Load a Cem Yuksel HAIR file (little-endian, 128-byte header).

    Absent segment / thickness arrays take the header defaults.  Thickness is
    a diameter and is halved.  Transparency and colours are skipped.
    """
    _check_basis(basis)
    data = _read(path)
    n = len(data)
    if n < 128:
        raise _fail(path, f"short header: file has {n} bytes, a HAIR header needs 128")
    h = np.frombuffer(data, _HAIR_HEADER, 1)[0]
    if h["magic"] != b"HAIR":
        raise _fail(path, f"wrong magic {bytes(data[:4])!r} (expected b'HAIR')")
    flags = int(h["flags"])
    if flags & ~31:
        raise _fail(path, f"unknown array flags 0x{flags:x} (known: 0x1f)")
    if not flags & _HAIR_POINTS:
        raise _fail(path, "header has no points array (flag 2 unset)")
    hc, pc = int(h["hair_count"]), int(h["point_count"])
    # Array sizes in file order; check the total before touching any array.
    sizes = [
        ("segments", 2 * hc if flags & _HAIR_SEGMENTS else 0),
        ("points", 12 * pc),
        ("thickness", 4 * pc if flags & _HAIR_THICKNESS else 0),
        ("transparency", 4 * pc if flags & _HAIR_TRANSPARENCY else 0),
        ("colors", 12 * pc if flags & _HAIR_COLORS else 0),
    ]
    expected = 128 + sum(s for _, s in sizes)
    if n < expected:
        present = ", ".join(f"{k} {s} B" for k, s in sizes if s)
        raise _fail(
            path,
            f"truncated: header says hair_count={hc}, point_count={pc} ({present}) = {expected} bytes, "
            f"file has {n}",
        )
    pos = 128
    if flags & _HAIR_SEGMENTS:
        segs = np.frombuffer(data, "<u2", hc, pos).astype(np.int64)
        pos += 2 * hc
        total = int(segs.sum()) + hc
        if total != pc:
            raise _fail(path, f"segment counts sum to {total} points (segments+1 per strand) but point_count is {pc}")
    else:
        ds = int(h["default_segments"])
        if hc * (ds + 1) != pc:
            raise _fail(
                path,
                f"no segments array: hair_count {hc} x (default_segments {ds} + 1) = {hc * (ds + 1)} "
                f"but point_count is {pc}",
            )
        segs = np.full(hc, ds, dtype=np.int64)
    # After the count checks: a wrong point_count is the likelier cause of extra bytes.
    if n > expected:
        raise _fail(path, f"{n - expected} unexpected bytes after the arrays the header describes ({expected} bytes)")
    offsets = np.zeros(hc + 1, dtype=np.int64)
    np.cumsum(segs + 1, out=offsets[1:])
    pts = np.frombuffer(data, "<f4", 3 * pc, pos).reshape(pc, 3).astype(np.float64)
    pos += 12 * pc
    _first_nonfinite(path, pts, "point", offsets)
    if flags & _HAIR_THICKNESS:
        th = np.frombuffer(data, "<f4", pc, pos).astype(np.float64)
        bad = np.flatnonzero(~(th >= 0) | ~np.isfinite(th))
        if bad.size:
            i = int(bad[0])
            raise _fail(
                path,
                f"thickness at point {i} (strand {_strand_of(offsets, i)}) is {th[i]!r}; must be finite and >= 0",
            )
        radii = th * 0.5
    else:
        dt = float(h["default_thickness"])
        if not (np.isfinite(dt) and dt >= 0):
            raise _fail(path, f"default thickness {dt!r} must be finite and >= 0")
        radii = np.full(pc, dt * 0.5)
    return Strands(pts, radii, offsets, basis, source=os.fspath(path))


def save_hair(path, strands: Strands, info: str = "written by hairline") -> None:
    """Write a HAIR file with segments, points and thickness (= 2 * radius) arrays.

    HAIR stores vertices that the curve passes through, so only "linear" and
    "catmull_rom" strands are accepted.  Values are stored as float32.
    """
    if not isinstance(strands, Strands):
        raise TypeError("save_hair needs a Strands")
    if strands.basis not in ("linear", "catmull_rom"):
        raise ValueError(
            f"save_hair: basis {strands.basis!r} cannot be stored in a HAIR file "
            "(it holds curve-interpolated vertices: use 'linear' or 'catmull_rom' strands)"
        )
    counts = strands.counts
    big = np.flatnonzero(counts > 65536)
    if big.size:
        s = int(big[0])
        raise ValueError(
            f"save_hair: strand {s} has {counts[s]} points; HAIR stores segment counts as uint16 (<= 65536 points)"
        )
    if strands.n_strands > 0xFFFFFFFF or strands.n_points > 0xFFFFFFFF:
        raise ValueError("save_hair: too many strands/points for HAIR's uint32 counts")
    with np.errstate(over="ignore"):
        pts = strands.points.astype("<f4")
        th = (2.0 * strands.radii).astype("<f4")
    bad = np.flatnonzero(~np.isfinite(pts).all(axis=1) | ~np.isfinite(th))
    if bad.size:
        raise ValueError(f"save_hair: point {int(bad[0])} overflows float32")
    h = np.zeros(1, _HAIR_HEADER)
    h["magic"] = b"HAIR"
    h["hair_count"] = strands.n_strands
    h["point_count"] = strands.n_points
    h["flags"] = _HAIR_SEGMENTS | _HAIR_POINTS | _HAIR_THICKNESS
    h["default_segments"] = 0
    h["default_thickness"] = 1.0
    h["default_transparency"] = 0.0
    h["default_color"] = (1.0, 1.0, 1.0)
    h["info"] = info.encode("ascii", "replace")[:87]
    segs = (counts - 1).astype("<u2")

    def write(f):
        f.write(h.tobytes())
        f.write(segs.tobytes())
        f.write(pts.tobytes())
        f.write(th.tobytes())

    _atomic_write(path, write)


# --------------------------------------------------------------------------- #
# PLY
# --------------------------------------------------------------------------- #

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}  # fmt: skip
_PLY_FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}
_STRAND_ELEMENTS = ("strand", "strands", "curve", "curves", "hair", "hairs", "fiber", "fibers")
_NSEG_NAMES = ("nsegs", "nseg", "nsegments", "num_segments", "segments", "segment_count")
_NVERT_NAMES = ("nverts", "nvert", "nvertices", "num_vertices", "vertex_count", "npoints", "num_points",
                "point_count", "count")  # fmt: skip
_INDEX_NAMES = ("vertex_indices", "vertex_index", "indices", "vertices")
_EDGE_ELEMENTS = ("edge", "edges")


class _Ragged:
    """A PLY list property: counts (rows,) and the concatenated values."""

    def __init__(self, counts, values):
        self.counts = counts
        self.values = values


class _PlyElement:
    def __init__(self, name, count, line):
        self.name, self.count, self.line = name, count, line
        self.props = []  # (name, code, list count code or None)
        self.data = {}

    @property
    def has_lists(self):
        return any(p[2] is not None for p in self.props)


def _ply_header(path, data):
    if not (data.startswith(b"ply\n") or data.startswith(b"ply\r\n")):
        raise _fail(path, "bad PLY header: the first line is not 'ply'")
    m = re.search(rb"\nend_header[ \t]*\r?\n", data)
    if m is None:
        # An ascii file may end right after end_header.
        m = re.search(rb"\nend_header[ \t]*\r?\n?$", data)
        if m is None:
            raise _fail(path, "bad PLY header: no 'end_header' line")
    try:
        text = data[: m.start()].decode("ascii")
    except UnicodeDecodeError:
        raise _fail(path, "bad PLY header: non-ASCII bytes in the header") from None
    lines = text.split("\n")
    fmt = None
    elements = []
    for ln, raw in enumerate(lines[1:], start=2):
        tok = raw.split()
        if not tok:
            continue
        kw = tok[0]
        if kw in ("comment", "obj_info"):
            continue
        if kw == "format":
            if fmt is not None:
                raise _fail(path, f"bad PLY header line {ln}: second 'format' line")
            if len(tok) != 3 or tok[1] not in _PLY_FORMATS or tok[2] != "1.0":
                raise _fail(
                    path,
                    f"bad PLY header line {ln}: {raw.strip()!r} "
                    "(expected 'format ascii|binary_little_endian|binary_big_endian 1.0')",
                )
            fmt = tok[1]
        elif kw == "element":
            if len(tok) != 3 or not re.fullmatch(r"\d+", tok[2]):
                raise _fail(path, f"bad PLY header line {ln}: {raw.strip()!r} (expected 'element NAME COUNT')")
            if any(e.name == tok[1] for e in elements):
                raise _fail(path, f"bad PLY header line {ln}: element {tok[1]!r} declared twice")
            elements.append(_PlyElement(tok[1], int(tok[2]), ln))
        elif kw == "property":
            if not elements:
                raise _fail(path, f"bad PLY header line {ln}: property before any element")
            el = elements[-1]
            if len(tok) == 3 and tok[1] in _PLY_TYPES:
                prop = (tok[2], _PLY_TYPES[tok[1]], None)
            elif (len(tok) == 5 and tok[1] == "list" and tok[2] in _PLY_TYPES and tok[3] in _PLY_TYPES
                  and _PLY_TYPES[tok[2]][0] in "iu"):  # fmt: skip
                prop = (tok[4], _PLY_TYPES[tok[3]], _PLY_TYPES[tok[2]])
            else:
                raise _fail(path, f"bad PLY header line {ln}: {raw.strip()!r} (unknown property type or syntax)")
            if any(p[0] == prop[0] for p in el.props):
                raise _fail(path, f"bad PLY header line {ln}: property {prop[0]!r} declared twice in {el.name!r}")
            el.props.append(prop)
        else:
            raise _fail(path, f"bad PLY header line {ln}: unknown keyword {kw!r}")
    if fmt is None:
        raise _fail(path, "bad PLY header: no 'format' line")
    for el in elements:
        if not el.props and el.count:
            raise _fail(path, f"bad PLY header line {el.line}: element {el.name!r} has no properties")
    # text holds lines 1..len(lines); end_header is the next one, then the body.
    return fmt, elements, m.end(), len(lines) + 2


def _ply_binary_list_element(path, data, pos, el, end):
    """Parse an element that has list properties.

    Fast path: if every row has the same list lengths as the first row, the
    element is one structured array; otherwise walk row by row.
    """
    if el.count == 0:
        for name, code, cnt in el.props:
            el.data[name] = _Ragged(np.zeros(0, np.int64), np.zeros(0, end + code)) if cnt else np.zeros(0, end + code)
        return pos

    def need(p, k):
        if p + k > len(data):
            raise _fail(path, f"truncated: element {el.name!r} runs past the end of the file (at byte {p})")

    # Every row holds at least its scalars and list counts: reject absurd counts before allocating.
    min_row = sum(int((cnt or code)[1]) for _, code, cnt in el.props)
    if pos + el.count * min_row > len(data):
        raise _fail(
            path, f"truncated: element {el.name!r} needs at least {el.count * min_row} bytes at offset {pos}, "
            f"only {len(data) - pos} remain"
        )

    # First row to learn its list lengths.
    p = pos
    lens = []
    for name, code, cnt in el.props:
        if cnt is None:
            need(p, int(code[1]))
            p += int(code[1])
        else:
            cdt = np.dtype(end + cnt)
            need(p, cdt.itemsize)
            c = int(np.frombuffer(data, cdt, 1, p)[0])
            if c < 0:
                raise _fail(path, f"element {el.name!r} row 0: negative list length {c}")
            p += cdt.itemsize + c * int(code[1])
            lens.append(c)
    fields = []
    lnames = [name for name, _, cnt in el.props if cnt is not None]
    lenof = dict(zip(lnames, lens))
    for name, code, cnt in el.props:
        if cnt is None:
            fields.append((name, end + code))
        else:
            fields.append(("__n_" + name, end + cnt))
            fields.append((name, end + code, (lenof[name],)))
    dt = np.dtype(fields)
    if pos + el.count * dt.itemsize <= len(data):
        arr = np.frombuffer(data, dt, el.count, pos)
        if all((arr["__n_" + n] == lenof[n]).all() for n in lnames):
            for name, code, cnt in el.props:
                if cnt is None:
                    el.data[name] = arr[name]
                else:
                    el.data[name] = _Ragged(np.full(el.count, lenof[name], np.int64), arr[name].reshape(-1))
            return pos + el.count * dt.itemsize
    # Variable lengths: row by row (only list elements take this path).
    scal = {p[0]: [] for p in el.props if p[2] is None}
    lcnt = {p[0]: np.empty(el.count, np.int64) for p in el.props if p[2] is not None}
    lval = {p[0]: [] for p in el.props if p[2] is not None}
    p = pos
    for r in range(el.count):
        for name, code, cnt in el.props:
            isz = int(code[1])
            if cnt is None:
                need(p, isz)
                scal[name].append(data[p : p + isz])
                p += isz
            else:
                cdt = np.dtype(end + cnt)
                need(p, cdt.itemsize)
                c = int(np.frombuffer(data, cdt, 1, p)[0])
                if c < 0:
                    raise _fail(path, f"element {el.name!r} row {r}: negative list length {c}")
                p += cdt.itemsize
                need(p, c * isz)
                lcnt[name][r] = c
                lval[name].append(data[p : p + c * isz])
                p += c * isz
    for name, code, cnt in el.props:
        if cnt is None:
            el.data[name] = np.frombuffer(b"".join(scal[name]), end + code)
        else:
            el.data[name] = _Ragged(lcnt[name], np.frombuffer(b"".join(lval[name]), end + code))
    return p


def _ply_ascii_locate(body, tok_index, first_line):
    """Error path only: the file line holding token number tok_index."""
    cum = np.cumsum([len(line.split()) for line in body.split(b"\n")])
    return int(np.searchsorted(cum, tok_index, side="right")) + first_line


def _ply_ascii_values(path, toks, idx, code, what, body, first_line):
    """Convert the tokens toks[idx] (idx: range or index array) to numbers of PLY type code."""
    sel = toks[idx.start : idx.stop : idx.step] if isinstance(idx, range) else [toks[k] for k in idx]
    try:
        vals = np.array(sel, dtype=np.float64)
    except ValueError:
        for j, tok in enumerate(sel):  # error path: find the culprit
            if not _is_float(tok):
                ln = _ply_ascii_locate(body, idx[j], first_line)
                raise _fail(path, f"line {ln}: unparsable number {tok.decode('latin-1')!r} in {what}") from None
        raise
    if code[0] == "f":
        return vals
    info = np.iinfo(code)
    ok = np.isfinite(vals) & (vals == np.floor(vals)) & (vals >= info.min) & (vals <= info.max)
    bad = np.flatnonzero(~ok)
    if bad.size:
        j = int(bad[0])
        ln = _ply_ascii_locate(body, idx[j], first_line)
        raise _fail(path, f"line {ln}: {sel[j].decode('latin-1')!r} is not a valid {code} integer in {what}")
    return vals.astype(np.int64)


def _ply_ascii_body(path, data, pos, elements, first_line):
    """Tokenise the whole body; rows are read in order (line breaks are not checked)."""
    body = data[pos:]
    toks = body.split()
    t = 0
    nt = len(toks)
    for el in elements:
        what = f"element {el.name!r}"
        w = len(el.props)
        if el.count * w > nt - t:
            raise _fail(path, f"truncated: {what} needs at least {el.count * w} values, only {nt - t} remain")
        if not el.has_lists:
            n = el.count * w
            for j, (name, code, _) in enumerate(el.props):
                el.data[name] = _ply_ascii_values(path, toks, range(t + j, t + n, w), code, what, body, first_line)
            t += n
            continue
        # Lists: walk the rows to find the list lengths (strand/edge-sized elements only).
        idx = {p[0]: [] for p in el.props}
        cnts = {p[0]: np.empty(el.count, np.int64) for p in el.props if p[2] is not None}
        for r in range(el.count):
            for name, code, cnt in el.props:
                if t >= nt:
                    raise _fail(path, f"truncated: {what} row {r} is incomplete")
                if cnt is None:
                    idx[name].append(t)
                    t += 1
                    continue
                try:
                    c = int(toks[t])
                except ValueError:
                    ln = _ply_ascii_locate(body, t, first_line)
                    raise _fail(path, f"line {ln}: bad list length {toks[t].decode('latin-1')!r} in {what}") from None
                if c < 0 or t + 1 + c > nt:
                    raise _fail(path, f"{what} row {r}: list length {c} is negative or runs past the end")
                cnts[name][r] = c
                idx[name].extend(range(t + 1, t + 1 + c))
                t += 1 + c
        for name, code, cnt in el.props:
            vals = _ply_ascii_values(path, toks, idx[name], code, what, body, first_line)
            el.data[name] = _Ragged(cnts[name], vals) if cnt is not None else vals
    if t != nt:
        ln = _ply_ascii_locate(body, t, first_line)
        raise _fail(path, f"line {ln}: {nt - t} unexpected values after the last element")


def _chains_from_edges(path, a, b, nv):
    """Order vertices into strands from directed edges (a -> b), vectorised.

    Each vertex may start and end at most one edge; chains are found by list
    ranking with pointer doubling, strands ordered by their first vertex.
    """
    bad = np.flatnonzero((a < 0) | (a >= nv) | (b < 0) | (b >= nv))
    if bad.size:
        k = int(bad[0])
        raise _fail(path, f"edge {k} ({a[k]}, {b[k]}) refers to a vertex outside 0..{nv - 1}")
    loop = np.flatnonzero(a == b)
    if loop.size:
        raise _fail(path, f"edge {int(loop[0])} joins vertex {a[loop[0]]} to itself")
    outd = np.bincount(a, minlength=nv)
    ind = np.bincount(b, minlength=nv)
    for deg, how in ((outd, "starts"), (ind, "ends")):
        v = np.flatnonzero(deg > 1)
        if v.size:
            raise _fail(path, f"vertex {int(v[0])} {how} {deg[v[0]]} edges: the edges do not form simple strands")
    lonely = np.flatnonzero((outd + ind) == 0)
    if lonely.size:
        raise _fail(path, f"vertex {int(lonely[0])} is on no edge ({lonely.size} such): a strand needs >= 2 vertices")
    prv = np.full(nv, -1, np.int64)
    prv[b] = a
    root = prv < 0
    p = np.where(root, np.arange(nv), prv)
    d = (~root).astype(np.int64)
    for _ in range(max(1, int(nv).bit_length()) + 1):
        pp = p[p]
        if np.array_equal(pp, p):
            break
        d = d + d[p]
        p = pp
    cyc = np.flatnonzero(~root[p])
    if cyc.size:
        raise _fail(path, f"the edges through vertex {int(cyc[0])} form a closed loop, not a strand")
    order = np.lexsort((d, p))
    heads = np.flatnonzero(root)
    counts = np.bincount(np.searchsorted(heads, p), minlength=heads.size)
    offsets = np.zeros(heads.size + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    return order, offsets


def _prop(el, names):
    for n in names:
        if n in el.data:
            return n, el.data[n]
    return None, None


def load_ply(path, basis="catmull_rom", default_radius=0.5) -> Strands:
    """Load hair strands from a PLY file (ascii or binary, either endianness).

    Vertices: x, y, z, optionally ``radius`` (a radius) or ``width`` /
    ``thickness`` / ``diameter`` (diameters), else ``default_radius`` (0.5,
    matching HAIR's default thickness of 1).  Strand layout, in this order:
    a strand element (``strand``/``curve``/``hair``...) with a per-strand count
    (``nsegs`` = vertices - 1, or ``nverts``/``vertex_count``...) over the
    vertices in file order, or with a vertex index list; else an ``edge``
    element (``vertex1``, ``vertex2``) whose edges chain the vertices.  When
    both are present, the edges must agree with the strands.
    """
    _check_basis(basis)
    if not (np.isfinite(default_radius) and default_radius >= 0):
        raise ValueError(f"default_radius must be finite and >= 0, got {default_radius!r}")
    data = _read(path)
    fmt, elements, pos, first_line = _ply_header(path, data)
    end = _PLY_FORMATS[fmt]
    if end is None:
        _ply_ascii_body(path, data, pos, elements, first_line)
    else:
        for el in elements:
            if el.has_lists:
                pos = _ply_binary_list_element(path, data, pos, el, end)
                continue
            dt = np.dtype([(name, end + code) for name, code, _ in el.props]) if el.props else np.dtype("V0")
            size = el.count * dt.itemsize
            if pos + size > len(data):
                raise _fail(
                    path,
                    f"truncated: element {el.name!r} needs {size} bytes at offset {pos}, "
                    f"only {len(data) - pos} remain",
                )
            if el.props:
                arr = np.frombuffer(data, dt, el.count, pos)
                for name, _, _ in el.props:
                    el.data[name] = arr[name]
            pos += size
        if pos != len(data):
            raise _fail(path, f"{len(data) - pos} unexpected bytes after the last element")

    byname = {el.name: el for el in elements}
    vert = byname.get("vertex")
    if vert is None:
        raise _fail(path, "no 'vertex' element")
    for c in "xyz":
        if not isinstance(vert.data.get(c), np.ndarray):
            raise _fail(path, f"vertex element has no scalar property {c!r}")
    nv = vert.count
    xyz = np.stack([vert.data[c].astype(np.float64) for c in "xyz"], axis=1).reshape(nv, 3)

    # Per-vertex radius, else per-strand, else the default.
    radii = None
    for n, scale in (("radius", 1.0), ("width", 0.5), ("thickness", 0.5), ("diameter", 0.5)):
        v = vert.data.get(n)
        if isinstance(v, np.ndarray):
            radii = v.astype(np.float64) * scale
            break

    sel = None  # vertex index of each strand point, in strand order
    offsets = None
    sel_el = next((byname[n] for n in _STRAND_ELEMENTS if n in byname), None)
    if sel_el is not None:
        sname, scnt = _prop(sel_el, _NSEG_NAMES)
        add = 1
        if scnt is None:
            sname, scnt = _prop(sel_el, _NVERT_NAMES)
            add = 0
        if isinstance(scnt, _Ragged):
            scnt = None
        if scnt is not None:
            counts = scnt.astype(np.int64) + add
            badc = np.flatnonzero(counts < 0)
            if badc.size:
                raise _fail(path, f"strand {int(badc[0])}: {sname} is {scnt[badc[0]]}")
            total = int(counts.sum())
            if total != nv:
                raise _fail(
                    path,
                    f"strand counts ({sel_el.name}.{sname}) sum to {total} vertices but the vertex element has {nv}",
                )
            offsets = np.zeros(counts.size + 1, np.int64)
            np.cumsum(counts, out=offsets[1:])
            sel = np.arange(nv)
        else:
            iname, ind = _prop(sel_el, _INDEX_NAMES)
            if not isinstance(ind, _Ragged):
                raise _fail(
                    path,
                    f"element {sel_el.name!r} has no vertex count ({'/'.join(_NSEG_NAMES[:1] + _NVERT_NAMES[:1])}) "
                    f"or vertex index list property",
                )
            sel = ind.values.astype(np.int64)
            bad = np.flatnonzero((sel < 0) | (sel >= nv))
            if bad.size:
                k = int(bad[0])
                raise _fail(path, f"{sel_el.name}.{iname} value {k} ({sel[k]}) is outside 0..{nv - 1}")
            offsets = np.zeros(ind.counts.size + 1, np.int64)
            np.cumsum(ind.counts, out=offsets[1:])
        if radii is None:
            for n, scale in (("radius", 1.0), ("width", 0.5), ("thickness", 0.5), ("diameter", 0.5)):
                v = sel_el.data.get(n)
                if isinstance(v, np.ndarray):
                    # per strand -> per strand point (before the gather below)
                    rs = np.repeat(v.astype(np.float64) * scale, np.diff(offsets))
                    radii = np.empty(nv)
                    radii[sel] = rs
                    break

    edge_el = next((byname[n] for n in _EDGE_ELEMENTS if n in byname), None)
    ea = eb = None
    if edge_el is not None:
        _, ea = _prop(edge_el, ("vertex1", "v1", "vertex0", "v0"))
        _, eb = _prop(edge_el, ("vertex2", "v2"))
        if isinstance(ea, np.ndarray) and isinstance(eb, np.ndarray) and ea is not eb:
            ea, eb = ea.astype(np.int64), eb.astype(np.int64)
        else:
            _, lst = _prop(edge_el, _INDEX_NAMES)
            if isinstance(lst, _Ragged):
                badl = np.flatnonzero(lst.counts != 2)
                if badl.size:
                    raise _fail(path, f"edge {int(badl[0])} has {lst.counts[badl[0]]} vertices, expected 2")
                e = lst.values.astype(np.int64).reshape(-1, 2)
                ea, eb = e[:, 0], e[:, 1]
            else:
                raise _fail(path, f"element {edge_el.name!r} has no vertex1/vertex2 properties")

    if sel is None:
        if ea is None:
            raise _fail(path, "no strand element (e.g. 'strand' with 'nsegs') and no 'edge' element")
        sel, offsets = _chains_from_edges(path, ea, eb, nv)
    elif ea is not None:
        # Both given: the edges must be exactly the consecutive pairs of the strands.
        inner = np.ones(sel.size, bool)
        inner[offsets[1:][np.diff(offsets) > 0] - 1] = False  # last point of each strand
        ka, kb = sel[inner], sel[np.flatnonzero(inner) + 1]
        if ka.size != ea.size:
            raise _fail(path, f"edge element has {ea.size} edges but the strand element implies {ka.size}")
        if not (np.array_equal(ka, ea) and np.array_equal(kb, eb)):
            exp = np.sort(np.minimum(ka, kb) * max(nv, 1) + np.maximum(ka, kb))
            got_key = np.minimum(ea, eb) * max(nv, 1) + np.maximum(ea, eb)
            got = np.sort(got_key)
            if not np.array_equal(exp, got):
                k = int(np.flatnonzero(exp != got)[0])
                gk, ek = divmod(int(got[k]), max(nv, 1)), divmod(int(exp[k]), max(nv, 1))
                raise _fail(path, f"edge element disagrees with the strand element (sorted edge {k}: {gk} vs {ek})")

    pts = xyz[sel]
    _first_nonfinite(path, pts, "strand point", offsets)
    r = np.full(sel.size, float(default_radius)) if radii is None else radii[sel]
    badr = np.flatnonzero(~(r >= 0) | ~np.isfinite(r))
    if badr.size:
        i = int(badr[0])
        raise _fail(path, f"radius of vertex {int(sel[i])} (strand {_strand_of(offsets, i)}) is {r[i]!r}")
    return Strands(pts, r, offsets, basis, source=os.fspath(path))


# --------------------------------------------------------------------------- #
# pbrt-v4
# --------------------------------------------------------------------------- #

_PBRT_TOKEN = re.compile(r'"[^"\n]*"|\[|\]|[^\s\[\]"]+|"')
_PBRT_STRIP = re.compile(r'"[^"\n]*"|#[^\n]*')
_PBRT_DIRECTIVE = re.compile(r"[A-Za-z_][A-Za-z_0-9]*\Z")
_BSPLINE_TO_BEZIER = np.array(
    [[1, 4, 1, 0], [0, 4, 2, 0], [0, 2, 4, 0], [0, 1, 4, 1]], dtype=np.float64
) / 6.0


def _bspline_to_bezier(p):
    """(N, k) uniform cubic B-spline control rows -> (3(N-3)+1, k) Bezier rows (exact)."""
    n = p.shape[0] - 3
    win = np.stack([p[i : i + n] for i in range(4)], axis=1)  # (n, 4, k)
    bez = np.einsum("ij,sjk->sik", _BSPLINE_TO_BEZIER, win)  # (n, 4, k)
    return np.concatenate([bez[:, :3].reshape(-1, p.shape[1]), bez[-1:, 3]], axis=0)


def load_pbrt(path) -> Strands:
    """Load the ``Shape "curve"`` statements of a pbrt-v4 scene file.

    Supported parameters: "point3 P" (also v3's "point P"), "string basis"
    "bezier" | "bspline", "integer degree" 3, "float width" / "width0" /
    "width1" (diameters; default 1; interpolated linearly over the curve's
    control vertices), "string type" flat|cylinder|ribbon (read as round
    strands).  Each curve statement becomes one strand.  Transforms, Include
    and all other directives are ignored.  If bezier and bspline curves are
    mixed, the bspline ones are converted exactly to bezier.
    """
    data = _read(path)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise _fail(path, f"not a UTF-8 text file ({e})") from None
    # Drop comments but not '#' inside strings; newlines stay, so do line numbers.
    text = _PBRT_STRIP.sub(lambda m: m.group(0) if m.group(0)[0] == '"' else "", text)
    cache = {}

    def line_of(k):
        """1-based line of token k (error path: positions are found on first use)."""
        if not cache:
            cache["pos"] = np.array([m.start() for m in _PBRT_TOKEN.finditer(text)] or [0])
            cache["nl"] = np.array([m.start() for m in re.finditer("\n", text)], dtype=np.int64)
        pos = cache["pos"][min(k, cache["pos"].size - 1)]
        return int(np.searchsorted(cache["nl"], pos)) + 1

    toks = _PBRT_TOKEN.findall(text)
    if '"' in toks:
        k = toks.index('"')
        raise _fail(path, f"line {line_of(k)}: unterminated string")
    nt = len(toks)
    curves = []  # (points (N,3), radii (N,), basis, line)
    i = 0
    while i < nt:
        tk = toks[i]
        if tk == "[":
            try:
                i = toks.index("]", i) + 1
            except ValueError:
                raise _fail(path, f"line {line_of(i)}: '[' is never closed") from None
            continue
        if tk != "Shape":
            i += 1
            continue
        start = i
        i += 1
        if i >= nt or toks[i][0] != '"':
            raise _fail(path, f"line {line_of(start)}: Shape needs a quoted type name")
        shape = toks[i][1:-1]
        i += 1
        params = {}
        while i < nt and toks[i][0] == '"':
            decl = toks[i][1:-1].split()
            if len(decl) != 2:
                raise _fail(path, f"line {line_of(i)}: bad parameter declaration {toks[i]!r} (expected \"type name\")")
            pk = i
            i += 1
            if i >= nt:
                raise _fail(path, f"line {line_of(pk)}: parameter {toks[pk]} has no value")
            if toks[i] == "[":
                try:
                    j = toks.index("]", i)
                except ValueError:
                    raise _fail(path, f"line {line_of(i)}: '[' is never closed") from None
                vals, i = toks[i + 1 : j], j + 1
            elif toks[i] == "]":
                raise _fail(path, f"line {line_of(i)}: unexpected ']'")
            else:
                vals, i = [toks[i]], i + 1
            params[decl[1]] = (decl[0], vals, pk)
        if shape != "curve":
            continue
        curves.append(_pbrt_curve(path, params, start, line_of))
    if not curves:
        raise _fail(path, 'no Shape "curve" statements')
    bases = {c[2] for c in curves}
    if len(bases) > 1:
        conv = []
        for p, r, b in curves:
            if b == "bspline":
                pr = _bspline_to_bezier(np.concatenate([p, r[:, None]], axis=1))
                p, r = pr[:, :3], pr[:, 3]
            conv.append((p, r, "bezier"))
        curves, basis = conv, "bezier"
    else:
        basis = bases.pop()
    counts = np.array([c[0].shape[0] for c in curves], np.int64)
    offsets = np.zeros(counts.size + 1, np.int64)
    np.cumsum(counts, out=offsets[1:])
    pts = np.concatenate([c[0] for c in curves])
    rad = np.concatenate([c[1] for c in curves])
    return Strands(pts, rad, offsets, basis, source=os.fspath(path))


def _pbrt_curve(path, params, start, line_of):
    def where():  # only error messages need the line number
        return f'line {line_of(start)}: Shape "curve"'

    def get(name, types, default=None):
        if name not in params:
            return default
        ty, vals, pk = params[name]
        if ty not in types:
            raise _fail(path, f"line {line_of(pk)}: parameter {name!r} has type {ty!r}, expected {' or '.join(types)}")
        return vals, pk

    def numbers(name, types):
        got = get(name, types)
        if got is None:
            return None
        vals, pk = got
        try:
            return np.array(vals, dtype=np.float64)
        except ValueError:
            bad = next(v for v in vals if not _is_float(v))
            raise _fail(path, f"line {line_of(pk)}: unparsable number {bad!r} in {name!r}") from None

    def string(name, default):
        got = get(name, ("string",))
        if got is None:
            return default
        vals, pk = got
        if len(vals) != 1 or vals[0][0] != '"':
            raise _fail(path, f"line {line_of(pk)}: {name!r} needs one quoted string")
        return vals[0][1:-1]

    P = numbers("P", ("point3", "point"))
    if P is None:
        raise _fail(path, f"{where()} has no \"point3 P\"")
    if P.size % 3:
        raise _fail(path, f"{where()}: P has {P.size} numbers, not a multiple of 3")
    P = P.reshape(-1, 3)
    if not np.isfinite(P).all():
        k = int(np.flatnonzero(~np.isfinite(P).all(axis=1))[0])
        raise _fail(path, f"{where()}: control point {k} is not finite: {P[k].tolist()}")
    basis = string("basis", "bezier")
    if basis not in ("bezier", "bspline"):
        raise _fail(path, f"{where()}: unsupported basis {basis!r} (bezier or bspline)")
    deg = numbers("degree", ("integer",))
    if deg is not None:
        if deg.size != 1 or deg[0] not in (2, 3):
            raise _fail(path, f"{where()}: degree must be 2 or 3, got {deg.tolist()}")
        if deg[0] == 2:
            raise _fail(path, f"{where()}: degree 2 (quadratic) curves are not supported; hairline segments are cubic")
    ctype = string("type", "flat")
    if ctype not in ("flat", "cylinder", "ribbon"):
        raise _fail(path, f"{where()}: unknown curve type {ctype!r}")
    n = P.shape[0]
    if basis == "bezier" and (n < 4 or (n - 1) % 3):
        raise _fail(path, f"{where()}: bezier curve has {n} control points, needs 3k+1 (k >= 1)")
    if basis == "bspline" and n < 4:
        raise _fail(path, f"{where()}: bspline curve has {n} control points, needs >= 4")
    ws = {}
    for name in ("width", "width0", "width1"):
        w = numbers(name, ("float",))
        if w is not None:
            if w.size != 1 or not (np.isfinite(w[0]) and w[0] >= 0):
                raise _fail(path, f"{where()}: {name} must be one finite number >= 0, got {w.tolist()}")
            ws[name] = float(w[0])
    w = ws.get("width", 1.0)
    w0, w1 = ws.get("width0", w), ws.get("width1", w)
    t = np.linspace(0.0, 1.0, n)
    radii = 0.5 * ((1.0 - t) * w0 + t * w1)  # width is a diameter
    return P, radii, basis


def _is_float(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


# --------------------------------------------------------------------------- #
# Mitsuba curve text files
# --------------------------------------------------------------------------- #


def load_mitsuba(path, basis="bspline") -> Strands:
    """Load a Mitsuba curve file: one "x y z radius" control point per line,
    curves separated by blank lines, '#' lines are comments.  Radii are radii.
    ``basis``: "bspline" (Mitsuba's bsplinecurve) or "linear" (linearcurve).
    """
    _check_basis(basis)
    data = _read(path)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise _fail(path, f"not a UTF-8 text file ({e})") from None
    lines = np.array(text.splitlines() or [""], dtype=np.str_)
    s = np.char.strip(lines)  # np.char works on numpy 1.x and 2.x alike
    blank = s == ""
    comment = np.char.startswith(s, "#")
    isdata = ~blank & ~comment
    di = np.flatnonzero(isdata)  # 0-based line index of each point
    if di.size == 0:
        raise _fail(path, "no control points")
    nblank = np.cumsum(blank)
    start = np.ones(di.size, bool)
    start[1:] = nblank[di[1:]] != nblank[di[:-1]]
    toks = " ".join(s[di].tolist()).split()
    vals = None
    if len(toks) == 4 * di.size:
        try:
            vals = np.array(toks, dtype=np.float64).reshape(-1, 4)
        except ValueError:
            pass
    if vals is None:  # error path: find the line
        for k in di:
            parts = str(s[k]).split()
            if len(parts) != 4:
                raise _fail(path, f"line {k + 1}: expected 4 numbers 'x y z radius', got {len(parts)}")
            for p in parts:
                if not _is_float(p):
                    raise _fail(path, f"line {k + 1}: unparsable number {p!r}")
        raise _fail(path, "unparsable numbers")
    bad = np.flatnonzero(~np.isfinite(vals).all(axis=1))
    if bad.size:
        raise _fail(path, f"line {di[bad[0]] + 1}: non-finite value {vals[bad[0]].tolist()}")
    bad = np.flatnonzero(vals[:, 3] < 0)
    if bad.size:
        raise _fail(path, f"line {di[bad[0]] + 1}: negative radius {vals[bad[0], 3]!r}")
    starts = np.flatnonzero(start)
    offsets = np.append(starts, di.size).astype(np.int64)
    counts = np.diff(offsets)
    need = _MIN_VERTS[basis]
    short = np.flatnonzero(counts < need)
    if short.size:
        s0 = int(short[0])
        raise _fail(
            path,
            f"line {di[starts[s0]] + 1}: curve {s0} has {counts[s0]} control points, basis {basis!r} needs >= {need}",
        )
    return Strands(vals[:, :3], vals[:, 3], offsets, basis, source=os.fspath(path))


# --------------------------------------------------------------------------- #
# numpy files
# --------------------------------------------------------------------------- #


def load_npy(path) -> Strands:
    """Load an .npy (N, 4, 4) array of Bezier segments (rows: x, y, z, radius),
    one 4-point "bezier" strand per segment; or an .npz written by save_npz
    (keys points, radii, offsets, basis)."""
    data = _read(path)
    if data.startswith(b"PK\x03\x04") or data.startswith(b"PK\x05\x06"):
        return _load_npz(path, data)
    if not data.startswith(b"\x93NUMPY"):
        raise _fail(path, "not an .npy or .npz file (wrong magic)")
    try:
        arr = np.load(_pyio.BytesIO(data), allow_pickle=False)
    except (ValueError, OSError, EOFError) as e:
        raise _fail(path, f"unreadable .npy ({e})") from None
    if arr.ndim != 3 or arr.shape[1:] != (4, 4):
        raise _fail(path, f"expected an (N, 4, 4) segment array, got shape {arr.shape}")
    if arr.dtype.kind not in "fiu":
        raise _fail(path, f"expected a real numeric array, got dtype {arr.dtype}")
    arr = arr.astype(np.float64)
    n = arr.shape[0]
    bad = np.flatnonzero(~np.isfinite(arr).all(axis=(1, 2)))
    if bad.size:
        raise _fail(path, f"segment {int(bad[0])} has a non-finite value ({bad.size} such segments)")
    bad = np.flatnonzero((arr[:, :, 3] < 0).any(axis=1))
    if bad.size:
        raise _fail(path, f"segment {int(bad[0])} has a negative radius ({bad.size} such segments)")
    return Strands(
        arr[:, :, :3].reshape(-1, 3),
        arr[:, :, 3].reshape(-1),
        np.arange(n + 1, dtype=np.int64) * 4,
        "bezier",
        source=os.fspath(path),
    )


def _load_npz(path, data):
    keys = ("points", "radii", "offsets", "basis")
    try:
        with np.load(_pyio.BytesIO(data), allow_pickle=False) as z:
            files = list(z.files)
            arrs = {k: z[k] for k in keys if k in files}
    except (ValueError, OSError, EOFError, KeyError, zipfile.BadZipFile, zipfile.LargeZipFile) as e:
        raise _fail(path, f"unreadable .npz ({type(e).__name__}: {e})") from None
    missing = [k for k in keys if k not in arrs]
    if missing:
        raise _fail(path, f"missing arrays {missing} (has {files})")
    b = arrs["basis"]
    if b.ndim != 0 or b.dtype.kind not in "US":
        raise _fail(path, f"'basis' must be a string scalar, got {b.dtype} {b.shape}")
    basis = str(b.item().decode() if b.dtype.kind == "S" else b.item())
    for k in ("points", "radii"):
        if arrs[k].dtype.kind not in "fiu":
            raise _fail(path, f"{k!r} has dtype {arrs[k].dtype}, expected numbers")
    return Strands(arrs["points"], arrs["radii"], arrs["offsets"], basis, source=os.fspath(path))


def save_npz(path, strands: Strands) -> None:
    """Write strands (float64, exact) as an .npz with points, radii, offsets, basis."""
    if not isinstance(strands, Strands):
        raise TypeError("save_npz needs a Strands")

    def write(f):
        np.savez(
            f,
            points=strands.points,
            radii=strands.radii,
            offsets=strands.offsets,
            basis=np.array(strands.basis),
        )

    _atomic_write(path, write)


# --------------------------------------------------------------------------- #
# USD BasisCurves (optional: needs the usd-core package)
# --------------------------------------------------------------------------- #

# Per USD basis, the 4x4 map from a window of four control points to the Bezier control points of
# the segment it makes (exact: every basis here is a cubic polynomial basis).
_USD_CUBIC_TO_BEZIER = {
    "bezier": np.eye(4),
    "bspline": _BSPLINE_TO_BEZIER,
    # Catmull-Rom through P1, P2 with tangents (P2 - P0) / 2, (P3 - P1) / 2 (Bezier: a third of them).
    "catmullRom": np.array([[0, 6, 0, 0], [-1, 6, 1, 0], [0, 1, 6, -1], [0, 0, 6, 0]], dtype=np.float64) / 6.0,
}
_LINEAR_TO_BEZIER = np.array([[3, 0], [2, 1], [1, 2], [0, 3]], dtype=np.float64) / 3.0


def _usd_windows(counts, starts, basis, wrap, kind):
    """Per segment, the indices of its control-point window (S, 4) or (S, 2), and per curve its
    segment count. Periodic curves wrap around; counts are already checked."""
    if kind == "linear":
        nseg = counts if wrap == "periodic" else counts - 1
        width, step = 2, 1
    elif basis == "bezier":
        nseg = counts // 3 if wrap == "periodic" else (counts - 1) // 3
        width, step = 4, 3
    else:
        nseg = counts if wrap == "periodic" else counts - 3
        width, step = 4, 1
    curve = np.repeat(np.arange(counts.size), nseg)
    first = np.cumsum(nseg) - nseg
    j = np.arange(int(nseg.sum())) - np.repeat(first, nseg)  # segment index within its curve
    local = j[:, None] * step + np.arange(width)[None, :]
    if wrap == "periodic":
        local = local % counts[curve][:, None]
    return starts[curve][:, None] + local, nseg


def _usd_prim_segments(path, prim, time, usd):
    """One BasisCurves prim -> (points (S, 4, 3), radii (S, 4), segments per curve), Bezier, in
    world space."""
    UsdGeom = usd["UsdGeom"]
    where = f"prim {prim.GetPath()}"
    curves = UsdGeom.BasisCurves(prim)
    kind = curves.GetTypeAttr().Get(time) or "cubic"
    basis = curves.GetBasisAttr().Get(time) or "bezier"
    wrap = curves.GetWrapAttr().Get(time) or "nonperiodic"
    if kind not in ("linear", "cubic"):
        raise _fail(path, f"{where}: curve type {kind!r} is not 'linear' or 'cubic'")
    if kind == "cubic" and basis not in _USD_CUBIC_TO_BEZIER:
        raise _fail(path, f"{where}: cubic basis {basis!r} is not supported (bezier, bspline, catmullRom)")
    if wrap not in ("nonperiodic", "periodic", "pinned"):
        raise _fail(path, f"{where}: wrap {wrap!r} is not nonperiodic, periodic or pinned")
    counts_v = curves.GetCurveVertexCountsAttr().Get(time)
    points_v = curves.GetPointsAttr().Get(time)
    if counts_v is None or points_v is None:
        raise _fail(path, f"{where}: no curveVertexCounts or no points")
    counts = np.asarray(counts_v, dtype=np.int64).reshape(-1)
    pts = np.asarray(points_v, dtype=np.float64).reshape(-1, 3)
    bad = np.flatnonzero(counts < 0)
    if bad.size:
        raise _fail(path, f"{where}: curve {int(bad[0])} has a negative vertex count {int(counts[bad[0]])}")
    if int(counts.sum()) != pts.shape[0]:
        raise _fail(path, f"{where}: curveVertexCounts sum to {int(counts.sum())} but there are {pts.shape[0]} points")
    _first_nonfinite(path, pts, f"{where}: point")
    # Pinned changes only bspline and catmullRom (USD): for linear and bezier it is nonperiodic.
    spline = kind == "cubic" and basis != "bezier"
    if wrap == "pinned" and not spline:
        wrap = "nonperiodic"
    if kind == "linear":
        badc, rule = counts < 2, ">= 2 points"
    elif basis == "bezier" and wrap == "periodic":
        badc, rule = (counts < 3) | (counts % 3 != 0), "3n points (n >= 1), periodic bezier"
    elif basis == "bezier":
        badc, rule = (counts < 4) | ((counts - 1) % 3 != 0), "3n+1 points (n >= 1), bezier"
    else:
        least = {"nonperiodic": 4, "pinned": 2, "periodic": 3}[wrap]
        badc, rule = counts < least, f">= {least} points, {wrap} {basis}"
    bad = np.flatnonzero(badc)
    if bad.size:
        c = int(bad[0])
        raise _fail(path, f"{where}: curve {c} has {int(counts[c])} points; needs {rule}")
    widths_v = curves.GetWidthsAttr().Get(time)
    interp = curves.GetWidthsInterpolation() if widths_v is not None else "constant"
    widths = np.asarray(widths_v if widths_v is not None else [1.0], dtype=np.float64).reshape(-1)
    bad = np.flatnonzero(~(widths >= 0) | ~np.isfinite(widths))  # catches NaN too
    if bad.size:
        raise _fail(path, f"{where}: width {int(bad[0])} is {float(widths[bad[0]])!r}; widths must be finite and >= 0")
    if interp == "vertex" and widths.size != pts.shape[0]:
        raise _fail(path, f"{where}: {widths.size} vertex widths for {pts.shape[0]} points")
    rad_v = 0.5 * widths if interp == "vertex" else None  # radii per control point
    starts = np.cumsum(counts) - counts
    if wrap == "pinned":
        # The curve runs through its first and last points: phantom points 2 P0 - P1 and
        # 2 Pn - Pn-1 at its two ends (USD's definition), then it is read as nonperiodic.
        first, last = starts, starts + counts - 1
        curve_of = np.repeat(np.arange(counts.size), counts)
        into = np.arange(pts.shape[0]) + 2 * curve_of + 1  # where each point goes
        new_starts = starts + 2 * np.arange(counts.size)

        def pad(v):
            out = np.empty((v.shape[0] + 2 * counts.size,) + v.shape[1:])
            out[into] = v
            out[new_starts] = 2.0 * v[first] - v[first + 1]
            out[new_starts + counts + 1] = 2.0 * v[last] - v[last - 1]
            return out

        pts = pad(pts)
        if rad_v is not None:
            rad_v = pad(rad_v)
        counts, starts, wrap = counts + 2, new_starts, "nonperiodic"
    idx, nseg = _usd_windows(counts, starts, basis, wrap, kind)
    M = _LINEAR_TO_BEZIER if kind == "linear" else _USD_CUBIC_TO_BEZIER[basis]
    seg_pts = np.einsum("ij,sjk->sik", M, pts[idx])
    ncurves, total = nseg.size, int(nseg.sum())
    if interp == "constant":
        if widths.size != 1:
            raise _fail(path, f"{where}: {widths.size} constant widths (one expected)")
        seg_rad = np.full((total, 4), 0.5 * widths[0])
    elif interp == "uniform":
        if widths.size != ncurves:
            raise _fail(path, f"{where}: {widths.size} uniform widths for {ncurves} curves")
        seg_rad = np.repeat(0.5 * widths, nseg)[:, None] * np.ones((1, 4))
    elif interp == "vertex":
        seg_rad = rad_v[idx] @ M.T
    elif interp in ("varying", "faceVarying"):
        # One value per segment end (a periodic curve's last end is its first), linear in u along
        # each segment.
        nvals = nseg if wrap == "periodic" else nseg + 1
        if widths.size != int(nvals.sum()):
            raise _fail(path, f"{where}: {widths.size} {interp} widths; the curves' segment ends need {int(nvals.sum())}")
        curve = np.repeat(np.arange(ncurves), nseg)
        j = np.arange(total) - np.repeat(np.cumsum(nseg) - nseg, nseg)
        vstart = (np.cumsum(nvals) - nvals)[curve]
        b = vstart + ((j + 1) % nvals[curve] if wrap == "periodic" else j + 1)
        seg_rad = (0.5 * np.stack([widths[vstart + j], widths[b]], axis=1)) @ _LINEAR_TO_BEZIER.T
    else:
        raise _fail(path, f"{where}: widths interpolation {interp!r} is not supported")
    neg = np.flatnonzero((seg_rad < 0).any(axis=1))
    if neg.size:
        s0 = int(neg[0])
        c = int(np.searchsorted(np.cumsum(nseg), s0, side="right"))
        raise _fail(
            path,
            f"{where}: curve {c}: a Bezier control radius of its exact conversion is negative "
            f"({seg_rad[s0].min():.6g}); hairline's strands need control radii >= 0",
        )
    # World space, in USD's row-vector convention (p' = p M); widths scale by the transform's mean
    # scale (the cube root of its determinant), exact for a similarity.
    xf = np.array(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(time), dtype=np.float64).reshape(4, 4)
    lin = xf[:3, :3]
    seg_pts = seg_pts @ lin + xf[3, :3]
    scale = abs(float(np.linalg.det(lin))) ** (1.0 / 3.0)
    return seg_pts, seg_rad * scale, nseg


def _import_usd():
    try:
        from pxr import Usd, UsdGeom  # noqa: F401
    except ImportError:
        raise ImportError(
            "reading USD needs the usd-core package: pip install usd-core (or pip install hairline[usd])"
        ) from None
    return {"Usd": Usd, "UsdGeom": UsdGeom}


def load_usd(path, prim=None, time=None) -> Strands:
    """Load the BasisCurves of a USD stage (.usd, .usda, .usdc, .usdz; needs usd-core) as
    "bezier" strands, one per curve, by exact conversion of every basis USD has for curves
    (linear; cubic bezier, bspline, catmullRom; nonperiodic, pinned or periodic: a periodic
    curve's seam is its strand's two ends). Points are taken to world space (the prims'
    transforms); ``widths`` are diameters, halved, in any interpolation (constant, uniform,
    vertex, varying), scaled by the transform's mean scale; without widths the radius is 0.5.

    ``prim``: the path of one BasisCurves prim, or of a prim whose BasisCurves descendants are
    read (default: the whole stage). Inactive and invisible prims, and those of purpose
    "guide" or "proxy" (not rendered), are left out. ``time``: the time code (default: each
    attribute's earliest sample, or its default value).
    """
    usd = _import_usd()
    Usd, UsdGeom = usd["Usd"], usd["UsdGeom"]
    path_s = os.fspath(path)
    if not os.path.exists(path_s):
        raise FileNotFoundError(2, "No such file or directory", path_s)
    try:
        stage = Usd.Stage.Open(path_s)
    except Exception as e:  # pxr raises Tf.ErrorException for a file it cannot read
        raise _fail(path, f"not a readable USD stage ({str(e).strip().splitlines()[-1] if str(e).strip() else e})") from None
    if stage is None:
        raise _fail(path, "not a readable USD stage")
    t = Usd.TimeCode.EarliestTime() if time is None else Usd.TimeCode(float(time))
    root = stage.GetPseudoRoot() if prim is None else stage.GetPrimAtPath(str(prim))
    if not root or not root.IsValid():
        raise _fail(path, f"no prim at {prim!r}")
    pts, rad, nsegs = [], [], []
    for p in Usd.PrimRange(root):
        if not p.IsA(UsdGeom.BasisCurves):
            continue
        img = UsdGeom.Imageable(p)
        if img.ComputeVisibility(t) == UsdGeom.Tokens.invisible:
            continue
        if img.ComputePurpose() in (UsdGeom.Tokens.guide, UsdGeom.Tokens.proxy):
            continue
        a, b, n = _usd_prim_segments(path, p, t, usd)
        pts.append(a)
        rad.append(b)
        nsegs.append(n)
    if not nsegs:
        raise _fail(path, "no BasisCurves prim" + (f" under {prim}" if prim is not None else ""))
    seg_pts = np.concatenate(pts)
    seg_rad = np.concatenate(rad)
    nseg = np.concatenate(nsegs)
    keep = nseg > 0  # a curve with no segment (no points) makes no strand
    nseg = nseg[keep]
    if nseg.size == 0:
        raise _fail(path, "the BasisCurves have no segments")
    # Strand k: its segments' first three control points, then the last segment's fourth.
    ends = np.cumsum(nseg)
    flat_p = seg_pts[:, :3].reshape(-1, 3)
    flat_r = seg_rad[:, :3].reshape(-1)
    flat_p = np.insert(flat_p, 3 * ends, seg_pts[ends - 1, 3], axis=0)
    flat_r = np.insert(flat_r, 3 * ends, seg_rad[ends - 1, 3])
    offsets = np.concatenate([[0], 3 * ends + np.arange(1, nseg.size + 1)]).astype(np.int64)
    return Strands(flat_p, flat_r, offsets, "bezier", source=path_s)


# --------------------------------------------------------------------------- #
# dispatch
# --------------------------------------------------------------------------- #

_LOADERS = {
    ".hair": load_hair,
    ".ply": load_ply,
    ".pbrt": load_pbrt,
    ".txt": load_mitsuba,
    ".mitsuba": load_mitsuba,
    ".npy": load_npy,
    ".npz": load_npy,
    ".usd": load_usd,
    ".usda": load_usd,
    ".usdc": load_usd,
    ".usdz": load_usd,
}


def load(path, **kw) -> Strands:
    """Load strands, choosing the loader by extension: .hair, .ply, .pbrt,
    .txt / .mitsuba (Mitsuba curves), .npy / .npz, .usd / .usda / .usdc / .usdz
    (BasisCurves; needs usd-core).  Keyword arguments go to the loader."""
    ext = os.path.splitext(os.fspath(path))[1].lower()
    fn = _LOADERS.get(ext)
    if fn is None:
        raise ValueError(f"{os.fspath(path)}: unknown hair file extension {ext!r} (known: {', '.join(_LOADERS)})")
    return fn(path, **kw)


# --------------------------------------------------------------------------- #
# procedural hair
# --------------------------------------------------------------------------- #


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _to_strands(pos, rad, basis, source):
    """(S, K, 3) positions and (S, K) radii sampled along each strand -> Strands.

    For bspline, reflected phantom end points make the curve start exactly at
    the root and end exactly at the tip.
    """
    _check_basis(basis)
    if basis == "bezier":
        raise ValueError("the generators produce 'bspline', 'catmull_rom' or 'linear' strands")
    if basis == "bspline":
        pos = np.concatenate([2 * pos[:, :1] - pos[:, 1:2], pos, 2 * pos[:, -1:] - pos[:, -2:-1]], axis=1)
        rad = np.concatenate(
            [2 * rad[:, :1] - rad[:, 1:2], rad, 2 * rad[:, -1:] - rad[:, -2:-1]], axis=1
        ).clip(min=0.0)
    s, k = rad.shape
    return Strands(pos.reshape(-1, 3), rad.reshape(-1), np.arange(s + 1, dtype=np.int64) * k, basis, source)


def _curl_offsets(rng, t, s, curl, turns, frame_u, frame_v):
    """Helical offsets (S, K, 3) around a strand's path, growing from 0 at the root."""
    if curl == 0:
        return 0.0
    amp = curl * rng.uniform(0.7, 1.3, (s, 1)) * np.clip(t / 0.15, 0.0, 1.0) ** 2
    freq = 2 * np.pi * turns * rng.uniform(0.8, 1.25, (s, 1))
    ang = freq * t + rng.uniform(0, 2 * np.pi, (s, 1))
    return amp[..., None] * (np.cos(ang)[..., None] * frame_u + np.sin(ang)[..., None] * frame_v)


def generate_head(
    n_strands=20000,
    segments_per_strand=12,
    seed=0,
    radius=10.0,
    length=14.0,
    curl=0.5,
    curl_turns=3.0,
    hair_radius=0.04,
    basis="bspline",
) -> Strands:
    """A head-sized sphere's scalp covered with curly, tapered strands.

    ``radius``: head radius; strands grow on the upper/back part (not the face,
    which looks along -y), out along the normal and then droop to -z.
    ``length``: mean strand length (+-20%); ``curl``: curl radius (0 =
    straight); ``curl_turns``: curls per strand; ``hair_radius``: root radius,
    tapering linearly to 0 at the tip.  Each strand has ``segments_per_strand``
    cubic segments.  Deterministic for a seed.
    """
    if n_strands < 0 or segments_per_strand < 1:
        raise ValueError("need n_strands >= 0 and segments_per_strand >= 1")
    rng = np.random.default_rng(seed)
    # Roots: area-uniform on a cap, minus the face (rejection, in batches).
    got = []
    have = 0
    while have < n_strands:
        m = 2 * (n_strands - have) + 64
        z = rng.uniform(-0.4, 1.0, m)
        phi = rng.uniform(0.0, 2 * np.pi, m)
        rho = np.sqrt(1.0 - z * z)
        d = np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=1)
        face = (d[:, 1] < -0.3) & (d[:, 2] < 0.55)
        d = d[~face]
        got.append(d)
        have += d.shape[0]
    nrm = np.concatenate(got)[:n_strands]
    s, k = n_strands, segments_per_strand + 1
    t = np.linspace(0.0, 1.0, k)[None, :]  # (1, K)
    lengths = length * rng.uniform(0.8, 1.2, (s, 1))
    down = np.array([0.0, 0.15, -1.0]) / np.hypot(0.15, 1.0)  # droop, a little backwards
    # Direction blends from the normal to down; it stays in span(normal, down).
    w = np.clip(t * rng.uniform(1.5, 2.5, (s, 1)), 0.0, 1.0)[..., None]
    dirs = _unit((1.0 - w) * nrm[:, None, :] + w * down)
    step = (lengths / segments_per_strand)[..., None]
    pos = np.concatenate(
        [np.zeros((s, 1, 3)), np.cumsum(dirs[:, :-1] * step, axis=1)], axis=1
    ) + radius * nrm[:, None, :]
    # A fixed binormal: perpendicular to every direction of the strand.
    bn = np.cross(nrm, down)
    small = np.linalg.norm(bn, axis=1) < 1e-6
    bn[small] = (1.0, 0.0, 0.0)
    bn = _unit(bn)[:, None, :]
    fv = np.cross(dirs, bn)
    pos = pos + _curl_offsets(rng, t, s, curl, curl_turns, np.broadcast_to(bn, dirs.shape), fv)
    # Keep strands off the scalp (root stays on it).
    rr = np.linalg.norm(pos, axis=2, keepdims=True)
    floor = radius * (1.0 + 0.03 * np.clip(t * 8, 0, 1))[..., None]
    pos = np.where(rr < floor, pos * (floor / np.maximum(rr, 1e-12)), pos)
    rad = hair_radius * rng.uniform(0.85, 1.15, (s, 1)) * (1.0 - t)
    return _to_strands(pos, rad, basis, f"generate_head(seed={seed})")


def generate_furball(
    n_strands=40000,
    segments_per_strand=3,
    seed=0,
    radius=1.0,
    length=0.25,
    curl=0.0,
    curl_turns=1.0,
    hair_radius=0.006,
    basis="bspline",
) -> Strands:
    """A ball covered with short tapered fur strands (default: 40k strands x
    3 segments = 120k cubic segments, for benchmarks).  Deterministic for a seed."""
    if n_strands < 0 or segments_per_strand < 1:
        raise ValueError("need n_strands >= 0 and segments_per_strand >= 1")
    rng = np.random.default_rng(seed)
    s, k = n_strands, segments_per_strand + 1
    z = rng.uniform(-1.0, 1.0, s)
    phi = rng.uniform(0.0, 2 * np.pi, s)
    rho = np.sqrt(1.0 - z * z)
    nrm = np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=1)
    # Tilt each strand away from the normal, and bend it further along its length.
    tan = _unit(np.cross(nrm, _unit(rng.normal(size=(s, 3)))))
    tilt = rng.uniform(0.1, 0.6, (s, 1))
    d0 = _unit(nrm + tilt * tan)
    t = np.linspace(0.0, 1.0, k)[None, :]
    bend = rng.uniform(0.2, 1.0, (s, 1, 1))
    dirs = _unit(d0[:, None, :] + bend * t[..., None] * tan[:, None, :])
    lengths = length * rng.uniform(0.7, 1.3, (s, 1))
    step = (lengths / segments_per_strand)[..., None]
    pos = np.concatenate([np.zeros((s, 1, 3)), np.cumsum(dirs[:, :-1] * step, axis=1)], axis=1)
    pos = pos + radius * nrm[:, None, :]
    bn = _unit(np.cross(nrm, tan))[:, None, :]  # perpendicular to nrm and tan, hence to every dir
    pos = pos + _curl_offsets(rng, t, s, curl, curl_turns, np.broadcast_to(bn, dirs.shape), np.cross(dirs, bn))
    rad = hair_radius * rng.uniform(0.8, 1.2, (s, 1)) * (1.0 - t)
    return _to_strands(pos, rad, basis, f"generate_furball(seed={seed})")
