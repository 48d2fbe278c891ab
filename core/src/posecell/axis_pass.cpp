#include "bioloc/core/posecell/detail/axis_pass.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <iterator>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include "bioloc/core/posecell/detail/parallel_bricks.hpp"

namespace bioloc::posecell {
namespace {

constexpr int kE = kBrickEdge;
constexpr int kMask = kBrickEdge - 1;
constexpr int kPlane = kBrickEdge * kBrickEdge;
// A pass over fewer output bricks runs on the calling thread: a packet's 20-40 bricks
// cost tens of microseconds, about what handing half of them to a sleeping worker costs.
constexpr std::size_t kSerialPassBricks = 32;

int axisCells(const PoseCellGeometry& g, Axis axis) {
  switch (axis) {
    case Axis::kX:
      return g.nx;
    case Axis::kY:
      return g.ny;
    case Axis::kTheta:
      break;
  }
  return g.ntheta;
}

int axisCoord(const BrickCoord& c, Axis axis) {
  switch (axis) {
    case Axis::kX:
      return c.bx;
    case Axis::kY:
      return c.by;
    case Axis::kTheta:
      break;
  }
  return c.btheta;
}

std::uint32_t withAxisCoord(const BrickField& f, BrickCoord c, Axis axis, int b) {
  switch (axis) {
    case Axis::kX:
      c.bx = b;
      break;
    case Axis::kY:
      c.by = b;
      break;
    case Axis::kTheta:
      c.btheta = b;
      break;
  }
  return f.brickId(c.bx, c.by, c.btheta);
}

int axisIndex(Axis axis) {
  switch (axis) {
    case Axis::kX:
      return 0;
    case Axis::kY:
      return 1;
    case Axis::kTheta:
      break;
  }
  return 2;
}

void mark(PassWorkspace& ws, std::uint32_t id) {
  if (ws.marks[id] == 0) {
    ws.marks[id] = 1;
    ws.ids.push_back(id);
  }
}

// Output bricks that can receive activity: input cell j feeds outputs j - hi .. j - lo.
void collectCandidates(const BrickField& in, Axis axis, int lo, int hi, PassWorkspace& ws) {
  ws.ids.clear();
  ws.marks.resize(in.latticeSize(), 0);
  const PoseCellGeometry& g = in.geometry();
  const int n = axisCells(g, axis);
  const int ax = axisIndex(axis);
  for (std::size_t i = 0; i < in.size(); ++i) {
    // Only the box can hold activity: a packet's edge brick feeds fewer neighbours.
    const BrickBox& box = in.box(i);
    if (box.empty()) continue;
    const BrickCoord c = in.brickCoord(in.id(i));
    const int start = axisCoord(c, axis) * kE + box.lo[ax];
    const int end = std::min(axisCoord(c, axis) * kE + box.hi[ax], n - 1);
    int a = start - hi;
    int z = end - lo;
    if (axis != Axis::kTheta) {
      a = std::max(a, 0);
      z = std::min(z, n - 1);
      for (int b = a >> kBrickShift; a <= z && b <= (z >> kBrickShift); ++b) {
        mark(ws, withAxisCoord(in, c, axis, b));
      }
    } else if (z - a + 1 >= n) {
      for (int b = 0; b < in.bricksTheta(); ++b) mark(ws, withAxisCoord(in, c, axis, b));
    } else {
      for (int j = a; j <= z;) {
        const int t = g.wrapTheta(j);
        const int b = t >> kBrickShift;
        mark(ws, withAxisCoord(in, c, axis, b));
        j += std::min((b + 1) * kE, n) - t;
      }
    }
  }
  std::sort(ws.ids.begin(), ws.ids.end());
  for (const std::uint32_t id : ws.ids) ws.marks[id] = 0;
}

// The input cells [start, end] along the axis of an output brick, as runs of one source
// brick each (or of zeros beyond the x/y bounds or where no brick is held).
void collectRuns(const BrickField& in, Axis axis, const BrickCoord& oc, int start, int end,
                 PassWorkspace::Scratch& s) {
  s.runs.clear();
  const int n = axisCells(in.geometry(), axis);
  for (int j = start; j <= end;) {
    PassWorkspace::Scratch::Run run{nullptr, nullptr, 0, 0, j - start};
    if (axis == Axis::kTheta) {
      const int t = in.geometry().wrapTheta(j);
      run.local = t & kMask;
      run.length = std::min({kE - run.local, n - t, end - j + 1});
      const std::int32_t index = in.indexOf(withAxisCoord(in, oc, axis, t >> kBrickShift));
      if (index >= 0) {
        run.source = in.data(static_cast<std::size_t>(index));
        run.box = &in.box(static_cast<std::size_t>(index));
      }
    } else if (j < 0) {
      run.length = std::min(-j, end - j + 1);
    } else if (j >= n) {
      run.length = end - j + 1;
    } else {
      run.local = j & kMask;
      run.length = std::min(kE - run.local, end - j + 1);
      const std::int32_t index = in.indexOf(withAxisCoord(in, oc, axis, j >> kBrickShift));
      if (index >= 0) {
        run.source = in.data(static_cast<std::size_t>(index));
        run.box = &in.box(static_cast<std::size_t>(index));
      }
    }
    s.runs.push_back(run);
    j += run.length;
  }
}

[[gnu::always_inline]] inline void copyOrZero(float* dst, const float* src, int count) {
  if (src != nullptr && count == kE) {
    // A whole brick row (most runs along x): two vector moves.
    for (int k = 0; k < kE; ++k) dst[k] = src[k];
  } else if (src != nullptr && count < kE) {
    // Runs of part of a brick row: a call to memcpy costs more than the copy.
    for (int k = 0; k < count; ++k) dst[k] = src[k];
  } else if (src != nullptr) {
    std::memcpy(dst, src, static_cast<std::size_t>(count) * sizeof(float));
  } else {
    std::fill_n(dst, count, 0.0f);
  }
}

// Lays the runs out so that the kernel walks the pass axis with unit stride over an
// 8-float row (x) or whole 8- and 64-float rows (y, theta) that the compiler vectorizes.
// Only the lines convolveBrick() reads are written: the rows of the `cross` box (x), its
// theta planes (y), its y rows of every plane (theta).
void fillExtended(Axis axis, int length, const BrickBox& cross, PassWorkspace::Scratch& s) {
  float* ext = s.line.data();
  for (const auto& run : s.runs) {
    switch (axis) {
      case Axis::kX:
        for (int lt = cross.lo[2]; lt <= cross.hi[2]; ++lt) {
          for (int ly = cross.lo[1]; ly <= cross.hi[1]; ++ly) {
            const int r = lt * kE + ly;
            copyOrZero(ext + r * length + run.offset,
                       run.source ? run.source + r * kE + run.local : nullptr, run.length);
          }
        }
        break;
      case Axis::kY:
        for (int lt = cross.lo[2]; lt <= cross.hi[2]; ++lt) {
          copyOrZero(ext + (lt * length + run.offset) * kE,
                     run.source ? run.source + (lt * kE + run.local) * kE : nullptr,
                     run.length * kE);
        }
        break;
      case Axis::kTheta: {
        const int p0 = cross.lo[1] * kE;
        const int count = (cross.hi[1] + 1) * kE - p0;
        for (int q = 0; q < run.length; ++q) {
          copyOrZero(ext + (run.offset + q) * kPlane + p0,
                     run.source ? run.source + (run.local + q) * kPlane + p0 : nullptr, count);
        }
        break;
      }
    }
  }
}

// Where the input can be nonzero: `cross` over the two other axes (same local coordinates
// in every source brick) and [ext_lo, ext_hi] along the pass axis, in extended-buffer
// positions. False when nothing can be.
bool inputExtent(Axis axis, const PassWorkspace::Scratch& s, BrickBox& cross, int& ext_lo,
                 int& ext_hi) {
  const int a = axisIndex(axis);
  cross = BrickBox{};
  ext_lo = std::numeric_limits<int>::max();
  ext_hi = std::numeric_limits<int>::min();
  for (const auto& run : s.runs) {
    if (run.box == nullptr || run.box->empty()) continue;
    const int lo = std::max<int>(run.box->lo[a], run.local);
    const int hi = std::min<int>(run.box->hi[a], run.local + run.length - 1);
    if (lo > hi) continue;
    ext_lo = std::min(ext_lo, run.offset + lo - run.local);
    ext_hi = std::max(ext_hi, run.offset + hi - run.local);
    cross.add(*run.box);
  }
  return ext_lo <= ext_hi;
}

// Bit lx set where row[lx] is nonzero (-0 counts as zero).
[[gnu::always_inline]] inline unsigned nonzeroMask(const float* row) {
#if defined(__SSE2__)
  static_assert(kE == 8, "the SSE path handles rows of 8");
  const __m128 zero = _mm_setzero_ps();
  const int lo = _mm_movemask_ps(_mm_cmpneq_ps(_mm_loadu_ps(row), zero));
  const int hi = _mm_movemask_ps(_mm_cmpneq_ps(_mm_loadu_ps(row + 4), zero));
  return static_cast<unsigned>(lo | (hi << 4));
#else
  unsigned mask = 0;
  for (int lx = 0; lx < kE; ++lx) mask |= (row[lx] != 0.0f ? 1U : 0U) << lx;
  return mask;
#endif
}

// The tight box of the nonzero cells of the rows it is shown, kept as bit sets (one bit
// per x, y, theta) in registers while a brick is written; box() converts at the end.
struct BoxBuilder {
  unsigned x = 0;
  unsigned y = 0;
  unsigned t = 0;

  [[gnu::always_inline]] void addRow(const float* row, int ly, int lt) {
    const unsigned mask = nonzeroMask(row);
    const unsigned hit = mask != 0 ? 1U : 0U;
    x |= mask;
    y |= hit << ly;
    t |= hit << lt;
  }
  [[nodiscard]] BrickBox box() const {
    BrickBox b;
    if (x == 0) return b;
    const unsigned bits[3] = {x, y, t};
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = static_cast<std::int8_t>(std::countr_zero(bits[a]));
      b.hi[a] = static_cast<std::int8_t>(std::bit_width(bits[a]) - 1);
    }
    return b;
  }
};

// The taps m in [0, taps) whose reads [base + m, base + m + width - 1] can meet the
// nonzero input [ext_lo, ext_hi].
void tapRange(int base, int width, int taps, int ext_lo, int ext_hi, int& m0, int& m1) {
  m0 = std::max(0, ext_lo - base - width + 1);
  m1 = std::min(taps - 1, ext_hi - base);
}

// Cloned for AVX2 where the CPU has it (8-wide rows in one register). No FMA: both clones
// round every product and sum alike, so results are the same bits on any x86-64.
__attribute__((target_clones("avx2", "default"))) BrickBox convolveBrick(
    Axis axis, const AxisKernel& kernel, const PoseCellGeometry& g, const BrickCoord& oc, int lo,
    int length, const float* ext, const BrickBox& cross, int ext_lo, int ext_hi, float* out) {
  BoxBuilder box;
  std::fill_n(out, kBrickCells, 0.0f);
  const int taps = kernel.taps;
  const int t_limit = std::min(kE, g.ntheta - oc.btheta * kE);
  int m0 = 0;
  int m1 = 0;
  if (axis == Axis::kTheta) {
    const int f = kernel.firstOf(0) - lo;
    const float* w = kernel.weightsOf(0);
    const int p0 = cross.lo[1] * kE;
    const int p1 = (cross.hi[1] + 1) * kE;
    for (int lt = 0; lt < t_limit; ++lt) {
      tapRange(lt + f, 1, taps, ext_lo, ext_hi, m0, m1);
      if (m0 > m1) continue;
      float* dst = out + lt * kPlane;
      for (int m = m0; m <= m1; ++m) {
        const float wm = w[m];
        const float* src = ext + (lt + f + m) * kPlane;
        for (int p = p0; p < p1; ++p) dst[p] += wm * src[p];
      }
      for (int ly = cross.lo[1]; ly <= cross.hi[1]; ++ly) box.addRow(dst + ly * kE, ly, lt);
    }
    return box.box();
  }
  const int limit = axis == Axis::kX ? g.nx - oc.bx * kE : g.ny - oc.by * kE;
  const int lt_end = std::min<int>(cross.hi[2] + 1, t_limit);
  for (int lt = cross.lo[2]; lt < lt_end; ++lt) {
    const int t = oc.btheta * kE + lt;
    const int f = kernel.firstOf(t) - lo;
    const float* w = kernel.weightsOf(t);
    const int ly0 = axis == Axis::kX ? cross.lo[1] : 0;
    const int ly1 = axis == Axis::kX ? cross.hi[1] : kE - 1;
    if (axis == Axis::kX) tapRange(f, kE, taps, ext_lo, ext_hi, m0, m1);
    for (int ly = ly0; ly <= ly1; ++ly) {
      if (axis == Axis::kY) {
        if (ly >= limit) break;
        tapRange(ly + f, 1, taps, ext_lo, ext_hi, m0, m1);
      }
      if (m0 > m1) continue;
      float* dst = out + (lt * kE + ly) * kE;
      float acc[kE] = {};
      for (int m = m0; m <= m1; ++m) {
        const float wm = w[m];
        const float* src = axis == Axis::kX ? ext + (lt * kE + ly) * length + f + m
                                            : ext + (lt * length + ly + f + m) * kE;
        for (int lx = 0; lx < kE; ++lx) acc[lx] += wm * src[lx];
      }
      // Cells past the network's x edge stay 0 (activity moved off the map is lost).
      const int x_end = axis == Axis::kX ? std::min(kE, limit) : kE;
      if (x_end == kE) {
        // A fixed count: vector moves, not a call to memcpy.
        for (int lx = 0; lx < kE; ++lx) dst[lx] = acc[lx];
      } else {
        for (int lx = 0; lx < x_end; ++lx) dst[lx] = acc[lx];
      }
      box.addRow(dst, ly, lt);
    }
  }
  return box.box();
}

// dst = (a ? a_scale a : 0) + (b ? b_scale b : 0) over one row of 8, clamped at 0 when
// asked; one loop per case so that each vectorizes (the sums are those of the general
// expression, term for term).
__attribute__((target_clones("avx2", "default"))) void combineRow(const float* a, float a_scale,
                                                                  const float* b, float b_scale,
                                                                  bool clamp, float* dst) {
  float v[kE];
  if (a != nullptr && b != nullptr) {
    for (int lx = 0; lx < kE; ++lx) v[lx] = a_scale * a[lx] + b_scale * b[lx];
  } else if (a != nullptr) {
    for (int lx = 0; lx < kE; ++lx) v[lx] = a_scale * a[lx] + 0.0f;
  } else if (b != nullptr) {
    for (int lx = 0; lx < kE; ++lx) v[lx] = 0.0f + b_scale * b[lx];
  } else {
    std::fill_n(v, kE, 0.0f);
  }
  if (clamp) {
    for (int lx = 0; lx < kE; ++lx) v[lx] = std::max(v[lx], 0.0f);
  }
  for (int lx = 0; lx < kE; ++lx) dst[lx] = v[lx];
}

}  // namespace

void AxisKernel::setUniform(int first_offset, const std::vector<float>& w) {
  first.assign(1, first_offset);
  taps = static_cast<int>(w.size());
  weights = w;
}

int AxisKernel::reachLow() const { return *std::min_element(first.begin(), first.end()); }

int AxisKernel::reachHigh() const {
  return *std::max_element(first.begin(), first.end()) + taps - 1;
}

bool AxisKernel::isIdentity() const {
  for (std::size_t layer = 0; layer < first.size(); ++layer) {
    for (int m = 0; m < taps; ++m) {
      const float expected = first[layer] + m == 0 ? 1.0f : 0.0f;
      if (weights[layer * static_cast<std::size_t>(taps) + static_cast<std::size_t>(m)] !=
          expected) {
        return false;
      }
    }
  }
  return true;
}

void applyAxisPass(const BrickField& in, BrickField& out, Axis axis, const AxisKernel& kernel,
                   PassWorkspace& ws) {
  const int lo = kernel.reachLow();
  const int hi = kernel.reachHigh();
  const int length = kE + hi - lo;
  collectCandidates(in, axis, lo, hi, ws);
  out.assignSorted(ws.ids);
  ws.keep.resize(out.size());
  const PoseCellGeometry& g = in.geometry();
  forBricks(
      out.size(),
      [&](std::size_t begin, std::size_t end) {
        PassWorkspace::Scratch& s = ws.scratch.local();
        s.line.resize(static_cast<std::size_t>(length) * kPlane);
        for (std::size_t i = begin; i != end; ++i) {
          const BrickCoord oc = out.brickCoord(out.id(i));
          const int start = axisCoord(oc, axis) * kE + lo;
          collectRuns(in, axis, oc, start, start + length - 1, s);
          BrickBox cross;
          int ext_lo = 0;
          int ext_hi = 0;
          if (!inputExtent(axis, s, cross, ext_lo, ext_hi)) {
            out.box(i) = BrickBox{};
            ws.keep[i] = 0;
            continue;
          }
          fillExtended(axis, length, cross, s);
          out.box(i) = convolveBrick(axis, kernel, g, oc, lo, length, s.line.data(), cross, ext_lo,
                                     ext_hi, out.data(i));
          ws.keep[i] = out.box(i).empty() ? 0 : 1;
        }
      },
      kSerialPassBricks);
  out.compact(ws.keep);
}

void combineFields(const BrickField& a, float a_scale, const BrickField& b, float b_scale,
                   bool clamp_at_zero, BrickField& out, PassWorkspace& ws, bool only_a_bricks) {
  ws.ids.clear();
  if (only_a_bricks) {
    ws.ids.assign(a.ids().begin(), a.ids().end());
  } else {
    std::set_union(a.ids().begin(), a.ids().end(), b.ids().begin(), b.ids().end(),
                   std::back_inserter(ws.ids));
  }
  out.assignSorted(ws.ids);
  ws.keep.resize(out.size());
  forBricks(out.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      const std::int32_t ia = a.indexOf(out.id(i));
      const std::int32_t ib = b.indexOf(out.id(i));
      const float* pa = ia < 0 ? nullptr : a.data(static_cast<std::size_t>(ia));
      const float* pb = ib < 0 ? nullptr : b.data(static_cast<std::size_t>(ib));
      // Rows outside both inputs' boxes are zero in both.
      BrickBox in;
      if (pa != nullptr) in.add(a.box(static_cast<std::size_t>(ia)));
      if (pb != nullptr) in.add(b.box(static_cast<std::size_t>(ib)));
      float* dst = out.data(i);
      std::fill_n(dst, kBrickCells, 0.0f);
      BoxBuilder box;
      for (int lt = in.lo[2]; lt <= in.hi[2]; ++lt) {
        for (int ly = in.lo[1]; ly <= in.hi[1]; ++ly) {
          const int row = brickLocal(0, ly, lt);
          combineRow(pa ? pa + row : nullptr, a_scale, pb ? pb + row : nullptr, b_scale,
                     clamp_at_zero, dst + row);
          box.addRow(dst + row, ly, lt);
        }
      }
      out.box(i) = box.box();
      ws.keep[i] = out.box(i).empty() ? 0 : 1;
    }
  });
  out.compact(ws.keep);
}

}  // namespace bioloc::posecell
