"""Groups the Python tests for parallel runs (scripts/test runs two workers, pytest-xdist's
`--dist loadgroup`): each suite folder is one group and runs on one worker in file order, so a
folder's fixtures (session and module viewers, Chromium) start once and its figure numbers are
its own. The suites' figures never overlap (see DEVELOPERS.md), so two groups can run at once.
"""

import pytest


def pytest_collection_modifyitems(config, items):
    for item in items:
        rel = item.path.relative_to(config.rootpath).parts
        group = rel[0] if rel[0] != "tests" else "tests/" + rel[1]
        item.add_marker(pytest.mark.xdist_group(group))
