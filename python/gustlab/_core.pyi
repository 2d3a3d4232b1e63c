"""Type stub of the native engine binding (crates/gustlab-py). Use gustlab.Simulator instead."""

from typing import Any

import numpy as np
import numpy.typing as npt

class CoreConfigError(ValueError):
    """args = (field, message)."""

class Batch:
    """N vehicles sharing one configuration (resolved JSON of the SimConfig)."""

    def __init__(self, config_json: str, n: int, seed: int, first_run_index: int = 0, threads: int = 0) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def n_rotors(self) -> int: ...
    @property
    def dt_s(self) -> float: ...
    @property
    def time_s(self) -> float: ...
    @property
    def steps_per_control(self) -> int: ...
    def step(self, steps: int) -> None: ...
    def record(self, samples: int, steps_per_sample: int, full: bool) -> npt.NDArray[np.float64]:
        """Shape (N, samples, width): see channels(full)."""
    def channels(self, full: bool) -> list[str]: ...
    def state(self) -> dict[str, Any]: ...
    def set_control_json(self, control_json: str) -> None: ...
    def set_setpoints(self, a: npt.NDArray[np.float64]) -> None:
        """Shape (N, 4): x, y, z (m), yaw (rad)."""
    def set_manual(self, a: npt.NDArray[np.float64]) -> None:
        """Shape (N, 4): thrust 0..1, roll, pitch, yaw rate −1..1."""
    def set_rotor_speeds(self, rad_s: npt.NDArray[np.float64], servo_rad: npt.NDArray[np.float64] | None = None) -> None: ...
    def set_wrench(self, a: npt.NDArray[np.float64]) -> None:
        """Shape (N, 4): thrust (N, body z), torques (N·m, body)."""
    def clear_commands(self) -> None: ...
    def reset(self) -> None: ...
    def reset_vehicles(
        self,
        indices: npt.NDArray[np.uint64],
        seeds: npt.NDArray[np.uint64],
        run_indices: npt.NDArray[np.uint64],
        body: npt.NDArray[np.float64],
        setpoints: npt.NDArray[np.float64],
    ) -> None:
        """indices, seeds, run_indices (K,); body (K, 13): p_W, v_W, q_WB (w x y z), w_B; setpoints (K, 4)."""
    def kinematics(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.uint8]]:
        """(body (N, 13): p_W m, v_W m/s, q_WB w x y z, w_B rad/s; status (N,) uint8)."""
    def model_info(self) -> dict[str, Any]: ...

def default_config_json() -> str: ...
def validate_config_json(config_json: str) -> None: ...
