#pragma once

// Validators for numeric options that reject NaN and infinities, with short messages
// (CLI11's own print the limits of double with about 300 digits).

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <string>

namespace bioloc::cli {

/// @brief A finite number v with low <= v <= high, or low < v when `low_open`.
inline CLI::Validator finiteIn(double low, double high, bool low_open,
                               const std::string& description) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool above = low_open ? value > low : value >= low;
        if (used != text.size() || !std::isfinite(value) || !above || value > high) {
          return "must be " + description + ", got '" + text + "'";
        }
        return {};
      },
      description);
}

/// @brief Any finite number.
inline CLI::Validator finiteNumber() {
  return finiteIn(-HUGE_VAL, HUGE_VAL, false, "a finite number");
}

/// @brief A finite number > 0.
inline CLI::Validator positiveNumber() {
  return finiteIn(0.0, HUGE_VAL, true, "a finite number > 0");
}

/// @brief A finite number >= 0.
inline CLI::Validator nonNegativeNumber() {
  return finiteIn(0.0, HUGE_VAL, false, "a finite number >= 0");
}

/// @brief A finite number in [low, high].
inline CLI::Validator numberIn(double low, double high) {
  char text[96];
  std::snprintf(text, sizeof text, "a finite number in [%g, %g]", low, high);
  return finiteIn(low, high, false, text);
}

/// @brief A whole number in [low, high], written as digits (CLI11 would read "-3" into an
/// unsigned option as 2^64 - 3, and saturate values above 2^64 - 1).
inline CLI::Validator wholeNumberIn(unsigned long long low, unsigned long long high,
                                    const std::string& what) {
  return CLI::Validator(
      [low, high, what](std::string& text) -> std::string {
        const std::string message = what + " must be a whole number in [" + std::to_string(low) +
                                    ", " + std::to_string(high) + "], got '" + text + "'";
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        if (!digits) return message;
        const std::string max = "18446744073709551615";
        if (text.size() == max.size() && text > max) return message;
        const unsigned long long value = std::stoull(text);
        return value < low || value > high ? message : std::string();
      },
      "UINT");
}

/// @brief A seed: any whole number in [0, 2^64 - 1].
inline CLI::Validator seedNumber() { return wholeNumberIn(0, ~0ULL, "seed"); }

}  // namespace bioloc::cli
