"""Frame helpers of the environments, written element-wise over N rows.

Every function works on arrays shaped (N, …) with plain element-wise numpy arithmetic (no matmul,
no einsum; the sines and cosines are taken once per episode with :mod:`math`): a row's result then depends on that row alone, whatever N, so one environment and
row i of a vector of environments compute the same bits.

Frames: W is the engine's world frame (z up). T is an episode's *task frame*: W turned by
``psi_rad`` about z. The environments randomise the wind direction by drawing ``psi_rad`` per
episode: the wind blows along fixed world directions, the task (start, target, waypoints) is laid
out in T, and the observation is expressed in T. Gravity and the ground plane are invariant under a
turn about z, so this is the same physics as a turned wind.
"""

from __future__ import annotations

import math

import numpy as np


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


def turn_z(cos_psi: np.ndarray, sin_psi: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Vectors (N, 3) turned by ψ about z, given cos ψ and sin ψ (N,): Rz(ψ) v. Pass −sin ψ to
    turn back (world → task frame)."""
    out = np.empty_like(v)
    out[:, 0] = cos_psi * v[:, 0] - sin_psi * v[:, 1]
    out[:, 1] = sin_psi * v[:, 0] + cos_psi * v[:, 1]
    out[:, 2] = v[:, 2]
    return out


def rotation_rows(q_wxyz: np.ndarray) -> np.ndarray:
    """Rotation matrices R_WB of unit quaternions (N, 4), flattened row-major to (N, 9)."""
    w, x, y, z = q_wxyz[:, 0], q_wxyz[:, 1], q_wxyz[:, 2], q_wxyz[:, 3]
    out = np.empty((q_wxyz.shape[0], 9))
    out[:, 0] = 1 - 2 * (y * y + z * z)
    out[:, 1] = 2 * (x * y - w * z)
    out[:, 2] = 2 * (x * z + w * y)
    out[:, 3] = 2 * (x * y + w * z)
    out[:, 4] = 1 - 2 * (x * x + z * z)
    out[:, 5] = 2 * (y * z - w * x)
    out[:, 6] = 2 * (x * z - w * y)
    out[:, 7] = 2 * (y * z + w * x)
    out[:, 8] = 1 - 2 * (x * x + y * y)
    return out


def rotation_in_task_frame(cos_psi: np.ndarray, sin_psi: np.ndarray, r_WB_rows: np.ndarray) -> np.ndarray:
    """R_TB = Rz(−ψ) R_WB for row-major (N, 9) matrices: rows 0 and 1 turned back, row 2 kept."""
    c, s = cos_psi[:, None], sin_psi[:, None]
    out = np.empty_like(r_WB_rows)
    row0, row1 = r_WB_rows[:, 0:3], r_WB_rows[:, 3:6]
    out[:, 0:3] = c * row0 + s * row1
    out[:, 3:6] = c * row1 - s * row0
    out[:, 6:9] = r_WB_rows[:, 6:9]
    return out
