"""Scoring camera poses from Python: the paper's Hall B counts, both pose layouts, one
pose against a batch, errors that name the pose, and the GIL released."""

import threading

import numpy as np
import pytest

import deltaseek
from conftest import HALL_B_CHASSIS, matrices_to_quaternions


def test_hall_b_chassis_admissible_counts(engine, poses):
    assert poses.chassis.shape == (240, 4, 4)
    assert poses.chassis.dtype == np.float64 and poses.chassis.flags.c_contiguous
    counts = engine.score_changes(poses.chassis)
    assert (counts.changes, counts.poses) == (8, 240)
    assert counts.visible.shape == (8, 240) and counts.visible.dtype == np.int32
    assert counts.admissible().sum(axis=1).tolist() == HALL_B_CHASSIS
    assert len(engine.change_ids) == 8


def test_counts_are_consistent(engine, poses):
    counts = engine.score_changes(poses.chassis)
    visible, total = counts.visible, counts.total
    assert np.all((visible >= 0) & (visible <= total))
    with np.errstate(invalid="ignore", divide="ignore"):
        expected = np.where(total > 0, visible / np.where(total > 0, total, 1), 0.0)
    np.testing.assert_array_equal(counts.visibility(), expected)
    np.testing.assert_array_equal(counts.admissible(),
                                  (total > 0) & (20 * visible.astype(np.int64) >= total))
    assert counts.visibility(3, 7) == counts.visibility()[3, 7]
    assert counts.admissible(0, 5) == bool(counts.admissible()[0, 5])
    assert not counts.visible.flags.writeable


def test_quaternions_give_the_same_counts(engine, poses):
    matrices = engine.score_changes(poses.chassis)
    quaternions = engine.score_changes(matrices_to_quaternions(poses.chassis))
    assert quaternions.admissible().sum(axis=1).tolist() == HALL_B_CHASSIS
    np.testing.assert_array_equal(quaternions.total, matrices.total)
    # The rotation round trip may move a sample across an edge: at most 0.1 % differ.
    assert np.count_nonzero(quaternions.visible != matrices.visible) <= matrices.visible.size // 1000


def test_lists_and_float32_are_converted(engine, poses):
    batch = engine.score_changes(poses.chassis[:5])
    np.testing.assert_array_equal(engine.score_changes(poses.chassis[:5].tolist()).visible,
                                  batch.visible)
    strided = engine.score_changes(poses.chassis[::48])  # not contiguous: copied
    np.testing.assert_array_equal(strided.visible,
                                  engine.score_changes(poses.chassis).visible[:, ::48])


def test_single_pose_equals_its_batch_column(engine, poses):
    batch = engine.score_changes(poses.wrist)
    for column in (0, 17, len(poses.wrist) - 1):
        one = engine.score_changes(poses.wrist[column])
        assert (one.changes, one.poses) == (8, 1)
        np.testing.assert_array_equal(one.visible[:, 0], batch.visible[:, column])
        np.testing.assert_array_equal(one.total[:, 0], batch.total[:, column])
        seven = engine.score_changes(matrices_to_quaternions(poses.wrist[column:column + 1])[0])
        assert seven.poses == 1
        np.testing.assert_array_equal(seven.total[:, 0], batch.total[:, column])


def test_flat_array_with_explicit_layout(engine, poses):
    flat = np.ascontiguousarray(poses.chassis[:3]).reshape(-1)
    counts = engine.score_changes(flat, layout=deltaseek.PoseLayout.MATRIX_4X4)
    np.testing.assert_array_equal(counts.visible,
                                  engine.score_changes(poses.chassis[:3]).visible)
    assert deltaseek.values_per_pose(deltaseek.PoseLayout.MATRIX_4X4) == 16
    assert deltaseek.values_per_pose(deltaseek.PoseLayout.POSITION_QUATERNION) == 7


def test_non_finite_pose_names_its_index(engine, poses):
    bad = poses.chassis.copy()
    bad[17, 0, 3] = np.nan
    with pytest.raises(ValueError, match=r"^poses\[17\]: non-finite translation$") as error:
        engine.score_changes(bad)
    assert isinstance(error.value, deltaseek.ArgumentError)
    assert error.value.argument == "poses"
    assert error.value.index == 17


def test_bad_rotation_and_quaternion(engine, poses):
    bad = poses.chassis[:5].copy()
    bad[3, :3, :3] *= 1.02
    with pytest.raises(deltaseek.ArgumentError, match=r"^poses\[3\]: rotation is not orthonormal"):
        engine.score_changes(bad)
    quaternions = matrices_to_quaternions(poses.chassis[:5])
    quaternions[2, 3:] *= 1.1
    with pytest.raises(deltaseek.ArgumentError, match=r"^poses\[2\]: "):
        engine.score_changes(quaternions)


def test_bad_shapes(engine):
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^poses: shape \(3, 5\) is not \(N, 4, 4\), \(N, 7\), \(4, 4\) or \(7,\)$"):
        engine.score_changes(np.zeros((3, 5)))
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^poses: 30 values is not a whole number of 7-value poses$"):
        engine.score_changes(np.zeros(30), layout=deltaseek.PoseLayout.POSITION_QUATERNION)


def test_read_poses_normalises_quaternions(poses):
    quaternions = matrices_to_quaternions(poses.chassis[:4])
    np.testing.assert_allclose(deltaseek.read_poses(quaternions), poses.chassis[:4], atol=1e-12)
    with pytest.raises(deltaseek.ArgumentError, match=r"^cameras\[1\]: non-finite"):
        quaternions[1, 0] = np.inf
        deltaseek.read_poses(quaternions, argument="cameras")


def test_score_elements(engine, poses):
    ids = engine.element_ids[:3]
    counts = engine.score_elements(ids, poses.chassis)
    assert (counts.changes, counts.poses) == (3, 240)
    assert np.all(counts.total > 0)
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^elements\[1\]: no element 'wall_9' in the actual scene$"):
        engine.score_elements([ids[0], "wall_9"], poses.chassis)


def test_bad_scene_folder_is_an_input_error(tmp_path):
    missing = str(tmp_path / "nowhere")
    with pytest.raises(deltaseek.InputError, match=f"^{missing}: scene folder not found$") as error:
        deltaseek.Engine.from_scene_folder(missing)
    assert isinstance(error.value, ValueError)
    assert error.value.file == missing and error.value.line == 0


def test_two_threads_score_at_once(engine, poses):
    expected = engine.score_changes(poses.wrist).visible.copy()
    results = [None, None]
    start = threading.Barrier(2)

    def work(slot):
        start.wait()
        for _ in range(3):
            results[slot] = engine.score_changes(poses.wrist).visible.copy()

    threads = [threading.Thread(target=work, args=(slot,)) for slot in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=300)
    assert not any(thread.is_alive() for thread in threads)
    for result in results:
        np.testing.assert_array_equal(result, expected)
