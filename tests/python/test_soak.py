"""Soak test of the module's thread-safety (docs/python.md, "Threads and the GIL"): 8
Python threads drive ONE fresh Engine with 1,000 mixed calls each, and every result must
equal, exactly, the same call made serially on a second Engine (integer counts equal,
floats bit-equal, routes' stations equal). The Engine of the concurrent phase is fresh
and each thread's first call touches a lazy part (planner model, a route, the envelope,
a travel-cost row), all released by one barrier, so the lazy builds are first touched by
racing threads. tests/core/engine_soak_test.cpp is the same test in C++.

The mix, per 1,000 calls of a thread (thread t draws from random.Random(1000 + t)):
  score_changes, one pose ((4, 4) or (7,); link or optical frame)           150
  score_changes, 2-8 poses ((N, 4, 4), (N, 7) or flat with layout=; frames) 150
  score_elements, 1-3 elements x 1-4 poses                                  100
  distance                                                                   110
  distances, 1-16 targets                                                    100
  distance_field                                                              60
  driven_path                                                                100
  plan_route over the candidates (4 planners x 3 configurations x
    2 travel models; sometimes another start or budget)                       90
  plan_route over 3-8 given viewpoints and a given model                      20
  planner_visibility (3 configurations)                                       40
  envelope                                                                    30
  travel_costs (2 models): from_site, from_point                              50
Points come from one menu (the candidate positions and 24 seeded points of the grid's
extent, some off every free cell), so the distance fields kept stay few.
"""

import random
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import deltaseek
from conftest import matrices_to_quaternions

THREADS = 8
CALLS_PER_THREAD = 1000
CONFIGURATIONS = [
    deltaseek.Configuration.CHASSIS,
    deltaseek.Configuration.WRIST,
    deltaseek.Configuration.BOTH,
]
MODELS = [deltaseek.TravelModel.GRID, deltaseek.TravelModel.EUCLIDEAN]


def exact(value):
    """A comparable form of a result: floats by their bits (hex), arrays as uint8
    views of their bytes (kept as arrays, no copy; compared with same())."""
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return ("f", value.hex())
    if isinstance(value, np.ndarray):
        return ("a", value.dtype.str, value.shape, np.ascontiguousarray(value).view(np.uint8))
    if isinstance(value, (list, tuple)):
        return tuple(exact(v) for v in value)
    if isinstance(value, dict):
        return tuple((k, exact(v)) for k, v in sorted(value.items()))
    if hasattr(value, "name") and hasattr(value, "value"):  # a pybind11 enum
        return ("e", value.name)
    raise TypeError(f"no exact form for {type(value)}")


def same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (
            isinstance(a, np.ndarray)
            and isinstance(b, np.ndarray)
            and a.shape == b.shape
            and np.array_equal(a, b)
        )
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


def path_form(path):
    if path is None:
        return None
    return [path.points, path.charged, path.length, path.unpaid_offsets]


def route_form(planned):
    stations = [[s.viewpoint, s.step, s.cumulative, s.gain] for s in planned.route.stations]
    return [
        planned.planner,
        planned.configuration,
        planned.distance,
        planned.status,
        stations,
        planned.route.budget_used,
        list(planned.route.unreachable_viewpoints),
        planned.info,
        [path_form(leg) for leg in planned.legs],
        planned.station_xy,
    ]


def camera_form(c):
    return [c.name, c.height, c.pitch, c.tan_half, c.reach, c.numeric_reach]


def envelope_form(r):
    return [
        r.far,
        r.ceiling,
        camera_form(r.chassis),
        [camera_form(w) for w in r.wrist],
        r.wrist_reach,
        r.band,
        r.numeric_max_error,
        [[h.id, h.bottom, h.above_chassis] for h in r.height_changes],
    ]


def counts_form(counts):
    return [counts.visible, counts.total]


class Menu:
    def __init__(self, engine):
        pose_set = engine.candidate_poses()
        self.link = [pose_set.chassis, pose_set.wrist]
        self.optical = [
            pose_set.poses(deltaseek.Sensor.CHASSIS, frame="optical"),
            pose_set.poses(deltaseek.Sensor.WRIST, frame="optical"),
        ]
        grid = engine.grid
        rng = random.Random(7)
        width = grid.cols * grid.resolution
        height = grid.rows * grid.resolution
        extra = [
            grid.origin + np.array([-1.0 + (width + 2.0) * rng.random(),
                                    -1.0 + (height + 2.0) * rng.random()])
            for _ in range(24)
        ]
        self.points = [np.array(p) for p in pose_set.positions] + extra
        self.elements = list(engine.element_ids)
        self.sites = engine.travel_costs(deltaseek.TravelModel.GRID).size


def make_calls(menu, thread):
    """Thread `thread`'s calls: (description, function of an engine) pairs."""
    rng = random.Random(1000 + thread)

    def point():
        return rng.choice(menu.points)

    def frame():
        return rng.choice(["link", "optical"])

    def poses(count, fr):
        sensor = rng.randrange(2)
        table = menu.link[sensor] if fr == "link" else menu.optical[sensor]
        return np.stack([table[rng.randrange(len(table))] for _ in range(count)])

    def plan():
        options = deltaseek.PlanOptions(
            planner=rng.choice(deltaseek.Engine.planners()),
            configuration=rng.choice(CONFIGURATIONS),
            distance=rng.choice(MODELS),
        )
        if rng.randrange(4) == 0:
            options.start = point()
        if rng.randrange(4) == 0:
            options.budget = 10.0 + rng.randrange(40)
        return options

    def score_one():
        fr = frame()
        pose = poses(1, fr)
        if rng.randrange(2) == 0:
            pose = pose[0]
        else:
            pose = matrices_to_quaternions(pose)[0]
        return f"score_changes(1 pose {pose.shape}, {fr})", lambda e: counts_form(
            e.score_changes(pose, frame=fr))

    def score_batch():
        fr = frame()
        batch = poses(2 + rng.randrange(7), fr)
        kind = rng.randrange(3)
        if kind == 1:
            batch = matrices_to_quaternions(batch)
        if kind == 2:
            flat = matrices_to_quaternions(batch).ravel()
            layout = deltaseek.PoseLayout.POSITION_QUATERNION
            return f"score_changes({len(batch)} poses, flat, {fr})", lambda e: counts_form(
                e.score_changes(flat, layout=layout, frame=fr))
        return f"score_changes({batch.shape}, {fr})", lambda e: counts_form(
            e.score_changes(batch, frame=fr))

    def score_elements():
        ids = [rng.choice(menu.elements) for _ in range(1 + rng.randrange(3))]
        fr = frame()
        batch = poses(1 + rng.randrange(4), fr)
        return "score_elements", lambda e: counts_form(e.score_elements(ids, batch, frame=fr))

    def distance():
        a, b = point(), point()
        return "distance", lambda e: e.distance(a, b)

    def distances():
        a = point()
        to = np.stack([point() for _ in range(1 + rng.randrange(16))])
        return "distances", lambda e: e.distances(a, to)

    def distance_field():
        a = point()

        def run(e):
            field = e.distance_field(a)
            if field is None:
                return None
            return [field.origin, field.resolution, field.rows, field.cols, field.source,
                    field.snap, field.metres]

        return "distance_field", run

    def driven_path():
        a, b = point(), point()
        return "driven_path", lambda e: path_form(e.driven_path(a, b))

    def plan_route():
        options = plan()
        return (f"plan_route({options.planner}, {options.configuration.name}, "
                f"{options.distance.name})"), lambda e: route_form(e.plan_route(options))

    def plan_given():
        options = plan()
        options.start = None
        xy = np.stack([point() for _ in range(3 + rng.randrange(6))])
        visibility = np.array([[rng.randrange(1001) / 1000.0 for _ in range(len(xy))]
                               for _ in range(4)])
        return (f"plan_route({options.planner}) over {len(xy)} given viewpoints",
                lambda e: route_form(e.plan_route(visibility, xy, options)))

    def planner_visibility():
        configuration = rng.choice(CONFIGURATIONS)
        return f"planner_visibility({configuration.name})", lambda e: e.planner_visibility(
            configuration)

    def envelope():
        return "envelope", lambda e: envelope_form(e.envelope())

    def travel_costs():
        model = rng.choice(MODELS)
        if rng.randrange(2) == 0:
            site = rng.randrange(menu.sites)
            return f"travel_costs({model.name}).from_site", lambda e: e.travel_costs(
                model).from_site(site)
        xy = point()
        return f"travel_costs({model.name}).from_point", lambda e: e.travel_costs(
            model).from_point(xy)

    lazy = [planner_visibility, plan_route, envelope, travel_costs]
    mix = [(150, score_one), (150, score_batch), (100, score_elements), (110, distance),
           (100, distances), (60, distance_field), (100, driven_path), (90, plan_route),
           (20, plan_given), (40, planner_visibility), (30, envelope), (50, travel_costs)]
    total = sum(weight for weight, _ in mix)
    calls = [lazy[thread % 4]()]
    while len(calls) < CALLS_PER_THREAD:
        pick = rng.randrange(total)
        for weight, make in mix:
            if pick < weight:
                calls.append(make())
                break
            pick -= weight
    return calls


def outcome(run, engine):
    try:
        return exact(run(engine))
    except Exception as error:  # compared as well
        return ("raised", type(error).__name__, str(error))


def test_eight_threads_give_the_serial_results():
    serial = deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())
    menu = Menu(serial)
    calls = [make_calls(menu, t) for t in range(THREADS)]
    expected = [[outcome(run, serial) for _, run in calls[t]] for t in range(THREADS)]
    # The mix has only valid arguments: a serial error would make the soak test vacuous.
    raised = [(calls[t][i][0], e) for t in range(THREADS) for i, e in enumerate(expected[t])
              if isinstance(e, tuple) and e and e[0] == "raised"]
    assert not raised, f"serially: {raised[:3]}"

    engine = deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())
    start = threading.Barrier(THREADS)

    def work(t):
        start.wait()
        failures = []
        for i, (what, run) in enumerate(calls[t]):
            if not same(outcome(run, engine), expected[t][i]):
                failures.append(f"thread {t} call {i} {what}: differs from the serial result")
        return len(calls[t]), failures

    with ThreadPoolExecutor(max_workers=THREADS) as pool:
        results = list(pool.map(work, range(THREADS)))
    checked = sum(n for n, _ in results)
    failures = [f for _, fs in results for f in fs]
    assert checked == THREADS * CALLS_PER_THREAD
    assert not failures, f"{len(failures)} of {checked} calls differ, the first:\n" + "\n".join(
        failures[:10])
