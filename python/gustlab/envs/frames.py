"""Frame helpers of the environments, written once for two widths.

The functions take *columns*: each argument is either a Python float (one environment) or a
numpy array (N,) (one entry per environment), and use + − × only (the sines and cosines are
taken once per episode with :mod:`math`). Python floats and numpy float64 arrays round these
operations the same way (IEEE double), so one environment and row i of a vector of environments
compute the same bits, and a row's result never depends on the other rows.

Frames: W is the engine's world frame (z up). T is an episode's *task frame*: W turned by
``psi_rad`` about z. The environments randomise the wind direction by drawing ``psi_rad`` per
episode: the wind blows along fixed world directions, the task (start, target, waypoints) is laid
out in T, and the observation is expressed in T. Gravity and the ground plane are invariant under a
turn about z, so this is the same physics as a turned wind.
"""

from __future__ import annotations

import math
from typing import Any


def quat_wxyz_from_rpy(roll_rad: float, pitch_rad: float, yaw_rad: float) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z) of Z-Y-X intrinsic Euler angles (the engine's convention)."""
    cr, sr = math.cos(roll_rad / 2), math.sin(roll_rad / 2)
    cp, sp = math.cos(pitch_rad / 2), math.sin(pitch_rad / 2)
    cy, sy = math.cos(yaw_rad / 2), math.sin(yaw_rad / 2)
    return (
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    )


def turn_back(cos_psi: Any, sin_psi: Any, x: Any, y: Any) -> tuple[Any, Any]:
    """The x, y components of Rz(−ψ) v, world → task frame (z is unchanged)."""
    return cos_psi * x + sin_psi * y, cos_psi * y - sin_psi * x


def rotation_rows(w: Any, x: Any, y: Any, z: Any) -> tuple[Any, ...]:
    """The rotation matrix R_WB of a unit quaternion (w, x, y, z), row-major (9 entries)."""
    return (
        1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
    )


def rotation_in_task_frame(cos_psi: Any, sin_psi: Any, r_WB: tuple[Any, ...]) -> tuple[Any, ...]:
    """R_TB = Rz(−ψ) R_WB (row-major, 9 entries): rows 0 and 1 turned back, row 2 kept."""
    c, s = cos_psi, sin_psi
    return (
        c * r_WB[0] + s * r_WB[3], c * r_WB[1] + s * r_WB[4], c * r_WB[2] + s * r_WB[5],
        c * r_WB[3] - s * r_WB[0], c * r_WB[4] - s * r_WB[1], c * r_WB[5] - s * r_WB[2],
        r_WB[6], r_WB[7], r_WB[8],
    )
