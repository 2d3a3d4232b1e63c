"""pytest set-up for the Python tests, independent of any pyproject: warnings are errors,
the package is imported from ``python/`` (src layout), hypothesis runs without deadlines."""

import sys
from pathlib import Path

from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT / "python") not in sys.path:
    sys.path.insert(0, str(ROOT / "python"))

settings.register_profile(
    "gustlab", deadline=None, max_examples=150, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("gustlab")


def pytest_configure(config):
    config.addinivalue_line("filterwarnings", "error")
    # hypothesis imports libcst to print a failure; libcst trips this third-party deprecation
    config.addinivalue_line("filterwarnings", "ignore:mypy_extensions.TypedDict is deprecated:DeprecationWarning")
