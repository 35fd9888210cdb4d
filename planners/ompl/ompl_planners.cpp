#include "planners/ompl/ompl_planners.h"

#include <ompl/base/GenericParam.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "planners/core/parameter_table.h"
#include "planners/ompl/counting_nearest_neighbors.h"
#include "planners/ompl/ompl_planner.h"

namespace replan::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_bridge::OmplPlannerType;

constexpr std::string_view prefix = "ompl:";
// Our own settings beside OMPL's ParamSet: which motion validator the planner uses.
const ParameterTable<ompl_bridge::OmplSettings>& own_parameter_table() {
  using Table = ParameterTable<ompl_bridge::OmplSettings>;
  static const Table table({Table::choice(
      "motion_validation", {"certified", "ompl-default"}, [](auto& s) -> auto& { return s.motion_validation; },
      "certified: our exact segment query decides every motion; ompl-default: OMPL's discrete motion validator "
      "at its default resolution, as a user would set it up")});
  return table;
}

template <typename OmplPlanner>
ob::PlannerPtr make(const ob::SpaceInformationPtr& space) {
  return std::make_shared<OmplPlanner>(space);
}

template <typename OmplPlanner>
void count_lookups(ob::Planner& planner) {
  static_cast<OmplPlanner&>(planner).template setNearestNeighbors<ompl_bridge::CountingGnat>();
}

// OMPL's roadmap planners give their index its distance only when they built the index
// themselves (PRM::setup(), LazyPRM::setup()), so one given to them gets it here.
template <typename Roadmap>
class RoadmapWithGivenIndex final : public Roadmap {
 public:
  using Roadmap::Roadmap;
  void setup() override {
    Roadmap::setup();
    this->nn_->setDistanceFunction([this](const typename Roadmap::Vertex a, const typename Roadmap::Vertex b) {
      return this->distanceFunction(a, b);
    });
  }
};

template <typename OmplPlanner>
constexpr OmplPlannerType counted(const char* name) {
  return {name, make<OmplPlanner>, count_lookups<OmplPlanner>};
}

template <typename OmplPlanner>
constexpr OmplPlannerType uncounted(const char* name) {
  return {name, make<OmplPlanner>, nullptr};
}

template <typename Roadmap>
constexpr OmplPlannerType counted_roadmap(const char* name) {
  return counted<RoadmapWithGivenIndex<Roadmap>>(name);
}

// The geometric planners that need nothing but a start, a goal and a 2D state space
// (with its default projection). Left out: the parallel ones (pRRT, pSBL, CForest),
// those that need more from the user (experience databases, task spaces, vector fields,
// quotient-space sequences, decompositions), the meta-planner AnytimePathShortening, and
// those that cannot resume a search in a later solve() call, as a search spread over
// ticks needs (FMT, BFMT and LBTRRT refuse the start they were given the first time), and
// LazyLBTRRT, which fails an assertion of Debian's OMPL 1.5.2 in its lazy graph search,
// and SST, which reaches a goal only within a tolerance (replan's goal is a point), and
// SPARS and SPARStwo, which look for the solution on a thread of their own, so that when
// they answer, and so a seeded run, varies from one program run to the next.
const std::vector<OmplPlannerType>& planner_types() {
  static const std::vector<OmplPlannerType> types{
      counted<og::RRT>("RRT"),
      counted<og::RRTConnect>("RRTConnect"),
      counted<og::RRTstar>("RRTstar"),
      counted<og::InformedRRTstar>("InformedRRTstar"),
      counted<og::SORRTstar>("SORRTstar"),
      counted<og::RRTXstatic>("RRTXstatic"),
      counted<og::RRTsharp>("RRTsharp"),
      uncounted<og::TRRT>("TRRT"),
      counted<og::BiTRRT>("BiTRRT"),
      counted<og::LazyRRT>("LazyRRT"),
      uncounted<og::RLRT>("RLRT"),
      uncounted<og::BiRLRT>("BiRLRT"),
      counted_roadmap<og::PRM>("PRM"),
      counted_roadmap<og::PRMstar>("PRMstar"),
      uncounted<og::LazyPRM>("LazyPRM"),
      counted_roadmap<og::LazyPRMstar>("LazyPRMstar"),
      uncounted<og::EST>("EST"),
      uncounted<og::BiEST>("BiEST"),
      uncounted<og::ProjEST>("ProjEST"),
      uncounted<og::SBL>("SBL"),
      uncounted<og::KPIECE1>("KPIECE1"),
      uncounted<og::BKPIECE1>("BKPIECE1"),
      uncounted<og::LBKPIECE1>("LBKPIECE1"),
      uncounted<og::STRIDE>("STRIDE"),
      uncounted<og::PDST>("PDST"),
      uncounted<og::BITstar>("BITstar"),
      uncounted<og::ABITstar>("ABITstar"),
      uncounted<og::AITstar>("AITstar"),
  };
  return types;
}

// Once, before OMPL makes its first random generator: its error messages only (it informs
// on every solve and warns of settings it ignores), and a fixed seed for the generators OMPL planners keep
// for their own choices (RRT's goal bias, say), so that a program run is repeatable.
void prepare_ompl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(2009);
  });
}

template <typename T>
bool is_param_of_type(const ob::GenericParamPtr& param) {
  return std::dynamic_pointer_cast<ob::SpecificParam<T>>(param) != nullptr;
}

// Integer, boolean or real; nullopt for parameters a number cannot set (strings).
std::optional<bool> is_integer_param(const ob::GenericParamPtr& param) {
  if (is_param_of_type<double>(param) || is_param_of_type<float>(param)) return false;
  if (is_param_of_type<bool>(param) || is_param_of_type<int>(param) || is_param_of_type<unsigned int>(param) ||
      is_param_of_type<long>(param) || is_param_of_type<unsigned long>(param) || is_param_of_type<long long>(param) ||
      is_param_of_type<unsigned long long>(param)) {
    return true;
  }
  return std::nullopt;
}

std::optional<double> parse_number(const std::string& text) {
  std::istringstream in(text);
  double value = 0;
  if (!(in >> value) || !(in >> std::ws).eof()) return std::nullopt;
  return value;
}

// OMPL's suggested ranges read "low:high", "low:step:high" or, for booleans, "0,1".
void read_range_suggestion(const std::string& suggestion, ParameterDeclaration& declaration) {
  std::vector<std::string> parts;
  std::istringstream in(suggestion);
  for (std::string part; std::getline(in, part, suggestion.find(',') != std::string::npos ? ',' : ':');) {
    parts.push_back(part);
  }
  if (parts.size() < 2) return;
  const auto low = parse_number(parts.front());
  const auto high = parse_number(parts.back());
  if (low && high && *low <= *high) {
    declaration.min = *low;
    declaration.max = *high;
  }
}

std::vector<ParameterDeclaration> declarations_of(const OmplPlannerType& type) {
  auto space = std::make_shared<ob::SpaceInformation>(ompl_bridge::make_position_space({{0, 0}, {1, 1}}));
  space->setStateValidityChecker([](const ob::State*) { return true; });
  space->setup();
  const ob::PlannerPtr planner = type.make(space);

  std::vector<ParameterDeclaration> declarations;
  for (const auto& [name, param] : planner->params().getParams()) {
    const auto integer = is_integer_param(param);
    const auto default_value = parse_number(param->getValue());
    if (!integer || !default_value) continue;
    ParameterDeclaration declaration{name,
                                     *default_value,
                                     -std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::max(),
                                     *integer,
                                     "OMPL's " + type.name + " parameter '" + name + "' (OMPL's default)"};
    read_range_suggestion(param->getRangeSuggestion(), declaration);
    declarations.push_back(std::move(declaration));
  }
  return declarations;
}

std::string ompl_text(double value, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(value));
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  out << value;
  return out.str();
}

PlannerDescription describe(const OmplPlannerType& type) {
  const std::vector<ParameterDeclaration> ompl_declarations = declarations_of(type);
  PlannerDescription description{
      std::string(prefix) + type.name,
      "OMPL's " + type.name + ", searching again from scratch whenever its path is blocked" +
          (type.count_lookups ? "" : "; its look-ups are not counted (OMPL keeps its index to itself)"),
      ompl_declarations,
      {}};
  for (ParameterDeclaration& own : own_parameter_table().declarations())
    description.parameters.push_back(std::move(own));
  description.make = [&type, declarations = ompl_declarations](PlannerSetup setup) {
    ompl_bridge::OmplSettings settings = own_parameter_table().bind(setup.parameters);
    for (const ParameterDeclaration& declaration : declarations) {
      const double value = setup.parameters.at(declaration.name);
      if (value != declaration.default_value) {
        settings.parameters.emplace_back(declaration.name, ompl_text(value, declaration.integer));
      }
    }
    return std::make_unique<ompl_bridge::OmplPlanner>(type, std::move(settings), std::move(setup));
  };
  return description;
}

}  // namespace

const PlannerDescription& ompl_planner(std::string_view name) {
  const auto& types = planner_types();
  const auto type = std::find_if(types.begin(), types.end(), [name](const OmplPlannerType& candidate) {
    return name.starts_with(prefix) && name.substr(prefix.size()) == candidate.name;
  });
  if (type == types.end()) {
    std::string offered;
    for (const std::string& known : ompl_planner_names()) offered += " " + known;
    throw std::invalid_argument("no OMPL planner named '" + std::string(name) + "'; offered:" + offered);
  }
  static std::mutex mutex;
  static std::map<std::string, PlannerDescription, std::less<>> described;
  const std::lock_guard lock(mutex);
  if (const auto found = described.find(name); found != described.end()) return found->second;
  prepare_ompl();
  return described.emplace(std::string(name), describe(*type)).first->second;
}

std::vector<std::string> ompl_planner_names() {
  std::vector<std::string> names;
  for (const OmplPlannerType& type : planner_types()) names.push_back(std::string(prefix) + type.name);
  return names;
}

}  // namespace replan::planners
