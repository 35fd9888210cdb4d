// The one place CGAL's kernel is named. Epick gives exact predicates on double
// coordinates (interval filter, exact fallback), which is the exactness contract of
// every collision answer in replan. Include only from geometry/*.cpp.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/exact/primitives.h"

namespace replan::geometry::kernel {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;

inline Point_2 to_cgal(Point p) { return {p.x, p.y}; }

}  // namespace replan::geometry::kernel
