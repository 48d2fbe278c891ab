// The output module's single files: atomic replacement, refused targets, checked writes.
#include "bioloc/io/output_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <zlib.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/io/output_path.hpp"
#include "io/io_test_support.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
using test::entriesOf;
using test::readBytes;
using test::writeBytes;

using OutputFileTest = test::OutputModuleTest;

TEST_F(OutputFileTest, TheNewFileAppearsOnlyOnCommit) {
  const fs::path target = dir.file("est.tum");
  writeBytes(target, "old\n");
  {
    io::OutputFile out(target);
    out.write("new ");
    out.write("content\n");
    EXPECT_EQ(readBytes(target), "old\n");
    EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"est.tum"});
    out.commit();
  }
  EXPECT_EQ(readBytes(target), "new content\n");
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"est.tum"});
}

TEST_F(OutputFileTest, WithoutCommitTheOldFileStaysAndNothingIsLeft) {
  const fs::path target = dir.file("est.tum");
  writeBytes(target, "old\n");
  {
    io::OutputFile out(target);
    out.write(std::string(3 << 20, 'x'));  // past the buffer: data reached the temp file
  }
  EXPECT_EQ(readBytes(target), "old\n");
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"est.tum"});
}

TEST_F(OutputFileTest, AUsersOwnTmpFileIsNeverTouched) {
  writeBytes(dir.file("est.tum.tmp"), "mine\n");
  io::writeFileAtomically(dir.file("est.tum"), "poses\n");
  EXPECT_EQ(readBytes(dir.file("est.tum.tmp")), "mine\n");
  EXPECT_EQ(entriesOf(dir.path()), (std::set<std::string>{"est.tum", "est.tum.tmp"}));
}

TEST_F(OutputFileTest, RefusesDevicesFifosAndDirectories) {
  EXPECT_THROW(io::OutputFile("/dev/null"), OutputPathError);
  EXPECT_THROW(io::OutputFile("/dev/full"), OutputPathError);
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
  EXPECT_THROW(io::OutputFile(dir.file("fifo")), OutputPathError);
  fs::create_directory(dir.file("sub"));
  EXPECT_THROW(io::OutputFile(dir.file("sub")), OutputPathError);
  EXPECT_THROW(io::OutputFile(dir.path().string() + "/x/"), OutputPathError);
  struct stat null_info {};
  ASSERT_EQ(::stat("/dev/null", &null_info), 0);
  EXPECT_TRUE(S_ISCHR(null_info.st_mode));
}

TEST_F(OutputFileTest, RefusesAMissingDirectoryBeforeAnyWork) {
  try {
    io::checkOutputFile(dir.file("absent/est.tum"));
    FAIL() << "accepted a path in a missing directory";
  } catch (const OutputPathError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("absent"), std::string::npos) << e.what();
  }
}

TEST_F(OutputFileTest, RefusesANotedInputThroughAnyName) {
  const fs::path input = dir.file("run.log");
  writeBytes(input, "ODOM 0 0 0 0 0 0 0 h 0\n");
  fs::create_hard_link(input, dir.file("hard.log"));
  fs::create_symlink(input, dir.file("soft.log"));
  io::noteInput(input);
  for (const char* name : {"run.log", "hard.log", "soft.log"}) {
    EXPECT_THROW(io::OutputFile(dir.file(name)), OutputPathError) << name;
  }
  EXPECT_EQ(readBytes(input), "ODOM 0 0 0 0 0 0 0 h 0\n");
  io::forgetInputs();
  EXPECT_NO_THROW(io::checkOutputFile(input));
}

TEST_F(OutputFileTest, ASymlinkToAFileIsKeptAndItsTargetReplaced) {
  writeBytes(dir.file("real.tum"), "old\n");
  fs::create_symlink("real.tum", dir.file("link.tum"));
  io::writeFileAtomically(dir.file("link.tum"), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir.file("link.tum")));
  EXPECT_EQ(readBytes(dir.file("real.tum")), "new\n");
}

TEST_F(OutputFileTest, ASymlinkToADeviceOrNowhereIsRefused) {
  fs::create_symlink("/dev/full", dir.file("full.json"));
  EXPECT_THROW(io::OutputFile(dir.file("full.json")), OutputPathError);
  fs::create_symlink(dir.file("absent/x"), dir.file("dangling.json"));
  EXPECT_THROW(io::OutputFile(dir.file("dangling.json")), OutputPathError);
  EXPECT_TRUE(fs::is_symlink(dir.file("full.json")));
}

TEST_F(OutputFileTest, KeepsThePermissionsOfTheFileItReplaces) {
  const fs::path target = dir.file("shared.csv");
  writeBytes(target, "a\n");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  io::writeFileAtomically(target, "b\n");
  EXPECT_EQ(fs::status(target).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(OutputFileTest, GzipTargetsAreCompressed) {
  const fs::path target = dir.file("run.log.gz");
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "ODOM " + std::to_string(i) + " 0 0 0 0 0\n";
  io::writeFileAtomically(target, text);
  const std::string bytes = readBytes(target);
  ASSERT_GE(bytes.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8b);
  EXPECT_LT(bytes.size(), text.size() / 4);
  gzFile in = gzopen(target.c_str(), "rb");
  ASSERT_NE(in, nullptr);
  std::string back(text.size() + 16, '\0');
  const int n = gzread(in, back.data(), static_cast<unsigned>(back.size()));
  gzclose(in);
  back.resize(static_cast<std::size_t>(n));
  EXPECT_EQ(back, text);
}

TEST_F(OutputFileTest, AFailedWriteIsAnErrorAndKeepsTheOldFile) {
  const fs::path target = dir.file("results.csv");
  writeBytes(target, "old\n");
  // A file size limit makes write(2) fail with EFBIG, as a full disk fails with ENOSPC.
  const int code = test::inChild([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      io::writeFileAtomically(target, std::string(64 << 10, 'x'));
    } catch (const WriteError& e) {
      return std::string(e.what()).find("results.csv") != std::string::npos ? 0 : 2;
    }
    return 1;
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(readBytes(target), "old\n");
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"results.csv"});
}

TEST_F(OutputFileTest, TempsOfKilledProcessesAreSweptButLiveOnesKept) {
  // A pid that is certainly dead: a child that has been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = ".est.tum.bioloc-" + std::to_string(child) + "-0";
  const std::string live = ".est.tum.bioloc-" + std::to_string(::getpid()) + "-999999";
  writeBytes(dir.file(stale), "stale");
  writeBytes(dir.file(live), "live");
  writeBytes(dir.file(".est.tum.bioloc-notapid"), "other");
  io::writeFileAtomically(dir.file("est.tum"), "x\n");
  EXPECT_EQ(entriesOf(dir.path()),
            (std::set<std::string>{"est.tum", live, ".est.tum.bioloc-notapid"}));
}

}  // namespace
}  // namespace bioloc
