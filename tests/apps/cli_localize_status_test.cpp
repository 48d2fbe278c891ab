// End-to-end: `bioloc localize --status --hypotheses` on the bundled simulated kidnap case,
// for both methods: one status row per TUM pose at its stamp, hypotheses ranked by weight,
// the kidnaps leave `tracking` within 1 s; and for the pose cells, no more than 1 % of the
// poses are confidently wrong (docs/CONFIDENCE.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "cli_test_support.hpp"

namespace bioloc::test {
namespace {

class CliLocalizeStatus : public testing::TestWithParam<std::string> {};

TEST_P(CliLocalizeStatus, WritesOneStatusPerPoseAndNoticesTheKidnaps) {
  TempDir dir;
  const std::string est = dir.file("est.tum");
  const std::string status = dir.file("status.csv");
  const std::string hypotheses = dir.file("hyp.csv");
  const std::string kase = dataPath("sim-maze-kidnap");
  const CommandResult r =
      runBioloc("localize --case " + kase + " --method " + GetParam() + " --quiet --output " + est +
                " --status " + status + " --hypotheses " + hypotheses);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Trajectory trajectory = readTum(est);
  const std::vector<StatusRecord> rows = readStatusCsv(status);
  const std::vector<HypothesisRecord> hyps = readHypothesesCsv(hypotheses);
  ASSERT_EQ(rows.size(), trajectory.size());
  EXPECT_FALSE(firstStatusMismatch(trajectory, rows).has_value());
  ASSERT_FALSE(hyps.empty());
  for (const HypothesisRecord& h : hyps) EXPECT_LE(h.rank, 4);

  const CaseMeta meta = readCaseMeta(CaseDirectory{kase}.meta());
  ASSERT_EQ(meta.kidnaps.size(), 2u);
  StatusEvaluationInput input;
  input.statuses = rows;
  input.hypotheses = hyps;
  input.kidnaps = meta.kidnaps;
  const StatusReport report =
      evaluateStatus(trajectory, readTum(CaseDirectory{kase}.groundTruth()), input);
  // The pose cells recover within 0.1 s and track nearly throughout, and say so. MCL
  // without recovery stays lost after the first kidnap; how often it then claims a wrong
  // pose is measured in docs/CONFIDENCE.md (not yet within 1 %).
  if (GetParam() == "posecell") {
    EXPECT_LE(report.confidently_wrong, 0.01);
    EXPECT_GT(shareOf(report, LocalizationStatus::Tracking), 0.95);
  }
  ASSERT_EQ(report.kidnap_detection.size(), 2u);
  for (const KidnapDetection& k : report.kidnap_detection) {
    ASSERT_TRUE(k.delay.has_value()) << "the kidnap at " << k.stamp << " s went unnoticed";
    EXPECT_LE(*k.delay, 1.0) << "kidnap at " << k.stamp << " s";
  }
}

TEST_P(CliLocalizeStatus, RefusesToWriteTheStatusOverAnInput) {
  TempDir dir;
  const std::string kase = dataPath("sim-maze-kidnap");
  // The landmarks, copied: an input that --status names must be refused, not replaced.
  const std::string landmarks = dir.file("landmarks.txt");
  std::filesystem::copy_file(CaseDirectory{kase}.landmarks(), landmarks);
  const std::string before = readBytes(landmarks);
  const CommandResult r =
      runBioloc("localize --case " + kase + " --method " + GetParam() + " --quiet --output " +
                dir.file("est.tum") + " --landmarks " + landmarks + " --status " + landmarks);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(readBytes(landmarks), before);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, CliLocalizeStatus, testing::Values("posecell", "mcl"));

}  // namespace
}  // namespace bioloc::test
