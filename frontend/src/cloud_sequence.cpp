#include "bioloc/frontend/cloud_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/carmen_reader.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "line_source.hpp"
#include "text_fields.hpp"

namespace bioloc {
namespace {

namespace fs = std::filesystem;

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The cloud files of one folder, sorted by name; throws if .pcd and .bin are mixed.
std::vector<fs::path> cloudFiles(const fs::path& folder, const fs::path& reported) {
  std::vector<fs::path> pcd, bin;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = lowerCase(entry.path().extension().string());
    if (ext == ".pcd") pcd.push_back(entry.path());
    if (ext == ".bin") bin.push_back(entry.path());
  }
  if (!pcd.empty() && !bin.empty()) {
    throw InputError(reported.string(), "mixes .pcd and .bin clouds; keep one kind per folder");
  }
  std::vector<fs::path> files = pcd.empty() ? bin : pcd;
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<double> readTimes(const fs::path& times, std::size_t expected) {
  detail::LineSource source(times);
  std::vector<double> stamps;
  std::string line;
  while (source.next(line)) {
    const std::string_view text = detail::trimFields(line);
    if (text.empty() || text.front() == '#') continue;
    const auto stamp = detail::parseDouble(text);
    if (!stamp || !std::isfinite(*stamp)) {
      throw InputError(source.name(), source.lineNumber(),
                       "not a time stamp in seconds: " + detail::quoteField(text));
    }
    if (!stamps.empty() && *stamp < stamps.back()) {
      throw InputError(source.name(), source.lineNumber(), "stamp is lower than the previous one");
    }
    if (stamps.size() == expected) {
      throw InputError(source.name(), source.lineNumber(),
                       "more stamps than the " + std::to_string(expected) + " clouds");
    }
    stamps.push_back(*stamp);
  }
  if (stamps.size() != expected) {
    throw InputError(source.name(), std::to_string(stamps.size()) + " stamps for " +
                                        std::to_string(expected) + " clouds");
  }
  return stamps;
}

bool isCarmenLog(const fs::path& path) {
  std::string name = lowerCase(path.filename().string());
  if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
  return name.ends_with(".log") || name.ends_with(".clf");
}

Trajectory readCarmenOdometry(const fs::path& path) {
  carmen::LogReader reader(path);
  Trajectory odometry;
  while (auto message = reader.next()) {
    const auto* odom = std::get_if<carmen::OdomMessage>(&*message);
    if (odom == nullptr) continue;
    if (!odometry.empty() && odom->stamps.ipc < odometry.back().stamp) {
      throw InputError(path.string(), reader.lineNumber(),
                       "ODOM stamp is lower than the previous one");
    }
    odometry.push_back({odom->stamps.ipc, odom->pose});
  }
  return odometry;
}

}  // namespace

std::vector<CloudFrame> listCloudSequence(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "is not a folder of clouds");
  std::vector<fs::path> files = cloudFiles(dir, dir);
  if (files.empty() && fs::is_directory(dir / "velodyne", ec)) {
    files = cloudFiles(dir / "velodyne", dir / "velodyne");
  }
  if (files.empty()) {
    throw InputError(dir.string(), "holds no .pcd or .bin cloud (nor does a velodyne/ folder)");
  }
  std::vector<CloudFrame> frames;
  frames.reserve(files.size());
  const fs::path times = dir / "times.txt";
  if (fs::exists(times, ec)) {
    const std::vector<double> stamps = readTimes(times, files.size());
    for (std::size_t i = 0; i < files.size(); ++i) frames.push_back({stamps[i], files[i]});
    return frames;
  }
  for (const fs::path& file : files) {
    const auto stamp = detail::parseDouble(file.stem().string());
    if (!stamp || !std::isfinite(*stamp)) {
      throw InputError(file.string(),
                       "without a times.txt beside the clouds, each file name must be its "
                       "stamp in seconds (e.g. 1317384506.123456.pcd)");
    }
    frames.push_back({*stamp, file});
  }
  std::sort(frames.begin(), frames.end(),
            [](const CloudFrame& a, const CloudFrame& b) { return a.stamp < b.stamp; });
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i].stamp == frames[i - 1].stamp) {
      throw InputError(frames[i].file.string(),
                       "has the same stamp as " + frames[i - 1].file.filename().string());
    }
  }
  return frames;
}

Trajectory readOdometry(const fs::path& path) {
  Trajectory odometry = isCarmenLog(path) ? readCarmenOdometry(path) : readTum(path);
  if (odometry.empty()) throw InputError(path.string(), "holds no odometry");
  return odometry;
}

std::optional<Pose2D> odometryAt(const Trajectory& odometry, double stamp) {
  if (odometry.empty() || stamp < odometry.front().stamp || stamp > odometry.back().stamp) {
    return std::nullopt;
  }
  const auto after = std::lower_bound(odometry.begin(), odometry.end(), stamp,
                                      [](const StampedPose& p, double t) { return p.stamp < t; });
  if (after->stamp == stamp || after == odometry.begin()) return after->pose;
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  return Pose2D{a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                normalizeAngle(a.pose.theta + f * normalizeAngle(b.pose.theta - a.pose.theta))};
}

}  // namespace bioloc
