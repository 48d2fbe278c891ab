#include "core/posecell/dense_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

namespace bioloc::posecell::reference {

double DenseVolume::sum() const {
  double s = 0.0;
  for (const double x : v) s += x;
  return s;
}

double DenseVolume::max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

std::size_t DenseVolume::nonzero() const {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return x != 0.0; }));
}

DenseVolume fromField(const BrickField& field) {
  DenseVolume out(field.geometry());
  for (int t = 0; t < out.g.ntheta; ++t) {
    for (int y = 0; y < out.g.ny; ++y) {
      for (int x = 0; x < out.g.nx; ++x) out.at(x, y, t) = field.value(x, y, t);
    }
  }
  return out;
}

void toField(const DenseVolume& volume, BrickField& field) {
  field.reset(volume.g);
  for (int t = 0; t < volume.g.ntheta; ++t) {
    for (int y = 0; y < volume.g.ny; ++y) {
      for (int x = 0; x < volume.g.nx; ++x) {
        const double a = volume.at(x, y, t);
        if (a != 0.0) field.addValue(x, y, t, static_cast<float>(a));
      }
    }
  }
}

DenseVolume randomActivity(const PoseCellGeometry& g, std::mt19937& rng) {
  DenseVolume out(g);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double& a : out.v) {
    if (unit(rng) < 0.03) a = 0.05 + 0.95 * unit(rng);
  }
  // Blobs: one at the theta wrap, one at a corner, one random.
  const double centres[3][3] = {{g.nx * unit(rng), g.ny * unit(rng), 0.3},
                                {0.5, g.ny - 1.0, g.ntheta * unit(rng)},
                                {g.nx * unit(rng), g.ny * unit(rng), g.ntheta * unit(rng)}};
  for (const auto& c : centres) {
    for (int t = 0; t < g.ntheta; ++t) {
      double dt = std::abs(t - c[2]);
      dt = std::min(dt, g.ntheta - dt);
      for (int y = 0; y < g.ny; ++y) {
        for (int x = 0; x < g.nx; ++x) {
          const double d2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + dt * dt;
          if (d2 < 9.0) out.at(x, y, t) += std::exp(-d2 / 4.0);
        }
      }
    }
  }
  return out;
}

DenseVolume pathIntegrate(const DenseVolume& in, const Pose2D& motion) {
  const PoseCellGeometry& g = in.g;
  DenseVolume out(g);
  const double dtheta = normalizeAngle(motion.theta) / g.cell_size_theta;
  for (int t = 0; t < g.ntheta; ++t) {
    const double heading = t * g.cell_size_theta;
    const double ux =
        (motion.x * std::cos(heading) - motion.y * std::sin(heading)) / g.cell_size_xy;
    const double uy =
        (motion.x * std::sin(heading) + motion.y * std::cos(heading)) / g.cell_size_xy;
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        const double a = in.at(x, y, t);
        if (a == 0.0) continue;
        const double X = x + ux;
        const double Y = y + uy;
        const double T = t + dtheta;
        const int x0 = static_cast<int>(std::floor(X));
        const int y0 = static_cast<int>(std::floor(Y));
        const int t0 = static_cast<int>(std::floor(T));
        for (int k = 0; k <= 1; ++k) {
          for (int j = 0; j <= 1; ++j) {
            for (int i = 0; i <= 1; ++i) {
              const double w = (1.0 - std::abs(X - (x0 + i))) * (1.0 - std::abs(Y - (y0 + j))) *
                               (1.0 - std::abs(T - (t0 + k)));
              if (!g.containsXY(x0 + i, y0 + j)) continue;
              out.at(x0 + i, y0 + j, g.wrapTheta(t0 + k)) += w * a;
            }
          }
        }
      }
    }
  }
  return out;
}

DenseVolume observe(const DenseVolume& in, const LikelihoodGrid& grid, const LaserScan& scan,
                    const std::vector<std::size_t>& beams, double gamma) {
  const PoseCellGeometry& g = in.g;
  DenseVolume p(g);
  double max_p = 0.0;
  for (int t = 0; t < g.ntheta; ++t) {
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        if (in.at(x, y, t) == 0.0) continue;
        const Pose2D sensor = compose(g.centerPose(x, y, t), scan.sensor_offset);
        double s = 0.0;
        for (const std::size_t b : beams) {
          const double r = scan.ranges[b];
          const Pose2D e =
              compose(sensor, {r * std::cos(scan.angle(b)), r * std::sin(scan.angle(b)), 0.0});
          s += grid.atWorld(e.x, e.y);
        }
        p.at(x, y, t) = s / static_cast<double>(beams.size());
        max_p = std::max(max_p, p.at(x, y, t));
      }
    }
  }
  DenseVolume out(g);
  if (max_p <= 0.0) return out;
  for (std::size_t i = 0; i < out.v.size(); ++i) {
    out.v[i] = in.v[i] * std::pow(p.v[i] / max_p, gamma);
  }
  return out;
}

std::vector<double> gaussian(double sigma_cells, double truncation) {
  if (sigma_cells <= 0.0) return {1.0};
  const int r = static_cast<int>(std::ceil(truncation * sigma_cells));
  std::vector<double> w;
  double total = 0.0;
  for (int m = -r; m <= r; ++m) {
    w.push_back(std::exp(-(m * m) / (2.0 * sigma_cells * sigma_cells)));
    total += w.back();
  }
  for (double& x : w) x /= total;
  return w;
}

DenseVolume convolve(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells,
                     double truncation) {
  const PoseCellGeometry& g = in.g;
  const std::vector<double> wxy = gaussian(sigma_xy_cells, truncation);
  const std::vector<double> wt = gaussian(sigma_theta_cells, truncation);
  const int rxy = static_cast<int>(wxy.size() / 2);
  const int rt = static_cast<int>(wt.size() / 2);
  DenseVolume out(g);
  for (int t = 0; t < g.ntheta; ++t) {
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        double s = 0.0;
        for (int k = -rt; k <= rt; ++k) {
          for (int j = -rxy; j <= rxy; ++j) {
            for (int i = -rxy; i <= rxy; ++i) {
              if (!g.containsXY(x + i, y + j)) continue;
              s += wxy[static_cast<std::size_t>(i + rxy)] * wxy[static_cast<std::size_t>(j + rxy)] *
                   wt[static_cast<std::size_t>(k + rt)] * in.at(x + i, y + j, g.wrapTheta(t + k));
            }
          }
        }
        out.at(x, y, t) = s;
      }
    }
  }
  return out;
}

DenseVolume excite(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells, double s,
                   double truncation) {
  DenseVolume out = convolve(in, sigma_xy_cells, sigma_theta_cells, truncation);
  for (std::size_t i = 0; i < out.v.size(); ++i) out.v[i] = in.v[i] + s * out.v[i];
  return out;
}

DenseVolume inhibit(const DenseVolume& in, double sigma_xy_cells, double sigma_theta_cells,
                    double s, double truncation) {
  DenseVolume out = convolve(in, sigma_xy_cells, sigma_theta_cells, truncation);
  for (std::size_t i = 0; i < out.v.size(); ++i) out.v[i] = std::max(0.0, in.v[i] - s * out.v[i]);
  return out;
}

void inhibitGlobally(DenseVolume& v, double threshold) {
  for (double& a : v.v) a -= std::min(a, threshold);
}

void inhibitRegionally(DenseVolume& v, double fraction, int reach, double floor) {
  const int nbt = (v.g.ntheta + kBrickEdge - 1) / kBrickEdge;
  const auto near = [&](int a, int b, bool wraps) {
    const int d = std::abs(a / kBrickEdge - b / kBrickEdge);
    return (wraps ? std::min(d, nbt - d) : d) <= reach;
  };
  const DenseVolume in = v;
  const double lowest = floor * in.max();
  for (int t = 0; t < v.g.ntheta; ++t) {
    for (int y = 0; y < v.g.ny; ++y) {
      for (int x = 0; x < v.g.nx; ++x) {
        double m = lowest;
        for (int t2 = 0; t2 < v.g.ntheta; ++t2) {
          if (!near(t, t2, true)) continue;
          for (int y2 = 0; y2 < v.g.ny; ++y2) {
            if (!near(y, y2, false)) continue;
            for (int x2 = 0; x2 < v.g.nx; ++x2) {
              if (near(x, x2, false)) m = std::max(m, in.at(x2, y2, t2));
            }
          }
        }
        double& a = v.at(x, y, t);
        a -= std::min(a, fraction * m);
      }
    }
  }
}

void normalize(DenseVolume& v) {
  const double s = v.sum();
  for (double& a : v.v) a /= s;
}

void prune(DenseVolume& v, double fraction) {
  const double threshold = fraction * v.max();
  for (double& a : v.v) {
    if (a < threshold) a = 0.0;
  }
}

Packet estimate(const DenseVolume& v, double threshold_fraction) {
  const PoseCellGeometry& g = v.g;
  const double threshold = threshold_fraction * v.max();
  std::vector<int> label(v.v.size(), -1);
  std::vector<double> mass;
  for (int t = 0; t < g.ntheta; ++t) {
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t i0 = v.index(x, y, t);
        if (label[i0] >= 0 || v.v[i0] <= 0.0 || v.v[i0] < threshold) continue;
        const int id = static_cast<int>(mass.size());
        mass.push_back(0.0);
        std::deque<std::array<int, 3>> queue{{x, y, t}};
        label[i0] = id;
        while (!queue.empty()) {
          const auto [cx, cy, ct] = queue.front();
          queue.pop_front();
          mass[static_cast<std::size_t>(id)] += v.at(cx, cy, ct);
          for (int dt = -1; dt <= 1; ++dt) {
            for (int dy = -1; dy <= 1; ++dy) {
              for (int dx = -1; dx <= 1; ++dx) {
                const int nx = cx + dx;
                const int ny = cy + dy;
                if (!g.containsXY(nx, ny)) continue;
                const int nt = g.wrapTheta(ct + dt);
                const std::size_t j = v.index(nx, ny, nt);
                if (label[j] >= 0 || v.v[j] <= 0.0 || v.v[j] < threshold) continue;
                label[j] = id;
                queue.push_back({nx, ny, nt});
              }
            }
          }
        }
      }
    }
  }
  Packet out;
  out.packets = mass.size();
  if (mass.empty()) return out;
  const int best = static_cast<int>(std::max_element(mass.begin(), mass.end()) - mass.begin());
  double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (int t = 0; t < g.ntheta; ++t) {
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        if (label[v.index(x, y, t)] != best) continue;
        const double w = v.at(x, y, t);
        const Pose2D c = g.centerPose(x, y, t);
        sw += w;
        sx += w * c.x;
        sy += w * c.y;
        sc += w * std::cos(c.theta);
        ss += w * std::sin(c.theta);
        ++out.cells;
      }
    }
  }
  out.pose = {sx / sw, sy / sw, std::atan2(ss, sc)};
  for (int t = 0; t < g.ntheta; ++t) {
    for (int y = 0; y < g.ny; ++y) {
      for (int x = 0; x < g.nx; ++x) {
        if (label[v.index(x, y, t)] != best) continue;
        const Pose2D c = g.centerPose(x, y, t);
        const Eigen::Vector3d d(c.x - out.pose.x, c.y - out.pose.y,
                                normalizeAngle(c.theta - out.pose.theta));
        out.covariance += v.at(x, y, t) * d * d.transpose();
      }
    }
  }
  out.covariance /= sw;
  out.covariance(0, 0) += g.cell_size_xy * g.cell_size_xy / 12.0;
  out.covariance(1, 1) += g.cell_size_xy * g.cell_size_xy / 12.0;
  out.covariance(2, 2) += g.cell_size_theta * g.cell_size_theta / 12.0;
  out.confidence = sw / v.sum();
  return out;
}

}  // namespace bioloc::posecell::reference

#include <gtest/gtest.h>

namespace bioloc::posecell::reference {

void expectMatches(const BrickField& field, const DenseVolume& volume, double tolerance) {
  const double bound = tolerance * std::max(volume.max(), 1e-30) + 1e-30;
  int mismatches = 0;
  for (int t = 0; t < volume.g.ntheta; ++t) {
    for (int y = 0; y < volume.g.ny; ++y) {
      for (int x = 0; x < volume.g.nx; ++x) {
        const double got = field.value(x, y, t);
        const double want = volume.at(x, y, t);
        if (std::abs(got - want) > bound && ++mismatches <= 5) {
          ADD_FAILURE() << "cell (" << x << ", " << y << ", " << t << "): sparse " << got
                        << ", dense " << want;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Nothing may live outside the network (tails of edge bricks).
  std::size_t inside = 0;
  field.forEachActive([&](int x, int y, int t, float) {
    if (volume.g.containsXY(x, y) && t < volume.g.ntheta) ++inside;
  });
  EXPECT_EQ(inside, field.activeCellCount());
}

PoseCellGeometry smallGeometry() {
  GridGeometry map;
  map.origin_x = -0.3;
  map.origin_y = 0.4;
  map.resolution = 0.05;
  map.width = 43;
  map.height = 37;
  return PoseCellGeometry::covering(map, 0.1, 2.0 * 3.14159265358979323846 / 20.0);
}

LikelihoodGrid randomLikelihood(double resolution, std::mt19937& rng) {
  GridGeometry geo;
  geo.origin_x = -0.3;
  geo.origin_y = 0.4;
  geo.resolution = resolution;
  geo.width = static_cast<int>(std::ceil(2.15 / resolution));
  geo.height = static_cast<int>(std::ceil(1.85 / resolution));
  LikelihoodGrid grid;
  grid.values = Grid2D<float>(geo);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : grid.values.cells) v = unit(rng);
  grid.outside_value = 0.05f;
  return grid;
}

}  // namespace bioloc::posecell::reference
