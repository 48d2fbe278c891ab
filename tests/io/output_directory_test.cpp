// The output module's directories: all or nothing, the user's files kept, stale ones gone.
#include "bioloc/io/output_directory.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/io/input_registry.hpp"
#include "bioloc/io/output_file.hpp"
#include "bioloc/io/signal_cleanup.hpp"
#include "io/io_test_support.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
using test::entriesOf;
using test::readBytes;
using test::writeBytes;

io::DirectoryLayout mapLayout() { return {{"map.yaml", "map.pgm", "landmarks.txt"}, {"*.png"}}; }

ino_t inodeOf(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 ? info.st_ino : 0;
}

using OutputDirectoryTest = test::OutputModuleTest;

TEST_F(OutputDirectoryTest, ANewDirectoryAppearsWholeOnCommit) {
  const fs::path target = dir.file("maps/fr079");
  io::OutputDirectory out(target, mapLayout());
  io::writeFileAtomically(out.file("map.yaml"), "yaml");
  io::writeFileAtomically(out.file("map.pgm"), "pgm");
  EXPECT_FALSE(fs::exists(target));
  out.commit();
  EXPECT_EQ(entriesOf(target), (std::set<std::string>{"map.pgm", "map.yaml"}));
  EXPECT_EQ(entriesOf(target.parent_path()), std::set<std::string>{"fr079"});
}

TEST_F(OutputDirectoryTest, ReplacesItsOwnFilesDropsStaleOnesAndKeepsTheUsers) {
  const fs::path target = dir.file("map");
  fs::create_directories(target / "notes");
  writeBytes(target / "map.yaml", "old yaml");
  writeBytes(target / "map.pgm", "old pgm");
  writeBytes(target / "landmarks.txt", "old landmarks");
  writeBytes(target / "old.png", "old figure");
  writeBytes(target / "README.txt", "the user's");
  writeBytes(target / "notes" / "a.txt", "nested");
  const ino_t readme = inodeOf(target / "README.txt");
  {
    io::OutputDirectory out(target, mapLayout());
    io::writeFileAtomically(out.file("map.yaml"), "new yaml");
    io::writeFileAtomically(out.file("map.pgm"), "new pgm");
    out.commit();
  }
  EXPECT_EQ(entriesOf(target),
            (std::set<std::string>{"README.txt", "map.pgm", "map.yaml", "notes"}));
  EXPECT_EQ(readBytes(target / "map.yaml"), "new yaml");
  EXPECT_EQ(readBytes(target / "README.txt"), "the user's");
  EXPECT_EQ(inodeOf(target / "README.txt"), readme);
  EXPECT_EQ(readBytes(target / "notes" / "a.txt"), "nested");
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"map"});
}

TEST_F(OutputDirectoryTest, WithoutCommitTheOldDirectoryStaysAsItWas) {
  const fs::path target = dir.file("map");
  fs::create_directory(target);
  writeBytes(target / "map.yaml", "old yaml");
  {
    io::OutputDirectory out(target, mapLayout());
    io::writeFileAtomically(out.file("map.yaml"), "new yaml");
  }
  EXPECT_EQ(entriesOf(target), std::set<std::string>{"map.yaml"});
  EXPECT_EQ(readBytes(target / "map.yaml"), "old yaml");
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"map"});
}

TEST_F(OutputDirectoryTest, RefusesToReplaceAnInputOrAFile) {
  const fs::path target = dir.file("case");
  fs::create_directory(target);
  writeBytes(target / "map.yaml", "input yaml");
  io::noteInput(target / "map.yaml");
  EXPECT_THROW(io::OutputDirectory(target, mapLayout()), OutputPathError);
  writeBytes(dir.file("plain"), "x");
  EXPECT_THROW(io::OutputDirectory(dir.file("plain"), mapLayout()), OutputPathError);
  EXPECT_EQ(readBytes(target / "map.yaml"), "input yaml");
  EXPECT_EQ(entriesOf(dir.path()), (std::set<std::string>{"case", "plain"}));
}

TEST_F(OutputDirectoryTest, AnEntryOutsideTheLayoutIsAProgrammingError) {
  io::OutputDirectory out(dir.file("map"), mapLayout());
  EXPECT_THROW((void)out.file("run.log"), std::logic_error);
}

TEST_F(OutputDirectoryTest, RefusesANonEmptyDirectoryUnlessReplacing) {
  fs::create_directory(dir.file("case"));
  EXPECT_NO_THROW(io::refuseNonEmptyDirectory(dir.file("case"), false, "--force"));
  writeBytes(dir.file("case/x"), "x");
  EXPECT_THROW(io::refuseNonEmptyDirectory(dir.file("case"), false, "--force"), OutputPathError);
  EXPECT_NO_THROW(io::refuseNonEmptyDirectory(dir.file("case"), true, "--force"));
}

TEST_F(OutputDirectoryTest, SigtermRemovesTheStagingDirectoryAndEndsTheProcess) {
  const fs::path target = dir.file("map");
  fs::create_directory(target);
  writeBytes(target / "map.yaml", "old yaml");
  const int how = test::inChild([&] {
    io::installSignalCleanup();
    io::OutputDirectory out(target, mapLayout());
    io::writeFileAtomically(out.file("map.yaml"), "new yaml");
    io::writeFileAtomically(out.file("map.pgm"), "new pgm");
    ::raise(SIGTERM);
    return 0;  // not reached: the signal ends the process
  });
  EXPECT_EQ(how, 128 + SIGTERM);
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"map"});
  EXPECT_EQ(entriesOf(target), std::set<std::string>{"map.yaml"});
  EXPECT_EQ(readBytes(target / "map.yaml"), "old yaml");
}

TEST_F(OutputDirectoryTest, StagingLeftByAKilledProcessIsRemovedNextTime) {
  const fs::path target = dir.file("map");
  const int how = test::inChild([&] {
    io::OutputDirectory out(target, mapLayout());
    io::writeFileAtomically(out.file("map.yaml"), "new yaml");
    ::raise(SIGKILL);
    return 0;
  });
  EXPECT_EQ(how, 128 + SIGKILL);
  ASSERT_EQ(entriesOf(dir.path()).size(), 1u);  // the hidden staging directory
  io::OutputDirectory again(target, mapLayout());
  io::writeFileAtomically(again.file("map.yaml"), "yaml");
  again.commit();
  EXPECT_EQ(entriesOf(dir.path()), std::set<std::string>{"map"});
}

}  // namespace
}  // namespace bioloc
