#pragma once

#include <numbers>

#include "bioloc/core/pose2d.hpp"

namespace bioloc::mcl {

// normalizeAngle for the hot loops: the angles there are sums of a couple of wrapped
// angles, so one conditional ±2π almost always suffices and avoids std::remainder, which
// dominated the motion step's profile.
inline double wrapAngle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > kPi) {
    a -= 2.0 * kPi;
  } else if (a <= -kPi) {
    a += 2.0 * kPi;
  }
  return a > -kPi && a <= kPi ? a : normalizeAngle(a);
}

}  // namespace bioloc::mcl
