"""gustlab: a fast multicopter flight simulator and wind-stability laboratory.

The configuration layer (``gustlab.config``) is pure Python; the engine binding
(``gustlab._core``) is imported only by the simulator layer, so configs load without it.
"""

from .config import Scenario, SimConfig, list_presets, load_preset, load_scenario, loads_scenario
from .errors import ConfigError, GustlabError, SimulationError

__version__ = "0.1.0"

__all__ = [
    "ConfigError", "GustlabError", "SimulationError", "Scenario", "SimConfig",
    "load_scenario", "loads_scenario", "load_preset", "list_presets", "__version__",
]
