#include "fp/common/truth_track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/test/temp_paths.h"
#include "mrpt/system/filesystem.h"

namespace fp {
namespace {

std::string WriteTemp(const std::string& content) {
  const std::string path = test::TempPath("file.truth");
  std::ofstream(path) << content;
  return path;
}

// The message of the fp::Error that `f` throws, or "" when it throws none.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TruthTrack, OursIsOneLinePerFrameCheckedByTimestamp) {
  const std::string path = WriteTemp(
      "# ground truth v1: timestamp x y phi room place\n"
      "10.000000 1 2 0.5 3 0\n"
      "10.500000 4 5 -0.5 -1 -1\n");
  const TruthTrack truth(path);
  EXPECT_EQ(truth.format(), TruthFormat::kPerFrame);
  const TruthRecord r = truth.At(1, 10.5004, "x.rawlog");
  EXPECT_DOUBLE_EQ(r.pose.x, 4.0);
  EXPECT_EQ(truth.At(0, 10.0, "x.rawlog").room, 3);
  // The frame is stamped otherwise than its line: another rawlog's truth, or a cut rawlog.
  const std::string shifted = ErrorOf([&] { truth.At(1, 10.6, "x.rawlog"); });
  EXPECT_NE(shifted.find(path + ": line for frame 2 is stamped 10.500000"), std::string::npos)
      << shifted;
  EXPECT_NE(shifted.find("x.rawlog is stamped 10.600000"), std::string::npos) << shifted;
  EXPECT_EQ(ErrorOf([&] { truth.At(2, 11.0, "x.rawlog"); }),
            path + ": 2 lines, but x.rawlog has a frame 3");
}

// A rawlog whose frames are all stamped alike (carmen2rawlog's): ours is matched line by line,
// the stamps unchecked; a trajectory, which only time could match, is an error naming both.
TEST(TruthTrack, FramesStampedAlikeTakeOursLineByLineAndRefuseATrajectory) {
  const std::string ours = WriteTemp(
      "# ground truth v1: timestamp x y phi room place\n"
      "21.019900 1 2 0.5 -1 -1\n"
      "21.980200 4 5 -0.5 -1 -1\n");
  const TruthTrack per_frame(ours);
  EXPECT_DOUBLE_EQ(per_frame.At(1, 1798184714.741625, "c.rawlog", true).pose.x, 4.0);
  EXPECT_NE(ErrorOf([&] { per_frame.At(1, 1798184714.741625, "c.rawlog"); }), "");
  EXPECT_NE(ErrorOf([&] { per_frame.At(2, 1798184714.741625, "c.rawlog", true); }), "");
  const std::string gt = test::TempPath("c.gt.txt");
  std::ofstream(gt) << "% Timestamp x y phi\n   1798184714.741625  7.470 -18.966 3.1101\n";
  const TruthTrack trajectory(gt);
  const std::string refused =
      ErrorOf([&] { trajectory.At(0, 1798184714.741625, "c.rawlog", true); });
  EXPECT_EQ(refused.rfind(gt + ": a trajectory is matched to frames by time, but the frames of "
                               "c.rawlog are stamped alike",
                          0),
            0u)
      << refused;
  mrpt::system::deleteFile(gt);
  mrpt::system::deleteFile(ours);
}

TEST(TruthTrack, MrptTrajectoriesAreInterpolatedAtTheFrameTimestamps) {
  // As carmen2rawlog writes its .gt.txt: '%' comments, 'timestamp x y phi', any order.
  const std::string path = WriteTemp(
      "%          Ground truth positioning data\n"
      "%  Timestamp (sec)       x (m)    y (m)    phi (rad)\n"
      "% ----------------------------------------------------\n"
      "   102.0   2.0   0.0   3.0\n"
      "   100.0   0.0   0.0   3.0\n"
      "   106.0   9.0   0.0   0.0\n");
  const TruthTrack truth(path);
  EXPECT_EQ(truth.format(), TruthFormat::kTrajectory);
  const TruthRecord exact = truth.At(7, 102.0005, "x.rawlog");
  EXPECT_DOUBLE_EQ(exact.pose.x, 2.0);
  EXPECT_EQ(exact.room, -1);
  EXPECT_EQ(exact.place, -1);
  const TruthRecord mid = truth.At(0, 101.5, "x.rawlog");
  EXPECT_NEAR(mid.pose.x, 1.5, 1e-12);
  EXPECT_NEAR(mid.pose.phi, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(mid.timestamp, 101.5);
  // Before the first pose, after the last, and in a gap wider than kMaxTruthGapS: no truth.
  const std::string before = ErrorOf([&] { truth.At(0, 99.0, "x.rawlog"); });
  EXPECT_NE(before.find(path + ": no pose for frame 1 of x.rawlog (stamped 99.000000)"),
            std::string::npos)
      << before;
  EXPECT_NE(before.find("spans 100.000000 to 106.000000"), std::string::npos) << before;
  EXPECT_NE(ErrorOf([&] { truth.At(0, 107.0, "x.rawlog"); }).find("spans"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { truth.At(0, 104.0, "x.rawlog"); }).find("gap of 4.000000 s"),
            std::string::npos);
}

TEST(TruthTrack, HeadingsAreInterpolatedAlongTheShorterArc) {
  const std::string path = WriteTemp("0 0 0 3.0\n1 0 0 -3.0\n");
  const double phi = TruthTrack(path).At(0, 0.5, "x.rawlog").pose.phi;
  // Halfway between 3.0 and −3.0 rad the short way round is ±π, not 0.
  EXPECT_NEAR(std::abs(phi), M_PI, 1e-12);
}

TEST(TruthTrack, MalformedFilesAreErrorsNamingTheLine) {
  const std::string mixed = WriteTemp("1 0 0 0\n2 0 0 0 1 1\n");
  EXPECT_EQ(ErrorOf([&] { TruthTrack t(mixed); }),
            mixed + ":2: 6 fields where the first line has 4");
  const std::string five = WriteTemp("1 0 0 0 1\n");
  EXPECT_NE(ErrorOf([&] { TruthTrack t(five); }).find(five + ":1: expected"), std::string::npos);
  const std::string text = WriteTemp("1 0 zero 0\n");
  EXPECT_EQ(ErrorOf([&] { TruthTrack t(text); }), text + ":1: expected 'timestamp x y phi'");
  const std::string empty = WriteTemp("% nothing\n# at all\n");
  EXPECT_EQ(ErrorOf([&] { TruthTrack t(empty); }), empty + ": truth file without any record");
}

// A truth of ours with more lines than the rawlog has frames (a rawlog cut at its end, or a
// line to spare) is an error once the rawlog is read; as many lines as frames is not.
TEST(TruthTrack, MoreLinesThanFramesIsAnError) {
  const std::string path = WriteTemp(
      "10.000000 1 2 0.5 3 0\n"
      "10.500000 4 5 -0.5 -1 -1\n");
  const TruthTrack truth(path);
  truth.At(0, 10.0, "run.rawlog");
  EXPECT_NO_THROW(truth.CheckFrames(2, "run.rawlog"));
  const std::string why = ErrorOf([&] { truth.CheckFrames(1, "run.rawlog"); });
  EXPECT_NE(why.find("2 lines, but run.rawlog has 1 frames"), std::string::npos) << why;
}

// Two poses at one timestamp in a trajectory: which the robot had is not known.
TEST(TruthTrack, TwoPosesAtOneTimestampIsAnError) {
  const std::string path = WriteTemp("10.0 1 2 0.5\n11.0 2 2 0.5\n10.0 1 3 0.5\n");
  const std::string why = ErrorOf([&] { TruthTrack truth(path); });
  EXPECT_NE(why.find("two different poses at timestamp 10.000000"), std::string::npos) << why;
  // The same pose twice says one thing.
  const std::string same = WriteTemp("10.0 1 2 0.5\n11.0 2 2 0.5\n10.0 1 2 0.5\n");
  EXPECT_NO_THROW(TruthTrack truth(same));
}

}  // namespace
}  // namespace fp
