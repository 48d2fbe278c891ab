#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "bioloc/core/posecell/detail/brick_field.hpp"

namespace bioloc::posecell {

/// @brief The axis a separable pass runs along.
enum class Axis { kX, kY, kTheta };

/// @brief A 1D kernel along one axis: out[i] = sum_m weights[m] * in[i + first + m].
///
/// Either one kernel for the whole network (first.size() == 1) or one per theta layer
/// (first.size() == n_theta; only along x or y), all with the same number of taps.
/// Path integration uses per-layer two-tap shifts; excitation and inhibition use one
/// Gaussian.
struct AxisKernel {
  std::vector<int> first;      ///< offset of tap 0, per layer (or one for all)
  int taps = 0;                ///< taps per layer
  std::vector<float> weights;  ///< layers x taps, layer-major

  /// @brief One kernel for every cell.
  void setUniform(int first_offset, const std::vector<float>& w);
  /// @brief Whether there is one kernel per theta layer.
  [[nodiscard]] bool perTheta() const { return first.size() > 1; }
  /// @brief The kernel of theta layer t (t ignored when uniform).
  [[nodiscard]] int firstOf(int t) const { return first[perTheta() ? t : 0]; }
  [[nodiscard]] const float* weightsOf(int t) const {
    return weights.data() + static_cast<std::size_t>(perTheta() ? t : 0) * taps;
  }
  /// @brief Smallest input offset any layer reads.
  [[nodiscard]] int reachLow() const;
  /// @brief Largest input offset any layer reads.
  [[nodiscard]] int reachHigh() const;
  /// @brief Whether every layer is the identity (the pass can be skipped).
  [[nodiscard]] bool isIdentity() const;
};

/// @brief Reusable buffers of the passes, so that a warmed-up step does not allocate.
class PassWorkspace {
 public:
  /// @brief Per-thread gather buffers.
  struct Scratch {
    std::vector<float> line;  // the input extended along the pass axis
    struct Run {
      const float* source;  // nullptr: zeros
      const BrickBox* box;  // the source's box (nullptr with source)
      int local;            // first source cell along the axis
      int length;           // cells
      int offset;           // position in the extended buffer
    };
    std::vector<Run> runs;
  };

  std::vector<std::uint8_t> marks;  ///< one per lattice brick, all 0 between passes
  std::vector<std::uint32_t> ids;   ///< candidate output bricks
  std::vector<std::uint8_t> keep;   ///< per output brick: holds a nonzero cell
  std::vector<float> brick_max;     ///< per brick: its largest cell (regional inhibition)
  std::vector<float> thresholds;    ///< per brick: the threshold of regional inhibition
  std::vector<BrickCoord> coords;   ///< per brick: its lattice coordinates
  tbb::enumerable_thread_specific<Scratch> scratch;
};

/// @brief One separable pass: out = kernel applied to `in` along `axis`.
///
/// A gather: every output brick reads the input bricks it needs, so threads never write
/// the same memory and the result does not depend on the thread count. Output bricks are
/// the dilation of the input's along the axis (x/y bounded: activity moved off the map is
/// lost; theta wraps); all-zero results are dropped. `out` must cover the same network.
void applyAxisPass(const BrickField& in, BrickField& out, Axis axis, const AxisKernel& kernel,
                   PassWorkspace& workspace);

/// @brief out = a_scale * a + b_scale * b over the union of their bricks (or a's bricks
/// only, when the result is known to be 0 elsewhere), clamped at 0 when clamp_at_zero;
/// all-zero bricks are dropped. `out` must not be `a` or `b`.
void combineFields(const BrickField& a, float a_scale, const BrickField& b, float b_scale,
                   bool clamp_at_zero, BrickField& out, PassWorkspace& workspace,
                   bool only_a_bricks = false);

}  // namespace bioloc::posecell
