#include "bioloc/core/posecell/packet_estimator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bioloc::posecell {
namespace {

constexpr int kE = kBrickEdge;
constexpr int kMask = kBrickEdge - 1;

struct Offset {
  int dx, dy, dt;
};

// The "forward" half of the 26-neighbourhood: each neighbour pair is visited once.
constexpr std::array<Offset, 13> forwardNeighbours() {
  std::array<Offset, 13> out{};
  int n = 0;
  for (int dt = -1; dt <= 1; ++dt) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const bool forward = dt > 0 || (dt == 0 && (dy > 0 || (dy == 0 && dx > 0)));
        if (forward) out[static_cast<std::size_t>(n++)] = {dx, dy, dt};
      }
    }
  }
  return out;
}

constexpr std::array<Offset, 13> kForward = forwardNeighbours();

// Brick coordinates cost integer divisions; cells come brick by brick, so each brick is
// looked up once.
class BrickCoordCache {
 public:
  explicit BrickCoordCache(const BrickField& field) : field_(field) {}
  BrickCoord operator()(std::size_t brick) {
    if (brick != brick_) {
      brick_ = brick;
      coord_ = field_.brickCoord(field_.id(brick));
    }
    return coord_;
  }

 private:
  const BrickField& field_;
  std::size_t brick_ = static_cast<std::size_t>(-1);
  BrickCoord coord_;
};

}  // namespace

std::int32_t PacketEstimator::find(std::int32_t i) {
  while (parent_[static_cast<std::size_t>(i)] != i) {
    // Path halving.
    const std::int32_t grand =
        parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(i)])];
    parent_[static_cast<std::size_t>(i)] = grand;
    i = grand;
  }
  return i;
}

PacketEstimate PacketEstimator::estimate(const BrickField& field, float threshold_fraction) {
  PacketEstimate out;
  if (field.empty()) return out;
  markMembers(field, threshold_fraction * field.maxValue());
  if (members_.empty()) return out;
  joinNeighbours(field);
  labelComponents(field);
  cacheHeadings(field.geometry());
  summarize(field, out);
  return out;
}

void PacketEstimator::markMembers(const BrickField& field, float threshold) {
  const std::size_t n = field.size();
  parent_.resize(n * kBrickCells);
  component_.resize(n * kBrickCells);
  members_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const float* cells = field.data(i);
    std::int32_t* parents = parent_.data() + i * kBrickCells;
    std::fill_n(parents, kBrickCells, -1);
    // Cells outside the box are 0, never members; its rows in ascending order keep the
    // members in ascending index order.
    const BrickBox& box = field.box(i);
    for (int lt = box.lo[2]; lt <= box.hi[2]; ++lt) {
      for (int ly = box.lo[1]; ly <= box.hi[1]; ++ly) {
        const int row = brickLocal(0, ly, lt);
        for (int k = row; k < row + kE; ++k) {
          if (!(cells[k] > 0.0f && cells[k] >= threshold)) continue;
          const auto index =
              static_cast<std::int32_t>(i * kBrickCells + static_cast<std::size_t>(k));
          parents[k] = index;
          members_.push_back(index);
        }
      }
    }
  }
}

// Unions every member with its forward neighbours; the root is the lowest cell index.
void PacketEstimator::joinNeighbours(const BrickField& field) {
  const PoseCellGeometry& g = field.geometry();
  BrickCoordCache coordOf(field);
  for (const std::int32_t m : members_) {
    const auto brick = static_cast<std::size_t>(m) / kBrickCells;
    const int local = m % kBrickCells;
    const int lx = local & kMask;
    const int ly = (local >> kBrickShift) & kMask;
    const int lt = local >> (2 * kBrickShift);
    const BrickCoord b = coordOf(brick);
    const int tcells = std::min(kE, g.ntheta - b.btheta * kE);  // theta cells in this brick
    std::int32_t root = find(m);  // kept current as m's set absorbs others
    for (const Offset& o : kForward) {
      const int x = lx + o.dx;
      const int y = ly + o.dy;
      const int t = lt + o.dt;
      std::int32_t other = -1;
      if (x >= 0 && x < kE && y >= 0 && y < kE && t >= 0 && t < tcells) {
        other = static_cast<std::int32_t>(brick * kBrickCells) + brickLocal(x, y, t);
      } else {
        const int gx = b.bx * kE + x;
        const int gy = b.by * kE + y;
        if (!g.containsXY(gx, gy)) continue;
        const int gt = g.wrapTheta(b.btheta * kE + t);
        const std::int32_t j =
            field.indexOf(field.brickId(gx >> kBrickShift, gy >> kBrickShift, gt >> kBrickShift));
        if (j < 0) continue;
        other = j * kBrickCells + brickLocal(gx & kMask, gy & kMask, gt & kMask);
      }
      if (parent_[static_cast<std::size_t>(other)] < 0) continue;
      const std::int32_t rb = find(other);
      if (root != rb) {
        parent_[static_cast<std::size_t>(std::max(root, rb))] = std::min(root, rb);
        root = std::min(root, rb);
      }
    }
  }
}

// Flattens the sets: the root is the lowest index, so in ascending order parent[parent[m]]
// is already final. Components are numbered in order of their root and weighed.
void PacketEstimator::labelComponents(const BrickField& field) {
  mass_.clear();
  for (const std::int32_t m : members_) {
    const auto um = static_cast<std::size_t>(m);
    parent_[um] = parent_[static_cast<std::size_t>(parent_[um])];
    if (parent_[um] == m) {
      component_[um] = static_cast<std::int32_t>(mass_.size());
      mass_.push_back(0.0);
    }
    component_[um] = component_[static_cast<std::size_t>(parent_[um])];
    mass_[static_cast<std::size_t>(component_[um])] +=
        field.data(um / kBrickCells)[m % kBrickCells];
  }
}

void PacketEstimator::cacheHeadings(const PoseCellGeometry& g) {
  if (cos_.size() == static_cast<std::size_t>(g.ntheta)) return;
  cos_.resize(static_cast<std::size_t>(g.ntheta));
  sin_.resize(static_cast<std::size_t>(g.ntheta));
  heading_.resize(static_cast<std::size_t>(g.ntheta));
  for (int t = 0; t < g.ntheta; ++t) {
    heading_[static_cast<std::size_t>(t)] = g.centerTheta(t);
    cos_[static_cast<std::size_t>(t)] = std::cos(heading_[static_cast<std::size_t>(t)]);
    sin_[static_cast<std::size_t>(t)] = std::sin(heading_[static_cast<std::size_t>(t)]);
  }
}

// Each kept packet's weighted centroid (circular mean in theta) and covariance about it,
// in one pass over the members per moment.
void PacketEstimator::summarize(const BrickField& field, PacketEstimate& out) {
  const PoseCellGeometry& g = field.geometry();
  BrickCoordCache coordOf(field);
  struct Cell {
    double x, y, w;
    std::size_t t;
  };
  auto cellOf = [&](std::int32_t m) {
    const auto brick = static_cast<std::size_t>(m) / kBrickCells;
    const int local = m % kBrickCells;
    const BrickCoord b = coordOf(brick);
    return Cell{g.centerX(b.bx * kE + (local & kMask)),
                g.centerY(b.by * kE + ((local >> kBrickShift) & kMask)),
                static_cast<double>(field.data(brick)[local]),
                static_cast<std::size_t>(b.btheta * kE + (local >> (2 * kBrickShift)))};
  };
  ranking_.rank(mass_, HypothesisList::kCapacity, [](std::size_t) { return true; });
  moments_.assign(ranking_.kept().size(), detail::WeightedPoseMoments{});
  const auto rankOf = [&](std::int32_t m) {
    return ranking_.rankOf(static_cast<std::size_t>(component_[static_cast<std::size_t>(m)]));
  };
  for (const std::int32_t m : members_) {
    const std::int32_t r = rankOf(m);
    if (r < 0) continue;
    const Cell c = cellOf(m);
    moments_[static_cast<std::size_t>(r)].add(c.x, c.y, cos_[c.t], sin_[c.t], c.w);
    if (r == 0) ++out.packet_cells;
  }
  for (detail::WeightedPoseMoments& packet : moments_) (void)packet.mean();
  for (const std::int32_t m : members_) {
    const std::int32_t r = rankOf(m);
    if (r < 0) continue;
    const Cell c = cellOf(m);
    moments_[static_cast<std::size_t>(r)].addDeviation({c.x, c.y, heading_[c.t]}, c.w);
  }
  const double total = field.sum();
  // One cell's own spread (k² / 12), so that a single-cell packet is not certain.
  const Eigen::Vector3d cell_variance(g.cell_size_xy * g.cell_size_xy / 12.0,
                                      g.cell_size_xy * g.cell_size_xy / 12.0,
                                      g.cell_size_theta * g.cell_size_theta / 12.0);
  out.heaviest.clear();
  for (detail::WeightedPoseMoments& packet : moments_) {
    Hypothesis h;
    h.pose = packet.mean();
    h.covariance = packet.covariance();
    h.covariance.diagonal() += cell_variance;
    h.weight = total > 0.0 ? std::min(1.0, packet.totalWeight() / total) : 0.0;
    out.heaviest.push_back(h);
  }
  out.pose = out.heaviest.front().pose;
  out.covariance = out.heaviest.front().covariance;
  out.confidence = out.heaviest.front().weight;
  out.packets = mass_.size();
  out.valid = true;
}

}  // namespace bioloc::posecell
