#include "geometry/nearest/kd_tree_nearest.h"

#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "geometry/exact/kernel.h"

namespace replan::geometry {
namespace {

using Item = std::pair<kernel::Point_2, std::size_t>;
using ItemPoint = CGAL::First_of_pair_property_map<Item>;
using PointTraits = CGAL::Search_traits_2<kernel::Kernel>;
using Traits = CGAL::Search_traits_adapter<Item, ItemPoint, PointTraits>;
using Distance = CGAL::Distance_adapter<Item, ItemPoint, CGAL::Euclidean_distance<PointTraits>>;
using Tree = CGAL::Kd_tree<Traits>;
using Disc = CGAL::Fuzzy_sphere<Traits>;

// CGAL's distance and disc, counting the points whose distance a search computes (the
// look-up's points visited); the searches copy them, so they count through a pointer.
class CountingDistance : public Distance {
 public:
  explicit CountingDistance(std::uint64_t& visited) : visited_(&visited) {}
  using Distance::transformed_distance;
  double transformed_distance(const Query_item& query, const Item& item) const {
    ++*visited_;
    return Distance::transformed_distance(query, item);
  }

 private:
  std::uint64_t* visited_;
};

class CountingDisc : public Disc {
 public:
  CountingDisc(const kernel::Point_2& centre, double radius, std::uint64_t& visited)
      : Disc(centre, radius), visited_(&visited) {}
  bool contains(const Item& item) const {
    ++*visited_;
    return Disc::contains(item);
  }
  template <class CoordinateIterator>
  bool contains_point_given_as_coordinates(CoordinateIterator begin, CoordinateIterator end) const {
    ++*visited_;
    return Disc::contains_point_given_as_coordinates(begin, end);
  }

 private:
  std::uint64_t* visited_;
};

using IncrementalSearch = CGAL::Orthogonal_incremental_neighbor_search<Traits, CountingDistance>;

}  // namespace

struct KdTreeNearest::Impl {
  Tree tree;
  // Kd_tree::size() still counts removed points, and removal needs the point's
  // coordinates to find it.
  std::unordered_map<std::size_t, Point> point_by_id;
};

KdTreeNearest::KdTreeNearest(LookupCounter& counter) : NearestNeighbors(counter), impl_(std::make_unique<Impl>()) {}

KdTreeNearest::~KdTreeNearest() = default;

void KdTreeNearest::insert(std::size_t id, Point point) {
  if (!impl_->point_by_id.try_emplace(id, point).second) {
    throw std::invalid_argument("KdTreeNearest::insert: id already present");
  }
  impl_->tree.insert(Item(kernel::to_cgal(point), id));
}

void KdTreeNearest::remove(std::size_t id) {
  const auto found = impl_->point_by_id.find(id);
  if (found == impl_->point_by_id.end()) {
    throw std::invalid_argument("KdTreeNearest::remove: id not present");
  }
  // Kd_tree::remove walks down by the coordinates, then matches with this predicate, so
  // the right one of several items at the same point goes.
  impl_->tree.remove(Item(kernel::to_cgal(found->second), id), [id](const Item& item) { return item.second == id; });
  impl_->point_by_id.erase(found);
}

std::size_t KdTreeNearest::size() const { return impl_->point_by_id.size(); }

void KdTreeNearest::clear() {
  impl_->tree.clear();
  impl_->point_by_id.clear();
}

std::optional<std::size_t> KdTreeNearest::find_nearest(Point query) const {
  if (impl_->point_by_id.empty()) return std::nullopt;  // CGAL cannot build an empty tree
  // Transformed distances are squared distances, computed as dx * dx + dy * dy like the
  // other indices, and come out in ascending order.
  const IncrementalSearch search(impl_->tree, kernel::to_cgal(query), 0.0, true,
                                 CountingDistance(counter().points_visited));
  auto it = search.begin();
  const double nearest_squared_distance = it->second;
  std::size_t nearest_id = it->first.second;
  for (++it; it != search.end() && it->second == nearest_squared_distance; ++it) {
    nearest_id = std::min(nearest_id, it->first.second);
  }
  return nearest_id;
}

void KdTreeNearest::find_within_radius(Point query, double radius, std::vector<std::size_t>& out) const {
  if (impl_->point_by_id.empty()) return;
  std::vector<Item> items;
  impl_->tree.search(std::back_inserter(items), CountingDisc(kernel::to_cgal(query), radius, counter().points_visited));
  for (const Item& item : items) out.push_back(item.second);
}

}  // namespace replan::geometry
