// The nearest-neighbour index OMPL's self-configuration gives a planner (GNAT without
// locks; even PRM queries it from one thread), counting every query as one look-up, the
// thesis's N.N., and the points whose distance a query computes, as our indices count
// them: OMPL planners that take an index type (setNearestNeighbors<NN>()) build these, and
// their look-ups join the run's counter as our planners' do.
#pragma once

// OMPL's header uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <vector>

#include "geometry/nearest/nearest_neighbors.h"

namespace replan::planners::ompl_bridge {

// OMPL default-constructs the index inside setNearestNeighbors<NN>(), so the counter it
// reports to is handed over through this thread's slot while the planner is configured.
class LookupCounterSlot {
 public:
  explicit LookupCounterSlot(geometry::LookupCounter& counter) : previous_(current_) { current_ = &counter; }
  ~LookupCounterSlot() { current_ = previous_; }
  LookupCounterSlot(const LookupCounterSlot&) = delete;
  LookupCounterSlot& operator=(const LookupCounterSlot&) = delete;
  static geometry::LookupCounter& current();

 private:
  geometry::LookupCounter* previous_;
  static thread_local geometry::LookupCounter* current_;
};

template <typename T>
class CountingGnat final : public ompl::NearestNeighbors<T> {
 public:
  using DistanceFunction = typename ompl::NearestNeighbors<T>::DistanceFunction;

  CountingGnat() : counter_(&LookupCounterSlot::current()) {}

  CountingGnat(const CountingGnat&) = delete;  // the index's distance function points at this
  CountingGnat& operator=(const CountingGnat&) = delete;

  // GNAT also measures distances while it files points; only a query's count as visited.
  void setDistanceFunction(const DistanceFunction& distance) override {
    ompl::NearestNeighbors<T>::setDistanceFunction(distance);
    index_.setDistanceFunction([this, distance](const T& a, const T& b) {
      counter_->points_visited += querying_ ? 1 : 0;
      return distance(a, b);
    });
  }
  bool reportsSortedResults() const override { return index_.reportsSortedResults(); }
  void clear() override { index_.clear(); }
  void add(const T& data) override { index_.add(data); }
  void add(const std::vector<T>& data) override { index_.add(data); }
  bool remove(const T& data) override { return index_.remove(data); }
  T nearest(const T& data) const override {
    const Query query(*this);
    return index_.nearest(data);
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& neighbors) const override {
    const Query query(*this);
    index_.nearestK(data, k, neighbors);
  }
  void nearestR(const T& data, double radius, std::vector<T>& neighbors) const override {
    const Query query(*this);
    index_.nearestR(data, radius, neighbors);
  }
  std::size_t size() const override { return index_.size(); }
  void list(std::vector<T>& data) const override { index_.list(data); }

 private:
  // One look-up, during which the distances computed are points visited.
  class Query {
   public:
    explicit Query(const CountingGnat& index) : index_(index) {
      ++index_.counter_->lookups;
      index_.querying_ = true;
    }
    ~Query() { index_.querying_ = false; }
    Query(const Query&) = delete;
    Query& operator=(const Query&) = delete;

   private:
    const CountingGnat& index_;
  };

  geometry::LookupCounter* counter_;
  mutable bool querying_ = false;
  ompl::NearestNeighborsGNATNoThreadSafety<T> index_;
};

}  // namespace replan::planners::ompl_bridge
