#include "geometry/exact/segment_box.h"

#include <algorithm>

#include "geometry/exact/exact_segment_box.h"

namespace replan::geometry {

bool do_intersect(const Segment& segment, const Box& box) { return exact::segment_meets_box(segment, box); }

double entry_parameter(const Segment& segment, const Box& box) {
  double entry = 0;
  double exit = 1;
  const auto clip = [&](double origin, double delta, double low, double high) {
    if (delta == 0) return;  // parallel to this slab, and known to lie within it
    double t_low = (low - origin) / delta;
    double t_high = (high - origin) / delta;
    if (t_low > t_high) std::swap(t_low, t_high);
    entry = std::max(entry, t_low);
    exit = std::min(exit, t_high);
  };
  clip(segment.source.x, segment.target.x - segment.source.x, box.min.x, box.max.x);
  clip(segment.source.y, segment.target.y - segment.source.y, box.min.y, box.max.y);
  // A grazing touch can round to entry > exit by an ulp; the touch point is still entry.
  return std::min(entry, 1.0);
}

double exit_parameter(const Segment& segment, const Box& box) {
  double exit = 1;
  const auto clip = [&exit](double origin, double delta, double low, double high) {
    if (delta > 0) exit = std::min(exit, (high - origin) / delta);
    if (delta < 0) exit = std::min(exit, (low - origin) / delta);
  };
  clip(segment.source.x, segment.target.x - segment.source.x, box.min.x, box.max.x);
  clip(segment.source.y, segment.target.y - segment.source.y, box.min.y, box.max.y);
  return std::max(exit, 0.0);  // exit starts at 1 and only falls
}

}  // namespace replan::geometry
