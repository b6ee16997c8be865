"""Pinhole cameras for whole scenes: primary rays in the (M, 8) layout of every scene query.

Shared by `hairline render` and `hairline bench scene` (whose rays it makes bit for bit as before).
Rays go through pixel centres, or through an n x n grid of points inside each pixel for
anti-aliasing, with unit directions, tmin = 0 and tmax = inf; they come in tile x tile blocks
(neighbours together, which the scene's packets of 8 rays trace best) and `pixels` says which
pixel each ray belongs to.
"""

from __future__ import annotations

import numpy as np


def unit(v) -> np.ndarray:
    """v scaled to unit length along its last axis."""
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def bounds(segments) -> tuple[np.ndarray, float]:
    """Centre and radius of a sphere holding every control point grown by the largest radius
    (a segment lies in its control points' hull, its solid within its largest radius of it)."""
    segments = np.asarray(segments, dtype=np.float64)
    p = segments[:, :, :3].reshape(-1, 3)
    lo, hi = p.min(axis=0), p.max(axis=0)
    centre = 0.5 * (lo + hi)
    radius = float(np.linalg.norm(p - centre, axis=1).max() + segments[:, :, 3].max())
    return centre, radius


def image_axes(fwd: np.ndarray, up=None) -> tuple[np.ndarray, np.ndarray]:
    """right and up of the image plane for a camera looking along fwd; up None: world z, or world
    y where the camera looks nearly along z."""
    if up is None:
        up0 = np.array([0.0, 0.0, 1.0]) if abs(fwd[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    else:
        up0 = np.asarray(up, dtype=np.float64)
        if not (up0.shape == (3,) and np.all(np.isfinite(up0))):
            raise ValueError("the camera's up direction must be a finite 3-vector")
    right = np.cross(fwd, up0)
    if not np.linalg.norm(right) > 0.0:
        raise ValueError("the camera's up direction is parallel to its viewing direction")
    right = unit(right)
    return right, np.cross(right, fwd)


def pinhole_rays(eye, target, width: int, height: int | None = None, fov_deg: float = 40.0, up=None,
                 samples: int = 1, tile: int = 8, rows=None) -> tuple[np.ndarray, np.ndarray]:
    """Rays (width * height * samples^2, 8) of a pinhole camera at eye looking at target.

    fov_deg is the field of view across the smaller image side; up (default world z, or y for a
    camera looking nearly along z) fixes the image's vertical; samples = n puts n x n rays in each
    pixel, at the centres of an n x n grid of sub-pixels (1: the pixel centre). rows = (r0, r1):
    only the pixel rows r0 <= row < r1 (an image made a band at a time; default all). Returns the
    rays and, per ray, the flat pixel index (row * width + column) it belongs to."""
    eye = np.asarray(eye, dtype=np.float64)
    target = np.asarray(target, dtype=np.float64)
    if not (eye.shape == (3,) and target.shape == (3,) and np.all(np.isfinite(eye)) and np.all(np.isfinite(target))):
        raise ValueError("the camera's eye and target must be finite 3-vectors")
    if not np.linalg.norm(target - eye) > 0.0:
        raise ValueError("the camera's eye and target are the same point")
    _check_image(width, height, fov_deg, samples)
    return _rays(eye, unit(target - eye), width, height, fov_deg, up, samples, tile, rows)


def framing_rays(segments, view, width: int, height: int | None = None, fov_deg: float = 40.0, up=None,
                 samples: int = 1, tile: int = 8, rows=None) -> tuple[np.ndarray, np.ndarray]:
    """As pinhole_rays, for a camera that looks at the scene's bounding sphere (bounds) from
    direction `view` (from the sphere's centre towards the eye), just far enough for the sphere
    to fill the field of view across the smaller image side."""
    view = np.asarray(view, dtype=np.float64)
    if not (view.shape == (3,) and np.all(np.isfinite(view)) and np.linalg.norm(view) > 0.0):
        raise ValueError("the view direction must be a finite non-zero 3-vector")
    _check_image(width, height, fov_deg, samples)
    centre, radius = bounds(segments)
    back = unit(view)
    eye = centre + back * radius / np.sin(np.radians(fov_deg) / 2)
    return _rays(eye, -back, width, height, fov_deg, up, samples, tile, rows)


def _check_image(width, height, fov_deg, samples) -> None:
    height = width if height is None else height
    if not (width >= 1 and height >= 1 and samples >= 1):
        raise ValueError(f"the image needs width, height and samples >= 1 (got {width}, {height}, {samples})")
    if not (0.0 < fov_deg < 180.0):
        raise ValueError(f"the field of view must lie strictly between 0 and 180 degrees, got {fov_deg}")


def _rays(eye, fwd, width, height, fov_deg, up, samples, tile, rows):  # arguments checked by the callers
    height = width if height is None else height
    r0, r1 = (0, height) if rows is None else (int(rows[0]), int(rows[1]))
    if not 0 <= r0 <= r1 <= height:
        raise ValueError(f"rows must satisfy 0 <= r0 <= r1 <= height ({height}), got {rows}")
    right, upv = image_axes(fwd, up)
    half = np.tan(np.radians(fov_deg) / 2)
    side = min(width, height)
    ii, jj = np.meshgrid(np.arange(r0, r1), np.arange(width), indexing="ij")  # row, column
    # Tile order: tiles row-major, pixels row-major inside a tile.
    order = np.lexsort((jj.ravel() % tile, ii.ravel() % tile, jj.ravel() // tile, ii.ravel() // tile))
    ii, jj = ii.ravel()[order], jj.ravel()[order]
    pixel = ii * width + jj
    if samples > 1:  # the sub-pixels of a pixel next to each other
        off = (np.arange(samples) + 0.5) / samples
        sy, sx = np.meshgrid(off, off, indexing="ij")
        fx = (jj[:, None] + sx.ravel()[None, :]).ravel()
        fy = (ii[:, None] + sy.ravel()[None, :]).ravel()
        pixel = np.repeat(pixel, samples * samples)
    else:
        fx, fy = jj + 0.5, ii + 0.5
    # Written as the square image's (fx / width * 2 - 1) * half: width == side scales by exactly 1.
    x = (fx / width * 2 - 1) * (half * (width / side))
    y = (1 - fy / height * 2) * (half * (height / side))
    d = unit(fwd[None, :] + x[:, None] * right[None, :] + y[:, None] * upv[None, :])
    rays = np.empty((d.shape[0], 8))
    rays[:, 0:3] = eye
    rays[:, 3] = 0.0
    rays[:, 4:7] = d
    rays[:, 7] = np.inf
    return rays, pixel


__all__ = ["unit", "bounds", "image_axes", "pinhole_rays", "framing_rays"]
