// Where a claim of the thesis changes its verdict along a sensitivity sweep: the claim
// decided (claims_evaluation.h) on each value's runs alone, restricted to the settings the
// sweep varied, and the neighbouring values between which its verdict differs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/report/claims_evaluation.h"
#include "experiments/report/sensitivity_runs.h"

namespace replan::experiments {

// A claim along one sweep: its settings cut to those the sweep has, and its verdict at
// each of the sweep's values, in the sweep's order.
struct ClaimAlongSweep {
  Claim claim;
  std::string key;
  std::vector<std::string> value_texts;
  std::vector<ClaimResult::Verdict> verdicts;
};

// The claim on the sweep's settings only (a drop keeps its baseline, which must be among
// them); nullopt when it is about none of them.
std::optional<Claim> claim_on_settings(const Claim& claim, const std::vector<std::string>& settings);

// Every claim that is about one of the sweep's settings, in the claims' order.
std::vector<ClaimAlongSweep> claims_along_sweep(const std::vector<Claim>& claims, const SensitivitySweep& sweep,
                                                const BootstrapSettings& bootstrap = {});

// A change of verdict between two values, the first below the second, with no value
// between them that has data (values where the claim has no data are passed over).
struct VerdictFlip {
  std::string claim;
  std::string key;
  std::string below;  // value texts
  std::string above;
  ClaimResult::Verdict from = ClaimResult::Verdict::no_data;
  ClaimResult::Verdict to = ClaimResult::Verdict::no_data;
};

std::vector<VerdictFlip> verdict_flips(const ClaimAlongSweep& along);

}  // namespace replan::experiments
