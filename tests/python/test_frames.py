"""E2: camera poses in the link frame (the default) or the optical frame (OpenCV,
Open3D, ROS *_optical_frame). The same poses in either frame give identical counts;
optical poses passed as link poses give other counts (the trap frame= closes)."""

import numpy as np
import pytest

import deltaseek
from conftest import HALL_B_CHASSIS, matrices_to_quaternions

# Worked out by hand (docs/frames.md): the optical x (right), y (down) and z (forward)
# axes in link coordinates (x forward, y left, z up) are -y, -z and +x.
LINK_FROM_OPTICAL = np.array([[0.0, 0.0, 1.0, 0.0],
                              [-1.0, 0.0, 0.0, 0.0],
                              [0.0, -1.0, 0.0, 0.0],
                              [0.0, 0.0, 0.0, 1.0]])


def test_link_from_optical_is_the_rep_103_rotation():
    np.testing.assert_array_equal(deltaseek.link_from_optical(), LINK_FROM_OPTICAL)
    optical = deltaseek.to_optical(np.eye(4))
    assert optical.shape == (4, 4)
    np.testing.assert_array_equal(optical[:3, 2], [1.0, 0.0, 0.0])  # looks along link +x
    np.testing.assert_array_equal(optical[:3, 0], [0.0, -1.0, 0.0])  # image right = -y
    np.testing.assert_array_equal(optical[:3, 1], [0.0, 0.0, -1.0])  # image down = -z


def test_conversions_are_exact_and_invert(poses):
    optical = deltaseek.to_optical(poses.chassis)
    assert optical.shape == poses.chassis.shape
    np.testing.assert_array_equal(optical, poses.chassis @ LINK_FROM_OPTICAL)
    np.testing.assert_array_equal(deltaseek.to_link(optical), poses.chassis)
    np.testing.assert_array_equal(poses.poses(deltaseek.Sensor.CHASSIS, frame="optical"), optical)
    np.testing.assert_array_equal(
        poses.poses(deltaseek.Sensor.WRIST, frame=deltaseek.CameraFrame.OPTICAL),
        deltaseek.to_optical(poses.wrist))
    np.testing.assert_array_equal(poses.poses(deltaseek.Sensor.WRIST), poses.wrist)
    quaternions = deltaseek.to_optical(matrices_to_quaternions(poses.chassis[:5]))
    assert quaternions.shape == (5, 7)
    np.testing.assert_allclose(deltaseek.read_poses(quaternions), optical[:5], atol=1e-12)


def test_the_same_poses_in_both_frames_give_identical_counts(engine, poses):
    link = engine.score_changes(poses.chassis)
    optical = engine.score_changes(poses.chassis @ LINK_FROM_OPTICAL, frame="optical")
    assert optical.admissible().sum(axis=1).tolist() == HALL_B_CHASSIS
    np.testing.assert_array_equal(optical.visible, link.visible)
    np.testing.assert_array_equal(optical.total, link.total)
    as_enum = engine.score_changes(deltaseek.to_optical(poses.wrist),
                                   frame=deltaseek.CameraFrame.OPTICAL)
    np.testing.assert_array_equal(as_enum.visible, engine.score_changes(poses.wrist).visible)
    quaternions = matrices_to_quaternions(poses.chassis @ LINK_FROM_OPTICAL)
    assert engine.score_changes(quaternions, frame="optical").admissible().sum(axis=1).tolist() \
        == HALL_B_CHASSIS
    ids = engine.element_ids[:2]
    np.testing.assert_array_equal(
        engine.score_elements(ids, poses.chassis @ LINK_FROM_OPTICAL, frame="optical").visible,
        engine.score_elements(ids, poses.chassis).visible)
    np.testing.assert_array_equal(
        deltaseek.read_poses(poses.chassis @ LINK_FROM_OPTICAL, frame="optical"), poses.chassis)


def test_optical_poses_passed_as_link_give_other_counts(engine, poses):
    # The trap of user-trial E2: accepted, plausible, wrong.
    wrong = engine.score_changes(poses.chassis @ LINK_FROM_OPTICAL)
    assert wrong.admissible().sum(axis=1).tolist() != HALL_B_CHASSIS


def test_unknown_frame(engine, poses):
    with pytest.raises(deltaseek.ArgumentError,
                       match=r"^frame: unknown 'camera' \(known: link, optical\)$"):
        engine.score_changes(poses.chassis, frame="camera")
    with pytest.raises(deltaseek.ArgumentError, match=r"^frame: a int, expected"):
        engine.score_changes(poses.chassis, frame=1)
    with pytest.raises(deltaseek.ArgumentError, match=r"^poses\[0\]: non-finite translation$"):
        deltaseek.to_link(np.full((1, 4, 4), np.nan))
