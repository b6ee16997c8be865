"""The ``hairline`` command line.

    hairline intersect CURVES.npy RAYS.npy -o HITS.npy --paired [--solid S] [--caps C] [--query Q]
    hairline bench ...     (hairline.bench.main_segment)
    hairline demo ...      (hairline.demo.main)
    hairline trace SCENE RAYS.npy -o HITS.npy [--solid S] [--caps C] [--query Q] [--threads N] [--basis B]
                           (hairline.trace.main: every ray against every strand of a hair file)
    hairline render SCENE -o OUT.png [--size W[xH]] [--view X,Y,Z] ...
                           (hairline.render.main: a picture of a hair file, exact hits and shadows)

Errors print one line on stderr naming the file, argument or row, and exit with status 2. An
output file is written to a temporary file beside it and renamed into place, so a failed run
never leaves a half-written output and never clobbers an existing one.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
import tempfile

import numpy as np

EXIT_ERROR = 2

# Subcommands implemented by modules of their own, which may not be built yet. Each is called
# with the argument list after the subcommand name and returns an exit status (None = 0).
_DELEGATED = {
    "bench": ("hairline.bench", "main_segment", "timings of the exact solvers against the sampling method"),
    "demo": ("hairline.demo", "main", "render a small demonstration picture"),
    "trace": ("hairline.trace", "main", "trace rays against every strand of a hair file (a scene)"),
    "render": ("hairline.render", "main", "render a hair file"),
}

_INTERSECT_EPILOG = """\
Input layouts (float64 .npy; other real dtypes are converted):
  CURVES.npy  (N, 4, 4): CURVES[i, k] = (x, y, z, r), control point k of cubic Bezier segment i.
              r is a RADIUS: HAIR thickness, pbrt width and USD widths are diameters (halve them).
  RAYS.npy    (N, 8): (ox, oy, oz, tmin, dx, dy, dz, tmax); t is in units of |d|, tmax may be inf.

Output, by --query:
  first  HITS.npy (N, 4) float64, columns t, u, segment, hit: the first crossing of ray i with
         segment i at or after tmin. On a miss t = inf, u = nan, hit = 0. segment is the row
         index i (rays and segments are paired).
  any    HITS.npy (N,) bool: whether ray i meets segment i's solid in [tmin, tmax].
  all    an .npz archive (written to the -o path as given) with
           offsets (N+1,) int64  the crossings of pair i are entries offsets[i]:offsets[i+1]
           t, u, v (M,) float64, normal (M, 3) float64, entering (M,) bool
         in increasing t for each pair.

Exit status 0 on success, 2 on any error (nothing is written then).
"""


class CliError(Exception):
    """An error to report on one line and exit with status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own usage errors: same one-line form, status 2
        self.print_usage(sys.stderr)
        self.exit(EXIT_ERROR, f"{self.prog}: error: {message}\n")


def add_solid_options(p: argparse.ArgumentParser, caps_of: str) -> None:
    """--solid and --caps, as every command that solves takes them (check_solid_caps checks them)."""
    p.add_argument("--solid", choices=("round", "disc"), default="round", help="which solid (default round)")
    p.add_argument(
        "--caps",
        choices=("closed", "open"),
        default="closed",
        help=f"{caps_of} of the disc solid (default closed); the round solid is always closed",
    )


def check_solid_caps(args) -> None:
    if args.solid == "round" and args.caps != "closed":
        raise CliError("--caps open applies to the disc solid only; the round solid is closed by its end balls")


def add_query_options(p: argparse.ArgumentParser, rays_shape: str, caps_of: str) -> None:
    """The arguments `intersect` and `trace` share: rays, output, solid, caps, query."""
    p.add_argument("rays", metavar="RAYS.npy", help=f"rays, {rays_shape} float64")
    p.add_argument("-o", "--output", metavar="HITS.npy", required=True, help="where to write the result")
    add_solid_options(p, caps_of)
    p.add_argument("--query", choices=("first", "any", "all"), default="first", help="what to report (default first)")


def _build_parser() -> argparse.ArgumentParser:
    from . import __version__

    p = _Parser(prog="hairline", description="Exact ray vs hair-segment intersection.")
    p.add_argument("--version", action="version", version=f"hairline {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    it = sub.add_parser(
        "intersect",
        help="intersect ray i with segment i",
        description="Intersect ray i with Bezier hair segment i, exactly.",
        epilog=_INTERSECT_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    it.add_argument("curves", metavar="CURVES.npy", help="segments, (N, 4, 4) float64")
    it.add_argument(
        "--paired",
        action="store_true",
        help="ray i against segment i only (required: tracing every ray against every segment needs a scene)",
    )
    add_query_options(it, rays_shape="(N, 8)", caps_of="end caps")

    for name, (_mod, _fn, text) in _DELEGATED.items():
        # Listed for --help only: these are dispatched before parsing, with their own arguments.
        sub.add_parser(name, help=text, add_help=False)
    return p


def _load_npy(path: str, what: str) -> np.ndarray:
    try:
        a = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise CliError(f"{path}: no such file ({what})") from None
    except IsADirectoryError:
        raise CliError(f"{path}: is a directory, expected a .npy file ({what})") from None
    except OSError as e:
        raise CliError(f"{path}: cannot read {what}: {e.strerror or e}") from None
    except (ValueError, EOFError) as e:  # truncated or not .npy; pickled object arrays
        raise CliError(f"{path}: not a valid .npy array ({what}): {e}") from None
    if not isinstance(a, np.ndarray):  # an .npz archive
        a.close()
        raise CliError(f"{path}: is an .npz archive, expected a single .npy array ({what})")
    return a


def _atomic_write(path: str, write) -> None:
    """write(fileobj) into a temporary file beside path, then rename it over path."""
    directory = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(directory):
        raise CliError(f"{path}: cannot write: directory {directory} does not exist")
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    except OSError as e:
        raise CliError(f"{path}: cannot write: {e.strerror or e}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file 0600; give it the permissions a plain open() would.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError):
            raise CliError(f"{path}: cannot write: {e.strerror or e}") from None
        raise


def save_result(path: str, query: str, res, first_columns, all_fields) -> None:
    """Writes a query's result to path, never half-written: "first" as an (N, k) float64 .npy of
    first_columns(res) (k columns of length N), "any" as a bool (N,) .npy, "all" as an .npz of the
    named fields of res. Shared by `hairline intersect` and `hairline trace`."""
    if query == "first":
        cols = first_columns(res)
        out = np.empty((len(res), len(cols)), dtype=np.float64)
        for k, c in enumerate(cols):
            out[:, k] = c
        _atomic_write(path, lambda f: np.save(f, out))
    elif query == "any":
        out = np.asarray(res, dtype=bool)
        _atomic_write(path, lambda f: np.save(f, out))
    else:
        arrays = {name: getattr(res, name) for name in all_fields}
        _atomic_write(path, lambda f: np.savez(f, **arrays))


def _intersect(args) -> int:
    from . import intersect_pairs

    if not args.paired:
        raise CliError(
            "unpaired tracing (every ray against every segment) needs a scene: use "
            "'hairline trace SCENE RAYS.npy -o HITS.npy'; pass --paired to intersect ray i with segment i"
        )
    check_solid_caps(args)
    curves = _load_npy(args.curves, "curves")
    rays = _load_npy(args.rays, "rays")
    try:
        res = intersect_pairs(curves, rays, solid=args.solid, caps=args.caps, query=args.query)
    except ValueError as e:
        msg = str(e)
        # Name the file that holds the bad row or array.
        if msg.startswith("curves"):
            msg = f"{args.curves}: {msg}"
        elif msg.startswith("rays"):
            msg = f"{args.rays}: {msg}"
        raise CliError(msg) from None

    save_result(args.output, args.query, res,
                first_columns=lambda r: [r.t, r.u, np.arange(len(r)), np.isfinite(r.t)],
                all_fields=("offsets", "t", "u", "v", "normal", "entering"))
    return 0


def _delegate(name: str, argv: list[str]) -> int:
    module_name, func_name, _ = _DELEGATED[name]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as e:
        if e.name != module_name:  # the module exists but something it imports does not
            raise
        raise CliError(f"'hairline {name}' is not built yet ({module_name} is missing)") from None
    func = getattr(module, func_name, None)
    if func is None:
        raise CliError(f"'hairline {name}' is not built yet ({module_name}.{func_name} is missing)")
    status = func(argv)
    return 0 if status is None else int(status)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] in _DELEGATED:
            return _delegate(argv[0], argv[1:])
        try:
            args = _build_parser().parse_args(argv)
        except SystemExit as e:  # --help, --version and usage errors: return the status instead
            return 0 if e.code is None else int(e.code)
        if args.command is None:
            _build_parser().print_help(sys.stderr)
            return EXIT_ERROR
        if args.command == "intersect":
            return _intersect(args)
        raise CliError(f"unknown command {args.command!r}")  # pragma: no cover - argparse rejects it first
    except CliError as e:
        cmd = argv[0] if argv and not argv[0].startswith("-") else ""
        print(f"hairline{' ' + cmd if cmd else ''}: error: {e}", file=sys.stderr)
        return EXIT_ERROR


if __name__ == "__main__":
    sys.exit(main())
