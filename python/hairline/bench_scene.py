"""``hairline bench scene``: hairline's BVH scene side by side with Embree 3 on whole hair scenes.

For each scene the C++ program bench/bench_scene.cpp (built here on first use) builds the same
Bezier segments with hairline::Scene (disc solid with open caps, the surface Embree's round curves
render, and the round solid) and with Embree 3's RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE, in one
process, and prints: build ms, bytes per segment, Mrays/s for first hit, any hit and all crossings
at each thread count, the ratio hairline/Embree of each, and every ray on which the two disagree,
classified against a brute-force exact answer (hairline wrong / Embree wrong / both / neither).

Scenes: straight (Cem Yuksel's straight.hair, 150k segments, 512x512 pinhole camera), furball
(generate_furball, 120k segments, primary rays and shadow rays from the primary hits to a point
light) and head (generate_head, 240k segments). The scene and ray values are rounded to float32
first, so that Embree (float storage) and hairline (double) trace exactly the same numbers.

Without Embree (libembree-dev) the program is built without it and prints hairline's own numbers
only, with a note saying so; the exit status is 0 then. Missing sources, a failed build or bad
input exit with status 2.

A benchmark, not a test: on a shared machine only numbers printed side by side in one run compare.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

import hairline
from hairline import camera
from hairline import io as hio

SCENES = ("straight", "furball", "head")
EXTRA_SCENES = ("tiny",)  # a few hundred segments, for the tests
BINARY_NAME = "hairline_bench_scene"


class BenchError(Exception):
    """An error to report on one line (exit status 2)."""


# --------------------------------------------------------------------------------------------- #
# finding and building the C++ program
# --------------------------------------------------------------------------------------------- #


def _is_source_dir(d: Path) -> bool:
    return (d / "bench" / "bench_scene.cpp").is_file() and (d / "include" / "hairline").is_dir()


def find_source_dir(explicit: str | os.PathLike | None = None) -> Path:
    """The hairline source tree (it holds bench/ and include/): explicit, $HAIRLINE_SOURCE_DIR,
    the tree this module sits in (python/hairline/), or the current directory or one above it.
    An installed package has no C++ sources, hence the search."""
    tried = []
    if explicit is not None:
        d = Path(explicit).resolve()
        if _is_source_dir(d):
            return d
        raise BenchError(f"{d}: not a hairline source tree (no bench/bench_scene.cpp and include/hairline/)")
    env = os.environ.get("HAIRLINE_SOURCE_DIR")
    cands = [Path(env)] if env else []
    cands.append(Path(__file__).resolve().parents[2])
    cwd = Path.cwd().resolve()
    cands += [cwd, *cwd.parents]
    for d in cands:
        tried.append(str(d))
        if _is_source_dir(d):
            return d.resolve()
    raise BenchError(
        "cannot find the hairline sources (bench/bench_scene.cpp); run from the source tree, or pass "
        "--source-dir or set HAIRLINE_SOURCE_DIR"
    )


def ensure_embree(log) -> None:
    """Installs Debian's Embree 3 (libembree-dev) for the comparison if it is missing and this
    process may (root with apt-get, and HAIRLINE_NO_INSTALL unset); says so either way. The library
    itself never depends on Embree: only this benchmark links it."""
    if any(Path(d, "embree3", "rtcore.h").is_file() for d in ("/usr/include", "/usr/local/include")):
        return
    apt = shutil.which("apt-get")
    if os.environ.get("HAIRLINE_NO_INSTALL") or apt is None or os.geteuid() != 0:
        print("hairline bench scene: Embree 3 is not installed (apt-get install libembree-dev); "
              "measuring hairline alone", file=log)
        return
    print("hairline bench scene: installing Embree 3 for the comparison (apt-get install libembree-dev)", file=log)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    ok = subprocess.run([apt, "update", "-qq"], env=env).returncode == 0 and subprocess.run(
        [apt, "install", "-y", "-qq", "--no-install-recommends", "libembree-dev"], env=env).returncode == 0
    if not ok:
        print("hairline bench scene: installing Embree failed; measuring hairline alone", file=log)


def build_binary(src: Path, build_dir: str | os.PathLike | None = None, jobs: int = 2, log=None) -> Path:
    """Configure (once) and build bench/ with CMake into build_dir (default SRC/build-bench), in
    Release (-O3, -march=native unless configured otherwise), and return the program's path.
    $HAIRLINE_BENCH_BINARY names a prebuilt program instead."""
    log = sys.stderr if log is None else log
    pre = os.environ.get("HAIRLINE_BENCH_BINARY")
    if pre:
        p = Path(pre)
        if not (p.is_file() and os.access(p, os.X_OK)):
            raise BenchError(f"HAIRLINE_BENCH_BINARY={pre}: not an executable file")
        return p
    if not (src / "include" / "hairline" / "scene.hpp").is_file():
        raise BenchError(f"{src}/include/hairline/scene.hpp is missing: the scene benchmark needs hairline::Scene")
    cmake = shutil.which("cmake")
    if cmake is None:
        raise BenchError("cmake is not on PATH: it is needed to build the scene benchmark")
    ensure_embree(log)
    bdir = Path(build_dir or os.environ.get("HAIRLINE_BENCH_BUILD_DIR") or src / "build-bench").resolve()

    def run(cmd, what):
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            tail = "\n".join(r.stdout.strip().splitlines()[-25:])
            print(tail, file=log)
            raise BenchError(f"{what} of the scene benchmark failed (cmake exit {r.returncode}, output above)")
        return r.stdout

    if not (bdir / "CMakeCache.txt").is_file():
        print(f"configuring the scene benchmark in {bdir} ...", file=log, flush=True)
        cmd = [cmake, "-S", str(src), "-B", str(bdir), "-DCMAKE_BUILD_TYPE=Release", "-DHAIRLINE_BUILD_BENCH=ON",
               "-DHAIRLINE_BUILD_TESTS=OFF", "-DHAIRLINE_BUILD_PYTHON=OFF", "-DHAIRLINE_INSTALL=OFF"]
        if shutil.which("ninja"):
            cmd += ["-G", "Ninja"]
        run(cmd, "configuring")
    out = run([cmake, "--build", str(bdir), "--target", BINARY_NAME, "-j", str(jobs)], "building")
    if "no work to do" not in out.lower():
        print(f"built {bdir / 'bench' / BINARY_NAME}", file=log, flush=True)
    exe = bdir / "bench" / BINARY_NAME
    if not exe.is_file():
        raise BenchError(f"{exe}: the build did not produce the program")
    return exe


def features(exe: Path) -> dict:
    """{'embree': '3.13.5' or None, 'flags': compile flags} of a built program."""
    r = subprocess.run([str(exe), "--features"], stdout=subprocess.PIPE, text=True, check=True)
    out = {"embree": None, "flags": ""}
    for line in r.stdout.splitlines():
        key, _, val = line.partition(" ")
        if key == "embree":
            out["embree"] = None if val == "none" else val
        elif key == "flags":
            out["flags"] = val
    return out


# --------------------------------------------------------------------------------------------- #
# scenes and rays
# --------------------------------------------------------------------------------------------- #


def _f32(a: np.ndarray) -> np.ndarray:
    """Round to float32 values, kept as float64: what Embree stores is then what hairline reads."""
    return np.asarray(a, dtype=np.float64).astype(np.float32).astype(np.float64)


def find_hair_file(name: str = "straight.hair", explicit=None, src: Path | None = None) -> Path:
    if explicit:
        p = Path(explicit)
        if not p.is_file():
            raise BenchError(f"{p}: no such hair file")
        return p
    dirs = []
    if os.environ.get("HAIRLINE_DATA_DIR"):
        dirs.append(Path(os.environ["HAIRLINE_DATA_DIR"]))
    if src is not None:
        dirs += [src / "shared" / "data", src.parent / "shared" / "data"]
    for d in dirs:
        if (d / name).is_file():
            return d / name
    raise BenchError(f"{name} not found (looked in {', '.join(map(str, dirs)) or 'nowhere'}); pass --hair PATH "
                     "or set HAIRLINE_DATA_DIR")


# name: (description, view direction from the target towards the camera, light direction)
_VIEWS = {
    "straight": ((0.0, -1.0, 0.25), (0.6, -1.0, 0.9)),
    "furball": ((0.3, -1.0, 0.4), (1.0, -0.6, 1.0)),
    "head": ((0.8, 1.0, 0.35), (1.0, 0.5, 1.0)),
    "tiny": ((0.3, -1.0, 0.4), (1.0, -0.6, 1.0)),
}


def scene_segments(name: str, hair: str | None = None, src: Path | None = None):
    """(segments (N,4,4) float64 float32-representable, strand ids (N,) int32, description)."""
    if name == "straight":
        path = find_hair_file("straight.hair", hair, src)
        try:
            strands = hio.load(path)  # HAIR thickness is a diameter: the loader halves it
        except (OSError, ValueError) as e:
            raise BenchError(str(e)) from None
        desc = f"{path.name} (Cem Yuksel), catmull_rom"
    elif name == "furball":
        strands = hio.generate_furball()
        desc = "generate_furball(), bspline"
    elif name == "head":
        strands = hio.generate_head()
        desc = "generate_head(), bspline"
    elif name == "tiny":
        strands = hio.generate_furball(n_strands=100, segments_per_strand=3, seed=1, length=0.5, hair_radius=0.03)
        desc = "generate_furball(100 strands, hair_radius=0.03), bspline"
    else:
        raise BenchError(f"unknown scene {name!r}")
    seg = hairline.strands_to_segments(strands)
    segments = _f32(seg.segments)
    if np.any(segments[:, :, 3] < 0):
        # Embree's float4 vertices want radii >= 0; the conversions used here keep them so.
        raise BenchError(f"scene {name}: a converted control radius is negative")
    return segments, np.ascontiguousarray(seg.strand_of_segment, dtype=np.int32), desc


def camera_rays(segments, width: int, view, fov_deg: float = 40.0, tile: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Pinhole primary rays (width*width, 8) framing the scene's bounding sphere from direction
    view (hairline.camera.framing_rays), float32-representable, and each ray's (row, column)."""
    rays, pixel = camera.framing_rays(segments, view, width, width, fov_deg=fov_deg, tile=tile)
    rays[:, 0:7] = _f32(rays[:, 0:7])
    return rays, (pixel // width, pixel % width)


def shadow_rays(primary: np.ndarray, t: np.ndarray, light: np.ndarray, eps: float) -> np.ndarray:
    """From each primary hit point towards the light: unit directions, tmin = eps, tmax = the
    distance to the light (so the light itself is never hit)."""
    hit = np.isfinite(t)
    p = primary[hit, 0:3] + t[hit, None] * primary[hit, 4:7]
    p = _f32(p)
    d = light[None, :] - p
    dist = np.linalg.norm(d, axis=1)
    d = _f32(d / dist[:, None])
    rays = np.empty((p.shape[0], 8))
    rays[:, 0:3] = p
    rays[:, 3] = _f32(np.full(p.shape[0], eps))
    rays[:, 4:7] = d
    rays[:, 7] = _f32(dist)
    return rays


# --------------------------------------------------------------------------------------------- #
# running
# --------------------------------------------------------------------------------------------- #


def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _run(cmd, capture: bool):
    r = subprocess.run(cmd, stdout=subprocess.PIPE if capture else None, text=True)
    if r.returncode != 0:
        raise BenchError(f"{Path(cmd[0]).name} exited with status {r.returncode}")
    return r.stdout


def run_scene(exe: Path, name: str, width: int, threads: str, tmp: Path, args, out=None) -> dict:
    out = sys.stdout if out is None else out  # looked up at call time (tests redirect it)
    segments, strands, desc = scene_segments(name, getattr(args, "hair", None), getattr(args, "_src", None))
    view, light_dir = _VIEWS[name]
    rays, _ = camera_rays(segments, width, view)
    seg_p, str_p = tmp / f"{name}_segments.npy", tmp / f"{name}_strands.npy"
    np.save(seg_p, segments)
    np.save(str_p, strands)
    prim_p = tmp / f"{name}_primary.npy"
    np.save(prim_p, rays)
    sets = [("primary", prim_p)]
    if name in ("furball", "tiny"):
        # Shadow rays start on hairline's exact primary hit points (disc solid, open caps).
        hits_p = tmp / f"{name}_hits.npy"
        _run([str(exe), "--segments", str(seg_p), "--strands", str(str_p), "--rays", f"primary={prim_p}",
              "--hits-out", str(hits_p), "--threads", threads.split(",")[-1]], capture=True)
        hits = np.load(hits_p)
        centre, radius = camera.bounds(segments)
        light = centre + 4.0 * radius * camera.unit(light_dir)
        # tmin relative to the scene size (--shadow-eps of its bounding radius), not to a hair.
        sh = shadow_rays(rays, hits[:, 0], light, eps=args.shadow_eps * radius)
        if sh.shape[0]:
            sh_p = tmp / f"{name}_shadow.npy"
            np.save(sh_p, sh)
            sets.append(("shadow", sh_p))
    json_p = tmp / f"{name}.json"
    cmd = [str(exe), "--name", name, "--segments", str(seg_p), "--strands", str(str_p), "--threads", threads,
           "--json", str(json_p), "--min-time", str(args.min_time), "--max-passes", str(args.max_passes),
           "--max-classify", str(args.max_classify), "--all-rays", str(args.all_rays), "--dump", str(args.dump)]
    for label, p in sets:
        cmd += ["--rays", f"{label}={p}"]
    if args.embree_robust:
        cmd.append("--embree-robust")
    if args.embree_quality:
        cmd += ["--embree-quality", args.embree_quality]
    print(f"scene {name}: {desc}; {width}x{width} pinhole camera"
          + ("; shadow rays from the primary hits to a point light" if len(sets) > 1 else ""), file=out, flush=True)
    text = _run(cmd, capture=True)
    out.write(text)
    out.flush()
    result = json.loads(json_p.read_text())
    result["description"] = desc
    result["table"] = text
    return result


_LEGEND = """\
ratio = hairline/Embree (Mrays/s: above 1 = hairline faster; build ms, bytes: above 1 = hairline slower, larger).
Disagreements (hit vs miss, or first t further apart than 1e-4 r): N (hl a, em b, both c, neither d; em beyond
float e, at joints j): on a, b, c rays hairline, Embree or both are wrong, on d both are acceptable, judged by a
brute-force exact answer (every segment near the ray, hairline's per-segment solvers, strands merged) for the
radius scaled by 1 and 1 +- 1e-4 (SOLIDS.md); hairline round is judged against the round solid, Embree against
the disc. e: Embree still wrong with the radius band widened by 8 float ulps of the scene's largest coordinate;
j: Embree wrong where the exact first crossing is the face of an inner joint (float32 control points kink every
smooth joint by ~1e-6 rad, leaving a thin wedge between the two end discs that Embree does not report).
"[k checked]": a random sample of k was judged. Hit points off the surface: measured without any solver."""


def _parser():
    ap = argparse.ArgumentParser(prog="hairline bench scene", description=__doc__.split("\n\n")[0],
                                 epilog="ratios are hairline/Embree: above 1 means hairline is faster for Mrays/s and "
                                        "slower (or larger) for build ms and bytes.")
    ap.add_argument("--scene", default="all", choices=(*SCENES, *EXTRA_SCENES, "all"),
                    help="which scene (default all: straight, furball, head; tiny is for tests)")
    ap.add_argument("--threads", default="1,2", help="comma-separated thread counts (default 1,2)")
    ap.add_argument("--width", type=int, default=512, help="image width and height in rays (default 512)")
    ap.add_argument("--min-time", type=float, default=0.3, help="repeat a timed pass until this many seconds (default 0.3)")
    ap.add_argument("--max-passes", type=int, default=3, help="at most this many timed passes; the best counts (default 3)")
    ap.add_argument("--max-classify", type=int, default=4000,
                    help="judge at most this many disagreeing rays per kind by brute force (a random sample beyond)")
    ap.add_argument("--all-rays", type=int, default=65536,
                    help="all crossings trace an evenly spread subset of about this many rays per set (default 65536)")
    ap.add_argument("--shadow-eps", type=float, default=1e-5,
                    help="shadow rays' tmin, relative to the scene's bounding radius (default 1e-5)")
    ap.add_argument("--dump", type=int, default=0, metavar="N",
                    help="print up to N wrongly answered rays of each kind on stderr, in detail")
    ap.add_argument("--embree-robust", action="store_true", help="build Embree scenes with RTC_SCENE_FLAG_ROBUST")
    ap.add_argument("--embree-quality", choices=("low", "medium", "high"), default=None,
                    help="Embree build quality (default Embree's medium)")
    ap.add_argument("--hair", metavar="PATH", help="straight.hair (default: $HAIRLINE_DATA_DIR or shared/data)")
    ap.add_argument("--source-dir", metavar="DIR", help="hairline source tree (default: searched)")
    ap.add_argument("--build-dir", metavar="DIR", help="CMake build folder (default SRC/build-bench)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel build jobs (default 2)")
    ap.add_argument("--json", metavar="PATH", help="also write every number as JSON")
    return ap


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    try:
        threads = [int(t) for t in args.threads.split(",")]
        if not threads or min(threads) < 1:
            raise ValueError
    except ValueError:
        print(f"hairline bench scene: error: --threads wants positive integers like 1,2, got {args.threads!r}",
              file=sys.stderr)
        return 2
    if args.width < 1 or args.max_passes < 1 or args.min_time < 0 or args.all_rays < 1 or not args.shadow_eps > 0:
        print("hairline bench scene: error: --width, --max-passes and --all-rays must be >= 1, --min-time >= 0, "
              "--shadow-eps > 0", file=sys.stderr)
        return 2
    try:
        src = find_source_dir(args.source_dir) if not os.environ.get("HAIRLINE_BENCH_BINARY") else None
        args._src = src
        exe = build_binary(src, args.build_dir, args.jobs) if src else build_binary(Path("."))
        feat = features(exe)
        names = SCENES if args.scene == "all" else (args.scene,)
        print(f"hairline bench scene: {_cpu_model()}, {os.cpu_count()} logical CPUs; threads {args.threads}; "
              f"program flags {feat['flags'] or '?'}", flush=True)
        if feat["embree"] is None:
            msg = ("NOTE: Embree 3 was not found when the program was built (apt-get install libembree-dev, then "
                   "delete the build folder): hairline's own numbers only, no comparison.")
            print(msg, flush=True)
            print("hairline bench scene: " + msg, file=sys.stderr)
        else:
            print("Embree is the system's prebuilt library (its own runtime ISA dispatch); the solids compared: "
                  "hairline disc open = Embree's surface; hairline round is a different solid, shown against the "
                  "same Embree numbers.", flush=True)
            print(_LEGEND, flush=True)
        print(flush=True)
        results = []
        with tempfile.TemporaryDirectory(prefix="hairline-bench-") as tmp:
            for name in names:
                results.append(run_scene(exe, name, args.width, args.threads, Path(tmp), args))
                print(flush=True)
        if args.json:
            from .cli import _atomic_write

            doc = {"cpu": _cpu_model(), "flags": feat["flags"], "embree": feat["embree"], "scenes": results}
            _atomic_write(args.json, lambda f: f.write(json.dumps(doc, indent=1).encode()))
    except BenchError as e:
        print(f"hairline bench scene: error: {e}", file=sys.stderr)
        return 2
    return 0


# --------------------------------------------------------------------------------------------- #
# reading the printed tables back (for tests and scripts)
# --------------------------------------------------------------------------------------------- #


def parse_tables(text: str) -> dict:
    """{scene name: {row label: [cells...]}} from the Markdown tables the program prints; the
    first row of each table (its header) is stored under the key ''."""
    tables, current = {}, None
    for line in text.splitlines():
        if line.startswith("### "):
            current = line[4:].split(":", 1)[0]
            tables[current] = {}
        elif line.startswith("|") and current is not None:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if all(set(c) <= set("-:") for c in cells):
                continue
            tables[current][cells[0]] = cells[1:]
    return tables


def parse_tally(cell: str) -> dict:
    """'12 [5 checked] (hl 1, em 3, both 0, neither 1; em beyond float 2, at joints 1)' or '0' ->
    dict of ints (rays, checked, hl, em, both, neither, em_beyond_float, em_at_joints)."""
    import re

    if cell.strip() == "0":
        return dict(rays=0, checked=0, hl=0, em=0, both=0, neither=0, em_beyond_float=0, em_at_joints=0)
    m = re.fullmatch(r"(\d+)(?: \[(\d+) checked\])? \(hl (\d+), em (\d+), both (\d+), neither (\d+); "
                     r"em beyond float (\d+), at joints (\d+)\)", cell.strip())
    if not m:
        raise ValueError(f"not a disagreement cell: {cell!r}")
    rays = int(m.group(1))
    checked = int(m.group(2)) if m.group(2) else rays
    return dict(rays=rays, checked=checked, hl=int(m.group(3)), em=int(m.group(4)), both=int(m.group(5)),
                neither=int(m.group(6)), em_beyond_float=int(m.group(7)), em_at_joints=int(m.group(8)))
