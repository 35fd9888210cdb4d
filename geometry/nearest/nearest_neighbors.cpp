#include "geometry/nearest/nearest_neighbors.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/nearest/brute_force_nearest.h"
#include "geometry/nearest/bucket_grid_nearest.h"
#include "geometry/nearest/kd_tree_nearest.h"
#include "geometry/nearest/logarithmic_nearest.h"

namespace replan::geometry {

void NearestNeighbors::insert_many(std::span<const IdentifiedPoint> items) {
  for (auto item = items.begin(); item != items.end(); ++item) {
    try {
      insert(item->id, item->point);
    } catch (const std::invalid_argument&) {
      for (auto inserted = items.begin(); inserted != item; ++inserted) remove(inserted->id);
      throw;
    }
  }
}

void NearestNeighbors::within_radius(Point query, double radius, std::vector<std::size_t>& out) const {
  ++counter_->lookups;
  out.clear();
  if (!(radius >= 0)) return;  // also catches NaN
  find_within_radius(query, radius, out);
  std::sort(out.begin(), out.end());
}

std::string_view to_string(NearestNeighborsKind kind) {
  switch (kind) {
    case NearestNeighborsKind::brute_force:
      return "brute-force";
    case NearestNeighborsKind::kd_tree:
      return "kd-tree";
    case NearestNeighborsKind::logarithmic:
      return "logarithmic";
    case NearestNeighborsKind::bucket_grid:
      return "bucket-grid";
  }
  return "unknown";
}

std::optional<NearestNeighborsKind> parse_nearest_neighbors_kind(std::string_view name) {
  for (const auto kind : {NearestNeighborsKind::brute_force, NearestNeighborsKind::kd_tree,
                          NearestNeighborsKind::logarithmic, NearestNeighborsKind::bucket_grid}) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

std::unique_ptr<NearestNeighbors> make_nearest_neighbors(NearestNeighborsKind kind, LookupCounter& counter) {
  switch (kind) {
    case NearestNeighborsKind::brute_force:
      return std::make_unique<BruteForceNearest>(counter);
    case NearestNeighborsKind::kd_tree:
      return std::make_unique<KdTreeNearest>(counter);
    case NearestNeighborsKind::logarithmic:
      return std::make_unique<LogarithmicNearest>(counter);
    case NearestNeighborsKind::bucket_grid:
      return std::make_unique<BucketGridNearest>(counter);
  }
  throw std::invalid_argument("make_nearest_neighbors: unknown kind");
}

}  // namespace replan::geometry
