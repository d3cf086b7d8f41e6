"""
Projections between texture layouts and the sphere of directions.

Each layout gives, per texel, a direction in the dome's local frame and the
exact solid angle the texel covers. Only the latlong layout is implemented;
the median cut runs on a latlong grid.
"""

from usdlightcut.core.projection.latlong import (
    block_sums,
    column_azimuths,
    direction_to_uv,
    row_polar_centres,
    row_block_sums,
    row_polar_edges,
    row_solid_angles,
    texel_directions,
    uv_to_direction,
)
from usdlightcut.core.projection.sphere import fibonacci_sphere

__all__ = [
    "block_sums",
    "column_azimuths",
    "fibonacci_sphere",
    "direction_to_uv",
    "row_polar_centres",
    "row_block_sums",
    "row_polar_edges",
    "row_solid_angles",
    "texel_directions",
    "uv_to_direction",
]
