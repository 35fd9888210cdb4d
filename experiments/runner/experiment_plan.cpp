#include "experiments/runner/experiment_plan.h"

#include <algorithm>
#include <utility>

#include "experiments/scenario/scenario_error.h"

namespace replan::experiments {

ExperimentPlan::ExperimentPlan(std::vector<ExperimentFile> files) : files_(std::move(files)) {
  std::map<RunKey, PlannedRun> runs;
  for (const ExperimentFile& experiment : files_) {
    for (const Scenario& scenario : experiment.scenarios) {
      const auto [known, added] = scenarios_.emplace(scenario.name, &scenario);
      if (!added && known->second->source != scenario.source) {
        throw ScenarioError(experiment.file.string(), 0,
                            "two scenarios are named '" + scenario.name + "', from " + known->second->source.string() +
                                " and " + scenario.source.string() + "; their runs could not be told apart");
      }
      auto& planners = planners_by_scenario_[scenario.name];
      for (const planners::PlannerDescription* planner : experiment.planners) {
        if (std::ranges::find(planners, planner) == planners.end()) planners.push_back(planner);
        for (int run = 0; run < scenario.runs; ++run) {
          const PlannedRun planned{known->second, planner, run};
          runs.emplace(planned.key(), planned);
        }
      }
    }
  }
  for (auto& [name, planners] : planners_by_scenario_) {
    std::ranges::sort(planners, {}, &planners::PlannerDescription::name);
  }
  for (const auto& [key, planned] : runs) runs_.push_back(planned);
}

const Scenario& ExperimentPlan::scenario(const std::string& name) const { return *scenarios_.at(name); }

std::vector<PlannedRun> ExperimentPlan::shard(const ShardSpec& shard) const {
  std::vector<PlannedRun> part;
  for (std::size_t position = 0; position < runs_.size(); ++position) {
    if (shard.holds(position)) part.push_back(runs_[position]);
  }
  return part;
}

}  // namespace replan::experiments
