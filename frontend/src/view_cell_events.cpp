#include "bioloc/frontend/view_cell_events.hpp"

#include <cstdio>

#include "bioloc/io/output_file.hpp"

namespace bioloc {

void writeInjectionsCsv(const std::filesystem::path& path,
                        const std::vector<ViewCellInjection>& injections) {
  io::OutputFile out(path);
  out.write("stamp,update,cell,x,y,theta,energy,score\n");
  char line[256];
  for (const ViewCellInjection& e : injections) {
    std::snprintf(line, sizeof line, "%.6f,%zu,%zu,%.4f,%.4f,%.5f,%.6f,%.4f\n", e.stamp, e.update,
                  e.cell_id, e.pose.x, e.pose.y, e.pose.theta, e.energy, e.score);
    out.write(line);
  }
  out.commit();
}

}  // namespace bioloc
