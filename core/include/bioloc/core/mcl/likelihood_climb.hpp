#pragma once

#include "bioloc/core/mcl/likelihood_field_model.hpp"
#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

/// @brief A pose moved uphill on one scan's likelihood, and its log-likelihood.
struct ClimbedPose {
  Pose2D pose;
  double log_likelihood = 0.0;
};

/// @brief Compass search of the scan log-likelihood (`model`, after setScan) from `start`,
/// whose log-likelihood is `start_log_likelihood`: steps of 0.1 m in x and y and 0.05 rad
/// in heading, each taken when it raises the likelihood, halved three times when none
/// does (so the last steps are 1.25 cm and 0.006 rad); at most 40 evaluations. The
/// result is never less likely than the start.
///
/// A global search holds too few particles to put one inside the product likelihood's
/// basin (about ±0.2 m × ±0.05 rad) in every place; climbing moves the particles near a
/// place into it, so a scan tells the places apart at once (docs/MCL.md, "Global start").
[[nodiscard]] ClimbedPose climbLikelihood(const LikelihoodFieldModel& model, const Pose2D& start,
                                          double start_log_likelihood);

}  // namespace bioloc::mcl
