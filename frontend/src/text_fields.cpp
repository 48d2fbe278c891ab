#include "text_fields.hpp"

#include <array>
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace bioloc::detail {

void splitFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isFieldSeparator(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !isFieldSeparator(line[i])) ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
}

std::string_view trimFields(std::string_view line) {
  std::size_t begin = 0;
  while (begin < line.size() && isFieldSeparator(line[begin])) ++begin;
  std::size_t end = line.size();
  while (end > begin && isFieldSeparator(line[end - 1])) --end;
  return line.substr(begin, end - begin);
}

namespace {

// from_chars rejects a leading '+', which strtod-based writers may emit; accept exactly one.
std::string_view withoutPlus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '+' && text[1] != '-') {
    return text.substr(1);
  }
  return text;
}

}  // namespace

std::optional<double> parseDouble(std::string_view text) {
  text = withoutPlus(text);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc{} || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<float> parseFloat(std::string_view text) {
  text = withoutPlus(text);
  float value = 0.0f;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc{} || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<long long> parseInteger(std::string_view text) {
  text = withoutPlus(text);
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc{} || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::string formatShortest(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), result.ptr};
}

std::string formatShortest(float value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return {buffer.data(), result.ptr};
}

void appendFixed(std::string& out, double value, int precision) {
  // 350 characters hold any finite double in fixed notation with up to 17 decimals.
  std::array<char, 350> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, precision);
  if (result.ec != std::errc()) throw std::logic_error("appendFixed: value does not fit");
  out.append(buffer.data(), result.ptr);
}

std::string quoteField(std::string_view field) {
  constexpr std::size_t kMaxShown = 40;
  std::string quoted = "'";
  for (const char c : field.substr(0, kMaxShown)) {
    // Keep the message one printable line even for binary garbage.
    quoted += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  if (field.size() > kMaxShown) quoted += "...";
  quoted += "'";
  return quoted;
}

}  // namespace bioloc::detail
