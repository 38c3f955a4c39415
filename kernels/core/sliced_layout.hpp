#pragma once
// The shape of a SELL-C layout (sliced ELLPACK), shared by the neighbour list's sliced view
// and the Hessian: rows in slices of `width` consecutive rows, each slice padded to its
// longest row and stored column by column (width entries a column), so that a vector kernel
// does a slice's rows in its lanes.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace gp {

// The first column of each slice, and the total number of columns last (ceil(n / width) + 1
// entries); slice s has columns[s + 1] - columns[s] columns. length(i) is row i's length for
// i < n; rows at or past n are empty.
template <class Length>
std::vector<std::size_t> slice_columns(std::size_t n, std::size_t width, const Length& length) {
  const std::size_t slices = (n + width - 1) / width;
  std::vector<std::size_t> columns(slices + 1, 0);
  for (std::size_t s = 0; s < slices; ++s) {
    std::size_t longest = 0;
    for (std::size_t i = s * width; i < std::min(n, (s + 1) * width); ++i)
      longest = std::max<std::size_t>(longest, length(i));
    columns[s + 1] = columns[s] + longest;
  }
  return columns;
}

}  // namespace gp
