#include "fp/calibration/experience.h"

#include <gtest/gtest.h>

#include "fp/common/error.h"

namespace fp {
namespace {

TEST(Experience, FeaturesOfAPassAreReobservedWhenTheNextPassAlignsTheSameSymbol) {
  Fingerprint a1 = FingerprintFromSymbols("ccvAnb");
  a1.label = "A";
  for (std::size_t i = 0; i < a1.size(); ++i) a1.features[i].value = static_cast<double>(i);
  Fingerprint a2 = a1;
  a2.features.erase(a2.features.begin() + 1);  // the second corner is gone
  Fingerprint b1 = FingerprintFromSymbols("GGKv");
  b1.label = "B";
  const auto samples = CollectExperience({a1, b1, a2}, ExperienceOptions(), CostOptions());
  // Pass 1 of A: c, c, v, A have bounds ('n' and 'b' do not); one corner was not seen again.
  ASSERT_EQ(samples.size(), 4u);
  int again = 0;
  for (const auto& s : samples) again += s.reobserved;
  EXPECT_EQ(again, 3);
  // Which corner is reported missing depends on the alignment; one of the two is.
  EXPECT_EQ(samples[0].type, FeatureType::kCorner);
  EXPECT_FALSE(samples[0].reobserved && samples[1].reobserved);

  // By pose: the same with poses, the revisit far enough down the sequence.
  ExperienceOptions by_pose;
  by_pose.association = ExperienceOptions::Association::kByPose;
  by_pose.min_frames_apart = 1;
  a1.pose = Pose2D{0, 0, 0};
  a2.pose = Pose2D{0.2, 0, 0};
  b1.pose = Pose2D{0.1, 0.1, 0};  // near, but only one frame after a1
  EXPECT_EQ(CollectExperience({a1, b1, a2}, by_pose, CostOptions()).size(), 4u);
}

// A rawlog's first frame has no odometry yet: it is no pass, rather than an error.
TEST(Experience, ByPoseAFingerprintWithoutAPoseIsNoPass) {
  ExperienceOptions by_pose;
  by_pose.association = ExperienceOptions::Association::kByPose;
  by_pose.min_frames_apart = 0;
  Fingerprint first = FingerprintFromSymbols("ccv");
  Fingerprint a1 = first, a2 = first;
  a1.pose = Pose2D{0, 0, 0};
  a2.pose = Pose2D{0.1, 0, 0};
  const auto samples = CollectExperience({first, a1, a2}, by_pose, CostOptions());
  ASSERT_EQ(samples.size(), 3u);  // a1's three features, re-observed by a2
  for (const auto& s : samples) EXPECT_EQ(s.revisit, 2u);
  EXPECT_THROW(CollectExperience({first, first}, by_pose, CostOptions()), Error);
}

TEST(Experience, HoldOutKeepsTheLastRevisitsInTime) {
  std::vector<ReobservationSample> samples;
  for (std::size_t revisit : {3, 3, 5, 8, 8, 8, 12}) {
    samples.push_back({FeatureType::kCorner, 1.0, true, revisit});
  }
  std::vector<ReobservationSample> fit, held;
  HoldOut(samples, 0.25, fit, held);  // 4 revisits: the last one (12) is held out
  ASSERT_EQ(held.size(), 1u);
  EXPECT_EQ(held[0].revisit, 12u);
  EXPECT_EQ(fit.size(), 6u);
  HoldOut(samples, 0.5, fit, held);  // revisits 8 and 12
  EXPECT_EQ(held.size(), 4u);
  EXPECT_EQ(fit.size(), 3u);
  HoldOut(samples, 0.0, fit, held);
  EXPECT_TRUE(held.empty());
  EXPECT_EQ(fit.size(), samples.size());
}

}  // namespace
}  // namespace fp
