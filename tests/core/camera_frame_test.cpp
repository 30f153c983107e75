// E2: camera poses in the link frame (REP 103 body: +x optical axis, +y left, +z up)
// or the optical frame (+z optical axis, +x right, +y down). The rotation between them
// worked out by hand, exact conversions both ways, and the same poses in either frame
// scoring identically, through isometries and through PoseArray.
#include "deltaseek/camera_frame.h"

#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/core.h"
#include "pose_values.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

using test::admissible_counts;
using test::row_major;

const Engine& hall_b() {
    static const Engine engine = Engine::from_scene_folder(test::hall_b_dir());
    return engine;
}

const std::vector<int> kPaperChassisCounts{30, 23, 0, 0, 10, 14, 16, 29};

TEST(CameraFrame, LinkFromOpticalByHand) {
    // Optical x (image right) is link -y, optical y (image down) is link -z, optical z
    // (the optical axis) is link +x.
    Eigen::Matrix3d expected;
    expected << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    EXPECT_EQ(link_from_optical().linear(), expected);
    EXPECT_EQ(link_from_optical().translation(), Eigen::Vector3d::Zero());
    const Eigen::Isometry3d optical = to_optical(Eigen::Isometry3d::Identity());
    EXPECT_EQ(optical.linear().col(2), Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(optical.linear().col(0), Eigen::Vector3d(0, -1, 0));
    EXPECT_EQ(optical.linear().col(1), Eigen::Vector3d(0, 0, -1));
}

TEST(CameraFrame, ConversionsAreExactInverses) {
    const auto link = hall_b().candidate_poses().cameras(Sensor::kWrist);
    const auto optical = to_optical(link);
    const auto back = to_link(optical);
    ASSERT_EQ(back.size(), link.size());
    for (std::size_t i = 0; i < link.size(); ++i) {
        EXPECT_EQ(back[i].matrix(), link[i].matrix());
        EXPECT_EQ(optical[i].translation(), link[i].translation());
        EXPECT_EQ(link_pose(optical[i], CameraFrame::kOptical).matrix(),
                  link[i].matrix());
    }
    const auto from_set =
        hall_b().candidate_poses().cameras(Sensor::kWrist, CameraFrame::kOptical);
    for (std::size_t i = 0; i < link.size(); ++i)
        EXPECT_EQ(from_set[i].matrix(), optical[i].matrix());
}

TEST(CameraFrame, NamesAndUnknownFrames) {
    EXPECT_STREQ(to_string(CameraFrame::kLink), "link");
    EXPECT_STREQ(to_string(CameraFrame::kOptical), "optical");
    EXPECT_EQ(camera_frame_from_string("optical"), CameraFrame::kOptical);
    try {
        (void)camera_frame_from_string("camera");
        ADD_FAILURE() << "no error";
    } catch (const ArgumentError& error) {
        EXPECT_STREQ(error.what(), "frame: unknown 'camera' (known: link, optical)");
    }
}

TEST(CameraFrame, TheSamePosesInBothFramesGiveIdenticalCounts) {
    const auto link = hall_b().candidate_poses().cameras(Sensor::kChassis);
    const auto optical = to_optical(link);
    const EvidenceCounts reference = hall_b().score_changes(link);
    ASSERT_EQ(admissible_counts(reference), kPaperChassisCounts);

    const EvidenceCounts from_isometries =
        hall_b().score_changes(optical, CameraFrame::kOptical);
    EXPECT_EQ(from_isometries.visible, reference.visible);
    EXPECT_EQ(from_isometries.total, reference.total);

    const std::vector<double> values = row_major(optical);
    const EvidenceCounts from_array = hall_b().score_changes(
        PoseArray{values, PoseLayout::kMatrix4x4, CameraFrame::kOptical});
    EXPECT_EQ(from_array.visible, reference.visible);
    EXPECT_EQ(admissible_counts(from_array), kPaperChassisCounts);

    const std::vector<std::string> ids = {hall_b().element_ids()[0]};
    EXPECT_EQ(hall_b().score_elements(ids, optical, CameraFrame::kOptical).visible,
              hall_b().score_elements(ids, link).visible);
    EXPECT_EQ(hall_b()
                  .score_elements(ids, PoseArray{values, PoseLayout::kMatrix4x4,
                                                 CameraFrame::kOptical})
                  .visible,
              hall_b().score_elements(ids, link).visible);
}

TEST(CameraFrame, OpticalPosesPassedAsLinkGiveOtherCounts) {
    // The trap the frame argument closes (user-trial E2): accepted, plausible, wrong.
    const auto optical = to_optical(hall_b().candidate_poses().cameras(Sensor::kChassis));
    EXPECT_NE(admissible_counts(hall_b().score_changes(optical)), kPaperChassisCounts);
}

}  // namespace
}  // namespace deltaseek
