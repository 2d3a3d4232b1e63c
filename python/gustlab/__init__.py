"""gustlab: a fast multicopter flight simulator and wind-stability laboratory.

``gustlab.Simulator`` drives the Rust engine (``gustlab._core``); ``gustlab.config`` validates
scenarios (TOML files and presets) before anything runs.
"""

from .config import Scenario, SimConfig, list_presets, load_preset, load_scenario, loads_scenario
from .errors import ConfigError, GustlabError, RunInterrupted, SimulationError
from .results import RunResult
from .sim import Simulator

__version__ = "0.1.0"

__all__ = [
    "ConfigError", "GustlabError", "SimulationError", "RunInterrupted", "Scenario", "SimConfig",
    "load_scenario", "loads_scenario", "load_preset", "list_presets", "Simulator", "RunResult", "__version__",
]
