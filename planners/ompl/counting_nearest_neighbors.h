// The nearest-neighbour index OMPL's self-configuration gives a planner (GNAT without
// locks; even PRM queries it from one thread), counting every query as one look-up, the
// thesis's N.N.: OMPL planners that take an index type (setNearestNeighbors<NN>()) build
// these, and their look-ups join the run's counter as our planners' do.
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

  void setDistanceFunction(const DistanceFunction& distance) override {
    ompl::NearestNeighbors<T>::setDistanceFunction(distance);
    index_.setDistanceFunction(distance);
  }
  bool reportsSortedResults() const override { return index_.reportsSortedResults(); }
  void clear() override { index_.clear(); }
  void add(const T& data) override { index_.add(data); }
  void add(const std::vector<T>& data) override { index_.add(data); }
  bool remove(const T& data) override { return index_.remove(data); }
  T nearest(const T& data) const override {
    ++counter_->lookups;
    return index_.nearest(data);
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& neighbors) const override {
    ++counter_->lookups;
    index_.nearestK(data, k, neighbors);
  }
  void nearestR(const T& data, double radius, std::vector<T>& neighbors) const override {
    ++counter_->lookups;
    index_.nearestR(data, radius, neighbors);
  }
  std::size_t size() const override { return index_.size(); }
  void list(std::vector<T>& data) const override { index_.list(data); }

 private:
  geometry::LookupCounter* counter_;
  ompl::NearestNeighborsGNATNoThreadSafety<T> index_;
};

}  // namespace replan::planners::ompl_bridge
