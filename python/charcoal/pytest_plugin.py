"""A pytest plugin for charcoal's golden-image tests: enable it with `pytest -p charcoal.pytest_plugin`, or
`pytest_plugins = ["charcoal.pytest_plugin"]` in a conftest.py.

Fixtures:
    charcoal_renderer   one charcoal.Renderer for the whole session (the device made once), with the
                        validation layers on when CHARCOAL_VALIDATE=1 (any message then fails the call)
    assert_matches_golden
                        charcoal.testing.assert_matches_golden, for tests that take it as a fixture
"""

import os

import pytest

import charcoal
from charcoal.testing import assert_matches_golden as _assert_matches_golden


@pytest.fixture(scope="session")
def charcoal_renderer():
    try:
        renderer = charcoal.Renderer(validation=os.environ.get("CHARCOAL_VALIDATE") == "1")
    except charcoal.NoDeviceError as e:
        pytest.skip(f"no Vulkan device: {e}")
    yield renderer
    renderer.close()


@pytest.fixture
def assert_matches_golden():
    return _assert_matches_golden
