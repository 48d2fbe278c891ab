#include "bioloc/frontend/run_status_records.hpp"

#include <algorithm>
#include <stdexcept>

namespace bioloc {
namespace {

void requireEstimates(const LocalizationRunResult& run) {
  if (run.estimates.size() != run.trajectory.size()) {
    throw std::invalid_argument(
        "the run kept no estimates (LocalizationRunOptions::keep_estimates)");
  }
}

}  // namespace

std::vector<std::size_t> stampOrder(const Trajectory& trajectory) {
  std::vector<std::size_t> order(trajectory.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return trajectory[a].stamp < trajectory[b].stamp;
  });
  return order;
}

std::vector<StatusRecord> statusRecords(const LocalizationRunResult& run) {
  requireEstimates(run);
  std::vector<StatusRecord> rows;
  rows.reserve(run.estimates.size());
  for (const std::size_t i : stampOrder(run.trajectory)) {
    const PoseEstimate& e = run.estimates[i];
    rows.push_back(
        {run.trajectory[i].stamp, e.status, e.confidence, e.covariance, e.hypothesis_count});
  }
  return rows;
}

std::vector<HypothesisRecord> hypothesisRecords(const LocalizationRunResult& run) {
  requireEstimates(run);
  std::vector<HypothesisRecord> rows;
  for (const std::size_t i : stampOrder(run.trajectory)) {
    int rank = 0;
    for (const Hypothesis& h : run.estimates[i].hypotheses) {
      rows.push_back({run.trajectory[i].stamp, ++rank, h.pose, h.weight});
    }
  }
  return rows;
}

}  // namespace bioloc
