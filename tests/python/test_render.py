"""Tests for hairline.camera and hairline render: coverage against brute force, shadows by
construction, the command line's outputs and errors."""

from __future__ import annotations

import os
import sys

import numpy as np
import pytest

import hairline
from hairline import camera, cli
from hairline import io as hio
from hairline import render as hr
from shared_data import find_data, needs

DATA = find_data("curly_100.ply", "bangs_100.hair")
needs_data = needs(DATA)


def _small_fur():
    strands = hio.generate_furball(n_strands=80, segments_per_strand=3, seed=3, length=0.5, hair_radius=0.02, curl=0.3)
    return hairline.strands_to_segments(strands)


def _line(x0, x1, y, z, r):
    """A straight segment along x (control points evenly spaced), constant radius."""
    xs = np.linspace(x0, x1, 4)
    return np.array([[x, y, z, r] for x in xs])


# ---- camera ------------------------------------------------------------------------------------


def test_camera_rays_cover_every_pixel_and_frame_the_scene():
    seg = _small_fur().segments
    w, h, n = 24, 16, 3
    rays, pixel = camera.framing_rays(seg, (0.3, -1.0, 0.4), w, h, fov_deg=40.0, samples=n)
    assert rays.shape == (w * h * n * n, 8)
    assert np.array_equal(np.bincount(pixel, minlength=w * h), np.full(w * h, n * n))
    assert np.allclose(np.linalg.norm(rays[:, 4:7], axis=1), 1.0)
    assert np.all(rays[:, 3] == 0.0) and np.all(np.isinf(rays[:, 7]))
    # The bounding sphere is held: every control point lies in front of the eye, inside the
    # field of view across the smaller side (the angle to the axis at most half of it).
    centre, radius = camera.bounds(seg)
    eye = rays[0, 0:3]
    axis = camera.unit(centre - eye)
    to_p = camera.unit(seg[:, :, :3].reshape(-1, 3) - eye)
    assert np.degrees(np.arccos(np.clip(to_p @ axis, -1, 1))).max() <= 20.0 + 1e-9
    assert np.isclose(np.linalg.norm(centre - eye), radius / np.sin(np.radians(20.0)))


def test_pinhole_rays_look_at_the_target_and_keep_the_image_upright():
    rays, pixel = camera.pinhole_rays((0.0, -10.0, 0.0), (0.0, 0.0, 0.0), 5, 5, fov_deg=30.0, up=(0.0, 0.0, 1.0))
    centre = rays[pixel == 2 * 5 + 2][0]
    assert np.allclose(centre[4:7], (0.0, 1.0, 0.0))
    top, bottom = rays[pixel == 2][0], rays[pixel == 4 * 5 + 2][0]
    assert top[6] > 0.0 > bottom[6]  # row 0 is the top of the picture
    left, right = rays[pixel == 2 * 5][0], rays[pixel == 2 * 5 + 4][0]
    assert left[4] < 0.0 < right[4]  # looking along +y with z up, +x is to the right


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(eye=(0, 0, 0), target=(0, 0, 0)), "same point"),
        (dict(eye=(0, 0, 0), target=(0, 1, 0), up=(0, 2, 0)), "parallel"),
        (dict(eye=(0, 0, np.nan), target=(0, 1, 0)), "finite"),
        (dict(eye=(0, 0, 0), target=(0, 1, 0), fov_deg=180.0), "field of view"),
        (dict(eye=(0, 0, 0), target=(0, 1, 0), samples=0), "samples"),
    ],
)
def test_degenerate_cameras_are_refused(kwargs, message):
    eye, target = kwargs.pop("eye"), kwargs.pop("target")
    with pytest.raises(ValueError, match=message):
        camera.pinhole_rays(eye, target, 4, 4, **kwargs)


# ---- what the picture shows ----------------------------------------------------------------


@pytest.mark.parametrize("solid, caps", [("round", "closed"), ("disc", "open")])
def test_hair_pixels_are_exactly_the_rays_that_hit(solid, caps):
    seg = _small_fur()
    scene = hairline.Scene(seg.segments, solid=solid, caps=caps, strand=seg.strand_of_segment)
    w, h = 40, 30
    img = hr.render(scene, w, h, view=(0.3, -1.0, 0.4))
    rays, pixel = camera.framing_rays(scene.curves, (0.3, -1.0, 0.4), w, h)
    # The brute-force answer (every segment solved, no BVH) decides which pixels are hair.
    hit = np.zeros(w * h, bool)
    hit[pixel] = np.isfinite(scene.intersect(rays, reference=True).t)
    background = np.all(img.reshape(-1, 3) == np.float32(hr.BACKGROUND), axis=1)
    assert hit.any() and (~hit).any()
    assert np.array_equal(background, ~hit)


def test_a_strand_above_shadows_the_one_below():
    lower, upper = _line(-1, 1, 0.0, 0.0, 0.1), _line(-1, 1, 0.0, 0.5, 0.1)
    light = (0.0, 0.0, 1.0)
    ray = np.array([[0.0, -5.0, 0.05, 0.0, 0.0, 1.0, 0.0, np.inf],    # the lower strand's upper half
                    [0.0, -5.0, -0.05, 0.0, 0.0, 1.0, 0.0, np.inf],   # its lower half, facing away
                    [0.0, -5.0, 0.55, 0.0, 0.0, 1.0, 0.0, np.inf]])   # the upper strand, lit
    both = hairline.Scene(np.stack([lower, upper]), strand=np.array([0, 1]))
    alone = hairline.Scene(lower[None])
    ambient = hr.AMBIENT * np.asarray(hr.ALBEDO)
    shaded = hr.shade(both, ray, light)
    assert np.allclose(shaded[0], ambient) and np.allclose(shaded[1], ambient)
    assert np.all(shaded[2] > ambient + 0.1)
    # Without the upper strand (or without shadow rays) the first point is lit: Kajiya-Kay's
    # diffuse sin(T, L) = 1 here, shaped by the wrapped n . l of the exact normal (n_z = 1/2), and
    # the full highlight (T is normal to both L and the view: cos = T.L T.V + sin sin = 1).
    lit = hr.shade(alone, ray[:1], light)[0]
    expect = ambient + (0.3 + 0.7 * 0.5) * np.asarray(hr.ALBEDO) + hr.SPECULAR
    assert np.allclose(lit, expect, atol=1e-12)
    assert np.allclose(hr.shade(both, ray[:1], light, shadows=False)[0], expect, atol=1e-12)
    # The point facing away from the light stays dark either way.
    assert np.allclose(hr.shade(alone, ray[1:2], light)[0], ambient)


def test_the_highlight_is_the_mirror_cone_about_the_tangent():
    strand = hairline.Scene(_line(-1, 1, 0.0, 0.0, 0.1)[None])  # along x, its top at z = 0.1
    d = np.array([1.0, 0.0, -1.0]) / np.sqrt(2.0)  # down onto the top, towards +x
    o = np.array([0.0, 0.0, 0.1]) - 10.0 * d
    ray = np.array([[*o, 0.0, *d, np.inf]])
    albedo, ambient = np.asarray(hr.ALBEDO), hr.AMBIENT * np.asarray(hr.ALBEDO)
    # Light from up and +x: it reflects off the top towards the eye (up and -x): the full
    # highlight. T.L = 1/sqrt 2, n.l = 1/sqrt 2.
    diffuse = np.sqrt(0.5) * (0.3 + 0.7 * np.sqrt(0.5))
    mirror = hr.shade(strand, ray, (1.0, 0.0, 1.0))[0]
    assert np.allclose(mirror, ambient + diffuse * albedo + hr.SPECULAR, atol=1e-9)
    # Light from up and -x (towards the eye's side): the same diffuse, no highlight.
    back = hr.shade(strand, ray, (-1.0, 0.0, 1.0))[0]
    assert np.allclose(back, ambient + diffuse * albedo, atol=1e-9)


def test_render_does_not_depend_on_threads_and_averages_its_samples():
    seg = _small_fur()
    scene = hairline.Scene(seg.segments, strand=seg.strand_of_segment)
    a = hr.render(scene, 20, 12, samples=2, threads=1)
    b = hr.render(scene, 20, 12, samples=2, threads=2)
    assert a.dtype == np.float32 and a.shape == (12, 20, 3)
    assert np.array_equal(a, b)
    # A pixel's value is the mean of its sub-pixel rays' colours.
    light = (1.0, -0.5, 1.0)
    rays, pixel = camera.framing_rays(scene.curves, hr.DEFAULT_VIEW, 20, 12, samples=2)
    colour = hr.shade(scene, rays, light)
    mean = np.stack([np.bincount(pixel, weights=colour[:, k], minlength=240) / 4 for k in range(3)], axis=1)
    assert np.allclose(hr.render(scene, 20, 12, samples=2, light=light).reshape(-1, 3), mean, rtol=1e-6, atol=1e-7)
    assert not np.array_equal(hr.render(scene, 20, 12, samples=1), a)  # the sub-pixels see other parts


def test_bands_of_rows_make_the_same_picture(monkeypatch):
    seg = _small_fur()
    scene = hairline.Scene(seg.segments, strand=seg.strand_of_segment)
    whole = hr.render(scene, 21, 13, samples=2)
    monkeypatch.setattr(hr, "RAYS_PER_BAND", 50)  # bands of one row (21 x 4 rays > 50)
    assert np.array_equal(hr.render(scene, 21, 13, samples=2), whole)
    monkeypatch.setattr(hr, "RAYS_PER_BAND", 3 * 21 * 4)  # bands of three rows, the last one short
    assert np.array_equal(hr.render(scene, 21, 13, samples=2), whole)
    rays, pixel = camera.framing_rays(scene.curves, hr.DEFAULT_VIEW, 21, 13, samples=2, rows=(3, 6))
    assert set(pixel // 21) == {3, 4, 5}
    with pytest.raises(ValueError, match="rows"):
        camera.framing_rays(scene.curves, hr.DEFAULT_VIEW, 21, 13, rows=(5, 14))


def test_srgb8_is_the_standard_curve():
    out = hr.to_srgb8(np.array([0.0, 0.0031308, 0.5, 1.0, 2.0, -1.0]))
    assert list(out) == [0, 10, 188, 255, 255, 0]  # 12.92 * 0.0031308 * 255 = 10.3


# ---- the command line ------------------------------------------------------------------------


def run(argv, capsys):
    status = cli.main(["render", *argv])
    return status, capsys.readouterr()


@needs_data
def test_cli_writes_png_of_a_real_file(tmp_path, capsys):
    Image = pytest.importorskip("PIL.Image")
    out = tmp_path / "curly.png"
    status, cap = run([str(DATA / "curly_100.ply"), "-o", str(out), "--size", "48x32", "--solid", "disc", "--caps", "open"], capsys)
    assert status == 0, cap.err
    assert "48x32 pixels" in cap.out
    with Image.open(out) as im:
        assert im.size == (48, 32) and im.mode == "RGB"
        pixels = np.asarray(im)
    assert (pixels != pixels[0, 0]).any()  # some hair in the picture
    assert os.listdir(tmp_path) == ["curly.png"]  # no temporary file left


@needs_data
def test_cli_npy_is_the_library_picture(tmp_path, capsys):
    out = tmp_path / "bangs.npy"
    args = ["--size", "30", "--view", "0,-1,0.2", "--light", "1,-1,1", "--samples", "2", "--threads", "1"]
    status, cap = run([str(DATA / "bangs_100.hair"), "-o", str(out), *args], capsys)
    assert status == 0, cap.err
    img = np.load(out)
    scene = hairline.Scene.load(DATA / "bangs_100.hair")
    expect = hr.render(scene, 30, view=(0, -1, 0.2), light=(1, -1, 1), samples=2, threads=1)
    assert img.dtype == np.float32 and np.array_equal(img, expect)


def test_cli_eye_and_look_at(tmp_path, capsys):
    path = tmp_path / "fur.npz"
    hio.save_npz(path, hio.generate_furball(n_strands=30, segments_per_strand=2, seed=1, length=0.5, hair_radius=0.03))
    out = tmp_path / "fur.npy"
    status, cap = run([str(path), "-o", str(out), "--size", "16", "--eye", "0,-6,0", "--look-at", "0,0,0", "--no-shadows"], capsys)
    assert status == 0, cap.err
    img = np.load(out)
    assert img.shape == (16, 16, 3)
    scene = hairline.Scene.load(path)
    assert np.array_equal(img, hr.render(scene, 16, eye=(0, -6, 0), look_at=(0, 0, 0), shadows=False))


@pytest.mark.parametrize(
    "extra, message",
    [
        (["-o", "{tmp}/x.jpg"], "must end in .png or .npy"),
        (["-o", "{tmp}/x.png", "--caps", "open"], "disc solid only"),
        (["-o", "{tmp}/x.png", "--eye", "0,0,5"], "--eye and --look-at go together"),
        (["-o", "{tmp}/x.png", "--samples", "0"], "--samples"),
        (["-o", "{tmp}/x.png", "--fov", "0"], "--fov"),
        (["-o", "{tmp}/x.png", "--light", "0,0,0"], "--light"),
        (["-o", "{tmp}/x.png", "--view", "0,0,1", "--up", "0,0,1"], "parallel"),
        (["-o", "{tmp}/x.png", "--eye", "0,0,0", "--look-at", "0,0,0"], "same point"),
        (["-o", "{tmp}/nowhere/x.png"], "does not exist"),
    ],
)
def test_cli_errors_name_the_argument_and_write_nothing(tmp_path, capsys, extra, message):
    path = tmp_path / "fur.npz"
    hio.save_npz(path, hio.generate_furball(n_strands=10, segments_per_strand=1, seed=2))
    argv = [str(path)] + [a.format(tmp=tmp_path) for a in extra] + ["--size", "8"]
    status, cap = run(argv, capsys)
    assert status == 2
    assert message in cap.err and cap.err.startswith("hairline render: error:")
    assert sorted(os.listdir(tmp_path)) == ["fur.npz"]


def test_cli_usage_errors_and_missing_files(tmp_path, capsys):
    status, cap = run([str(tmp_path / "missing.hair"), "-o", str(tmp_path / "x.npy")], capsys)
    assert status == 2 and "missing.hair: no such file" in cap.err
    for bad in (["--size", "0"], ["--size", "10x"], ["--view", "1,2"], ["--view", "a,b,c"]):
        status, cap = run([str(tmp_path / "missing.hair"), "-o", str(tmp_path / "x.npy"), *bad], capsys)
        assert status == 2 and "hairline render: error:" in cap.err
    broken = tmp_path / "broken.hair"
    broken.write_bytes(b"HAIR" + b"\x00" * 10)
    status, cap = run([str(broken), "-o", str(tmp_path / "x.npy")], capsys)
    assert status == 2 and "broken.hair" in cap.err
    assert sorted(os.listdir(tmp_path)) == ["broken.hair"]


def test_cli_builtin_scenes(tmp_path, capsys):
    out = tmp_path / "fur.npy"
    status, cap = run(["builtin:furball", "-o", str(out), "--size", "12", "--solid", "disc", "--caps", "open"], capsys)
    assert status == 0, cap.err
    assert "120000 segments" in cap.out
    scene = hairline.Scene.from_strands(hio.generate_furball(), solid="disc", caps="open")
    assert np.array_equal(np.load(out), hr.render(scene, 12))
    # trace takes the same names.
    rays = np.array([[0.0, -30.0, 0.0, 0.0, 0.0, 1.0, 0.0, np.inf], [0.0, -30.0, 0.0, 0.0, 0.0, -1.0, 0.0, np.inf]])
    np.save(tmp_path / "rays.npy", rays)
    status = cli.main(["trace", "builtin:head", str(tmp_path / "rays.npy"), "-o", str(tmp_path / "hits.npy")])
    cap = capsys.readouterr()
    assert status == 0, cap.err
    hits = np.load(tmp_path / "hits.npy")
    assert hits.shape == (2, 5) and hits[0, 4] == 1.0 and hits[1, 4] == 0.0  # into the head; away from it
    for bad, message in ((["builtin:cat"], "no such built-in scene (choose from builtin:head, builtin:furball)"),
                         (["builtin:head", "--basis", "linear"], "fixes its own basis")):
        status, cap = run([*bad[:1], "-o", str(tmp_path / "x.npy"), *bad[1:]], capsys)
        assert status == 2 and message in cap.err


def test_cli_png_without_pillow_says_so_and_keeps_the_old_file(tmp_path, capsys, monkeypatch):
    path = tmp_path / "fur.npz"
    hio.save_npz(path, hio.generate_furball(n_strands=10, segments_per_strand=1, seed=2))
    out = tmp_path / "old.png"
    out.write_bytes(b"keep me")
    monkeypatch.setitem(sys.modules, "PIL", None)  # import PIL raises ImportError
    status, cap = run([str(path), "-o", str(out), "--size", "8"], capsys)
    assert status == 2 and "Pillow" in cap.err
    assert out.read_bytes() == b"keep me"
