#include "planners/rrt/rrt_parameters.h"

namespace replan::planners {

ParameterDeclaration goal_bias_parameter() {
  return {"goal_bias",
          0.05,
          0,
          1,
          false,
          "probability that a target is the goal rather than a uniform sample; 0.05, the usual value (OMPL's RRT "
          "default too), pulls the tree to the goal while nineteen targets in twenty still explore"};
}

ParameterDeclaration step_parameter() {
  return {"step",
          30,
          1,
          1000,
          false,
          "longest extension, in map units; 30, three robot widths and about the width of map 1's doors (25 to 50 "
          "units), explores at the scale of the passages to be found, and from 10 to 30 the work of a first plan "
          "falls by a quarter on map 1 and by half on map 2"};
}

ParameterDeclaration midpoint_rule_parameter() {
  return {"midpoint_rule",
          0,
          0,
          1,
          true,
          "1 makes a blocked extension add the midpoint between its node and the first contact, the thesis's "
          "EXTEND (§4.2, point 2); 0 by default, the paper's Extend, which adds nothing: in a single tree the "
          "midpoints pile up against obstacles, and a first plan of map 1 (map 2) costs 1.7 (2.4) times the work"};
}

ParameterDeclaration post_process_parameter() {
  return {"post_process",
          0,
          0,
          1,
          true,
          "1 shortcuts every found path with the thesis's postProcess (algorithm 3.6); 0 by default, to stay "
          "faithful to the paper, which has no post-processing"};
}

}  // namespace replan::planners
