#include "generate/ls/neighbour_lists.hpp"

#include <stdexcept>

namespace granpack::ls {

void NeighbourLists::assign(std::size_t n) {
  n_ = n;
  lines_.assign(n * stride_ / 16, Line{});
}

void NeighbourLists::unlink_all(std::uint32_t i) {
  std::uint32_t* own = of(i);
  for (std::uint32_t k = 1; k <= own[0]; ++k) remove(own[k], i);
  own[0] = 0;
}

void NeighbourLists::remove(std::uint32_t i, std::uint32_t j) {
  std::uint32_t* l = of(i);
  const std::uint32_t count = l[0];
  for (std::uint32_t k = 1; k <= count; ++k)
    if (l[k] == j) {
      l[k] = l[count];
      --l[0];
      return;
    }
  throw std::logic_error("Engine: neighbour lists out of sync");
}

void NeighbourLists::renumber(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> renamed(n_);
  for (std::uint32_t k = 0; k < n_; ++k) renamed[order[k]] = k;
  HugePageVector<Line> lines(lines_.size());
  for (std::size_t k = 0; k < n_; ++k) {
    const std::uint32_t* from = of(order[k]);
    std::uint32_t* to = lines[0].word + k * stride_;
    to[0] = from[0];
    for (std::uint32_t q = 1; q <= from[0]; ++q) to[q] = renamed[from[q]];
  }
  lines_.swap(lines);
}

void NeighbourLists::grow() {
  const std::uint32_t bigger = stride_ * 2;
  HugePageVector<Line> lines(n_ * bigger / 16);
  for (std::uint32_t i = 0; i < n_; ++i) {
    const std::uint32_t* from = of(i);
    std::uint32_t* to = lines[0].word + std::size_t(i) * bigger;
    for (std::uint32_t q = 0; q <= from[0]; ++q) to[q] = from[q];
  }
  lines_.swap(lines);
  stride_ = bigger;
}

}  // namespace granpack::ls
