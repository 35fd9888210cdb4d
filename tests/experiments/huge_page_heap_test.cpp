#include "experiments/cli/huge_page_heap.h"

#include <catch2/catch.hpp>

using replan::experiments::tunables_with_huge_page_heap;

TEST_CASE("The huge-page heap is added to glibc's tunables, after any already set", "[cli]") {
  CHECK(tunables_with_huge_page_heap(nullptr) == "glibc.malloc.hugetlb=1");
  CHECK(tunables_with_huge_page_heap("") == "glibc.malloc.hugetlb=1");
  CHECK(tunables_with_huge_page_heap("glibc.malloc.arena_max=2") == "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
  CHECK(tunables_with_huge_page_heap("glibc.malloc.arena_max=2:glibc.malloc.tcache_count=0") ==
        "glibc.malloc.arena_max=2:glibc.malloc.tcache_count=0:glibc.malloc.hugetlb=1");
}

TEST_CASE("A heap setting already in glibc's tunables is left as it is", "[cli]") {
  CHECK_FALSE(tunables_with_huge_page_heap("glibc.malloc.hugetlb=0"));
  CHECK_FALSE(tunables_with_huge_page_heap("glibc.malloc.hugetlb=1"));
  CHECK_FALSE(tunables_with_huge_page_heap("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=0"));
  CHECK_FALSE(tunables_with_huge_page_heap("glibc.malloc.hugetlb=2:glibc.malloc.arena_max=2"));
  // A name that only begins like it is another tunable.
  CHECK(tunables_with_huge_page_heap("glibc.malloc.hugetlbx=0") == "glibc.malloc.hugetlbx=0:glibc.malloc.hugetlb=1");
}
