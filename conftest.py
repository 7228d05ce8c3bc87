"""Groups the Python tests for parallel runs (scripts/test runs two workers, pytest-xdist's
`--dist loadgroup`): a group runs on one worker in file order. Each file is a group, except the
client's suite (python-client/tests), whose modules take turns on figure 71. No two groups use
one figure number (see DEVELOPERS.md), so any two can run at once.
"""

import pytest


def pytest_collection_modifyitems(config, items):
    for item in items:
        rel = item.path.relative_to(config.rootpath)
        group = "python-client" if rel.parts[0] == "python-client" else rel.as_posix()
        item.add_marker(pytest.mark.xdist_group(group))
