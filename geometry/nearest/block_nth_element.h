// std::nth_element's arrangement, found faster. The kd-trees of the logarithmic method
// split at medians, and where each point lands decides which points a search visits, a
// count the runs record: a faster selection must leave every element where libstdc++'s
// std::nth_element leaves it.
//
// libstdc++ selects by introselect: median-of-three pivots and Hoare's partition, down to
// three elements, which it sorts by insertion; after 2 log2(n) partitions it falls back to
// heap selection. Hoare's partition swaps the k-th element from the left that is not below
// the pivot with the k-th from the right that is not above it, until the two scans cross,
// and every element is compared with the pivot at its original value. On points in no
// order the comparisons that decide a swap are coin flips the processor mispredicts about
// half the time (on a kd-tree's points, partly ordered by earlier builds, less often).
// So the same swaps are found as Edelkamp & Weiss's BlockQuicksort (ESA 2016) finds them:
// the positions to swap are listed a block at a time without branches, then swapped
// pairwise in the same order; near the crossing, where blocks would overlap, Hoare's loop
// resumes from the same state.
// The rest of introselect is libstdc++'s own code, called by its internal names: being
// bound to libstdc++'s arrangement, this selection is bound to libstdc++.
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>

#ifndef __GLIBCXX__
#error "block_nth_element reproduces libstdc++'s std::nth_element and uses its internals"
#endif

namespace replan::geometry {
namespace block_selection {

// Lists and swaps, a block at a time, the pairs Hoare's partition of [first, last) around
// `pivot` would swap, while two blocks fit apart; then leaves `first` and `last` as Hoare's
// loop stands after a swap: `first` at the next left element to compare (or one listed
// but not swapped), `last` one past the next right one. Every element between them still
// holds its original value, so another pass, or Hoare's loop, can go on from there.
template <std::ptrdiff_t block_size, typename Iterator, typename Key>
void swap_by_blocks(Iterator& first, Iterator& last, double pivot, Key key) {
  static_assert(block_size <= 256, "offsets are bytes");
  unsigned char left_offsets[block_size];
  unsigned char right_offsets[block_size];
  // The listed positions not yet swapped are offsets[start .. start + count).
  std::ptrdiff_t left_start = 0, left_count = 0, right_start = 0, right_count = 0;
  // The blocks [first, first + block_size) and [last - block_size, last) must not overlap.
  while (last - first > 2 * block_size) {
    if (left_count == 0) {
      left_start = 0;
      for (std::ptrdiff_t i = 0; i < block_size; ++i) {
        left_offsets[left_count] = static_cast<unsigned char>(i);
        left_count += !(key(first[i]) < pivot);
      }
    }
    if (right_count == 0) {
      right_start = 0;
      for (std::ptrdiff_t i = 0; i < block_size; ++i) {
        right_offsets[right_count] = static_cast<unsigned char>(i);
        right_count += !(pivot < key(*(last - 1 - i)));
      }
    }
    const std::ptrdiff_t pairs = std::min(left_count, right_count);
    for (std::ptrdiff_t j = 0; j < pairs; ++j) {
      std::iter_swap(first + left_offsets[left_start + j], last - 1 - right_offsets[right_start + j]);
    }
    left_count -= pairs;
    right_count -= pairs;
    left_start += pairs;
    right_start += pairs;
    if (left_count == 0) first += block_size;
    if (right_count == 0) last -= block_size;
  }
  if (left_count != 0) first += left_offsets[left_start];
  if (right_count != 0) last -= right_offsets[right_start];
}

// libstdc++'s __unguarded_partition over [first, last) around `pivot`, with the same swaps.
// Long blocks pay on long ranges; short ones then take most of what is left, as the
// kd-trees' nodes are mostly short.
template <typename Iterator, typename Key>
Iterator partition(Iterator first, Iterator last, double pivot, Key key) {
  swap_by_blocks<64>(first, last, pivot, key);
  swap_by_blocks<8>(first, last, pivot, key);
  while (true) {
    while (key(*first) < pivot) ++first;
    --last;
    while (pivot < key(*last)) --last;
    if (!(first < last)) return first;
    std::iter_swap(first, last);
    ++first;
  }
}

}  // namespace block_selection

// Arranges [first, last) exactly as std::nth_element(first, nth, last, comp) does, for
// comp(a, b) = key(a) < key(b) on the double `key` gives.
template <typename Iterator, typename Key>
void block_nth_element(Iterator first, Iterator nth, Iterator last, Key key) {
  if (first == last || nth == last) return;
  const auto less = [&key](const auto& a, const auto& b) { return key(a) < key(b); };
  const auto iterator_less = __gnu_cxx::__ops::__iter_comp_iter(less);
  // libstdc++'s __introselect, its partition replaced.
  auto depth_limit = std::__lg(last - first) * 2;
  while (last - first > 3) {
    if (depth_limit == 0) {
      std::__heap_select(first, nth + 1, last, iterator_less);
      std::iter_swap(first, nth);
      return;
    }
    --depth_limit;
    const Iterator middle = first + (last - first) / 2;
    std::__move_median_to_first(first, first + 1, middle, last - 1, iterator_less);
    const Iterator cut = block_selection::partition(first + 1, last, key(*first), key);
    if (cut <= nth) {
      first = cut;
    } else {
      last = cut;
    }
  }
  std::__insertion_sort(first, last, iterator_less);
}

}  // namespace replan::geometry
