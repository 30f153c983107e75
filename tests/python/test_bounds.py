"""E1: no index argument of the module reads outside its array. Every index-taking
method is called with -1, n and 2**31 for each of its index arguments and must raise
deltaseek.ArgumentError naming the argument, the value and the range (anything else,
a wrong result or a crash, fails). The methods are found by reading the module's
signatures, so a new index-taking method without a case here fails the test."""

import re
import subprocess
import sys

import numpy as np
import pytest

import deltaseek

# int parameters that are counts or sizes, not indices.
NOT_INDICES = {"threads", "yaws", "value", "cache_bytes"}
# Defined for every cell, inside the grid or not (documented): checked separately.
TOTAL = {("OccupancyGrid", "cell_centre"), ("OccupancyGrid", "is_occupied")}
BAD = (-1, "n", 2**31)


def index_methods():
    """(owner, method) -> the names of its int parameters, from pybind11's signatures."""
    found = {}
    owners = [("deltaseek", vars(deltaseek))] + [
        (name, vars(item)) for name, item in vars(deltaseek).items()
        if isinstance(item, type) and not name.startswith("_")]
    for owner, members in owners:
        for name, member in members.items():
            if name.startswith("_") or isinstance(member, property) or not callable(member):
                continue
            doc = getattr(member, "__doc__", "") or ""
            for line in doc.splitlines():
                if not re.match(rf"^(\d+\. )?{name}\(", line):
                    continue
                ints = set(re.findall(r"(\w+): int\b", line)) - NOT_INDICES
                if ints:
                    found.setdefault((owner, name), set()).update(ints)
    return found


@pytest.fixture(scope="module")
def cases(engine, poses):
    """(owner, method) -> [(argument, n, call(index))]: one entry per index argument."""
    counts = engine.score_changes(poses.chassis[:7])
    costs = engine.travel_costs(deltaseek.TravelModel.EUCLIDEAN)
    views = len(poses.viewpoints)
    chassis, wrist = deltaseek.Sensor.CHASSIS, deltaseek.Sensor.WRIST
    return {
        ("EvidenceCounts", "visibility"): [
            ("change", counts.changes, lambda i: counts.visibility(i, 0)),
            ("pose", counts.poses, lambda i: counts.visibility(0, i))],
        ("EvidenceCounts", "admissible"): [
            ("change", counts.changes, lambda i: counts.admissible(i, 0)),
            ("pose", counts.poses, lambda i: counts.admissible(0, i))],
        ("PoseSet", "column"): [
            ("viewpoint", views, lambda i: poses.column(chassis, i)),
            ("viewpoint", views, lambda i: poses.column(wrist, i))],
        ("TravelCosts", "from_site"): [
            ("from_site", costs.size, lambda i: costs.from_site(i))],
    }


def test_every_index_taking_method_has_a_case(cases):
    found = index_methods()
    assert ("EvidenceCounts", "visibility") in found  # the scan reads the signatures
    covered = {key: {argument for argument, _, _ in calls} for key, calls in cases.items()}
    expected = dict(covered)
    for key in TOTAL:
        expected[key] = found.get(key, set())
    assert {key: found[key] for key in found} == expected, \
        "an index-taking method without a bounds case in test_bounds.py"


def test_out_of_range_indices_raise_argument_error(cases):
    for (owner, method), calls in cases.items():
        for argument, n, call in calls:
            for bad in BAD:
                value = n if bad == "n" else bad
                try:
                    result = call(value)
                except deltaseek.ArgumentError as error:
                    assert str(error) == f"{argument}: {value} is out of range [0, {n})", \
                        f"{owner}.{method}"
                    assert error.argument == argument and error.index is None
                else:
                    pytest.fail(f"{owner}.{method}({argument}={value}) returned {result!r}")


def test_in_range_indices_still_work(engine, poses, cases):
    counts = engine.score_changes(poses.chassis[:7])
    assert counts.visibility(counts.changes - 1, counts.poses - 1) == \
        counts.visibility()[-1, -1]
    assert counts.admissible(counts.changes - 1, 0) == bool(counts.admissible()[-1, 0])
    last = len(poses.viewpoints) - 1
    assert poses.column(deltaseek.Sensor.CHASSIS, last) == poses.viewpoints[last, 0]
    assert poses.column(deltaseek.Sensor.WRIST, last) == poses.wrist_column[last]
    costs = engine.travel_costs(deltaseek.TravelModel.EUCLIDEAN)
    assert costs.from_site(costs.size - 1)[costs.size - 1] == 0.0
    for calls in cases.values():
        for _, n, call in calls:
            call(0)
            call(n - 1)


def test_grid_cells_outside_the_grid_are_defined(engine):
    grid = engine.grid
    for row, col in ((-1, 0), (grid.rows, 0), (0, grid.cols), (2**31, 2**31), (0, -2**31)):
        assert grid.is_occupied(row, col) is True
        np.testing.assert_allclose(grid.cell_centre(row, col),
                                   grid.origin + np.array([col, row]) * grid.resolution)
    assert grid.cell_centre(0, 0).tolist() == grid.origin.tolist()


def test_enum_values_out_of_range_raise(engine):
    # pybind11 enums take any int: Configuration(7) must not index past the end.
    with pytest.raises(deltaseek.ArgumentError, match=r"^configuration: 7 is not a Configuration"):
        engine.planner_visibility(deltaseek.Configuration(7))
    with pytest.raises(deltaseek.ArgumentError, match=r"^configuration: -1 is not"):
        engine.plan_route(deltaseek.PlanOptions(configuration=deltaseek.Configuration(-1)))
    with pytest.raises(deltaseek.ArgumentError, match=r"^model: 5 is not a TravelModel"):
        engine.travel_costs(deltaseek.TravelModel(5))


def test_the_reviewed_segfault_is_an_error_in_a_fresh_interpreter():
    # user-trial E1: this killed the interpreter with SIGSEGV (rc 139).
    code = ("import deltaseek as d\n"
            "e = d.Engine.from_scene_folder(d.default_scene_dir())\n"
            "k = e.score_changes(e.candidate_poses().chassis)\n"
            "try:\n    k.visibility(0, 99999)\n"
            "except d.ArgumentError as error:\n    print(error)\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout == "pose: 99999 is out of range [0, 240)\n"
