#pragma once

#include <cstddef>
#include <vector>

#include "bioloc/core/laser_scan.hpp"
#include "bioloc/core/likelihood_grid.hpp"
#include "bioloc/core/mcl/mcl_params.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief Settings of the likelihood-field sensor model (a subset of MclParams).
struct LikelihoodFieldSettings {
  double z_hit = 0.5;                             ///< weight of the field value
  double z_rand = 0.5;                            ///< weight of the uniform 1/range_max term
  std::size_t max_beams = 60;                     ///< beams used per scan
  MclSensorModel form = MclSensorModel::Product;  ///< how beam likelihoods combine
};

/// @brief AMCL's likelihood-field model on a precomputed LikelihoodGrid.
///
/// The grid holds exp(-d²/2σ_hit²) per cell, with d capped at the max distance, and that
/// capped value as outside_value, so an endpoint off the map scores as "max distance"
/// (AMCL's rule). Each beam scores pz = z_hit·field(endpoint) + z_rand/range_max. NaN,
/// infinite, short and max-range beams are skipped; of the remaining n beams, max_beams
/// evenly spaced ones are used (all of them when n ≤ max_beams).
class LikelihoodFieldModel {
 public:
  /// @brief A model reading `field` (shared).
  LikelihoodFieldModel(SharedLikelihoodGrid field, const LikelihoodFieldSettings& settings);
  /// @brief A model reading a copy of `field`.
  LikelihoodFieldModel(const LikelihoodGrid& field, const LikelihoodFieldSettings& settings)
      : LikelihoodFieldModel(shareGrid(field), settings) {}

  /// @brief Selects the beams of a scan and precomputes their endpoints in the robot frame
  /// (through scan.sensor_offset). Returns the number of beams selected.
  /// @throws InputError if the scan has usable beams but a range_max that is not positive
  ///         and finite (the z_rand term needs it).
  std::size_t setScan(const LaserScan& scan);

  /// @brief Beams selected by the last setScan().
  [[nodiscard]] std::size_t beamCount() const { return endpoint_x_.size(); }

  /// @brief log p(scan | robot at pose), in the configured form: Σ log pz (Product) or
  /// log(1 + Σ pz³) (AmclCube). 0 when no beam is selected; -inf if a beam has pz = 0.
  [[nodiscard]] double logLikelihood(const Pose2D& pose) const;

  /// @brief pz of every selected beam for a pose, in beam order (for tests and tools).
  void beamLikelihoods(const Pose2D& pose, std::vector<double>& out) const;

  /// @brief How many selected beams, cast from the sensor at `pose`, cross an occupied
  /// cell (field value 1) more than `margin` metres before their endpoint: readings the
  /// map rules out at that pose, as a wrong pose gives them and an occluded or covered
  /// sensor (short readings) does not. Off-map stretches count as free.
  [[nodiscard]] std::size_t beamsThroughWalls(const Pose2D& pose, double margin) const;

 private:
  // Hands the likelihood of each selected beam for one pose to `sink`, in beam order.
  template <typename Sink>
  void forEachBeam(const Pose2D& pose, Sink&& sink) const;

  SharedLikelihoodGrid field_;
  LikelihoodFieldSettings settings_;
  double z_rand_term_ = 0.0;        // z_rand / range_max of the current scan
  std::vector<double> endpoint_x_;  // robot frame, in cells (metres / resolution)
  std::vector<double> endpoint_y_;
  double sensor_x_ = 0.0;  // the sensor's origin in the robot frame, in cells
  double sensor_y_ = 0.0;
};

}  // namespace bioloc::mcl
