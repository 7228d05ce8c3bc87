"""The browser view's fixtures (browser_fixtures.py holds them and the helpers the tests use)."""

from browser_fixtures import browser, chromium_paths, viewer  # noqa: F401  (pytest fixtures)
