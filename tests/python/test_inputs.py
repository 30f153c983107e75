"""E11: what the module accepts. Pose and point arrays must hold real numbers (any float
or integer dtype; bool, complex, object and str are refused, naming the dtype), a bad
argument is a short ArgumentError (never pybind11's TypeError that prints every
argument, whole arrays included), the errors print as deltaseek.*, and importing
without numpy says what to install."""

import os
import subprocess
import sys
import traceback

import numpy as np
import pytest

import deltaseek

SHORT = 200  # characters: an error that echoes an array is longer than this


@pytest.mark.parametrize("dtype", [np.complex128, np.complex64, np.bool_, object, np.str_])
def test_pose_arrays_of_other_dtypes_are_refused(engine, poses, dtype):
    bad = poses.chassis[:3].astype(dtype)
    name = np.dtype(dtype).name if dtype is not np.str_ else bad.dtype.name
    expected = f"poses: dtype {bad.dtype} is not a real number type (float64, float32 or integer)"
    for call in (lambda: engine.score_changes(bad),
                 lambda: engine.score_elements(engine.element_ids[:1], bad),
                 lambda: deltaseek.read_poses(bad), lambda: deltaseek.to_optical(bad)):
        with pytest.raises(deltaseek.ArgumentError) as error:
            call()
        assert str(error.value) == expected, name


def test_complex_identity_is_refused(engine):
    # user-trial E11: passed with only a ComplexWarning.
    with pytest.raises(deltaseek.ArgumentError, match=r"^poses: dtype complex128 "):
        engine.score_changes(np.eye(4, dtype=complex))
    with pytest.raises(deltaseek.ArgumentError, match=r"^poses: dtype bool "):
        engine.score_changes(np.eye(4, dtype=bool))


def test_real_dtypes_are_accepted(engine, poses):
    reference = engine.score_changes(poses.chassis[:4]).visible
    for dtype in (np.float32, np.float64, np.longdouble):
        counts = engine.score_changes(poses.chassis[:4].astype(dtype))
        assert counts.poses == 4
    np.testing.assert_array_equal(engine.score_changes(poses.chassis[:4].astype(np.float64)).visible,
                                  reference)
    # An integer pose (axis-aligned, whole metres) is converted exactly.
    pose = np.eye(4, dtype=np.int64)
    pose[:3, 3] = [1, 2, 1]
    np.testing.assert_array_equal(engine.score_changes(pose).visible,
                                  engine.score_changes(pose.astype(float)).visible)
    np.testing.assert_array_equal(engine.score_changes(pose.tolist()).visible,
                                  engine.score_changes(pose.astype(float)).visible)


def short_argument_error(call, pattern):
    with pytest.raises(deltaseek.ArgumentError, match=pattern) as error:
        call()
    assert len(str(error.value)) < SHORT, str(error.value)


def test_wrong_arguments_are_short_argument_errors(engine, poses):
    p = poses
    # user-trial E11: these printed pybind11's TypeError with the whole other array.
    short_argument_error(lambda: engine.distances(np.zeros(3), p.positions),
                         r"^from_xy: shape \(3,\) is not \(2,\)$")
    short_argument_error(lambda: engine.score_elements("wall_1", p.chassis),
                         r"^elements: a str, expected a sequence of ids")
    short_argument_error(lambda: engine.score_elements([1], p.chassis),
                         r"^elements\[0\]: a int, expected a str$")
    short_argument_error(lambda: engine.distance(np.zeros((2, 2)), p.positions[0]),
                         r"^from_xy: shape \(2, 2\) is not \(2,\)$")
    short_argument_error(lambda: engine.distance(p.positions[0], "here"),
                         r"^to_xy: dtype <U4 is not a real number type")
    short_argument_error(lambda: engine.distance_field([1.0, 2.0, 3.0]),
                         r"^from_xy: shape \(3,\) is not \(2,\)$")
    short_argument_error(lambda: engine.driven_path(None, p.positions[0]),
                         r"^from_xy: dtype object is not a real number type")
    short_argument_error(lambda: engine.score_changes(p.chassis, layout="matrix"),
                         r"^layout: a str, expected a PoseLayout or None$")
    short_argument_error(lambda: engine.score_changes([[1, 2], [3]]),
                         r"^poses: a list, not an array of numbers$")
    short_argument_error(lambda: engine.plan_route(p.chassis, p.viewpoint_xy),
                         r"^visibility: shape \(240, 4, 4\) is not \(rows, cols\)$")
    short_argument_error(lambda: engine.plan_route(options=p.chassis),
                         r"^options: a ndarray, expected a PlanOptions$")
    short_argument_error(lambda: engine.grid.nearest_cell(np.zeros(5)),
                         r"^xy: shape \(5,\) is not \(2,\)$")
    short_argument_error(
        lambda: engine.travel_costs(deltaseek.TravelModel.GRID).from_point(np.zeros(4)),
        r"^from_xy: shape \(4,\) is not \(2,\)$")
    short_argument_error(lambda: deltaseek.PlanOptions(start=np.zeros(3)),
                         r"^start: shape \(3,\) is not \(2,\)$")
    options = deltaseek.PlanOptions()
    options.start = [1.0, 2.0]
    assert options.start.tolist() == [1.0, 2.0]
    options.start = None
    assert options.start is None
    short_argument_error(lambda: setattr(options, "start", "x"), r"^start: dtype <U1")


def test_valid_point_arguments_still_work(engine, poses):
    start = poses.positions[0]
    assert engine.distance(start, start) == pytest.approx(0.0, abs=1e-9)
    assert engine.distance(tuple(start), list(poses.positions[1])) == \
        engine.distance(start, poses.positions[1])
    assert engine.distances(start, poses.positions[:3]).shape == (3,)
    assert engine.distance_field(start) is not None
    assert engine.driven_path(start, poses.positions[1]) is not None
    assert engine.score_elements(tuple(engine.element_ids[:2]), poses.chassis[:2]).changes == 2


def test_errors_print_as_deltaseek():
    assert deltaseek.ArgumentError.__module__ == "deltaseek"
    assert deltaseek.InputError.__module__ == "deltaseek"
    assert repr(deltaseek.ArgumentError) == "<class 'deltaseek.ArgumentError'>"
    assert deltaseek.EvidenceCounts.__module__ == "deltaseek"
    try:
        deltaseek.read_poses(np.zeros(3))
    except deltaseek.ArgumentError as error:
        text = "".join(traceback.format_exception_only(type(error), error))
    assert text.startswith("deltaseek.ArgumentError: poses: shape (3,) is not"), text


BLOCK_NUMPY = """
import sys
class BlockNumpy:
    def find_spec(self, name, path=None, target=None):
        if name == "numpy" or name.startswith("numpy."):
            raise ImportError("No module named 'numpy'", name=name)
        return None
sys.meta_path.insert(0, BlockNumpy())
"""


def test_import_without_numpy_says_what_to_install(tmp_path):
    (tmp_path / "sitecustomize.py").write_text(BLOCK_NUMPY)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    blocked = subprocess.run([sys.executable, "-c", "import numpy"], env=env,
                             capture_output=True, text=True)
    assert blocked.returncode != 0, "the blocker does not block numpy"
    run = subprocess.run([sys.executable, "-c", "import deltaseek"], env=env,
                         capture_output=True, text=True)
    assert run.returncode == 1
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("ImportError: deltaseek needs numpy (apt-get install python3-numpy)"), \
        run.stderr
