#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/viewcells/landmark.hpp"

namespace bioloc {

/// @brief Number of pair-distance bins of a LandmarkSignature.
///
/// Measured on 1000 stored random layouts (revisits with 2-5 cm noise, 20-30 % of the corners
/// dropped and as many spurious): 128 bins over the default 16 m (12.5 cm per bin, about the
/// inlier distance) ranked the right cell among the 16 closest most often; 32 and 64 bins are
/// too coarse to tell layouts apart, 256 and more too fine for 5 cm noise.
inline constexpr std::size_t kSignatureBins = 128;

/// @brief A rotation- and translation-invariant summary of a landmark, for ranking stored
/// view cells before the (costly) geometric verification.
///
/// The histogram of the distances between every two corners: soft-binned (each distance is
/// shared linearly between its two nearest bin centres, so a few centimetres of noise move
/// weight smoothly instead of flipping bins) and normalized to sum 1. Distances do not
/// change under a rigid motion, so neither does the signature.
struct LandmarkSignature {
  /// @brief Share of the corner pairs per distance bin; all zero with fewer than two corners.
  std::array<float, kSignatureBins> histogram{};
  /// @brief Number of (finite) corners of the landmark.
  std::uint32_t corners = 0;
};

/// @brief The signature of a landmark; non-finite corners are ignored.
/// @param max_pair_distance distances at or beyond this (metres, > 0) fall into the last bin.
[[nodiscard]] LandmarkSignature computeSignature(const Landmark& landmark,
                                                 double max_pair_distance);

/// @brief How unlike two signatures are, in [0, 1 + count_weight]: the total-variation
/// distance of the histograms (in [0, 1]) plus count_weight times the relative difference of
/// the corner counts (in [0, 1]). 0 for identical signatures; symmetric.
[[nodiscard]] double signatureDistance(const LandmarkSignature& a, const LandmarkSignature& b,
                                       double count_weight);

}  // namespace bioloc
