#include "bioloc/core/posecell/pose_cell_params.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "bioloc/core/error.hpp"

namespace bioloc {
namespace {

void require(bool ok, const char* name, const char* rule) {
  if (!ok) throw ConfigError(std::string("pose-cell parameter ") + name + " must be " + rule);
}

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void validate(const PoseCellParams& p) {
  require(std::isfinite(p.cell_size_xy) && p.cell_size_xy > 0.0, "cell_size_xy", "> 0");
  require(std::isfinite(p.cell_size_theta) && p.cell_size_theta > 0.0 &&
              p.cell_size_theta <= std::numbers::pi / 2.0,
          "cell_size_theta", "in (0, pi/2]");
  require(p.init_samples > 0, "init_samples", "> 0");
  require(std::isfinite(p.observation_gamma) && p.observation_gamma > 0.0 &&
              p.observation_gamma <= 1000.0,
          "observation_gamma", "in (0, 1000]");
  require(finiteNonNegative(p.excitation_sigma_xy), "excitation_sigma_xy", ">= 0");
  require(finiteNonNegative(p.excitation_sigma_theta), "excitation_sigma_theta", ">= 0");
  require(finiteNonNegative(p.excitation_coefficient), "excitation_coefficient", ">= 0");
  require(finiteNonNegative(p.inhibition_sigma_xy), "inhibition_sigma_xy", ">= 0");
  require(finiteNonNegative(p.inhibition_sigma_theta), "inhibition_sigma_theta", ">= 0");
  require(finiteNonNegative(p.inhibition_coefficient), "inhibition_coefficient", ">= 0");
  require(finiteNonNegative(p.global_inhibition), "global_inhibition", ">= 0");
  require(!p.global_inhibition_relative || p.global_inhibition < 1.0, "global_inhibition",
          "< 1 when relative (a fraction of the maximum)");
  require(p.prune_fraction >= 0.0 && p.prune_fraction < 1.0, "prune_fraction", "in [0, 1)");
  // One pose spreads trilinearly over 2x2x2 cells: a smaller cap would cut every injection.
  require(p.max_active_cells == 0 || p.max_active_cells >= 8, "max_active_cells",
          "0 (no cap) or >= 8");
  require(p.packet_threshold_fraction >= 0.0 && p.packet_threshold_fraction <= 1.0,
          "packet_threshold_fraction", "in [0, 1]");
  require(std::isfinite(p.kernel_truncation_sigmas) && p.kernel_truncation_sigmas >= 1.0 &&
              p.kernel_truncation_sigmas <= 10.0,
          "kernel_truncation_sigmas", "in [1, 10]");
  require(p.refinement_iterations >= 0 && p.refinement_iterations <= 100, "refinement_iterations",
          "in [0, 100]");
  require(finiteNonNegative(p.refinement_gate_xy), "refinement_gate_xy", ">= 0");
  require(finiteNonNegative(p.refinement_gate_theta), "refinement_gate_theta", ">= 0");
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
    return p;
  }
  throw ConfigError("unknown pose-cell preset '" + std::string(name) + "' (known: default, paper)");
}

}  // namespace bioloc
