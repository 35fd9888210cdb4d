#include "geometry/base/fnv1a.h"

#include <catch2/catch.hpp>

TEST_CASE("FNV-1a gives the specification's test vectors, in one piece or in several", "[fnv1a]") {
  // draft-eastlake-fnv, 64-bit FNV-1a.
  CHECK(replan::fnv1a("") == 0xcbf29ce484222325ULL);
  CHECK(replan::fnv1a("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(replan::fnv1a("foobar") == 0x85944171f73967e8ULL);
  replan::Fnv1a pieces;
  pieces.add("foo");
  pieces.add("");
  pieces.add("bar");
  CHECK(pieces.value() == replan::fnv1a("foobar"));
}

TEST_CASE("a file nobody can read has no fingerprint", "[fnv1a]") {
  CHECK_FALSE(replan::file_fingerprint("no/such/file").has_value());
}
