// Every run an experiment makes: each (scenario, planner, run index) of its experiment
// files once, in one deterministic order (by scenario name, planner name, run index), so
// that shards and resumed experiments agree on what the runs are.
#pragma once

#include <map>
#include <vector>

#include "experiments/runner/experiment_file.h"
#include "experiments/runner/experiment_runs_file.h"
#include "experiments/runner/experiment_shard.h"

namespace replan::experiments {

struct PlannedRun {
  const Scenario* scenario;
  const planners::PlannerDescription* planner;
  int run;

  RunKey key() const { return {scenario->name, planner->name, run}; }
};

class ExperimentPlan {
 public:
  // Throws ScenarioError when two different scenario files give scenarios the same name:
  // their rows could not be told apart. The same scenario file in several experiment
  // files is one scenario, run as often as the most runs asked of it.
  explicit ExperimentPlan(std::vector<ExperimentFile> files);
  ExperimentPlan(const ExperimentPlan&) = delete;  // runs point into files
  ExperimentPlan& operator=(const ExperimentPlan&) = delete;

  const std::vector<ExperimentFile>& files() const { return files_; }
  const std::vector<PlannedRun>& runs() const { return runs_; }
  // Each scenario, by name, with the planners that run in it.
  const std::map<std::string, std::vector<const planners::PlannerDescription*>>& planners_by_scenario() const {
    return planners_by_scenario_;
  }
  const Scenario& scenario(const std::string& name) const;

  std::vector<PlannedRun> shard(const ShardSpec& shard) const;

 private:
  std::vector<ExperimentFile> files_;
  std::vector<PlannedRun> runs_;
  std::map<std::string, const Scenario*> scenarios_;
  std::map<std::string, std::vector<const planners::PlannerDescription*>> planners_by_scenario_;
};

}  // namespace replan::experiments
