#include "experiments/report/sensitivity_flips.h"

#include <algorithm>

namespace replan::experiments {

namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::ranges::find(names, name) != names.end();
}

}  // namespace

std::optional<Claim> claim_on_settings(const Claim& claim, const std::vector<std::string>& settings) {
  if (claim.baseline && !has(settings, *claim.baseline)) return std::nullopt;
  Claim cut = claim;
  std::erase_if(cut.settings, [&](const std::string& setting) { return !has(settings, setting); });
  if (cut.settings.empty()) return std::nullopt;
  return cut;
}

std::vector<ClaimAlongSweep> claims_along_sweep(const std::vector<Claim>& claims, const SensitivitySweep& sweep,
                                                const BootstrapSettings& bootstrap) {
  const std::vector<std::string> settings = settings_with_aliases(sweep.settings);
  std::vector<ClaimAlongSweep> along;
  std::vector<Claim> cut;
  for (const Claim& claim : claims) {
    if (std::optional<Claim> on_sweep = claim_on_settings(claim, settings)) {
      along.push_back({*on_sweep, sweep.key, {}, {}});
      cut.push_back(std::move(*on_sweep));
    }
  }
  if (cut.empty()) return along;
  for (const SensitivityValue& value : sweep.values) {
    const std::vector<ClaimResult> results = evaluate_claims(cut, with_setting_aliases(value.runs), bootstrap);
    for (std::size_t i = 0; i < along.size(); ++i) {
      along[i].value_texts.push_back(value.text);
      along[i].verdicts.push_back(results[i].verdict);
    }
  }
  return along;
}

std::vector<VerdictFlip> verdict_flips(const ClaimAlongSweep& along) {
  std::vector<VerdictFlip> flips;
  std::optional<std::size_t> previous;
  for (std::size_t i = 0; i < along.verdicts.size(); ++i) {
    if (along.verdicts[i] == ClaimResult::Verdict::no_data) continue;
    if (previous && along.verdicts[*previous] != along.verdicts[i]) {
      flips.push_back({along.claim.id, along.key, along.value_texts[*previous], along.value_texts[i],
                       along.verdicts[*previous], along.verdicts[i]});
    }
    previous = i;
  }
  return flips;
}

}  // namespace replan::experiments
