// BagFile: a bag opened through the bag backend, with the errors of its messages named by
// file, topic and message index.
#include "rosbag_file.hpp"

#include <exception>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "bioloc/core/error.hpp"
#include "rosbag_backend.hpp"

namespace bioloc::detail {
namespace {

namespace fs = std::filesystem;

// Readable without a hang: a FIFO or a device would block or never end.
void refuseNonRegular(const fs::path& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s)) throw InputError(path.string(), "cannot open: no such file");
  if (!fs::is_regular_file(s)) throw InputError(path.string(), "not a regular file");
}

// The decoder for a topic's type; tf/tfMessage has the definition and MD5 of TFMessage.
BagMessageKind messageKind(const std::string& type) {
  if (type == ros_types::kLaserScan) return BagMessageKind::kLaserScan;
  if (type == ros_types::kPointCloud2) return BagMessageKind::kPointCloud2;
  if (type == ros_types::kOdometry) return BagMessageKind::kOdometry;
  if (type == ros_types::kTFMessage || type == "tf/tfMessage") return BagMessageKind::kTFMessage;
  throw std::logic_error("BagFile::messages: type " + type + " is not one bioloc reads");
}

}  // namespace

BagFile::BagFile(const fs::path& path) : path_(path) {
  refuseNonRegular(path);
  storage_ = bagBackend(path).open(path);
}

BagFile::~BagFile() = default;

const BagSummary& BagFile::summary() const { return storage_->summary(); }

const BagTopic* BagFile::topic(const std::string& name) const {
  for (const BagTopic& t : summary().topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

BagFile::Cursor BagFile::messages(const std::string& topic) const {
  const BagTopic* t = this->topic(topic);
  if (t == nullptr) throw std::logic_error("BagFile::messages: no topic " + topic);
  Cursor cursor(path_, topic);
  const BagMessageKind kind = messageKind(t->type);
  try {
    cursor.stream_ = storage_->messages(topic, kind);
  } catch (const std::exception& e) {
    cursor.fail(std::string("cannot be read (truncated or corrupt bag?): ") + e.what());
  }
  return cursor;
}

BagFile::Cursor::Cursor(fs::path path, std::string topic)
    : path_(std::move(path)), topic_(std::move(topic)) {}
BagFile::Cursor::~Cursor() = default;
BagFile::Cursor::Cursor(Cursor&&) noexcept = default;
BagFile::Cursor& BagFile::Cursor::operator=(Cursor&&) noexcept = default;

std::size_t BagFile::Cursor::count() const { return count_; }

void BagFile::Cursor::fail(const std::string& what) const {
  throw InputError(path_.string(),
                   "topic " + topic_ + ", message " + std::to_string(count_) + ": " + what);
}

std::optional<BagMessage> BagFile::Cursor::next() {
  try {
    std::optional<BagMessage> out = stream_->next();
    if (out) ++count_;
    return out;
  } catch (const std::exception& e) {
    ++count_;  // the message that did not decode
    fail(std::string("does not decode (truncated or corrupt bag?): ") + e.what());
  }
}

}  // namespace bioloc::detail
