"""Offscreen pictures: the rasterizer, PNG helpers, descriptor colours and ``vhks render``."""

from __future__ import annotations

import dataclasses
import io

import numpy as np
import pytest
import trimesh
from matplotlib.image import imread
from scipy.ndimage import binary_fill_holes

from vhks import DescribeConfig, describe
from vhks import render as render_module
from vhks.cli import main
from vhks.errors import ConfigError, MeshError
from vhks.render import descriptor_colors, render, save_png, thumbnail_png, to_png

from conftest import make_blob

BLUE, RED = (0.2, 0.3, 1.0), (1.0, 0.2, 0.2)


@pytest.fixture(scope="module")
def blob_description():
    blob = make_blob()
    return blob, describe(blob, DescribeConfig(target_voxels=1500))


def covered(image: np.ndarray) -> np.ndarray:
    return image[..., 3] > 0


def two_boxes(small_at_x: float) -> tuple[trimesh.Trimesh, np.ndarray]:
    """A big blue box and a small red one on the x axis, with per-vertex colours."""
    big = trimesh.creation.box(extents=(4.0, 4.0, 4.0))
    small = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    small.apply_translation([small_at_x, 0.0, 0.0])
    colors = np.vstack([np.tile(BLUE, (len(big.vertices), 1)), np.tile(RED, (8, 1))])
    return trimesh.util.concatenate([big, small]), colors


def test_png_decodes_with_the_requested_size(box_mesh, tmp_path):
    png = thumbnail_png(box_mesh, size=96)
    assert png.startswith(b"\x89PNG")
    assert imread(io.BytesIO(png)).shape == (96, 96, 4)
    save_png(render(box_mesh, 40), tmp_path / "box.png")
    assert imread(tmp_path / "box.png").shape == (40, 40, 4)


@pytest.mark.parametrize("channels", [3, 4])
def test_png_round_trips_every_pixel(channels):
    pixels = np.random.default_rng(3).integers(0, 256, (17, 29, channels), dtype=np.uint8)
    decoded = imread(io.BytesIO(to_png(pixels)))  # an independent decoder (Pillow)
    assert decoded.shape == pixels.shape
    assert np.array_equal(np.round(decoded * 255).astype(np.uint8), pixels)


@pytest.mark.parametrize("shape", [(4, 4), (4, 4, 2), (0, 4, 3)])
def test_png_refuses_what_is_not_an_image(shape):
    with pytest.raises(ConfigError, match="image"):
        to_png(np.zeros(shape, dtype=np.uint8))
    with pytest.raises(ConfigError, match="float64"):
        to_png(np.zeros((4, 4, 3)))


def test_picture_fills_the_frame_and_shows_shading(ball_mesh):
    image = render(ball_mesh, 128)
    assert image.shape == (128, 128, 4)
    assert image.dtype == np.uint8
    mask = covered(image)
    # a ball fitted with 5 % margins covers π·0.45² ≈ 64 % of the frame
    assert 0.55 < mask.mean() < 0.7
    assert image[mask, 0].astype(float).std() > 20
    assert np.all(image[~mask] == [255, 255, 255, 0])


def test_no_holes_inside_the_silhouette(ball_mesh):
    mask = covered(render(ball_mesh, 160, view=(-35, 110)))
    assert np.array_equal(mask, binary_fill_holes(mask))


def test_flat_sides_are_shaded_flat(box_mesh):
    image = render(box_mesh, 96)
    # three sides visible, each of one grey however it is cut into triangles
    assert len(np.unique(image[covered(image), :3], axis=0)) == 3


def test_different_shapes_give_different_pictures(box_mesh, blob_mesh):
    box, blob = render(box_mesh, 96).astype(float), render(blob_mesh, 96).astype(float)
    assert np.abs(box - blob).mean() > 20


def test_same_mesh_gives_identical_bytes(blob_mesh):
    assert to_png(render(blob_mesh, 96)) == to_png(render(make_blob(), 96))
    assert thumbnail_png(blob_mesh, 64) == thumbnail_png(blob_mesh, 64)


def test_scaled_and_moved_mesh_gives_the_same_picture(blob_mesh):
    moved = blob_mesh.copy()
    moved.apply_scale(37.0)
    moved.apply_translation([120.0, -8.0, 3.5])
    difference = np.abs(render(blob_mesh, 96).astype(int) - render(moved, 96).astype(int))
    assert difference.mean() < 0.5
    assert difference.max() <= 2 or (difference > 2).mean() < 0.002


def test_near_surface_hides_far_one():
    # looking along −x from +x: the small box at x = +3 is in front, at x = −3 behind
    for small_at_x, expected in ((3.0, RED), (-3.0, BLUE)):
        mesh, colors = two_boxes(small_at_x)
        image = render(mesh, 65, colors=colors, view=(0.0, 0.0))
        hue = image[32, 32, :3] / image[32, 32, :3].max()
        np.testing.assert_allclose(hue, np.array(expected) / max(expected), atol=0.02)


def test_batched_rasterization_matches_one_pass(blob_mesh, monkeypatch):
    whole = render(blob_mesh, 80)
    monkeypatch.setattr(render_module, "_BATCH_CANDIDATES", 300)
    np.testing.assert_array_equal(render(blob_mesh, 80), whole)


def test_supersampling_softens_edges_and_background_is_honoured(blob_mesh):
    alpha = render(blob_mesh, 64, supersampling=2)[..., 3]
    assert np.any((alpha > 0) & (alpha < 255))
    assert set(np.unique(render(blob_mesh, 64)[..., 3])) == {0, 255}
    opaque = render(blob_mesh, 64, background=(0.0, 0.0, 0.0))
    assert np.all(opaque[..., 3] == 255)
    assert np.all(opaque[0, 0] == [0, 0, 0, 255])


def test_bad_inputs_raise(box_mesh):
    with pytest.raises(ConfigError):
        render(box_mesh, 32, colors=np.zeros((3, 3)))
    with pytest.raises(ConfigError):
        render(box_mesh, 0)
    with pytest.raises(ConfigError):
        render(box_mesh, 32, view=(float("nan"), 0.0))
    with pytest.raises(MeshError):
        render(trimesh.Trimesh(np.zeros((3, 3)), np.zeros((0, 3), dtype=int)), 32)


def test_descriptor_colors_span_the_unit_cube(blob_description):
    blob, description = blob_description
    colors = descriptor_colors(blob, description)
    assert colors.shape == (len(blob.vertices), 3)
    assert colors.min() >= 0 and colors.max() <= 1
    assert np.all(colors.std(axis=0) > 0.1)


def test_descriptor_colors_are_decorrelated(blob_description):
    blob, description = blob_description
    colors = descriptor_colors(blob, description)
    raw = np.corrcoef(np.log(description.descriptor[:, :3]).T)
    shown = np.corrcoef(colors.T)
    assert np.min(np.abs(raw[np.triu_indices(3, 1)])) > 0.9  # neighbouring scales agree
    assert np.max(np.abs(shown[np.triu_indices(3, 1)])) < 0.5


def test_descriptor_colors_repeat_a_short_descriptor(blob_description):
    blob, description = blob_description
    single = dataclasses.replace(description, descriptor=description.descriptor[:, :1])
    colors = descriptor_colors(blob, single)
    np.testing.assert_array_equal(colors[:, 0], colors[:, 1])
    np.testing.assert_array_equal(colors[:, 0], colors[:, 2])


@pytest.fixture
def blob_file(tmp_path):
    path = tmp_path / "blob.ply"
    path.write_bytes(make_blob().export(file_type="ply"))
    return path


def test_cli_renders_a_png(blob_file, tmp_path, capsys):
    out = tmp_path / "blob.png"
    status = main(
        ["render", str(blob_file), "--out", str(out), "--size", "72", "--color", "normals"]
    )
    assert status == 0
    assert imread(out).shape == (72, 72, 4)
    assert (
        capsys.readouterr().out.strip()
        == f"72x72 PNG of 1280 faces (normals colours) written to {out}"
    )


def test_cli_colours_by_descriptor(blob_file, tmp_path):
    out = tmp_path / "blob.png"
    args = ["render", str(blob_file), "--out", str(out), "--size", "64", "--view", "10", "30"]
    assert main([*args, "--target-voxels", "1500", "--supersampling", "1"]) == 0
    image = (imread(out) * 255).round()
    # not the plain grey of --color normals: the channels differ somewhere
    assert np.abs(image[..., 0] - image[..., 2])[image[..., 3] > 0].max() > 10


def test_cli_reports_bad_input_with_status_2(blob_file, tmp_path, capsys):
    missing = main(["render", str(tmp_path / "none.ply"), "--out", str(tmp_path / "x.png")])
    unwritable = main(
        [
            "render",
            str(blob_file),
            "--out",
            str(tmp_path / "no" / "x.png"),
            "--color",
            "normals",
            "--size",
            "16",
        ]
    )
    assert (missing, unwritable) == (2, 2)
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 2
    assert all(line.startswith("vhks: error:") for line in errors)
