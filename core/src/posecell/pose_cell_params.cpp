#include "bioloc/core/posecell/pose_cell_params.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/core/parameter_range.hpp"

namespace bioloc {
namespace {

constexpr double kPi = std::numbers::pi;

// The documented ranges (docs/PARAMETERS.md, "Valid ranges"; a test compares the two).
// Upper bounds stop values that cannot be meant from costing memory or minutes: e.g. an
// excitation sigma of 1000 m spreads every cell over the whole network at each step.
constexpr ParameterRange kCellSizeXy{0.02, 10.0};          // below 2 cm a global start outgrows RAM
constexpr ParameterRange kCellSizeTheta{0.01, kPi / 2.0};  // 4 .. 628 theta bins
constexpr ParameterRange kInitSamples{1.0, 1e7};
constexpr ParameterRange kObservationGamma{0.0, 1000.0, true};
constexpr ParameterRange kMaxBeams{0.0, 100000.0};  // the CARMEN reader's beam limit
constexpr ParameterRange kSigmaXy{0.0, 2.0};        // m: 20 cells at the default size
constexpr ParameterRange kSigmaTheta{0.0, 2.0};     // rad
constexpr ParameterRange kExcitationCoefficient{0.0, 10.0};
constexpr ParameterRange kInhibitionCoefficient{0.0, 1.0};
constexpr ParameterRange kUnitFraction{0.0, 1.0};
// Bricks: each brick looks at up to (2 reach + 1)^3 others, 9 800 at 16 (12.8 m and every
// heading at the default sizes); a region wider than that is the whole network (0).
constexpr ParameterRange kGlobalInhibitionReach{0.0, 16.0};
constexpr ParameterRange kOpenFraction{0.0, 1.0, false, true};
// One pose spreads trilinearly over 2x2x2 cells: a smaller cap would cut every injection.
constexpr ParameterRange kMaxActiveCells{8.0, 4294967296.0};
// The largest network PoseCellGeometry::covering() accepts.
constexpr ParameterRange kGlobalStartSearchAbove{0.0, 17179869184.0};
constexpr ParameterRange kKernelTruncation{1.0, 10.0};
constexpr ParameterRange kRefinementIterations{0.0, 100.0};
constexpr ParameterRange kRefinementGateXy{0.0, 10.0};
constexpr ParameterRange kRefinementGateTheta{0.0, kPi};

constexpr ParameterRange kRelocalizeAfter{1.0, 1000.0};
constexpr ParameterRange kRelocalizePlaces{0.0, 16.0};
constexpr ParameterRange kRelocalizeEnergy{0.0, 1.0, true};

constexpr ParameterSection check{"posecell"};

}  // namespace

void validate(const PoseCellParams& p) {
  check("cell_size_xy", p.cell_size_xy, kCellSizeXy, "m");
  check("cell_size_theta", p.cell_size_theta, kCellSizeTheta, "rad");
  check("init_samples", static_cast<double>(p.init_samples), kInitSamples);
  check("observation_gamma", p.observation_gamma, kObservationGamma);
  check("max_beams", static_cast<double>(p.max_beams), kMaxBeams);
  check("excitation_sigma_xy", p.excitation_sigma_xy, kSigmaXy, "m");
  check("excitation_sigma_theta", p.excitation_sigma_theta, kSigmaTheta, "rad");
  check("excitation_coefficient", p.excitation_coefficient, kExcitationCoefficient);
  check("inhibition_sigma_xy", p.inhibition_sigma_xy, kSigmaXy, "m");
  check("inhibition_sigma_theta", p.inhibition_sigma_theta, kSigmaTheta, "rad");
  check("inhibition_coefficient", p.inhibition_coefficient, kInhibitionCoefficient);
  // Relative: a fraction of the maximum; absolute: of the activity, which sums to 1. Either
  // way 1 or more wipes out every cell.
  check("global_inhibition", p.global_inhibition, kOpenFraction);
  check("global_inhibition_reach", p.global_inhibition_reach, kGlobalInhibitionReach, "bricks");
  check("global_inhibition_floor", p.global_inhibition_floor, kUnitFraction);
  check("prune_fraction", p.prune_fraction, kOpenFraction);
  if (p.max_active_cells != 0 &&
      !kMaxActiveCells.contains(static_cast<double>(p.max_active_cells))) {
    throw ParameterError("posecell.max_active_cells",
                         "posecell.max_active_cells = " + std::to_string(p.max_active_cells) +
                             " is outside its valid range " + kMaxActiveCells.text() +
                             " (or 0: no cap)");
  }
  check("global_start_floor", p.global_start_floor, kOpenFraction);
  check("global_start_search_above", static_cast<double>(p.global_start_search_above),
        kGlobalStartSearchAbove, "cells");
  check("packet_threshold_fraction", p.packet_threshold_fraction, kUnitFraction);
  check("kernel_truncation_sigmas", p.kernel_truncation_sigmas, kKernelTruncation);
  check("refinement_iterations", p.refinement_iterations, kRefinementIterations);
  check("refinement_gate_xy", p.refinement_gate_xy, kRefinementGateXy, "m");
  check("refinement_gate_theta", p.refinement_gate_theta, kRefinementGateTheta, "rad");
  check("relocalize_below_fit", p.relocalize_below_fit, kUnitFraction);
  check("relocalize_after", static_cast<double>(p.relocalize_after), kRelocalizeAfter, "updates");
  check("relocalize_places", static_cast<double>(p.relocalize_places), kRelocalizePlaces);
  check("relocalize_energy", p.relocalize_energy, kRelocalizeEnergy);
}

PoseCellParams poseCellPreset(std::string_view name) {
  if (name == "default") return PoseCellParams{};
  if (name == "paper") {
    // The paper prints no kernel constants; these are openRatSLAM's (whose pose cells the
    // paper adapts): excitation sigma 1 cell, inhibition sigma 2 cells, absolute global
    // inhibition, no sharpening, no refinement.
    PoseCellParams p;
    p.observation_gamma = 1.0;
    p.excitation_sigma_xy = p.cell_size_xy;
    p.excitation_sigma_theta = p.cell_size_theta;
    p.excitation_coefficient = 1.0;
    p.inhibition_sigma_xy = 2.0 * p.cell_size_xy;
    p.inhibition_sigma_theta = 2.0 * p.cell_size_theta;
    p.inhibition_coefficient = 0.9;
    p.global_inhibition_relative = false;
    // Below the 1/(cells) activity of a uniform start over a 16x12 m maze (about 7e-7),
    // so a global start is not wiped out by the very first decay.
    p.global_inhibition = 1e-7;
    p.refinement = false;
    p.relocalize_places = 0;
    return p;
  }
  throw ConfigError("unknown pose-cell preset '" + std::string(name) + "' (known: default, paper)");
}

}  // namespace bioloc
