"""``hairline render``: a picture of a hair file, every pixel an exact first hit.

    hairline render SCENE -o OUT.png [--size W[xH]] [--solid round|disc] [--caps closed|open]
                    [--basis B] [--view X,Y,Z | --eye X,Y,Z --look-at X,Y,Z] [--up X,Y,Z]
                    [--fov DEG] [--light X,Y,Z] [--no-shadows] [--samples N] [--threads N]

Primary rays from a pinhole camera (hairline.camera) find their first crossing with the scene
(Scene.intersect); each hit is lit by one directional light with Kajiya and Kay's hair model
(diffuse by the sine between the hair's tangent and the light, a highlight where the light
reflects off the tangent towards the eye), the diffuse part shaped across the strand by the
exact normal, and shadowed by a second exact ray from the hit point towards the light. The
image is written as PNG (8-bit sRGB, through Pillow) or as .npy (float32 linear RGB, rows from
the top). Nothing is sampled along the hair: a pixel is hair exactly where its rays hit it.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from . import camera
from .cli import CliError, _atomic_write, _Parser, add_solid_options, check_solid_caps

# The look: a brown hair under a white key light with a dim ambient fill, on a dark background.
# Kajiya-Kay's highlight exponent 40 gives the narrow sheen of real hair; 0.3 keeps it below the
# diffuse colour's saturation on the brightest strands.
ALBEDO = (0.45, 0.30, 0.18)
BACKGROUND = (0.02, 0.02, 0.025)
AMBIENT = 0.12
SPECULAR = 0.3
SPECULAR_EXPONENT = 40.0
# The default camera looks at the scene from the front, a little from the right and above (z up,
# as HAIR files and hairline.io's generators have it), and the light comes from above the
# camera's left.
DEFAULT_VIEW = (0.3, -1.0, 0.4)
DEFAULT_FOV = 40.0
# Rays traced per call of the scene (a band of image rows): 2^20 rays keep the arrays of a band
# near 200 MB at most, and are enough to keep every core busy.
RAYS_PER_BAND = 1 << 20


def _tangents(curves: np.ndarray, segment: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Unit tangents p'(u) / |p'(u)| of the hit segments (0 where p'(u) vanishes)."""
    P = curves[segment, :, :3]
    a, b, c = P[:, 1] - P[:, 0], P[:, 2] - P[:, 1], P[:, 3] - P[:, 2]
    w = u[:, None]
    d = (1 - w) ** 2 * a + 2 * w * (1 - w) * b + w**2 * c
    n = np.linalg.norm(d, axis=1, keepdims=True)
    return np.divide(d, n, out=np.zeros_like(d), where=n > 0)


def shade(scene, rays: np.ndarray, light, shadows: bool = True, threads=None, curves=None) -> np.ndarray:
    """(M, 3) float64 linear RGB of each ray's first hit (BACKGROUND where it misses).

    light: direction towards the (directional) light. The shadow ray of a hit starts at the hit
    point with tmin = 0 (the scene does not report the surface it starts on) and runs towards the
    light; a hit whose normal faces away from the light is in its own strand's shadow. curves:
    scene.curves, where the caller has them already."""
    light = camera.unit(np.asarray(light, dtype=np.float64))
    hits = scene.intersect(rays, threads=threads)
    out = np.empty((len(rays), 3))
    out[:] = BACKGROUND
    hit = np.isfinite(hits.t)
    if not hit.any():
        return out
    d = rays[hit, 4:7] / np.linalg.norm(rays[hit, 4:7], axis=1, keepdims=True)
    p = rays[hit, 0:3] + hits.t[hit, None] * rays[hit, 4:7]
    n = hits.normal[hit]
    # scene.curves copies the scene's segments: a caller shading many batches passes them once.
    tangent = _tangents(scene.curves if curves is None else curves, hits.segment[hit], hits.u[hit])
    view = -d
    tl, tv = tangent @ light, np.sum(tangent * view, axis=1)
    sin_tl = np.sqrt(np.clip(1.0 - tl * tl, 0.0, 1.0))
    sin_tv = np.sqrt(np.clip(1.0 - tv * tv, 0.0, 1.0))
    nl = n @ light
    # Kajiya-Kay: diffuse sin(T, L); the diffuse part also falls off across the strand with the
    # exact normal (a wrapped n . l), so that thick strands look round. The highlight is the cone
    # of mirror directions about T, those with R . T = -L . T: cos(angle of V to it) =
    # sin(T, L) sin(T, V) - (T . L)(T . V).
    diffuse = sin_tl * np.clip(0.3 + 0.7 * nl, 0.0, 1.0)
    specular = np.clip(sin_tl * sin_tv - tl * tv, 0.0, 1.0) ** SPECULAR_EXPONENT
    lit = nl > 0.0
    if shadows and lit.any():
        sr = np.empty((int(lit.sum()), 8))
        sr[:, 0:3] = p[lit]
        sr[:, 3] = 0.0
        sr[:, 4:7] = light
        sr[:, 7] = np.inf
        blocked = np.isfinite(scene.intersect(sr, threads=threads).t)
        lit[np.flatnonzero(lit)[blocked]] = False
    albedo = np.asarray(ALBEDO)
    colour = AMBIENT * albedo[None, :] + lit[:, None] * (diffuse[:, None] * albedo[None, :] + SPECULAR * specular[:, None])
    out[hit] = colour
    return out


def render(scene, width: int = 512, height: int | None = None, view=DEFAULT_VIEW, eye=None, look_at=None, up=None,
           fov: float = DEFAULT_FOV, light=None, shadows: bool = True, samples: int = 1, threads=None) -> np.ndarray:
    """(height, width, 3) float32 linear RGB picture of scene (rows from the top).

    The camera looks from eye at look_at when both are given, else at the scene's bounding sphere
    from direction view, just holding it in the field of view fov (degrees, across the smaller
    side). light: direction towards the light (default: from above the camera's left). samples:
    n x n rays per pixel, averaged."""
    height = width if height is None else height
    curves = scene.curves
    if (eye is None) != (look_at is None):
        raise ValueError("give both eye and look_at, or neither (the camera then frames the scene from view)")
    if eye is None and len(curves) == 0:
        raise ValueError("the scene is empty: nothing to frame (give eye and look_at)")

    def rays_of(rows):
        if eye is not None:
            return camera.pinhole_rays(eye, look_at, width, height, fov_deg=fov, up=up, samples=samples, rows=rows)
        return camera.framing_rays(curves, view, width, height, fov_deg=fov, up=up, samples=samples, rows=rows)

    rays_of((0, 0))  # the camera's arguments checked before anything is traced
    if light is None:
        # Above and to the left of the camera, and a little behind it.
        fwd = camera.unit(np.subtract(look_at, eye)) if eye is not None else -camera.unit(view)
        right, upv = camera.image_axes(fwd, up)
        light = camera.unit(-0.6 * right + 0.8 * upv - 0.5 * fwd)
    img = np.empty((height * width, 3), dtype=np.float32)
    # A band of rows at a time, about RAYS_PER_BAND rays each, so that memory stays bounded.
    band = max(1, RAYS_PER_BAND // (width * samples * samples))
    for r0 in range(0, height, band):
        r1 = min(height, r0 + band)
        rays, pixel = rays_of((r0, r1))
        acc = np.zeros(((r1 - r0) * width, 3))
        np.add.at(acc, pixel - r0 * width, shade(scene, rays, light, shadows=shadows, threads=threads, curves=curves))
        img[r0 * width:r1 * width] = acc / (samples * samples)
    return img.reshape(height, width, 3)


def to_srgb8(img: np.ndarray) -> np.ndarray:
    """Linear RGB in [0, 1] to 8-bit sRGB (the standard transfer curve), clipped."""
    c = np.clip(np.asarray(img, dtype=np.float64), 0.0, 1.0)
    s = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1 / 2.4) - 0.055)
    return np.round(s * 255.0).astype(np.uint8)


# --------------------------------------------------------------------------------------------- #
# command line
# --------------------------------------------------------------------------------------------- #

_EPILOG = """\
SCENE is any hair file hairline.io.load reads, or builtin:head / builtin:furball (see 'hairline
trace --help'); --basis overrides the file's default curve basis where the format does not fix it.

The camera frames the scene's bounding sphere from --view (a direction from its centre towards
the eye; default 0.3,-1,0.4, z up) unless --eye and --look-at place it. --light is the direction
towards a directional light (default: above the camera's left). --samples N traces N x N rays
per pixel (anti-aliasing). Output by extension: .png (8-bit sRGB, needs Pillow: pip install
hairline[render]) or .npy (float32 linear RGB, height x width x 3, rows from the top).

Exit status 0 on success, 2 on any error (nothing is written then).
"""


def _vector(text: str) -> tuple[float, float, float]:
    try:
        v = tuple(float(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected three numbers X,Y,Z, got {text!r}") from None
    if len(v) != 3 or not all(np.isfinite(v)):
        raise argparse.ArgumentTypeError(f"expected three finite numbers X,Y,Z, got {text!r}")
    return v


def _size(text: str) -> tuple[int, int]:
    parts = text.lower().split("x")
    try:
        w, h = (int(parts[0]), int(parts[0])) if len(parts) == 1 else (int(parts[0]), int(parts[1]))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected W or WxH (pixels), got {text!r}") from None
    if len(parts) > 2 or not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"expected W or WxH with sides from 1 to 8192 pixels, got {text!r}")
    return w, h


def _parser() -> argparse.ArgumentParser:
    from .trace import SCENE_HELP, add_scene_options

    p = _Parser(
        prog="hairline render",
        description="Render a hair file: exact first hits, Kajiya-Kay shading, exact shadow rays.",
        epilog=_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scene", metavar="SCENE", help=SCENE_HELP)
    p.add_argument("-o", "--output", metavar="OUT.png", required=True, help="where to write the picture (.png or .npy)")
    p.add_argument("--size", type=_size, default=(512, 512), metavar="W[xH]", help="image size in pixels (default 512)")
    add_solid_options(p, caps_of="strand-end caps")
    add_scene_options(p)
    p.add_argument("--view", type=_vector, default=DEFAULT_VIEW, metavar="X,Y,Z",
                   help="direction from the scene's centre towards the camera (default 0.3,-1,0.4)")
    p.add_argument("--eye", type=_vector, default=None, metavar="X,Y,Z", help="camera position (with --look-at)")
    p.add_argument("--look-at", type=_vector, default=None, metavar="X,Y,Z", help="point the camera looks at (with --eye)")
    p.add_argument("--up", type=_vector, default=None, metavar="X,Y,Z", help="the image's up direction (default z)")
    p.add_argument("--fov", type=float, default=DEFAULT_FOV, metavar="DEG", help="field of view in degrees (default 40)")
    p.add_argument("--light", type=_vector, default=None, metavar="X,Y,Z", help="direction towards the light")
    p.add_argument("--no-shadows", action="store_true", help="light every hit (no shadow rays)")
    p.add_argument("--samples", type=int, default=1, metavar="N", help="N x N rays per pixel (default 1)")
    return p


def main(argv: list[str]) -> int:
    from .trace import check_threads, load_scene

    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:  # --help and usage errors: return the status instead
        return 0 if e.code is None else int(e.code)
    out = args.output
    kind = out.lower().rsplit(".", 1)[-1] if "." in out else ""
    if kind not in ("png", "npy"):
        raise CliError(f"{out}: the output must end in .png or .npy (-o)")
    check_solid_caps(args)
    check_threads(args)
    if not 1 <= args.samples <= 16:
        raise CliError(f"--samples must be from 1 to 16, got {args.samples}")
    if (args.eye is None) != (args.look_at is None):
        raise CliError("--eye and --look-at go together (or give neither: the camera frames the scene from --view)")
    if not 0.0 < args.fov < 180.0:
        raise CliError(f"--fov must lie strictly between 0 and 180 degrees, got {args.fov}")
    if args.light is not None and not np.linalg.norm(args.light) > 0.0:
        raise CliError("--light must be a non-zero direction")
    if not np.linalg.norm(args.view) > 0.0:
        raise CliError("--view must be a non-zero direction")
    image_module = None
    if kind == "png":
        try:
            from PIL import Image as image_module
        except ImportError:
            raise CliError(f"{out}: writing PNG needs Pillow (pip install 'hairline[render]'), or write .npy") from None

    t0 = time.perf_counter()
    scene = load_scene(args.scene, args.solid, args.caps, args.basis, args.threads)
    t1 = time.perf_counter()
    w, h = args.size
    try:
        img = render(scene, w, h, view=args.view, eye=args.eye, look_at=args.look_at, up=args.up, fov=args.fov,
                     light=args.light, shadows=not args.no_shadows, samples=args.samples, threads=args.threads)
    except ValueError as e:  # a degenerate camera (up along the view, eye at the target, empty scene)
        raise CliError(str(e)) from None
    t2 = time.perf_counter()
    if kind == "png":
        picture = image_module.fromarray(to_srgb8(img), mode="RGB")
        _atomic_write(out, lambda f: picture.save(f, format="PNG"))
    else:
        _atomic_write(out, lambda f: np.save(f, img))
    print(f"hairline render: {args.scene}: {scene.n_segments} segments, {scene.n_strands} strands, built in "
          f"{1e3 * (t1 - t0):.0f} ms; {w}x{h} pixels, {args.samples ** 2} rays each, rendered in "
          f"{1e3 * (t2 - t1):.0f} ms -> {out}", file=sys.stdout)
    return 0


__all__ = ["render", "shade", "to_srgb8", "main"]
