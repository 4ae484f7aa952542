#include "geometry/cell_list.hpp"

#include <stdexcept>

namespace granpack {

CellList::CellList(int cells_per_side, std::size_t particles) : n_(cells_per_side), width_(1.0 / cells_per_side) {
  if (n_ < 1 || n_ > 1024) throw std::logic_error("CellList: cells per side out of range");
  const std::size_t cells = std::size_t(n_) * n_ * n_;
  count_.assign(cells, 0);
  slots_.assign(cells * capacity_, 0);
  where_.assign(particles, 0);
}

void CellList::clear() { std::fill(count_.begin(), count_.end(), 0u); }

void CellList::insert(std::uint32_t particle, std::uint32_t cell) {
  if (count_[cell] == capacity_) grow();
  const std::uint32_t k = count_[cell]++;
  slots_[std::size_t(cell) * capacity_ + k] = particle;
  where_[particle] = k;
}

void CellList::remove(std::uint32_t particle, std::uint32_t cell) {
  const std::uint32_t k = where_[particle];
  const std::uint32_t last = --count_[cell];
  std::uint32_t* s = &slots_[std::size_t(cell) * capacity_];
  if (k != last) {
    s[k] = s[last];
    where_[s[k]] = k;
  }
}

void CellList::grow() {
  const std::uint32_t bigger = capacity_ * 2;
  HugePageVector<std::uint32_t> s(count_.size() * bigger, 0);
  for (std::size_t c = 0; c < count_.size(); ++c)
    for (std::uint32_t k = 0; k < count_[c]; ++k) s[c * bigger + k] = slots_[c * capacity_ + k];
  slots_.swap(s);
  capacity_ = bigger;
}

}  // namespace granpack
