"""``hairline trace``: every ray against every strand of a hair file (a Scene), on all cores.

    hairline trace SCENE RAYS.npy -o HITS.npy [--solid round|disc] [--caps closed|open]
                   [--query first|any|all] [--threads N] [--basis B]

Errors print one line naming the file, argument or row, and exit with status 2; the output is
written to a temporary file beside it and renamed into place, so a failed run leaves nothing.
"""

from __future__ import annotations

import argparse

import numpy as np

from .cli import EXIT_ERROR, CliError, _load_npy, _Parser, add_query_options, check_solid_caps, save_result

_EPILOG = """\
SCENE is any hair file hairline.io.load reads: .hair .ply .pbrt .txt/.mitsuba (Mitsuba curves),
.npy ((N, 4, 4) Bezier segments, each its own strand), .npz (hairline.io.save_npz) or
.usd/.usda/.usdc/.usdz (USD BasisCurves, with the usd-core package), or a built-in scene:
builtin:head (hairline.io.generate_head(): 240k curly segments) or builtin:furball. --basis
overrides the file's default curve basis for HAIR, PLY and Mitsuba files (default: catmull_rom for
HAIR and PLY, bspline for Mitsuba).

RAYS.npy  (M, 8) float64: (ox, oy, oz, tmin, dx, dy, dz, tmax); t is in units of |d|, tmax may be
          inf. Every ray is traced against every strand.

A strand's solid is the union of its segments' solids, so a ray along a strand crosses it once in
and once out. Crossings within ~1e-9 of the strand's radius (or a few dozen ulps of the
coordinates) after tmin count as at the origin: a ray started on a surface (tmin = 0 at a hit
point) does not hit it again.

Output, by --query:
  first  HITS.npy (M, 5) float64, columns t, u, segment, strand, hit: the first crossing of ray i
         at or after tmin (the exit when it starts inside a strand). segment is the row of the
         segment in the file's segment list (strands in order, segments in order along each),
         strand the strand's index. On a miss t = inf, u = nan, segment = strand = -1, hit = 0.
  any    HITS.npy (M,) bool: closed solids: whether some point of [tmin, tmax] is inside a
         strand; --caps open: whether a crossing lies in [tmin, tmax].
  all    an .npz archive (written to the -o path as given) with
           offsets (M+1,) int64  the crossings of ray i are entries offsets[i]:offsets[i+1]
           t, u, v (K,) float64, segment, strand (K,) int32, normal (K, 3), entering (K,) bool
         in increasing t for each ray.

Exit status 0 on success, 2 on any error (nothing is written then).
"""


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="hairline trace",
        description="Trace rays against a hair scene: every ray against every strand, exactly.",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scene", metavar="SCENE", help=SCENE_HELP)
    add_query_options(p, rays_shape="(M, 8)", caps_of="strand-end caps")
    add_scene_options(p)
    return p


SCENE_HELP = "hair file (.hair .ply .pbrt .txt .npy .npz .usd*) or builtin:head"


def add_scene_options(p: argparse.ArgumentParser) -> None:
    """--threads and --basis, as the commands that load a scene (trace, render) take them
    (check_threads checks --threads)."""
    from . import BASES

    p.add_argument("--threads", type=int, default=0, metavar="N", help="threads (default 0: all cores)")
    p.add_argument("--basis", choices=BASES, default=None, help="curve basis of the file's strands (default: the file's)")


def check_threads(args) -> None:
    if args.threads < 0:
        raise CliError(f"--threads must be >= 0 (0 = all cores), got {args.threads}")


def _name_file(msg: str, path: str) -> str:
    return msg if path in msg else f"{path}: {msg}"


# SCENE names of the built-in procedural scenes (hairline.io's generators, their defaults).
BUILTIN = {"builtin:head": "generate_head", "builtin:furball": "generate_furball"}


def load_scene(path: str, solid: str, caps: str, basis, threads: int):
    """Scene.load for a command: a file that is missing, unreadable or broken is a CliError
    naming it (shared by trace and render). The names in BUILTIN give the generated scenes."""
    from . import Scene
    from . import io as hio

    if path.startswith("builtin:"):
        if path not in BUILTIN:
            raise CliError(f"{path}: no such built-in scene (choose from {', '.join(BUILTIN)})")
        if basis is not None:
            raise CliError(f"{path}: a built-in scene fixes its own basis; --basis cannot override it")
        try:
            return Scene.from_strands(getattr(hio, BUILTIN[path])(), solid=solid, caps=caps, threads=threads)
        except ValueError as e:
            raise CliError(f"{path}: {e}") from None
    try:
        return Scene.load(path, solid=solid, caps=caps, basis=basis, threads=threads)
    except FileNotFoundError:
        raise CliError(f"{path}: no such file (scene)") from None
    except IsADirectoryError:
        raise CliError(f"{path}: is a directory, expected a hair file (scene)") from None
    except OSError as e:
        raise CliError(f"{path}: cannot read the scene: {e.strerror or e}") from None
    except ValueError as e:
        raise CliError(_name_file(str(e), path)) from None


def main(argv: list[str]) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:  # --help and usage errors: return the status instead
        return 0 if e.code is None else int(e.code)
    check_solid_caps(args)
    check_threads(args)

    scene = load_scene(args.scene, args.solid, args.caps, args.basis, args.threads)

    rays = _load_npy(args.rays, "rays")
    try:
        if args.query == "first":
            res = scene.intersect(rays, threads=args.threads)
        elif args.query == "any":
            res = scene.occluded(rays, threads=args.threads)
        else:
            res = scene.intersect_all(rays, threads=args.threads)
    except ValueError as e:  # shapes, dtypes and the first bad row ("rays[12]: ...")
        raise CliError(_name_file(str(e), args.rays)) from None

    save_result(args.output, args.query, res,
                first_columns=lambda r: [r.t, r.u, r.segment, r.strand, np.isfinite(r.t)],
                all_fields=("offsets", "t", "u", "v", "segment", "strand", "normal", "entering"))
    return 0


__all__ = ["main", "load_scene", "BUILTIN", "EXIT_ERROR"]
