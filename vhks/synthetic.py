"""Shapes the package builds itself: articulated box figures, bumpy blobs, a bump and its dent.

They train the vocabulary that ships with the package (the third-party meshes of
the benchmarks may not be redistributed), and they serve as test solids.

A figure is a union of axis-aligned boxes that meet face to face: a torso, a
head, four limbs and an optional tail, with random proportions. Where two boxes
touch, their coincident faces are crossed twice at the same depth by every ray,
which leaves the parity of [`vhks.voxelize`][vhks.voxelize] unchanged — the union is exact
with no Boolean operation. A blob is a ball with smooth random radial bumps. A
bump and its dent (the paper's Section 6.1) are two surfaces isometric to each
other that bound different volumes.
"""

from __future__ import annotations

import numpy as np
import trimesh


def _box(lo: np.ndarray, hi: np.ndarray) -> trimesh.Trimesh:
    box = trimesh.creation.box(extents=hi - lo)
    return box.apply_translation((lo + hi) / 2)


def box_figure(rng: np.random.Generator) -> trimesh.Trimesh:
    """A random four-limbed figure of face-adjacent boxes, randomly rotated.

    Parameters
    ----------
    rng : np.random.Generator
        Source of the proportions and the rotation.

    Returns
    -------
    trimesh.Trimesh
        Closed union of 6–7 boxes (internal faces coincide pairwise).
    """
    length, width, height = rng.uniform([2.0, 0.6, 0.6], [4.0, 1.4, 1.4])
    torso_lo = np.array([-length / 2, -width / 2, 0.0])
    torso_hi = np.array([length / 2, width / 2, height])
    parts = [_box(torso_lo, torso_hi)]
    leg = rng.uniform(0.8, 2.5)
    thick = rng.uniform(0.15, 0.45) * min(width, height)
    for x in (torso_lo[0], torso_hi[0] - thick):
        for y in (torso_lo[1], torso_hi[1] - thick):
            lo = np.array([x, y, -leg])
            parts.append(_box(lo, lo + np.array([thick, thick, leg])))
    head = rng.uniform(0.4, 1.0) * np.array([1.0, width, height])
    head_lo = np.array([torso_hi[0], -head[1] / 2, height - head[2]])
    parts.append(_box(head_lo, head_lo + head))
    if rng.random() < 0.5:
        tail = rng.uniform([0.5, 0.1, 0.1], [2.0, 0.3, 0.3])
        tail_lo = np.array([torso_lo[0] - tail[0], -tail[1] / 2, height - tail[2]])
        parts.append(_box(tail_lo, tail_lo + tail))
    figure = trimesh.util.concatenate(parts)
    figure.apply_transform(trimesh.transformations.random_rotation_matrix(rng.random(3)))
    return figure


def blob(rng: np.random.Generator, subdivisions: int = 4) -> trimesh.Trimesh:
    """A ball with smooth random radial bumps (closed, star-shaped).

    Parameters
    ----------
    rng : np.random.Generator
        Source of the bumps.
    subdivisions : int
        Icosphere subdivisions.

    Returns
    -------
    trimesh.Trimesh
    """
    ball = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    directions = rng.normal(size=(4, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    amplitude = rng.uniform(0.05, 0.35, 4)
    sharpness = rng.uniform(1.0, 4.0, 4)
    cosines = ball.vertices @ directions.T
    radius = 1 + (amplitude * np.exp(sharpness * (cosines - 1))).sum(axis=1)
    return trimesh.Trimesh(ball.vertices * radius[:, None], ball.faces, process=False)


def bump_and_dent(
    cap_height: float = 0.35, rings: int = 48, sectors: int = 64
) -> tuple[trimesh.Trimesh, trimesh.Trimesh]:
    """A unit ball, and the same surface with a cap reflected through its base plane.

    The cap's boundary is a ring of the latitude-longitude mesh, so no triangle
    crosses the plane: every edge keeps its length and the two surfaces are
    exactly isometric, while the dent removes twice the cap's volume.

    Parameters
    ----------
    cap_height : float
        Height of the reflected cap (the plane is the ring nearest ``z = 1 - cap_height``).
    rings, sectors : int
        Latitude and longitude counts of the mesh.

    Returns
    -------
    bump, dent : trimesh.Trimesh
        Closed surfaces with the same faces and edge lengths.
    """
    bump = trimesh.creation.uv_sphere(radius=1.0, count=[rings, sectors])
    heights = np.unique(np.round(bump.vertices[:, 2], 12))
    plane = heights[np.argmin(np.abs(heights - (1 - cap_height)))]
    vertices = np.array(bump.vertices)
    cap = vertices[:, 2] > plane + 1e-9
    vertices[cap, 2] = 2 * plane - vertices[cap, 2]
    dent = trimesh.Trimesh(vertices, np.array(bump.faces), process=False)
    return bump, dent


def training_shapes(count: int = 24, seed: int = 0) -> list[trimesh.Trimesh]:
    """Alternating box figures and blobs for training a vocabulary.

    Parameters
    ----------
    count : int
        Number of shapes.
    seed : int
        Seed of the whole set.

    Returns
    -------
    list of trimesh.Trimesh
    """
    rng = np.random.default_rng(seed)
    return [box_figure(rng) if i % 2 == 0 else blob(rng) for i in range(count)]


def synthetic_vocabulary(
    count: int = 24,
    seed: int = 0,
    n_words: int = 64,
    samples_per_shape: int = 2000,
    config=None,
    surface: bool = False,
):
    """Train a vocabulary on synthetic shapes: the recipe of the shipped words.

    The shapes are those of [`training_shapes`][vhks.synthetic.training_shapes].

    Parameters
    ----------
    count : int
        Number of training shapes.
    seed : int
        Seed of the shapes, the samples and the k-means.
    n_words : int
        Vocabulary size.
    samples_per_shape : int
        Descriptors sampled from each shape (volume-proportional, or area-proportional
        with ``surface``).
    config : DescribeConfig, optional
        Descriptor settings; the defaults when omitted (the vocabulary only fits
        descriptors computed with the same settings).
    surface : bool
        Fit the words of the solid's boundary HKS
        ([`vhks.solid_surface.boundary_hks`][vhks.solid_surface.boundary_hks]) instead
        of the VHKS words.

    Returns
    -------
    Vocabulary
        Fitted.
    """
    from vhks.bof import Vocabulary, sample_descriptors
    from vhks.describe import DescribeConfig, describe
    from vhks.solid_surface import boundary_hks

    config = config or DescribeConfig()
    samples = []
    for i, shape in enumerate(training_shapes(count, seed)):
        description = describe(shape, config)
        local = boundary_hks(description) if surface else description
        sample = sample_descriptors(local.descriptor, local.weights, samples_per_shape, seed + i)
        samples.append(sample.descriptors)
    return Vocabulary(n_words=n_words, seed=seed).fit(np.concatenate(samples))
