// libFuzzer target: the ROS bag reader (frontend/rosbag_reader.hpp) on arbitrary bytes:
// the index summary, then every scan of the topics the seeds use, read as LaserScans with
// /odom odometry, as PointCloud2s with /tf odometry and a /tf_static mount.
//
// librosbag-storage trusts much of a file; bioloc promises an InputError naming the file
// for any bag it cannot use, so nothing here may crash, hang or read out of bounds.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "fuzz_support.hpp"

namespace {

void readScans(const std::filesystem::path& bag, const bioloc::BagSource& source) {
  try {
    bioloc::BagScanReader reader(bag, source);
    while (auto scan = reader.next()) {
      BIOLOC_FUZZ_CHECK(std::isfinite(scan->odometry.x) && std::isfinite(scan->odometry.y));
      BIOLOC_FUZZ_CHECK(std::isfinite(scan->scan.angle_increment));
    }
    const bioloc::BagReadStats& s = reader.stats();
    BIOLOC_FUZZ_CHECK(s.scans + s.without_odometry == s.scan_messages);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == bag.string());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path bag =
      bioloc::fuzz::scratch().write("fuzz.bag", bioloc::fuzz::asText(data, size));
  try {
    const bioloc::BagSummary summary = bioloc::summarizeBag(bag);
    std::size_t messages = 0;
    for (const bioloc::BagTopic& t : summary.topics) {
      messages += t.messages;
      BIOLOC_FUZZ_CHECK(t.rate() >= 0.0);
    }
    BIOLOC_FUZZ_CHECK(messages == summary.messages);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == bag.string());
    return 0;
  }
  bioloc::BagSource laser;
  laser.scan_topic = "/scan";
  laser.odom_topic = "/odom";
  readScans(bag, laser);
  bioloc::BagSource clouds;
  clouds.cloud_topic = "/points";
  readScans(bag, clouds);
  return 0;
}
