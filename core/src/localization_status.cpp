#include "bioloc/core/localization_status.hpp"

#include <array>
#include <utility>

namespace bioloc {
namespace {

constexpr std::array<std::pair<LocalizationStatus, std::string_view>, 4> kNames{{
    {LocalizationStatus::Initializing, "initializing"},
    {LocalizationStatus::Tracking, "tracking"},
    {LocalizationStatus::Ambiguous, "ambiguous"},
    {LocalizationStatus::Lost, "lost"},
}};

}  // namespace

std::string_view statusName(LocalizationStatus status) {
  for (const auto& [value, name] : kNames) {
    if (value == status) return name;
  }
  return "lost";
}

std::optional<LocalizationStatus> parseStatus(std::string_view name) {
  for (const auto& [value, text] : kNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace bioloc
