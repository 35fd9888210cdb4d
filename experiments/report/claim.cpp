#include "experiments/report/claim.h"

#include <array>
#include <utility>

namespace replan::experiments {
namespace {

constexpr std::array<std::pair<ClaimMetric, std::string_view>, 6> metric_names{{
    {ClaimMetric::time, "time"},
    {ClaimMetric::time_std, "time_std"},
    {ClaimMetric::collision_checks, "collision_checks"},
    {ClaimMetric::lookups, "lookups"},
    {ClaimMetric::success_rate, "success_rate"},
    {ClaimMetric::success_without_contact_rate, "success_without_contact_rate"},
}};

constexpr std::array<std::pair<ClaimKind, std::string_view>, 4> kind_names{{
    {ClaimKind::less, "less"},
    {ClaimKind::greater, "greater"},
    {ClaimKind::ratio, "ratio"},
    {ClaimKind::drop, "drop"},
}};

template <typename Value, std::size_t size>
std::string name_of(const std::array<std::pair<Value, std::string_view>, size>& names, Value value) {
  for (const auto& [candidate, name] : names) {
    if (candidate == value) return std::string(name);
  }
  return {};
}

template <typename Value, std::size_t size>
std::optional<Value> value_named(const std::array<std::pair<Value, std::string_view>, size>& names,
                                 std::string_view wanted) {
  for (const auto& [value, name] : names) {
    if (name == wanted) return value;
  }
  return std::nullopt;
}

}  // namespace

std::string metric_name(ClaimMetric metric) { return name_of(metric_names, metric); }
std::string kind_name(ClaimKind kind) { return name_of(kind_names, kind); }
std::optional<ClaimMetric> metric_named(std::string_view name) { return value_named(metric_names, name); }
std::optional<ClaimKind> kind_named(std::string_view name) { return value_named(kind_names, name); }

}  // namespace replan::experiments
