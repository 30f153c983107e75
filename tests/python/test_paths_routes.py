"""Drivable distances, fields, driven paths and routes from Python, checked against the
CLI's `deltaseek paths` figures and against each other."""

import json
import math
import subprocess

import numpy as np
import pytest

import deltaseek


def find_key(node, key):
    if isinstance(node, dict):
        if key in node:
            return node
        node = list(node.values())
    if isinstance(node, list):
        for item in node:
            found = find_key(item, key)
            if found is not None:
                return found
    return None


def test_ratios_match_the_cli_paths_figures(engine, poses, cli):
    out = subprocess.run([cli, "paths", "--json", "--quiet"], check=True,
                         capture_output=True, text=True).stdout
    figures = find_key(json.loads(out), "ratio_mean")
    positions = poses.positions
    ratios, unreachable = [], 0
    for i in range(len(positions)):
        drivable = engine.distances(positions[i], positions[i + 1:])
        straight = np.hypot(*(positions[i + 1:] - positions[i]).T)
        unreachable += int(np.count_nonzero(np.isinf(drivable)))
        ratios.extend((drivable / straight)[np.isfinite(drivable) & (straight > 0)])
    ratios = np.array(ratios)
    assert len(ratios) == figures["pairs"]
    assert unreachable == figures["unreachable_pairs"]
    assert round(float(ratios.mean()), 4) == pytest.approx(figures["ratio_mean"], abs=1e-4)
    assert round(float(ratios.max()), 4) == pytest.approx(figures["ratio_max"], abs=1e-4)
    assert round(float(ratios.min()), 4) == pytest.approx(figures["ratio_min"], abs=1e-4)
    assert engine.grid.resolution == pytest.approx(figures["resolution"])
    assert engine.grid.inflation == pytest.approx(figures["inflation"], abs=1e-4)


def test_distances_are_symmetric_and_agree(engine, poses):
    positions = poses.positions
    a, b = positions[0], positions[-1]
    forward, backward = engine.distance(a, b), engine.distance(b, a)
    assert forward is not None and forward == backward
    assert forward >= math.hypot(*(b - a)) - 2 * engine.grid.resolution
    many = engine.distances(a, positions)
    assert many.shape == (len(positions),)
    for j in (0, 5, len(positions) - 1):
        single = engine.distance(a, positions[j])
        assert many[j] == (math.inf if single is None else single)
    assert many[0] == 0.0


def test_off_grid_points_give_none(engine):
    far = (1e4, 1e4)
    assert engine.distance(far, (6.4, 4.5)) is None
    assert engine.driven_path(far, (6.4, 4.5)) is None
    assert engine.distance_field(far) is None
    assert np.all(np.isinf(engine.distances(far, np.array([[6.4, 4.5], [5.0, 0.0]]))))


def test_distance_field_and_driven_path(engine, poses):
    a, b = poses.positions[0], poses.positions[-1]
    field = engine.distance_field(a)
    assert field.metres.shape == (field.rows, field.cols) == (engine.grid.rows, engine.grid.cols)
    np.testing.assert_array_equal(field.source, a)
    row, col = engine.grid.nearest_cell(b)
    path = engine.driven_path(a, b)
    assert path.length == engine.distance(a, b)
    assert not engine.grid.is_occupied(row, col)  # a candidate position: a free cell
    assert field.snap + field.metres[row, col] == pytest.approx(path.length, abs=1e-9)
    assert path.points.shape == (len(path.charged), 2)
    np.testing.assert_array_equal(path.points[0], a)
    np.testing.assert_array_equal(path.points[-1], b)
    assert np.all(np.diff(path.charged) >= 0) and path.charged[-1] == path.length
    assert abs(path.geometric_length() - path.length) <= path.unpaid_offsets + 1e-9
    occupied = engine.grid.occupied
    assert occupied.shape == field.metres.shape
    assert np.all(np.isinf(field.metres[occupied]))
    assert int(occupied.sum()) == engine.grid.occupied_count()


def test_plan_route_gives_stations(engine, poses):
    planned = engine.plan_route()
    stations = planned.route.stations
    assert planned.planner == "deviation-seeking"
    assert planned.configuration == deltaseek.Configuration.CHASSIS
    assert len(stations) > 0
    assert planned.route.budget_used <= engine.budget + 1e-9
    assert planned.station_xy.shape == (len(stations), 2)
    assert len(planned.legs) == len(stations)
    for station, xy, leg in zip(stations, planned.station_xy, planned.legs):
        np.testing.assert_array_equal(xy, poses.viewpoint_xy[station.viewpoint])
        assert leg.length == pytest.approx(station.step)
    assert sum(s.step for s in stations) == pytest.approx(planned.route.budget_used)


def test_plan_route_over_given_visibility_is_the_same_route(engine, poses):
    options = deltaseek.PlanOptions(configuration=deltaseek.Configuration.WRIST, budget=15.0)
    planned = engine.plan_route(options)
    visibility = engine.planner_visibility(deltaseek.Configuration.WRIST)
    assert visibility.ndim == 2 and visibility.shape[1] == len(poses.viewpoints)
    assert not visibility.flags.writeable
    again = engine.plan_route(visibility, poses.viewpoint_xy, options)
    assert [s.viewpoint for s in again.route.stations] == \
        [s.viewpoint for s in planned.route.stations]
    assert planned.route.budget_used <= 15.0 + 1e-9


def test_plan_route_errors(engine, poses):
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^planner: unknown 'foo' \(known: deviation-seeking, coverage, "
                             r"frontier, goal-directed\)$"):
        engine.plan_route(deltaseek.PlanOptions(planner="foo"))
    assert deltaseek.Engine.planners() == ["deviation-seeking", "coverage", "frontier",
                                           "goal-directed"]
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^no_such_parameter: not a parameter of the deviation-seeking "
                             r"planner$"):
        engine.plan_route(deltaseek.PlanOptions(parameters={"no_such_parameter": 1.0}))
    with pytest.raises(deltaseek.ArgumentError, match=r"^viewpoint_xy: shape \(3, 3\) is not \(N, 2\)$"):
        engine.plan_route(np.zeros((2, 3)), np.zeros((3, 3)))


def test_envelope_and_candidates(engine, poses):
    envelope = engine.envelope()
    assert envelope.far == engine.camera.far
    assert len(envelope.wrist) == len(engine.postures)
    assert envelope.wrist_reach == max(w.reach for w in envelope.wrist)
    assert envelope.numeric_max_error < 1e-3
    assert poses.base_poses.shape == (240, 3)
    assert poses.viewpoints.shape == (240 * len(engine.postures), 2)
    for v in (0, 7, len(poses.viewpoints) - 1):
        base, posture = poses.viewpoints[v]
        assert poses.column(deltaseek.Sensor.CHASSIS, v) == base
        column = poses.column(deltaseek.Sensor.WRIST, v)
        assert column == poses.wrist_column[v]
        if column >= 0:
            assert poses.wrist_base_pose[column] == base
            assert poses.wrist_posture[column] == posture
    np.testing.assert_array_equal(poses.start, poses.positions[poses.start_position])


@pytest.mark.parametrize("planner", ["deviation-seeking", "coverage", "frontier", "goal-directed"])
def test_every_planner_plans_within_budget(engine, poses, planner):
    planned = engine.plan_route(deltaseek.PlanOptions(planner=planner, budget=12.0))
    assert planned.planner == planner
    assert planned.status == deltaseek.PlanStatus.PLANNED
    assert planned.distance == deltaseek.TravelModel.GRID
    assert 0 < len(planned.route.stations) == len(planned.legs)
    assert planned.route.budget_used <= 12.0 + 1e-9
    assert isinstance(planned.info, dict)


def test_euclidean_travel_and_nothing_affordable(engine):
    planned = engine.plan_route(deltaseek.PlanOptions(distance=deltaseek.TravelModel.EUCLIDEAN))
    assert planned.distance == deltaseek.TravelModel.EUCLIDEAN
    assert planned.status == deltaseek.PlanStatus.PLANNED and planned.legs == []
    # Statuses, not errors: a start off the grid, and a budget too small for any site.
    off = engine.plan_route(deltaseek.PlanOptions(budget=0.01, start=(1e4, 1e4)))
    assert off.status == deltaseek.PlanStatus.START_UNREACHABLE and off.route.stations == []
    poor = engine.plan_route(deltaseek.PlanOptions(budget=0.01, start=(3.5, -5.0)))
    assert poor.status == deltaseek.PlanStatus.NOTHING_AFFORDABLE and poor.route.stations == []


def test_travel_costs_agree_with_distances(engine):
    costs = engine.travel_costs(deltaseek.TravelModel.GRID)
    assert costs.model == deltaseek.TravelModel.GRID
    assert costs.sites.shape == (costs.size, 2)
    row = costs.from_site(3)
    assert row.shape == (costs.size,) and not row.flags.writeable
    np.testing.assert_array_equal(row, engine.distances(costs.sites[3], costs.sites))
    np.testing.assert_array_equal(costs.from_point(costs.sites[3]), row)
    straight = engine.travel_costs(deltaseek.TravelModel.EUCLIDEAN).from_site(3)
    np.testing.assert_allclose(straight, np.hypot(*(costs.sites - costs.sites[3]).T))
    assert np.all(row >= straight - 2 * engine.grid.resolution)
    n = costs.size
    with pytest.raises(deltaseek.ArgumentError,
                       match=rf"^from_site: {n} is out of range \[0, {n}\)$"):
        costs.from_site(costs.size)
