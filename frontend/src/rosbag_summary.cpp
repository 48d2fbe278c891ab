// `bioloc info FILE.bag`: the topics of a bag from its index.
#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag_file.hpp"

namespace bioloc {

double BagTopic::rate() const {
  const double span = last_stamp - first_stamp;
  return messages >= 2 && span > 0 ? static_cast<double>(messages - 1) / span : 0.0;
}

BagSummary summarizeBag(const std::filesystem::path& bag) { return detail::BagFile(bag).summary(); }

}  // namespace bioloc
