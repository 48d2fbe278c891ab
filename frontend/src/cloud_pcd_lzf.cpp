// The LZF decompressor of PCD's binary_compressed bodies (liblzf's format, which PCL writes).
// The input is untrusted: every read and write is bounds-checked.

#include <cstring>

#include "bioloc/core/error.hpp"
#include "cloud_pcd_header.hpp"

namespace bioloc::detail {
namespace {

// The most output one input byte can give: a back-reference of 3 bytes (control, length,
// offset) copies at most 7 + 255 + 2 = 264 bytes.
constexpr std::size_t kMaxExpansion = 264 / 3;

// A control byte c below 32 starts a literal run: the next c + 1 bytes, copied as they are.
// Any other starts a back-reference: (c >> 5) + 2 bytes (when c >> 5 is 7, plus the next
// byte) copied from ((c & 0x1f) << 8) + next byte + 1 bytes back in the output; the copy may
// overlap the bytes it writes (a repeated pattern), so it goes byte by byte.
class LzfDecoder {
 public:
  LzfDecoder(std::string_view in, std::size_t size, const std::string& name)
      : in_(in), size_(size), name_(name) {}

  std::string run() {
    // A short stream cannot unpack to more: refusing it first means no allocation is ever
    // larger than the input can justify.
    if (size_ / kMaxExpansion > in_.size()) {
      fail("binary_compressed data of " + std::to_string(in_.size()) + " bytes cannot unpack to " +
           std::to_string(size_));
    }
    out_.assign(size_, '\0');
    while (ip_ < in_.size()) {
      const unsigned control = nextByte();
      if (control < 32) {
        copyLiteralRun(control + 1);
      } else {
        copyBackReference(control);
      }
    }
    if (op_ != size_) {
      fail("binary_compressed data unpacks to " + std::to_string(op_) +
           " bytes, the header promises " + std::to_string(size_) + " (truncated stream?)");
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(name_, what); }

  unsigned nextByte() {
    if (ip_ >= in_.size()) fail("binary_compressed data ends inside a back-reference");
    return static_cast<unsigned char>(in_[ip_++]);
  }

  void reserveOutput(std::size_t length) const {
    if (size_ - op_ < length) {
      fail("binary_compressed data unpacks to more than the header's " + std::to_string(size_) +
           " bytes");
    }
  }

  void copyLiteralRun(std::size_t length) {
    if (in_.size() - ip_ < length) fail("binary_compressed data ends inside a literal run");
    reserveOutput(length);
    std::memcpy(out_.data() + op_, in_.data() + ip_, length);
    ip_ += length;
    op_ += length;
  }

  void copyBackReference(unsigned control) {
    std::size_t length = (control >> 5) + 2;
    if (control >> 5 == 7) length += nextByte();
    const std::size_t distance = ((control & 0x1fU) << 8) + nextByte() + 1;
    if (distance > op_) {
      fail("binary_compressed data refers " + std::to_string(distance) +
           " bytes back at output byte " + std::to_string(op_) + " (corrupt stream)");
    }
    reserveOutput(length);
    for (std::size_t i = 0; i < length; ++i, ++op_) out_[op_] = out_[op_ - distance];
  }

  std::string_view in_;
  std::size_t size_;
  const std::string& name_;
  std::size_t ip_ = 0;
  std::size_t op_ = 0;
  std::string out_;
};

}  // namespace

std::string decompressLzf(std::string_view compressed, std::size_t size,
                          const std::string& source) {
  return LzfDecoder(compressed, size, source).run();
}

}  // namespace bioloc::detail
