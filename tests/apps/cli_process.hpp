#pragma once

// Runs the bioloc binary for the end-to-end output-safety suites with an argument vector
// (fork + execv, never a shell), and the helpers those suites share: how a run ended, a
// file size limit (RLIMIT_FSIZE with SIGXFSZ ignored, so that writes fail with EFBIG), a
// signal sent after a delay, snapshots of a directory tree, and a short simulated case.
//
// Used by cli_output_safety_test.cpp, cli_interrupt_test.cpp and
// cli_output_property_test.cpp.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <fnmatch.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <zlib.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "support/scratch_files.hpp"

namespace bioloc::test {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Running a process
// ---------------------------------------------------------------------------------------

/// @brief How to run one process.
struct ProcessOptions {
  /// Working directory of the child (empty: the test's).
  fs::path cwd;
  /// The child (and its process group) is killed with SIGKILL after this long.
  std::chrono::milliseconds timeout{std::chrono::minutes(5)};
  /// RLIMIT_FSIZE of the child in bytes, with SIGXFSZ ignored: a write past it fails with
  /// EFBIG, as on a full disk.
  std::optional<rlim_t> file_size_limit;
  /// Send this signal (e.g. SIGKILL, SIGTERM) to the child `signal_delay` after its start,
  /// if it is still running then.
  std::optional<int> signal;
  std::chrono::milliseconds signal_delay{0};
  /// When set, `signal_delay` counts from the moment the output first contains this text
  /// (e.g. the end of a progress line, to aim the signal at the writes that follow it).
  std::string signal_after_output;
};

/// @brief How a process ended, and everything it printed (stdout and stderr interleaved).
struct ProcessResult {
  bool exited = false;                ///< it called exit(): exit_code holds the status
  int exit_code = -1;                 ///< WEXITSTATUS, or -1
  bool signaled = false;              ///< a signal ended it: term_signal holds which
  int term_signal = 0;                ///< WTERMSIG, or 0
  bool timed_out = false;             ///< the runner killed it after ProcessOptions::timeout
  bool signal_sent = false;           ///< ProcessOptions::signal was delivered while it ran
  std::chrono::milliseconds wall{0};  ///< from fork to the end of the child
  std::string output;

  /// @brief One line for assertion messages.
  [[nodiscard]] std::string describe() const {
    std::ostringstream s;
    if (timed_out) s << "timed out; ";
    if (exited) s << "exit " << exit_code;
    if (signaled) s << "killed by signal " << term_signal << " (" << strsignal(term_signal) << ")";
    s << " after " << wall.count() << " ms" << (signal_sent ? " (signal sent)" : "")
      << "; output:\n"
      << output;
    return s.str();
  }
};

/// @brief Runs `argv[0]` with the arguments `argv` (no shell, no word splitting), waits for
/// it and returns how it ended. The child runs in its own process group; anything it left
/// running (e.g. a plotting script) is killed when it ends.
inline ProcessResult runProcess(const std::vector<std::string>& argv,
                                const ProcessOptions& options = {}) {
  ProcessResult result;
  if (argv.empty()) return result;
  // Everything the child needs is prepared before fork: after it, only async-signal-safe
  // calls are made.
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  cargv.reserve(args.size() + 1);
  for (std::string& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string cwd = options.cwd.string();

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    ADD_FAILURE() << "pipe2: " << std::strerror(errno);
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork: " << std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return result;
  }
  if (pid == 0) {
    setpgid(0, 0);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    signal(SIGXFSZ, SIG_DFL);
    if (options.file_size_limit) {
      const struct rlimit limit { *options.file_size_limit, *options.file_size_limit };
      if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(126);
      signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
    }
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  setpgid(pid, pid);  // also from the parent, so that it holds before we signal the group
  close(fds[1]);
  const int out = fds[0];
  fcntl(out, F_SETFL, fcntl(out, F_GETFL) | O_NONBLOCK);

  const auto drain = [&] {
    char buffer[4096];
    for (;;) {
      const ssize_t n = read(out, buffer, sizeof buffer);
      if (n > 0) {
        result.output.append(buffer, static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      return n == 0;  // true at end of file
    }
  };

  int status = 0;
  bool reaped = false;
  bool eof = false;
  std::optional<std::chrono::steady_clock::time_point> signal_clock;
  if (options.signal_after_output.empty()) signal_clock = start;
  while (!reaped) {
    if (!eof) {
      pollfd p{out, POLLIN, 0};
      poll(&p, 1, 10);
      eof = drain();
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) {
      reaped = true;
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    const auto elapsed = now - start;
    if (!signal_clock && result.output.find(options.signal_after_output) != std::string::npos) {
      signal_clock = now;
    }
    if (options.signal && !result.signal_sent && signal_clock &&
        now - *signal_clock >= options.signal_delay) {
      if (kill(pid, *options.signal) == 0) result.signal_sent = true;
    }
    if (elapsed >= options.timeout && !result.timed_out) {
      result.timed_out = true;
      kill(-pid, SIGKILL);
    }
  }
  result.wall = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - start);
  // Whatever the child started and left behind (its group) ends with it; then the pipe
  // reaches its end.
  kill(-pid, SIGKILL);
  const auto drain_until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!eof && std::chrono::steady_clock::now() < drain_until) {
    pollfd p{out, POLLIN, 0};
    poll(&p, 1, 20);
    eof = drain();
  }
  close(out);

  if (WIFEXITED(status)) {
    result.exited = true;
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signaled = true;
    result.term_signal = WTERMSIG(status);
  }
  return result;
}

/// @brief Runs `bioloc <args...>` (BIOLOC_CLI) with an argument vector.
inline ProcessResult bioloc(const std::vector<std::string>& args,
                            const ProcessOptions& options = {}) {
  std::vector<std::string> argv{BIOLOC_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProcess(argv, options);
}

/// @brief A bundled data path (BIOLOC_DATA_DIR).
inline fs::path bundled(const std::string& relative) {
  return fs::path(BIOLOC_DATA_DIR) / relative;
}

// ---------------------------------------------------------------------------------------
// What a run printed
// ---------------------------------------------------------------------------------------

/// @brief The lines of `text` that hold anything but blanks (progress lines written with
/// '\r' count as separate lines).
inline std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  const auto flush = [&] {
    if (line.find_first_not_of(" \t") != std::string::npos) lines.push_back(line);
    line.clear();
  };
  for (const char c : text) {
    if (c == '\n' || c == '\r') {
      flush();
    } else {
      line.push_back(c);
    }
  }
  flush();
  return lines;
}

/// @brief Whether `text` contains `needle`.
inline bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

/// @brief The contract of an error: at least one line, every line of the error starting
/// with "bioloc: ", one of them naming `name` (a path or a file name).
inline ::testing::AssertionResult isOneLineErrorNaming(const ProcessResult& r,
                                                       const std::string& name) {
  const std::vector<std::string> lines = nonEmptyLines(r.output);
  if (lines.size() != 1) {
    return ::testing::AssertionFailure()
           << "expected exactly one line of error, got " << lines.size() << ":\n"
           << r.output;
  }
  if (lines[0].rfind("bioloc: ", 0) != 0) {
    return ::testing::AssertionFailure()
           << "the error does not start with 'bioloc: ': " << lines[0];
  }
  if (!name.empty() && !contains(lines[0], name)) {
    return ::testing::AssertionFailure() << "the error does not name " << name << ": " << lines[0];
  }
  return ::testing::AssertionSuccess();
}

/// @brief Whether some line of the output starts with "bioloc: " and names `name`.
inline ::testing::AssertionResult hasErrorLineNaming(const ProcessResult& r,
                                                     const std::string& name) {
  for (const std::string& line : nonEmptyLines(r.output)) {
    if (line.rfind("bioloc: ", 0) == 0 && contains(line, name)) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no line 'bioloc: ...' naming " << name << " in:\n"
                                       << r.output;
}

/// @brief Whether some line of the output starts with "bioloc: " and names one of `names`
/// (e.g. the path as given, or the file it resolves to).
inline ::testing::AssertionResult hasErrorLineNamingAny(const ProcessResult& r,
                                                        const std::vector<std::string>& names) {
  for (const std::string& line : nonEmptyLines(r.output)) {
    if (line.rfind("bioloc: ", 0) != 0) continue;
    for (const std::string& name : names) {
      if (contains(line, name)) return ::testing::AssertionSuccess();
    }
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : " or ") + name;
  return ::testing::AssertionFailure() << "no line 'bioloc: ...' naming " << list << " in:\n"
                                       << r.output;
}

// ---------------------------------------------------------------------------------------
// Files and trees
// ---------------------------------------------------------------------------------------

/// @brief What one entry of a tree is: type (f file, d directory, l symlink, c character
/// device, p FIFO, s socket, b block device, ? other) and content (the bytes of a file,
/// the target of a symlink, empty otherwise), plus the inode (to see a replaced file).
struct EntryState {
  char type = '?';
  std::string content;
  ino_t inode = 0;

  bool operator==(const EntryState& o) const { return type == o.type && content == o.content; }
};

/// @brief The state of one path, without following a final symlink; nullopt if absent.
inline std::optional<EntryState> entryState(const fs::path& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return std::nullopt;
  EntryState e;
  e.inode = st.st_ino;
  if (S_ISREG(st.st_mode)) {
    e.type = 'f';
    e.content = readBytes(path);
  } else if (S_ISDIR(st.st_mode)) {
    e.type = 'd';
  } else if (S_ISLNK(st.st_mode)) {
    e.type = 'l';
    std::error_code ec;
    e.content = fs::read_symlink(path, ec).string();
  } else if (S_ISCHR(st.st_mode)) {
    e.type = 'c';
  } else if (S_ISFIFO(st.st_mode)) {
    e.type = 'p';
  } else if (S_ISSOCK(st.st_mode)) {
    e.type = 's';
  } else if (S_ISBLK(st.st_mode)) {
    e.type = 'b';
  }
  return e;
}

/// @brief Every entry under `root` (relative path -> state), symlinks not followed.
using TreeSnapshot = std::map<std::string, EntryState>;

inline TreeSnapshot snapshotTree(const fs::path& root) {
  TreeSnapshot tree;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(root, ec))) return tree;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::none, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), root);
    if (auto e = entryState(it->path())) tree[rel.string()] = *e;
  }
  return tree;
}

/// @brief The names directly in `dir`.
inline std::set<std::string> entryNames(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    names.insert(it->path().filename().string());
  }
  return names;
}

/// @brief The names in `dir` that start with '.' (bioloc's temp and staging names do).
inline std::set<std::string> hiddenEntries(const fs::path& dir) {
  std::set<std::string> hidden;
  for (const std::string& n : entryNames(dir)) {
    if (!n.empty() && n[0] == '.') hidden.insert(n);
  }
  return hidden;
}

inline std::string joinNames(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

/// @brief Compares two snapshots of one tree: the entries of `before` that are missing or
/// changed in `after`, and the entries of `after` that are new and not `allowed_new`
/// (shell patterns on the relative path, fnmatch with FNM_PATHNAME). Empty: as expected.
inline std::string treeChanges(const TreeSnapshot& before, const TreeSnapshot& after,
                               const std::vector<std::string>& allowed_new = {}) {
  std::ostringstream s;
  for (const auto& [path, state] : before) {
    const auto it = after.find(path);
    if (it == after.end()) {
      s << "  removed: " << path << "\n";
    } else if (!(it->second == state)) {
      s << "  changed: " << path << " (type " << state.type << " -> " << it->second.type << ", "
        << state.content.size() << " -> " << it->second.content.size() << " bytes)\n";
    }
  }
  for (const auto& [path, state] : after) {
    if (before.count(path) != 0) continue;
    bool ok = false;
    for (const std::string& pattern : allowed_new) {
      if (fnmatch(pattern.c_str(), path.c_str(), FNM_PATHNAME) == 0) ok = true;
    }
    if (!ok) s << "  new, not an output: " << path << " (type " << state.type << ")\n";
  }
  return s.str();
}

/// @brief Text for a message: at most 40 characters, control characters escaped.
inline std::string excerpt(const std::string& bytes, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < bytes.size() && i < from + 40; ++i) {
    const char c = bytes[i];
    if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) {
      out += '?';
    } else {
      out += c;
    }
  }
  return out;
}

/// @brief Byte equality, with a short message (sizes, first difference) instead of a dump
/// of two large files.
inline ::testing::AssertionResult sameBytes(const std::string& actual,
                                            const std::string& expected) {
  if (actual == expected) return ::testing::AssertionSuccess();
  std::size_t i = 0;
  while (i < actual.size() && i < expected.size() && actual[i] == expected[i]) ++i;
  return ::testing::AssertionFailure()
         << actual.size() << " bytes where " << expected.size()
         << " were expected; first difference at byte " << i << ": \"" << excerpt(actual, i)
         << "\" instead of \"" << excerpt(expected, i) << "\"";
}

/// @brief Copies a file (content only).
inline void copyFile(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

/// @brief Copies every regular file of directory `from` into `to` (created).
inline void copyDirectoryFiles(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (e.is_regular_file()) copyFile(e.path(), to / e.path().filename());
  }
}

/// @brief Whether `path` (not following a final symlink) is a character device.
inline bool isCharacterDevice(const fs::path& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

/// @brief Whether `path` is a symlink whose target reads `target`.
inline bool isSymlinkTo(const fs::path& path, const fs::path& target) {
  std::error_code ec;
  return fs::is_symlink(fs::symlink_status(path, ec)) && fs::read_symlink(path, ec) == target;
}

/// @brief Number of '\n' in `text`.
inline std::size_t lineCount(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

/// @brief A test that writes to a shared system path (/dev/null, /dev/stdout) puts it back
/// if a faulty bioloc replaced it, so that one failing test does not break the machine.
class SystemPathGuard {
 public:
  /// @brief /dev/null-like: a character device with `major`, `minor`.
  static SystemPathGuard device(fs::path path, unsigned major, unsigned minor) {
    SystemPathGuard g(std::move(path));
    g.major_ = major;
    g.minor_ = minor;
    return g;
  }
  /// @brief /dev/stdout-like: a symlink to `target`.
  static SystemPathGuard symlink(fs::path path, fs::path target) {
    SystemPathGuard g(std::move(path));
    g.link_target_ = std::move(target);
    return g;
  }
  SystemPathGuard(SystemPathGuard&&) = default;
  ~SystemPathGuard() { restore(); }

  /// @brief Puts the path back if it is not what it was; returns whether it had to.
  bool restore() {
    std::error_code ec;
    if (!link_target_.empty()) {
      if (isSymlinkTo(path_, link_target_)) return false;
      fs::remove(path_, ec);
      fs::create_symlink(link_target_, path_, ec);
      return true;
    }
    if (path_.empty() || isCharacterDevice(path_)) return false;
    fs::remove(path_, ec);
    if (mknod(path_.c_str(), S_IFCHR | 0666, makedev(major_, minor_)) == 0) {
      chmod(path_.c_str(), 0666);
    }
    return true;
  }

 private:
  explicit SystemPathGuard(fs::path path) : path_(std::move(path)) {}
  fs::path path_;
  fs::path link_target_;
  unsigned major_ = 0, minor_ = 0;
};

// ---------------------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------------------

/// @brief The argument list of the short simulated case every suite runs on: 20 s of the
/// maze, 72 beams, 201 scans (a run takes well under a second).
inline std::vector<std::string> shortCaseSimulateArgs(const fs::path& output,
                                                      const std::string& duration = "20") {
  return {"simulate", "--world", "maze",     "--scenario",   "tracking",
          "--seed",   "1",       "--beams",  "72",           "--duration",
          duration,   "--quiet", "--output", output.string()};
}

/// @brief A short tracking case, made once per test process and never written again:
/// map.yaml + map.pgm, run.log, groundtruth.tum, meta.json and landmarks.txt (the view
/// cells of a mapping pass over the same log). Copy it before a test that could harm it.
inline const fs::path& shortCase() {
  static ScratchDir dir;
  static const fs::path path = [] {
    const fs::path c = dir.file("case");
    const ProcessResult sim = bioloc(shortCaseSimulateArgs(c));
    EXPECT_TRUE(sim.exited && sim.exit_code == 0) << sim.describe();
    const ProcessResult map = bioloc({"map", "--log", (c / "run.log").string(), "--poses",
                                      "truepos", "--output", dir.file("lm").string()});
    EXPECT_TRUE(map.exited && map.exit_code == 0) << map.describe();
    std::error_code ec;
    fs::copy_file(dir.file("lm") / "landmarks.txt", c / "landmarks.txt", ec);
    EXPECT_FALSE(ec) << ec.message();
    return c;
  }();
  return path;
}

/// @brief A copy of the short case in `to` (every file).
inline void copyShortCase(const fs::path& to) { copyDirectoryFiles(shortCase(), to); }

/// @brief The case's initial pose as "X,Y,YAW" for --initial-pose (from its meta.json,
/// printed with all digits).
inline std::string shortCaseInitialPose() {
  static const std::string pose = [] {
    const std::string meta = readBytes(shortCase() / "meta.json");
    const auto open = meta.find('[', meta.find("\"initial_pose\""));
    const auto close = meta.find(']', open);
    std::string inside = meta.substr(open + 1, close - open - 1);
    std::string compact;
    for (const char c : inside) {
      if (c != ' ' && c != '\n' && c != '\r' && c != '\t') compact.push_back(c);
    }
    return compact;
  }();
  return pose;
}

/// @brief A small synthetic point cloud (OctoMap scan log: one "x y z" per line): a ring
/// of 360 points 2 m around the sensor at three heights.
inline std::string smallCloudText() {
  std::ostringstream s;
  s.precision(6);
  for (int i = 0; i < 360; ++i) {
    const double a = static_cast<double>(i) * 3.14159265358979 / 180.0;
    for (const double z : {0.1, 0.5, 1.0}) {
      s << 2.0 * std::cos(a) << ' ' << 2.0 * std::sin(a) << ' ' << z << '\n';
    }
  }
  return s.str();
}

/// @brief The first `lines` lines of a bundled Radish corrected log, as text (a short
/// input for `convert radish`).
inline std::string radishLogHead(std::size_t lines) {
  const fs::path path = bundled("radish/freiburg-101-corrected.log.gz");
  gzFile in = gzopen(path.c_str(), "rb");
  if (in == nullptr) {
    ADD_FAILURE() << "cannot open " << path;
    return {};
  }
  std::string text;
  std::size_t n = 0;
  char buffer[8192];
  while (n < lines && gzgets(in, buffer, sizeof buffer) != nullptr) {
    text += buffer;
    if (!text.empty() && text.back() == '\n') ++n;
  }
  gzclose(in);
  return text;
}

}  // namespace bioloc::test
