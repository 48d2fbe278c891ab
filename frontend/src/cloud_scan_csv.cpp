#include "bioloc/frontend/cloud_scan_csv.hpp"

#include <cmath>
#include <string>

#include "bioloc/io/output_file.hpp"
#include "text_fields.hpp"

namespace bioloc {

void writeScanCsv(const std::filesystem::path& path, const LaserScan& scan) {
  io::OutputFile file(path);
  file.write("beam,angle,range,x,y\n");
  std::string row;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle(i);
    row = std::to_string(i) + "," + detail::formatShortest(angle) + ",";
    if (scan.isValid(i)) {
      const float r = scan.ranges[i];
      row += detail::formatShortest(r) + "," + detail::formatShortest(r * std::cos(angle)) + "," +
             detail::formatShortest(r * std::sin(angle));
    } else {
      row += "nan,nan,nan";
    }
    row += "\n";
    file.write(row);
  }
  file.commit();
}

void writeCloudCsv(const std::filesystem::path& path, const Cloud3D& cloud) {
  io::OutputFile file(path);
  file.write("x,y,z\n");
  std::string row;
  for (const Eigen::Vector3f& p : cloud) {
    row = detail::formatShortest(p.x()) + "," + detail::formatShortest(p.y()) + "," +
          detail::formatShortest(p.z()) + "\n";
    file.write(row);
  }
  file.commit();
}

}  // namespace bioloc
