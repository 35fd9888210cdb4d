#include "support/misbehaving_planners.h"

#include <signal.h>
#include <sys/mman.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

namespace replan::testing {
namespace {

class MisbehavingPlanner final : public planners::Planner {
 public:
  explicit MisbehavingPlanner(Misbehaviour misbehaviour) : misbehaviour_(misbehaviour) {}

  void plan(const planners::PlanningContext&, const planners::Budget&) override {
    switch (misbehaviour_) {
      case Misbehaviour::segfault: {
        // Catch2 reports a fatal signal as the test's failure (and a sanitizer reports
        // it too); the runner must see the signal itself, as in `replan experiment`.
        ::signal(SIGSEGV, SIG_DFL);
        void* page = ::mmap(nullptr, 4096, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        *static_cast<volatile char*>(page) = 1;
        break;
      }
      case Misbehaviour::endless_loop:
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      case Misbehaviour::unbounded_allocation:
        for (;;) blocks_.push_back(std::make_unique_for_overwrite<char[]>(std::size_t{64} << 20));
      case Misbehaviour::exit:
        std::_Exit(3);
    }
  }
  bool may_advance() const override { return false; }
  void append_tree_edges(std::vector<geometry::Segment>&) const override {}

 private:
  Misbehaviour misbehaviour_;
  std::vector<std::unique_ptr<char[]>> blocks_;
};

const char* name_of(Misbehaviour misbehaviour) {
  switch (misbehaviour) {
    case Misbehaviour::segfault:
      return "misbehaving-segfault";
    case Misbehaviour::endless_loop:
      return "misbehaving-endless-loop";
    case Misbehaviour::unbounded_allocation:
      return "misbehaving-unbounded-allocation";
    case Misbehaviour::exit:
      return "misbehaving-exit";
  }
  return "misbehaving";
}

}  // namespace

planners::PlannerDescription misbehaving_planner(Misbehaviour misbehaviour) {
  return {
      name_of(misbehaviour), "fails on purpose, for the runner's tests", {}, [misbehaviour](planners::PlannerSetup) {
        return std::make_unique<MisbehavingPlanner>(misbehaviour);
      }};
}

}  // namespace replan::testing
