// A PGM header is checked against the map size limit before the raster is read or
// allocated: a 40000 x 40000 image used to be read whole (1.6 GB, 14-20 s) before the
// limit refused it, and under a memory limit the run died "out of memory" naming no file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/pgm_io.hpp"
#include "maps/map_test_support.hpp"
#include "support/sanitizer_build.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

// A P5 file with this header and every raster byte the header promises, as a sparse file:
// it takes no disk space, but reading it means reading all of it.
fs::path sparsePgm(const fs::path& dir, const std::string& name, std::uint64_t width,
                   std::uint64_t height) {
  const std::string header =
      "P5\n# made by a test\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  const fs::path path = dir / name;
  test::writeFile(path, header);
  fs::resize_file(path, header.size() + width * height);
  return path;
}

// Exit codes of the child that reads under an address-space limit.
enum ChildOutcome : int {
  kInputErrorNamingTheFile = 0,
  kResourceLimitNamingTheFile = 1,
  kOutOfMemoryUnnamed = 2,
  kOtherError = 3,
  kNoError = 4,
};

// Reads `path` in a child process whose address space may grow by `headroom` bytes only,
// so that reading or allocating the raster fails there instead of taking the memory.
int readUnderMemoryLimit(const fs::path& path, std::uint64_t headroom) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::ifstream status("/proc/self/statm");
    std::uint64_t pages = 0;
    status >> pages;
    const std::uint64_t now = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
    const rlimit limit{now + headroom, now + headroom};
    setrlimit(RLIMIT_AS, &limit);
    int outcome = kNoError;
    try {
      (void)readPgm(path);
    } catch (const InputError& e) {
      outcome = e.source() == path.string() ? kInputErrorNamingTheFile : kOtherError;
    } catch (const ResourceLimitError& e) {
      outcome = std::string(e.what()).find(path.string()) != std::string::npos
                    ? kResourceLimitNamingTheFile
                    : kOtherError;
    } catch (const std::bad_alloc&) {
      outcome = kOutOfMemoryUnnamed;
    } catch (...) {
      outcome = kOtherError;
    }
    _exit(outcome);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PgmHeaderLimits, AHugeHeaderIsRefusedBeforeTheRasterIsRead) {
  const fs::path dir = test::freshTestDir();
  const fs::path path = sparsePgm(dir, "huge.pgm", 40000, 40000);  // 1.6 GB of raster
  const auto start = std::chrono::steady_clock::now();
  // 64 MiB of headroom: reading the 1.6 GB raster into memory is impossible.
  EXPECT_EQ(readUnderMemoryLimit(path, std::uint64_t{64} << 20), kInputErrorNamingTheFile);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0) << "the reader read the raster before checking the header";
  try {
    (void)readPgm(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_NE(std::string(e.what()).find("40000 x 40000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exceeds the limit"), std::string::npos) << e.what();
  }
}

TEST(PgmHeaderLimits, AHeaderOnlyFileFailsFastNamingTheFile) {
  const fs::path dir = test::freshTestDir();
  test::writeFile(dir / "header_only.pgm", "P5\n40000 40000\n255\n");
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)readPgm(dir / "header_only.pgm");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), (dir / "header_only.pgm").string());
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(PgmHeaderLimits, ARasterLongerThanTheHeaderSaysIsRefusedBeforeReadingIt) {
  const fs::path dir = test::freshTestDir();
  const fs::path path = dir / "long.pgm";
  test::writeFile(path, "P5\n2 2\n255\n");
  fs::resize_file(path, std::uint64_t{1} << 30);  // 1 GiB after a 4-pixel image
  EXPECT_EQ(readUnderMemoryLimit(path, std::uint64_t{64} << 20), kInputErrorNamingTheFile);
}

using test::kSanitized;

TEST(PgmHeaderLimits, RunningOutOfMemoryWithinTheLimitNamesTheFile) {
  // A sanitizer's allocator aborts on an address-space limit instead of failing the
  // allocation, so there is no std::bad_alloc to turn into an error.
  if (kSanitized) GTEST_SKIP() << "address-space limits abort sanitizer allocators";
  // 11000 x 11000 is within the 2^27-cell limit, but not within 64 MiB of headroom.
  const fs::path dir = test::freshTestDir();
  const fs::path path = sparsePgm(dir, "big.pgm", 11000, 11000);
  EXPECT_EQ(readUnderMemoryLimit(path, std::uint64_t{64} << 20), kResourceLimitNamingTheFile);
}

TEST(PgmHeaderLimits, LongHeaderCommentsStillRead) {
  // The header is read from the first bytes, more while it runs past them.
  const fs::path dir = test::freshTestDir();
  const std::string comment = "# " + std::string(10000, 'c') + "\n";
  test::writeFile(dir / "comment.pgm", "P5\n" + comment + "3 " + comment + "1\n255\n\x01\x02\x03");
  const PgmImage image = readPgm(dir / "comment.pgm");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.at(2, 0), 3);
  test::writeFile(dir / "ascii.pgm", "P2\n" + comment + "2 1\n9\n" + comment + "4 5\n");
  EXPECT_EQ(readPgm(dir / "ascii.pgm").at(1, 0), 5);
}

}  // namespace
}  // namespace bioloc
