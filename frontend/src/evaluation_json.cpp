#include "bioloc/frontend/evaluation_json.hpp"

#include <optional>

namespace bioloc {

namespace {

nlohmann::json optionalNumber(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json consistencyToJson(const ConsistencyStatistics& c) {
  return {{"n", c.n},
          {"singular", c.singular},
          {"mean", optionalNumber(c.mean_nees)},
          {"coverage_95", c.coverage}};
}

nlohmann::json shareToJson(const StatusReport& r) {
  nlohmann::json share = nlohmann::json::object();
  for (const LocalizationStatus s : {LocalizationStatus::Initializing, LocalizationStatus::Tracking,
                                     LocalizationStatus::Ambiguous, LocalizationStatus::Lost}) {
    share[std::string(statusName(s))] = shareOf(r, s);
  }
  return share;
}

nlohmann::json hypothesesToJson(const std::optional<std::vector<HypothesisAcquisition>>& h) {
  if (!h) return nullptr;
  nlohmann::json out = nlohmann::json::array();
  for (const HypothesisAcquisition& a : *h) {
    out.push_back(
        {{"t", a.event.stamp}, {"start", a.event.start}, {"delay_s", optionalNumber(a.delay)}});
  }
  return out;
}

nlohmann::json cueToJson(const std::optional<std::vector<CueAcquisition>>& cue) {
  if (!cue) return nullptr;
  nlohmann::json out = nlohmann::json::array();
  for (const CueAcquisition& a : *cue) {
    out.push_back({{"t", a.event.stamp},
                   {"start", a.event.start},
                   {"sighting", optionalNumber(a.sighting)},
                   {"delay_s", optionalNumber(a.delay)},
                   {"scored_before", a.scored_before},
                   {"wrong_before", a.wrong_before},
                   {"wrong_share_before", a.wrong_share_before}});
  }
  return out;
}

}  // namespace

nlohmann::json statusToJson(const StatusReport& r) {
  nlohmann::json detections = nlohmann::json::array();
  for (const KidnapDetection& d : r.kidnap_detection) {
    detections.push_back({{"t", d.stamp}, {"delay_s", optionalNumber(d.delay)}});
  }
  return {{"poses", r.poses},
          {"scored", r.scored},
          {"confidently_wrong", r.confidently_wrong},
          {"confidently_wrong_poses", r.confidently_wrong_poses},
          {"share", shareToJson(r)},
          {"nees", consistencyToJson(r.nees)},
          {"nees_position", consistencyToJson(r.position_nees)},
          {"kidnap_detection", detections},
          {"hypotheses", hypothesesToJson(r.hypotheses)},
          {"cue", cueToJson(r.cue)}};
}

}  // namespace bioloc
