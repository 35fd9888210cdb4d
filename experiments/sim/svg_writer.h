// Draws a run as an SVG picture in the style of the thesis's figures: black walls, a green
// robot, blue moving squares, yellow suddenly appearing obstacles, a blue cross at the goal.
#pragma once

#include <iosfwd>
#include <vector>

#include "experiments/sim/run_picture.h"

namespace replan::experiments {

// The viewBox is the map's bounds and a legend strip below them, one unit one pixel; map
// coordinates are already y-down like SVG's. Numbers are written with at most two decimals. The robot's path and the
// trails are simplified with `drawing_tolerance`. Requires picture.map.
void write_svg(const RunPicture& picture, std::ostream& out);

// Half a pixel: what simplifying a polyline by this much changes can't be seen.
inline constexpr double drawing_tolerance = 0.5;

// Douglas–Peucker: keeps the endpoints, and every point it drops is within `tolerance` of
// the kept segment that replaces it, so a 6000-tick trail of straight runs keeps little more
// than its turns.
std::vector<geometry::Point> simplify_polyline(const std::vector<geometry::Point>& points, double tolerance);

}  // namespace replan::experiments
