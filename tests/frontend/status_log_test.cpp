// Status and hypotheses files: exact round trips, the documented layout, and every
// rejected input with its file and line.
#include "bioloc/frontend/status_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <random>
#include <stdexcept>

#include "formats_test_support.hpp"

namespace bioloc {
namespace {

using test::expectInputError;
using test::ScratchDir;
using test::writeBytes;

Eigen::Matrix3d covariance(double xx, double xy, double yy, double yawyaw) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c(0, 0) = xx;
  c(0, 1) = c(1, 0) = xy;
  c(1, 1) = yy;
  c(2, 2) = yawyaw;
  return c;
}

std::vector<StatusRecord> randomStatuses() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<StatusRecord> records;
  double stamp = 1305031102.175304;
  for (int i = 0; i < 400; ++i) {
    stamp += i % 9 == 0 ? 0.0 : 0.0333 * unit(rng);  // a repeated stamp is allowed
    const double xx = unit(rng) * 3.0;
    const double yy = unit(rng) / 7.0;
    const double xy = (2.0 * unit(rng) - 1.0) * std::sqrt(xx * yy);
    const auto status = static_cast<LocalizationStatus>(i % 4);
    records.push_back({stamp, status, unit(rng), covariance(xx, xy, yy, unit(rng) * 1e-5),
                       static_cast<std::size_t>(i % 6)});
  }
  // Edge values: certainty, a perfectly correlated covariance, tiny and huge numbers.
  records.push_back({stamp + 1, LocalizationStatus::Tracking, 1.0, covariance(0, 0, 0, 0), 1});
  records.push_back(
      {stamp + 2, LocalizationStatus::Lost, 0.0, covariance(0.3, 0.3, 0.3, 1e300), 0});
  records.push_back({stamp + 3, LocalizationStatus::Ambiguous, 5e-324,
                     covariance(1e-310, -1e-310, 1e-310, 0.1), 1000000});
  return records;
}

void expectSameStatus(const StatusRecord& a, const StatusRecord& b, std::size_t i) {
  EXPECT_EQ(a.stamp, b.stamp) << i;
  EXPECT_EQ(a.status, b.status) << i;
  EXPECT_EQ(a.confidence, b.confidence) << i;
  EXPECT_EQ(a.covariance(0, 0), b.covariance(0, 0)) << i;
  EXPECT_EQ(a.covariance(0, 1), b.covariance(0, 1)) << i;
  EXPECT_EQ(a.covariance(1, 0), b.covariance(0, 1)) << i;
  EXPECT_EQ(a.covariance(1, 1), b.covariance(1, 1)) << i;
  EXPECT_EQ(a.covariance(2, 2), b.covariance(2, 2)) << i;
  EXPECT_EQ(a.hypotheses, b.hypotheses) << i;
}

TEST(StatusLog, StatusRoundTripIsExact) {
  const std::vector<StatusRecord> records = randomStatuses();
  ScratchDir dir;
  for (const char* name : {"status.csv", "status.csv.gz"}) {
    const auto path = dir.file(name);
    writeStatusCsv(path, records);
    const std::vector<StatusRecord> back = readStatusCsv(path);
    ASSERT_EQ(back.size(), records.size());
    for (std::size_t i = 0; i < back.size(); ++i) expectSameStatus(records[i], back[i], i);
  }
}

TEST(StatusLog, StatusFileHasTheDocumentedLayout) {
  ScratchDir dir;
  const auto path = dir.file("status.csv");
  writeStatusCsv(
      path, {{12.5, LocalizationStatus::Tracking, 0.75, covariance(0.01, -0.002, 0.04, 0.0025), 1},
             {12.6, LocalizationStatus::Ambiguous, 0.25, covariance(1, 0, 2, 0.5), 3}});
  EXPECT_EQ(test::readBytes(path),
            "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses\n"
            "12.5,tracking,0.75,0.01,-0.002,0.04,0.0025,1\n"
            "12.6,ambiguous,0.25,1,0,2,0.5,3\n");
}

TEST(StatusLog, ReadsCrLfBlanksAroundFieldsAndAnEmptyFile) {
  ScratchDir dir;
  const auto path = dir.file("by_hand.csv");
  writeBytes(path,
             "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses\r\n"
             " 1 , lost ,0,1,0,1,1, 0\r\n"
             "2,initializing,+0.5,1e-2,0,1,1,2");  // no final newline
  const std::vector<StatusRecord> r = readStatusCsv(path);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].status, LocalizationStatus::Lost);
  EXPECT_EQ(r[1].status, LocalizationStatus::Initializing);
  EXPECT_EQ(r[1].confidence, 0.5);
  EXPECT_EQ(r[1].covariance(0, 0), 0.01);
  EXPECT_EQ(r[1].hypotheses, 2u);
  const auto empty = dir.file("none.csv");
  writeStatusCsv(empty, {});
  EXPECT_TRUE(readStatusCsv(empty).empty());
}

struct BadRow {
  const char* name;
  std::string row;
};

void PrintTo(const BadRow& value, std::ostream* os) { *os << value.name; }

std::string rowName(const testing::TestParamInfo<BadRow>& info) { return info.param.name; }

class StatusBadInput : public testing::TestWithParam<BadRow> {};

TEST_P(StatusBadInput, ThrowsInputErrorNamingFileAndLine) {
  ScratchDir dir;
  const auto path = dir.file(std::string(GetParam().name) + ".csv");
  writeBytes(path, std::string(kStatusCsvHeader) + "\n5,tracking,0.9,0.01,0,0.01,0.001,1\n" +
                       GetParam().row + "\n9,tracking,0.9,0.01,0,0.01,0.001,1\n");
  expectInputError([&] { (void)readStatusCsv(path); }, path, 3);
}

INSTANTIATE_TEST_SUITE_P(
    EachRule, StatusBadInput,
    testing::Values(BadRow{"too_few_fields", "6,tracking,0.9,0.01,0,0.01,0.001"},
                    BadRow{"too_many_fields", "6,tracking,0.9,0.01,0,0.01,0.001,1,7"},
                    BadRow{"space_separated", "6 tracking 0.9 0.01 0 0.01 0.001 1"},
                    BadRow{"empty_line", ""},
                    BadRow{"unknown_status", "6,confident,0.9,0.01,0,0.01,0.001,1"},
                    BadRow{"status_in_capitals", "6,Tracking,0.9,0.01,0,0.01,0.001,1"},
                    BadRow{"empty_field", "6,tracking,,0.01,0,0.01,0.001,1"},
                    BadRow{"not_a_number", "6,tracking,high,0.01,0,0.01,0.001,1"},
                    BadRow{"trailing_garbage", "6,tracking,0.9,0.01x,0,0.01,0.001,1"},
                    BadRow{"nan_stamp", "nan,tracking,0.9,0.01,0,0.01,0.001,1"},
                    BadRow{"inf_variance", "6,tracking,0.9,inf,0,0.01,0.001,1"},
                    BadRow{"nan_covariance", "6,tracking,0.9,0.01,nan,0.01,0.001,1"},
                    BadRow{"confidence_above_one", "6,tracking,1.5,0.01,0,0.01,0.001,1"},
                    BadRow{"confidence_negative", "6,tracking,-0.1,0.01,0,0.01,0.001,1"},
                    BadRow{"negative_xx", "6,tracking,0.9,-0.01,0,0.01,0.001,1"},
                    BadRow{"negative_yy", "6,tracking,0.9,0.01,0,-0.01,0.001,1"},
                    BadRow{"negative_yawyaw", "6,tracking,0.9,0.01,0,0.01,-0.001,1"},
                    BadRow{"correlation_above_one", "6,tracking,0.9,0.01,0.02,0.01,0.001,1"},
                    BadRow{"negative_hypotheses", "6,tracking,0.9,0.01,0,0.01,0.001,-1"},
                    BadRow{"fractional_hypotheses", "6,tracking,0.9,0.01,0,0.01,0.001,1.5"},
                    BadRow{"backwards_stamp", "4.999,tracking,0.9,0.01,0,0.01,0.001,1"}),
    rowName);

TEST(StatusLog, WrongOrMissingHeaderIsAnError) {
  ScratchDir dir;
  const auto path = dir.file("no_header.csv");
  writeBytes(path, "5,tracking,0.9,0.01,0,0.01,0.001,1\n");
  expectInputError([&] { (void)readStatusCsv(path); }, path, 1);
  writeBytes(path, "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw\n");
  expectInputError([&] { (void)readStatusCsv(path); }, path, 1);
  writeBytes(path, std::string(kHypothesesCsvHeader) + "\n");  // the other file's header
  expectInputError([&] { (void)readStatusCsv(path); }, path, 1);
  writeBytes(path, "");
  expectInputError([&] { (void)readStatusCsv(path); }, path, 0);
  expectInputError([&] { (void)readStatusCsv(dir.file("missing.csv")); }, dir.file("missing.csv"),
                   0);
}

TEST(StatusLog, WriteRejectsWhatReadWouldReject) {
  ScratchDir dir;
  const auto path = dir.file("bad.csv");
  const StatusRecord good{1.0, LocalizationStatus::Tracking, 0.5, covariance(1, 0, 1, 1), 1};
  const auto rejects = [&](StatusRecord r) {
    EXPECT_THROW(writeStatusCsv(path, {good, r}), std::invalid_argument);
  };
  StatusRecord r = good;
  r.stamp = NAN;
  rejects(r);
  r = good;
  r.stamp = 0.5;  // before the previous record
  rejects(r);
  r = good;
  r.confidence = 1.0000001;
  rejects(r);
  r = good;
  r.covariance(1, 1) = -1e-12;
  rejects(r);
  r = good;
  r.covariance(2, 2) = INFINITY;
  rejects(r);
  r = good;
  r.covariance(0, 1) = 1.01;
  rejects(r);
  EXPECT_FALSE(std::filesystem::exists(path));
}

std::vector<HypothesisRecord> randomHypotheses() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<HypothesisRecord> records;
  double stamp = 1305031102.175304;
  for (int i = 0; i < 200; ++i) {
    stamp += i % 13 == 0 ? 0.0 : 0.05 * unit(rng);  // a repeated stamp starts at rank 1 again
    double weight = unit(rng);
    const int k = 1 + i % 4;
    for (int rank = 1; rank <= k; ++rank) {
      records.push_back(
          {stamp,
           rank,
           {200 * unit(rng) - 100, 200 * unit(rng) - 100, std::numbers::pi * (2 * unit(rng) - 1)},
           weight});
      weight *= unit(rng);
    }
  }
  return records;
}

TEST(HypothesesLog, RoundTripIsExact) {
  const std::vector<HypothesisRecord> records = randomHypotheses();
  ScratchDir dir;
  for (const char* name : {"hyp.csv", "hyp.csv.gz"}) {
    const auto path = dir.file(name);
    writeHypothesesCsv(path, records);
    const std::vector<HypothesisRecord> back = readHypothesesCsv(path);
    ASSERT_EQ(back.size(), records.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
      EXPECT_EQ(back[i].stamp, records[i].stamp) << i;
      EXPECT_EQ(back[i].rank, records[i].rank) << i;
      test::expectSamePose(back[i].pose, records[i].pose);
      EXPECT_EQ(back[i].weight, records[i].weight) << i;
    }
  }
}

TEST(HypothesesLog, FileHasTheDocumentedLayout) {
  ScratchDir dir;
  const auto path = dir.file("hyp.csv");
  writeHypothesesCsv(path, {{3.5, 1, {1.5, -2, 0.25}, 0.625},
                            {3.5, 2, {10, 4, -3}, 0.25},
                            {3.6, 1, {1.5, -2, 0.25}, 1}});
  EXPECT_EQ(test::readBytes(path),
            "stamp,rank,x,y,yaw,weight\n"
            "3.5,1,1.5,-2,0.25,0.625\n"
            "3.5,2,10,4,-3,0.25\n"
            "3.6,1,1.5,-2,0.25,1\n");
}

class HypothesesBadInput : public testing::TestWithParam<BadRow> {};

TEST_P(HypothesesBadInput, ThrowsInputErrorNamingFileAndLine) {
  ScratchDir dir;
  const auto path = dir.file(std::string(GetParam().name) + ".csv");
  // Line 3 is the bad one, after rank 1 of stamp 5.
  writeBytes(path, std::string(kHypothesesCsvHeader) + "\n5,1,0,0,0,0.5\n" + GetParam().row +
                       "\n9,1,0,0,0,1\n");
  expectInputError([&] { (void)readHypothesesCsv(path); }, path, 3);
}

INSTANTIATE_TEST_SUITE_P(
    EachRule, HypothesesBadInput,
    testing::Values(
        BadRow{"too_few_fields", "5,2,0,0,0"}, BadRow{"too_many_fields", "5,2,0,0,0,0.1,1"},
        BadRow{"not_a_number", "5,2,0,east,0,0.1"}, BadRow{"nan_x", "5,2,nan,0,0,0.1"},
        BadRow{"inf_yaw", "5,2,0,0,-inf,0.1"}, BadRow{"rank_zero", "5,0,0,0,0,0.1"},
        BadRow{"rank_negative", "5,-2,0,0,0,0.1"}, BadRow{"rank_fractional", "5,1.5,0,0,0,0.1"},
        BadRow{"rank_skipped", "5,3,0,0,0,0.1"}, BadRow{"rank_at_another_stamp", "6,2,0,0,0,0.1"},
        BadRow{"weight_above_one", "6,1,0,0,0,1.5"}, BadRow{"weight_negative", "5,2,0,0,0,-0.1"},
        BadRow{"weight_above_rank_one", "5,2,0,0,0,0.75"},
        BadRow{"backwards_stamp", "4,1,0,0,0,0.1"}),
    rowName);

TEST(HypothesesLog, FirstRowMustBeRankOneAndTheHeaderMustMatch) {
  ScratchDir dir;
  const auto path = dir.file("hyp.csv");
  writeBytes(path, std::string(kHypothesesCsvHeader) + "\n5,2,0,0,0,0.5\n");
  expectInputError([&] { (void)readHypothesesCsv(path); }, path, 2);
  writeBytes(path, std::string(kStatusCsvHeader) + "\n");
  expectInputError([&] { (void)readHypothesesCsv(path); }, path, 1);
}

TEST(HypothesesLog, WriteRejectsWhatReadWouldReject) {
  ScratchDir dir;
  const auto path = dir.file("bad.csv");
  const HypothesisRecord first{1.0, 1, {0, 0, 0}, 0.5};
  EXPECT_THROW(writeHypothesesCsv(path, {{1.0, 2, {0, 0, 0}, 0.5}}), std::invalid_argument);
  EXPECT_THROW(writeHypothesesCsv(path, {first, {1.0, 3, {0, 0, 0}, 0.1}}), std::invalid_argument);
  EXPECT_THROW(writeHypothesesCsv(path, {first, {1.0, 2, {0, 0, 0}, 0.6}}), std::invalid_argument);
  EXPECT_THROW(writeHypothesesCsv(path, {first, {0.5, 1, {0, 0, 0}, 0.5}}), std::invalid_argument);
  EXPECT_THROW(writeHypothesesCsv(path, {{1.0, 1, {NAN, 0, 0}, 0.5}}), std::invalid_argument);
  EXPECT_THROW(writeHypothesesCsv(path, {{1.0, 1, {0, 0, 0}, 2.0}}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace bioloc
