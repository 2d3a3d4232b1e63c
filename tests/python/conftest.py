"""pytest set-up for the Python tests, independent of any pyproject: warnings are errors,
the package is imported from ``python/`` (src layout), hypothesis runs without deadlines."""

import sys
from pathlib import Path

import pytest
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


def _csp_safe_wait_for_function() -> None:
    """Let browser tests write ``page.wait_for_function("gustlab.state.t_s > 1")``.

    Playwright polls a predicate given as an expression string through ``eval`` inside the page,
    which the server's Content-Security-Policy forbids (no 'unsafe-eval'); a function is passed
    as a function. So an expression is wrapped in an arrow function here, once for every test.
    """
    import re

    from playwright.sync_api import Page

    is_function = re.compile(r"^\s*(async\s+)?(function\b|\([^()]*\)\s*=>|[A-Za-z_$][\w$]*\s*=>)")
    original = Page.wait_for_function

    def wait_for_function(self, expression, *args, **kwargs):
        if isinstance(expression, str) and not is_function.match(expression):
            expression = f"() => ({expression})"
        return original(self, expression, *args, **kwargs)

    Page.wait_for_function = wait_for_function


_csp_safe_wait_for_function()


# Shared by the browser and server test modules (a module may define its own, e.g. a server with a
# settings file): one Chromium and one server per module.
@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    from web_util import CHROMIUM_ARGS

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def base():
    """A real server on loopback (``server_util.running_server``) with no settings file."""
    from server_util import running_server

    with running_server() as url:
        yield url
