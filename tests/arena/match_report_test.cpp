// The terminal match result (arena/report/match_report.h): perception errors with no samples (a
// camera that drops every frame) read "no samples", never a perfect 0.0 mm, and the summary writes
// them as null.
#include "arena/report/match_report.h"

#include <gtest/gtest.h>

#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;

TEST(MatchReportTest, ErrorsFromNoSamplesSaySoInsteadOfZero) {
  MatchSetup setup;
  MatchSummary s;
  PerceptionReport blind;  // camera.drop_rate 1: nothing was ever seen
  PerceptionReport seeing;
  seeing.team = sim::wire::TeamColour::kBlue;
  seeing.ball_seen_m.add(0.0125);
  s.perception = {blind, seeing};
  const std::string text = match_result_text(setup, s, "out");
  EXPECT_PRED2(contains, text,
               "seeing    yellow ball no samples while seen (0.0 % of frames), own robots no "
               "samples, opponents no samples\n");
  EXPECT_PRED2(contains, text, "seeing    blue ball 12.5 mm RMS (median ");
  EXPECT_EQ(text.find("0.0 mm"), std::string::npos) << text;
}

TEST(MatchReportTest, ASummaryWritesNullErrorsForNoSamplesAndFiguresForSome) {
  PerceptionReport blind;        // camera.drop_rate 1: nothing was ever seen
  blind.ball_unseen_m.add(0.0);  // a sample of another figure leaves this one alone
  const Json j = to_json(blind);
  EXPECT_TRUE(j["ball"]["seen"]["rms_m"].is_null()) << j.dump();
  EXPECT_TRUE(j["ball"]["seen"]["p95_m"].is_null()) << j.dump();
  EXPECT_EQ(j["ball"]["seen"]["samples"], 0);
  EXPECT_EQ(j["ball"]["unseen"]["rms_m"], 0.0);
  EXPECT_EQ(j["ball"]["unseen"]["samples"], 1);
}

}  // namespace
}  // namespace arena
