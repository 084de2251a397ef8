"""vhks: shape description and retrieval by volumetric heat kernel signatures.

The pipeline, one module per step::

    bytes ──mesh.load_mesh──▶ Trimesh ──voxelize──▶ Solid
          ──laplacian──▶ L ──spectrum──▶ Spectrum ──signatures──▶ descriptors

[`describe`][vhks.describe.describe] runs it with one frozen
[`DescribeConfig`][vhks.describe.DescribeConfig]; [`vhks.render`][vhks.render] draws meshes
offscreen (PNG thumbnails, descriptor colours).
"""

from vhks.describe import DescribeConfig, Description, describe
from vhks.errors import ConfigError, MeshError, VhksError
from vhks.mesh import SUPPORTED_FORMATS, MeshLimits, load_mesh

__version__ = "0.1.0"

__all__ = [
    "SUPPORTED_FORMATS",
    "ConfigError",
    "DescribeConfig",
    "Description",
    "MeshError",
    "MeshLimits",
    "VhksError",
    "__version__",
    "describe",
    "load_mesh",
]
