#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "bioloc/core/error.hpp"

namespace bioloc {

/// @brief A parameter outside its documented range (docs/PARAMETERS.md, "Valid ranges").
///
/// key() is the parameter's YAML name, `section.key` (e.g. `posecell.cell_size_xy`), so a
/// reader of a parameter file can point at the line that set it.
class ParameterError : public ConfigError {
 public:
  /// @brief `what` is the whole one-line message; it names the key and the range.
  ParameterError(std::string key, const std::string& what)
      : ConfigError(what), key_(std::move(key)) {}

  /// @brief The parameter's YAML name, `section.key`.
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// @brief The interval of values a parameter accepts; each end closed or open. Values
/// that are not finite never lie inside.
struct ParameterRange {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  ///< true: min itself is outside
  bool max_open = false;  ///< true: max itself is outside

  /// @brief Whether `value` is finite and lies in the interval.
  [[nodiscard]] bool contains(double value) const;
  /// @brief The interval as written in docs/PARAMETERS.md: "[0.02, 10]", "(0, 1000]".
  [[nodiscard]] std::string text() const;
};

/// @brief Throws ParameterError "key = value is outside its valid range [a, b] unit" when
/// `value` does not lie in `range`. `unit` ("m", "rad", "" for none) follows the range.
void requireInRange(std::string_view key, double value, const ParameterRange& range,
                    std::string_view unit = "");

/// @brief requireInRange for the keys of one YAML section: with
/// `constexpr ParameterSection check{"posecell"};`, `check("cell_size_xy", v, range, "m")`
/// names `posecell.cell_size_xy`.
struct ParameterSection {
  std::string_view name;  ///< the section, e.g. "posecell"
  void operator()(std::string_view key, double value, const ParameterRange& range,
                  std::string_view unit = "") const;
};

/// @brief The shortest text that reads back to exactly `value` ("0.1", "1e-06", "nan").
[[nodiscard]] std::string formatParameterValue(double value);

}  // namespace bioloc
