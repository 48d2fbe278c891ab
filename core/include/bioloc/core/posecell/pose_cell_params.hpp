#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace bioloc {

/// @brief Every constant of the pose-cell network and its localizer, with units.
///
/// Defaults were chosen by a measured sweep on the simulated maze and the real Freiburg 079
/// log, raw and refined (docs/POSECELL_SWEEP.md, scripts/sweep_posecell.py).
/// "Per step" means per accepted scan (one update() call). The valid range of each field is
/// in docs/PARAMETERS.md ("Valid ranges") and checked by validate().
struct PoseCellParams {
  /// @brief Cell edge in x and y (k_xy), metres.
  double cell_size_xy = 0.1;
  /// @brief Requested cell size in theta (k_theta), radians. The network uses
  /// N_theta = round(2 pi / cell_size_theta) bins, so the effective size is 2 pi / N_theta.
  double cell_size_theta = 0.087266462599716474;  // 5 degrees

  /// @brief Gaussian initialization: number of sampled cells n, each given energy 1/n.
  std::size_t init_samples = 1000;
  /// @brief Seed of the Gaussian initialization's random generator (deterministic runs).
  std::uint64_t seed = 1;

  /// @brief Sharpening exponent gamma of the observation update PC *= (p / max p)^gamma.
  /// 1 is the paper's eq. 4 (up to the global factor that normalization removes).
  double observation_gamma = 10.0;
  /// @brief At most this many valid beams per scan (evenly subsampled); 0 means all.
  std::size_t max_beams = 90;

  /// @brief Local excitation sigma in x and y, metres per step (the motion-noise model).
  double excitation_sigma_xy = 0.1;
  /// @brief Local excitation sigma in theta, radians per step.
  double excitation_sigma_theta = 0.06;
  /// @brief Local excitation coefficient s_e: PC += s_e * (G_e * PC), G_e summing to 1.
  double excitation_coefficient = 1.0;

  /// @brief Local inhibition sigma in x and y, metres.
  double inhibition_sigma_xy = 0.2;
  /// @brief Local inhibition sigma in theta, radians.
  double inhibition_sigma_theta = 0.12;
  /// @brief Local inhibition coefficient s_i: PC = max(0, PC - s_i * (G_i * PC)).
  /// 0 (the default) skips the stage: in the sweep no s_i in 0.1-0.6 improved accuracy, s_i =
  /// 0.3 lost the real log at gamma 5, and the stage costs half of a tracking step. The
  /// paper preset keeps the paper's inhibition (0.9).
  double inhibition_coefficient = 0.0;

  /// @brief Global inhibition (eq. 7) PC -= min(PC, s_g). When relative, s_g is this
  /// fraction of the current maximum activity; otherwise it is this absolute activity
  /// (the paper's constant, meaningful only for activity normalized to sum 1).
  double global_inhibition = 0.02;
  /// @brief Whether global_inhibition is a fraction of the maximum (true) or absolute.
  bool global_inhibition_relative = true;
  /// @brief Relative global inhibition compares a cell with the largest activity within
  /// this many bricks (8 cells: 0.8 m and 40 degrees at the default cell sizes) along x, y
  /// and theta, not with the whole network's: packets farther apart do not compete, so
  /// equally supported places keep their activity until the scans separate them (a
  /// symmetric world) instead of the strongest starving the others. One packet alone is
  /// inhibited exactly as by the whole-network maximum. 0: the whole network (eq. 7 as
  /// printed, winner-take-all between packets).
  int global_inhibition_reach = 2;
  /// @brief With global_inhibition_reach > 0, the nearby maximum a brick is inhibited
  /// against is never taken below this fraction of the whole network's maximum. Packets
  /// within this share of the strongest keep their own scale and survive side by side;
  /// weaker ones are inhibited against the strongest and fade, as in eq. 7. 0: purely
  /// regional; 1: the whole network (as reach 0). On a 10^4 m2 campus a purely regional
  /// inhibition let a weak distant place survive the converged packet and later take the
  /// belief over; 0.1-0.25 holds the pose there and keeps the symmetric hall's four copies,
  /// 0.5 drops them (docs/POSECELL.md, "Competing packets").
  double global_inhibition_floor = 0.25;

  /// @brief After normalization, cells below this fraction of the maximum are dropped.
  double prune_fraction = 1e-3;
  /// @brief Resource bound: after pruning, at most this many cells stay active, the
  /// strongest (the prune threshold is raised until the count fits); 0 means no cap. The
  /// default, 2^24 cells (64 MiB of float activity per copy), is above every bundled global
  /// start (docs/ROBUSTNESS.md). A global start seeds at most this many cells (see
  /// global_start_floor).
  std::size_t max_active_cells = std::size_t{1} << 24;
  /// @brief A global start seeds activity only on the free cells whose first-scan activity
  /// (p / max p)^gamma reaches this fraction of the best cell's (found coarse to fine on
  /// max-pooled likelihood grids, exactly the cells that scoring every free cell would
  /// keep; at most max_active_cells of them, the strongest). The default equals the default
  /// prune_fraction: a cell left out is below what pruning keeps before excitation even
  /// starts (p below 0.5 max p at gamma 10). 0 scores and seeds every free cell (the former
  /// global start: time and memory linear in the free area).
  double global_start_floor = 1e-3;
  /// @brief A global start over more free cells (x, y and theta) than this uses the
  /// coarse-to-fine search; a smaller one is scored densely, which is faster there (the
  /// vectorized dense observation of the 1.2 M cells of a 16 x 12 m maze takes about as long
  /// as bounding its blocks) and gives the same cells. The default, 2^22 cells, is a free
  /// area of about 58 x 58 m. 0: always search.
  std::size_t global_start_search_above = std::size_t{1} << 22;
  /// @brief Packets (connected components) are formed by the cells at or above this
  /// fraction of the maximum; cells below it count towards no packet.
  double packet_threshold_fraction = 0.02;
  /// @brief Gaussian kernels are truncated at this many sigmas.
  double kernel_truncation_sigmas = 3.0;

  /// @brief Sub-cell refinement of the packet centroid by Gauss-Newton on the refinement
  /// field (beyond the paper; output only, never fed back into the cells).
  bool refinement = true;
  /// @brief Gauss-Newton iterations of the refinement.
  int refinement_iterations = 5;
  /// @brief A refined pose farther than this from the centroid is rejected, metres.
  double refinement_gate_xy = 0.3;
  /// @brief A refined pose turned more than this from the centroid is rejected, radians.
  double refinement_gate_theta = 0.15;

  /// @brief When all activity dies, spread it over the free space again (and count it).
  /// Off: the network stays empty and the estimate keeps its last value.
  bool reinitialize_when_dead = true;

  /// @brief Relocalization from the map (beyond the paper; no view cells needed): after
  /// relocalize_after consecutive updates whose refined fit (mean refinement-field value
  /// of the endpoints, 0..1) is below this, the scan is searched over the whole free space
  /// (the global start's coarse-to-fine search, the belief left as it is) and the best
  /// places it fits are injected as new hypotheses; the scans then decide between them and
  /// the held one. 0: off. No bundled case, run with its view cells, triggers a search.
  double relocalize_below_fit = 0.6;
  /// @brief Consecutive poorly fitting updates before a search, and between two searches.
  std::size_t relocalize_after = 5;
  /// @brief Distinct places injected per search, best first (0: off); places within 0.5 m
  /// and 0.5 rad of a better one or of a held hypothesis are skipped.
  std::size_t relocalize_places = 3;
  /// @brief Activity injected at the best place (the network's total is 1); the others
  /// get this times (their score / the best's)^observation_gamma.
  double relocalize_energy = 0.2;
};

/// @brief Throws ParameterError (a ConfigError) naming the first parameter outside its
/// valid range as `posecell.key`, with the range (docs/PARAMETERS.md, "Valid ranges").
void validate(const PoseCellParams& params);

/// @brief A named parameter set: "default" (sharpened, relative inhibition, refinement) or
/// "paper" (gamma = 1, the paper's kernels and absolute global inhibition, no refinement).
/// Throws ConfigError for any other name.
[[nodiscard]] PoseCellParams poseCellPreset(std::string_view name);

}  // namespace bioloc
