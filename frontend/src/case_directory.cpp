#include "bioloc/frontend/case_directory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bioloc/core/error.hpp"
#include "bioloc/io/output_file.hpp"

namespace bioloc {

namespace {

constexpr const char* kScenarioKey = "scenario";
constexpr const char* kInitialPoseKey = "initial_pose";
constexpr const char* kInitialSigmaKey = "initial_sigma";
constexpr const char* kKidnapsKey = "kidnaps";

bool isScenario(const std::string& s) { return s == "tracking" || s == "global" || s == "kidnap"; }

bool isReservedKey(const std::string& key) {
  return key == kScenarioKey || key == kInitialPoseKey || key == kInitialSigmaKey ||
         key == kKidnapsKey;
}

std::string readWholeFile(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(path.string(), "no such file");
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string(), "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "cannot read");
  return text.str();
}

// nlohmann reports the byte offset of the character it stopped at.
std::size_t lineOfByte(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  return 1 + static_cast<std::size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line L,
// column C: "; the line is reported separately, so keep only the description.
std::string describeParseError(const nlohmann::json::parse_error& e) {
  const std::string what = e.what();
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : "JSON " + what.substr(colon + 2);
}

std::vector<double> finiteNumbers(const nlohmann::json& value, std::size_t expected_size,
                                  const std::string& source, const std::string& key,
                                  const std::string& shape) {
  const auto fail = [&] { throw InputError(source, "\"" + key + "\" must be " + shape); };
  if (!value.is_array()) fail();
  if (expected_size != 0 && value.size() != expected_size) fail();
  std::vector<double> numbers;
  for (const auto& item : value) {
    if (!item.is_number()) fail();
    const double v = item.get<double>();
    if (!std::isfinite(v)) fail();
    numbers.push_back(v);
  }
  return numbers;
}

bool isValidSigma(const std::array<double, 2>& sigma) {
  return std::all_of(sigma.begin(), sigma.end(),
                     [](double s) { return std::isfinite(s) && s >= 0.0; });
}

}  // namespace

CaseMeta readCaseMeta(const std::filesystem::path& meta_json) {
  const std::string source = meta_json.string();
  const std::string text = readWholeFile(meta_json);
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, lineOfByte(text, e.byte), describeParseError(e));
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large for a double; nlohmann gives no position for these.
    throw InputError(source, std::string("invalid JSON: ") + e.what());
  }
  if (!root.is_object()) throw InputError(source, "must hold a JSON object");
  CaseMeta meta;
  meta.extra = nlohmann::json::object();
  const auto scenario = root.find(kScenarioKey);
  if (scenario == root.end()) throw InputError(source, "\"scenario\" is missing");
  if (!scenario->is_string() || !isScenario(scenario->get<std::string>())) {
    throw InputError(source, "\"scenario\" must be \"tracking\", \"global\" or \"kidnap\", not " +
                                 scenario->dump());
  }
  meta.scenario = scenario->get<std::string>();
  for (const auto& [key, value] : root.items()) {
    if (key == kScenarioKey) continue;
    if (key == kInitialPoseKey) {
      if (value.is_null()) continue;
      const auto v = finiteNumbers(value, 3, source, key, "null or [x, y, yaw] (3 finite numbers)");
      meta.initial_pose = Pose2D{v[0], v[1], v[2]};
    } else if (key == kInitialSigmaKey) {
      if (value.is_null()) continue;
      const std::string shape = "null or [sigma_xy, sigma_yaw] (2 finite numbers >= 0)";
      const auto v = finiteNumbers(value, 2, source, key, shape);
      const std::array<double, 2> sigma = {v[0], v[1]};
      if (!isValidSigma(sigma)) throw InputError(source, "\"" + key + "\" must be " + shape);
      meta.initial_sigma = sigma;
    } else if (key == kKidnapsKey) {
      meta.kidnaps = finiteNumbers(value, 0, source, key, "an array of finite numbers (seconds)");
      if (!std::is_sorted(meta.kidnaps.begin(), meta.kidnaps.end())) {
        throw InputError(source, "\"kidnaps\" must be in non-decreasing time order");
      }
    } else {
      meta.extra[key] = value;
    }
  }
  return meta;
}

void writeCaseMeta(const std::filesystem::path& meta_json, const CaseMeta& meta) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("writeCaseMeta: " + what);
  };
  if (!isScenario(meta.scenario)) fail("unknown scenario \"" + meta.scenario + "\"");
  if (!meta.extra.is_object()) fail("extra must be a JSON object");
  nlohmann::json root = nlohmann::json::object();
  for (const auto& [key, value] : meta.extra.items()) {
    if (isReservedKey(key)) fail("extra holds the reserved key \"" + key + "\"");
    root[key] = value;
  }
  root[kScenarioKey] = meta.scenario;
  if (meta.initial_pose) {
    const Pose2D& p = *meta.initial_pose;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
      fail("initial_pose is not finite");
    }
    root[kInitialPoseKey] = {p.x, p.y, p.theta};
  } else {
    root[kInitialPoseKey] = nullptr;
  }
  if (meta.initial_sigma) {
    if (!isValidSigma(*meta.initial_sigma)) fail("initial_sigma must be finite and >= 0");
    root[kInitialSigmaKey] = {(*meta.initial_sigma)[0], (*meta.initial_sigma)[1]};
  } else {
    root[kInitialSigmaKey] = nullptr;
  }
  for (const double t : meta.kidnaps) {
    if (!std::isfinite(t)) fail("kidnap times must be finite");
  }
  if (!std::is_sorted(meta.kidnaps.begin(), meta.kidnaps.end())) {
    fail("kidnap times must be in non-decreasing order");
  }
  root[kKidnapsKey] = meta.kidnaps;
  io::OutputFile file(meta_json);
  file.write(root.dump(2) + "\n");
  file.commit();
}

std::filesystem::path CaseDirectory::mapYaml() const { return root / "map.yaml"; }
io::DirectoryLayout caseDirectoryLayout() {
  return {{"map.yaml", "map.pgm", "run.log", "run.log.gz", "groundtruth.tum", "meta.json",
           "landmarks.txt"},
          {}};
}

std::filesystem::path CaseDirectory::runLog() const {
  // Large real logs are bundled gzip-compressed; the plain name wins when both exist.
  const std::filesystem::path plain = root / "run.log";
  const std::filesystem::path gz = root / "run.log.gz";
  return !std::filesystem::exists(plain) && std::filesystem::exists(gz) ? gz : plain;
}
std::filesystem::path CaseDirectory::groundTruth() const { return root / "groundtruth.tum"; }
std::filesystem::path CaseDirectory::meta() const { return root / "meta.json"; }
std::filesystem::path CaseDirectory::landmarks() const { return root / "landmarks.txt"; }

}  // namespace bioloc
