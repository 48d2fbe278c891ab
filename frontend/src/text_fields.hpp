#pragma once

// Internal: splitting text lines into fields and parsing numbers strictly.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bioloc::detail {

/// @brief Whether c separates fields (space, tab, CR, VT, FF).
inline bool isFieldSeparator(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// @brief Splits a line at runs of separators; the views point into line.
void splitFields(std::string_view line, std::vector<std::string_view>& fields);

/// @brief The line without leading and trailing separators.
std::string_view trimFields(std::string_view line);

/// @brief The whole text as a double ("nan" and "inf" included), or nullopt when the text
/// is not exactly one number or is out of double's range.
std::optional<double> parseDouble(std::string_view text);

/// @brief The whole text as a float, rounded once (so the shortest text of a float reads
/// back exactly), or nullopt when it is not one number or is out of float's range.
std::optional<float> parseFloat(std::string_view text);

/// @brief The whole text as a decimal integer, or nullopt.
std::optional<long long> parseInteger(std::string_view text);

/// @brief The shortest decimal text that parses back to exactly the same double.
std::string formatShortest(double value);

/// @brief The shortest decimal text that parses back to exactly the same float.
std::string formatShortest(float value);

/// @brief Appends value with `precision` digits after the point, the text printf's "%.Nf"
/// gives (both round the exact binary value correctly), at a fraction of printf's cost.
void appendFixed(std::string& out, double value, int precision);

/// @brief A field quoted for an error message, cut short if long.
std::string quoteField(std::string_view field);

}  // namespace bioloc::detail
