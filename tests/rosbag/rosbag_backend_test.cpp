// The bag backend (librosbag-storage's side) is a module that bioloc::frontend opens only
// when a bag is read: a command without a bag never maps the ROS libraries, and a missing or
// broken module is one error line with exit code 2, never a crash. A static build links the
// backend in; these tests skip there.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "apps/cli_process.hpp"
#include "bioloc/frontend/rosbag_reader.hpp"
#include "rosbag/bag_writing.hpp"
#include "support/scratch_files.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;
using test::bioloc;
using test::contains;

// The shared library that defines `symbol` in this process (the test binary itself when
// bioloc is linked statically).
fs::path libraryOf(const void* symbol) {
  Dl_info info{};
  if (dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return {};
  return fs::path(info.dli_fname);
}

bool frontendIsShared() {
  return libraryOf(reinterpret_cast<const void*>(&summarizeBag))
             .filename()
             .string()
             .rfind("libbioloc_frontend", 0) == 0;
}

// Sets an environment variable for the processes the test starts, and restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class RosbagBackend : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!frontendIsShared()) GTEST_SKIP() << "static build: the bag backend is linked in";
    test::writeSmallBag(bag_);
  }

  // What the dynamic loader loads for `bioloc <args...>` (LD_DEBUG=libs), and the output.
  static test::ProcessResult withLoaderTrace(const std::vector<std::string>& args) {
    const ScopedEnv trace("LD_DEBUG", "libs");
    return bioloc(args);
  }

  // Every bag command with the backend at `module`: one error line naming the bag and the
  // backend, exit code 2, nothing written.
  void expectEveryBagCommandFails(const std::string& module, const std::string& reason) {
    const ScopedEnv backend("BIOLOC_ROSBAG_BACKEND", module);
    const fs::path out = scratch_.path() / "out.log";
    const std::vector<std::vector<std::string>> commands{
        {"info", bag_.string()},
        {"convert", "bag", bag_.string(), "--scan-topic", "/scan", "--odom-topic", "/odom",
         "--output", out.string()},
        {"localize", "--bag", bag_.string(), "--scan-topic", "/scan", "--odom-topic", "/odom",
         "--map", test::bundled("sim-maze-tracking/map.yaml").string(), "--initial-pose",
         "14.25,4.95,2.356", "--output", out.string(), "--quiet"}};
    for (const auto& args : commands) {
      const test::ProcessResult r = bioloc(args);
      EXPECT_TRUE(r.exited) << args[0] << ": " << r.describe();
      EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.output;
      EXPECT_TRUE(test::isOneLineErrorNaming(r, "small.bag")) << args[0];
      EXPECT_TRUE(contains(r.output, "cannot read ROS bags: the bag backend does not load"))
          << r.output;
      EXPECT_TRUE(contains(r.output, reason)) << r.output;
      EXPECT_FALSE(fs::exists(out)) << args[0];
    }
  }

  test::ScratchDir scratch_;
  fs::path bag_ = scratch_.path() / "small.bag";
};

TEST_F(RosbagBackend, RosLibrariesAreMappedOnlyWhenABagIsRead) {
  const std::string log = test::bundled("sim-maze-tracking/run.log").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, std::vector<std::string>{"info", log}}) {
    const test::ProcessResult r = withLoaderTrace(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "libbioloc_frontend")) << "no loader trace:\n" << r.output;
    EXPECT_FALSE(contains(r.output, "librosbag_storage")) << args[0];
    EXPECT_FALSE(contains(r.output, "libpython")) << args[0];
    EXPECT_FALSE(contains(r.output, "libbioloc_rosbag")) << args[0];
  }
  const test::ProcessResult bag = withLoaderTrace({"info", bag_.string()});
  ASSERT_EQ(bag.exit_code, 0) << bag.output;
  EXPECT_TRUE(contains(bag.output, "libbioloc_rosbag.so")) << bag.output;
  EXPECT_TRUE(contains(bag.output, "librosbag_storage")) << bag.output;
  EXPECT_TRUE(contains(bag.output, "21 msgs")) << bag.output;
}

TEST_F(RosbagBackend, MissingModuleIsOneErrorLine) {
  expectEveryBagCommandFails((scratch_.path() / "none" / "libbioloc_rosbag.so").string(),
                             "No such file");
}

TEST_F(RosbagBackend, ModuleThatIsNoLibraryIsOneErrorLine) {
  const fs::path fake = scratch_.path() / "libbioloc_rosbag.so";
  test::writeBytes(fake, "not a shared library\n");
  expectEveryBagCommandFails(fake.string(), fake.string());
}

TEST_F(RosbagBackend, LibraryWithoutTheEntryPointIsOneErrorLine) {
  // libbioloc_frontend itself: a shared library, but not the backend.
  const fs::path frontend = libraryOf(reinterpret_cast<const void*>(&summarizeBag));
  expectEveryBagCommandFails(frontend.string(), "no bioloc_rosbag_backend()");
}

TEST_F(RosbagBackend, ExplicitModulePathIsUsed) {
  // The module beside libbioloc_frontend, named explicitly: the same as finding it there.
  const fs::path module = libraryOf(reinterpret_cast<const void*>(&summarizeBag)).parent_path() /
                          "bioloc" / "libbioloc_rosbag.so";
  ASSERT_TRUE(fs::exists(module)) << module;
  const ScopedEnv backend("BIOLOC_ROSBAG_BACKEND", module.string());
  const test::ProcessResult r = bioloc({"info", bag_.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "21 msgs")) << r.output;
}

}  // namespace
}  // namespace bioloc
