// Whatever follows the last gzip member of a compressed log is an error naming the file
// (zlib's gzread ignores it silently, so a damaged or appended-to file read as if whole).
// Concatenated members, as `cat a.gz b.gz` makes them, are one valid stream, as for gzip(1).
#include <gtest/gtest.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/carmen_writer.hpp"
#include "formats_test_support.hpp"

namespace bioloc::carmen {
namespace {

// The bytes of a gzip log holding `count` ODOM messages from stamp `t0` on.
std::string gzipLog(const test::ScratchDir& dir, const std::string& name, int count, double t0) {
  const auto path = dir.file(name);
  {
    LogWriter writer(path);
    for (int i = 0; i < count; ++i) {
      const double t = t0 + i;
      writer.write(OdomMessage{{0.1 * i, 0.0, 0.0}, 0.0, 0.0, 0.0, {t, "h", t}});
    }
    writer.close();
  }
  return test::readBytes(path);
}

void expectTrailingDataError(const std::string& bytes, const test::ScratchDir& dir) {
  const auto path = dir.file("damaged.log.gz");
  test::writeBytes(path, bytes);
  try {
    (void)test::readAll(path);
    ADD_FAILURE() << "trailing data accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_NE(std::string(e.what()).find("after the end of the gzip stream"), std::string::npos)
        << e.what();
  }
}

TEST(GzipTrailing, ConcatenatedMembersReadAsOneLog) {
  test::ScratchDir dir;
  const std::string both = gzipLog(dir, "a.log.gz", 3, 0.0) + gzipLog(dir, "b.log.gz", 2, 10.0);
  test::writeBytes(dir.file("both.log.gz"), both);
  const std::vector<Message> messages = test::readAll(dir.file("both.log.gz"));
  ASSERT_EQ(messages.size(), 5u);
  EXPECT_DOUBLE_EQ(ipcStamp(messages[2]), 2.0);
  EXPECT_DOUBLE_EQ(ipcStamp(messages[3]), 10.0);
}

TEST(GzipTrailing, TextAfterTheLastMemberIsAnError) {
  test::ScratchDir dir;
  expectTrailingDataError(gzipLog(dir, "a.log.gz", 3, 0.0) + "ODOM 1 2 3 0 0 0 9 h 9\n", dir);
}

TEST(GzipTrailing, ASingleTrailingByteIsAnError) {
  test::ScratchDir dir;
  expectTrailingDataError(gzipLog(dir, "a.log.gz", 3, 0.0) + "\x1f", dir);
}

TEST(GzipTrailing, TrailingZerosAreAnError) {
  test::ScratchDir dir;
  expectTrailingDataError(gzipLog(dir, "a.log.gz", 3, 0.0) + std::string(4096, '\0'), dir);
}

TEST(GzipTrailing, GarbageAfterConcatenatedMembersIsAnError) {
  test::ScratchDir dir;
  expectTrailingDataError(
      gzipLog(dir, "a.log.gz", 3, 0.0) + gzipLog(dir, "b.log.gz", 2, 10.0) + "garbage", dir);
}

TEST(GzipTrailing, AGzipLogReadsWhole) {
  test::ScratchDir dir;
  test::writeBytes(dir.file("ok.log.gz"), gzipLog(dir, "a.log.gz", 2000, 0.0));
  EXPECT_EQ(test::readAll(dir.file("ok.log.gz")).size(), 2000u);
}

}  // namespace
}  // namespace bioloc::carmen
