#include "octomap_payload_check.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "bioloc/core/error.hpp"

namespace bioloc::detail {
namespace {

// OctoMap trees have 16 levels below the root; leaves at depth 16 are the finest voxels.
constexpr int kTreeDepth = 16;

class PayloadWalker {
 public:
  PayloadWalker(std::string_view payload, OctomapPayload encoding, const std::string& source,
                std::size_t data_offset)
      : payload_(payload), encoding_(encoding), source_(source), data_offset_(data_offset) {}

  std::size_t walk() {
    nodes_ = 1;  // the root
    if (encoding_ == OctomapPayload::Binary) {
      binaryNode(0);
    } else {
      fullNode(0);
    }
    return nodes_;
  }
  [[nodiscard]] std::size_t consumed() const { return pos_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, what + " (at byte " + std::to_string(data_offset_ + pos_) + ")");
  }

  void need(std::size_t bytes) const {
    if (payload_.size() - pos_ < bytes) fail("truncated tree data: the file ends inside a node");
  }

  // A .bt inner node: 16 bits, 2 per child, then its inner children in order. Child i's code
  // is bit 2i + 2 * bit 2i+1: 1 free leaf, 2 occupied leaf, 3 inner node, 0 no child.
  void binaryNode(int depth) {
    need(2);
    const auto low = static_cast<std::uint8_t>(payload_[pos_]);
    const auto high = static_cast<std::uint8_t>(payload_[pos_ + 1]);
    pos_ += 2;
    const unsigned bits = static_cast<unsigned>(low) | (static_cast<unsigned>(high) << 8);
    bool inner[8] = {};
    for (int i = 0; i < 8; ++i) {
      const unsigned code = (bits >> (2 * i)) & 3u;
      if (code != 0) ++nodes_;
      inner[i] = code == 3;
      if (inner[i] && depth + 1 >= kTreeDepth) {
        fail("a node below OctoMap's finest level (depth 16) has children");
      }
    }
    for (int i = 0; i < 8; ++i) {
      if (inner[i]) binaryNode(depth + 1);
    }
  }

  // A .ot node: its value (and colour), then one byte of child-exists flags, then each
  // existing child in order.
  void fullNode(int depth) {
    const std::size_t value_bytes = encoding_ == OctomapPayload::FullColor ? 4 + 3 : 4;
    need(value_bytes + 1);
    float log_odds = 0.0f;
    std::memcpy(&log_odds, payload_.data() + pos_, sizeof(log_odds));
    if (!std::isfinite(log_odds)) fail("a node's log-odds value is not finite");
    const auto children = static_cast<std::uint8_t>(payload_[pos_ + value_bytes]);
    pos_ += value_bytes + 1;
    if (children != 0 && depth >= kTreeDepth) {
      fail("a node below OctoMap's finest level (depth 16) has children");
    }
    for (int i = 0; i < 8; ++i) {
      if ((children >> i) & 1u) {
        ++nodes_;
        fullNode(depth + 1);
      }
    }
  }

  std::string_view payload_;
  OctomapPayload encoding_;
  const std::string& source_;
  std::size_t data_offset_;
  std::size_t pos_ = 0;
  std::size_t nodes_ = 0;
};

}  // namespace

void checkOctomapPayload(std::string_view payload, OctomapPayload encoding,
                         std::size_t expected_nodes, const std::string& source,
                         std::size_t data_offset) {
  if (expected_nodes == 0) {
    if (!payload.empty()) {
      throw InputError(source, "the header says 'size 0' but " + std::to_string(payload.size()) +
                                   " bytes of tree data follow");
    }
    return;
  }
  PayloadWalker walker(payload, encoding, source, data_offset);
  const std::size_t nodes = walker.walk();
  if (nodes != expected_nodes) {
    throw InputError(source, "the tree data holds " + std::to_string(nodes) +
                                 " nodes but the header says 'size " +
                                 std::to_string(expected_nodes) + "'");
  }
  if (walker.consumed() != payload.size()) {
    throw InputError(source, std::to_string(payload.size() - walker.consumed()) +
                                 " unexpected bytes after the tree data (from byte " +
                                 std::to_string(data_offset + walker.consumed()) + ")");
  }
}

}  // namespace bioloc::detail
