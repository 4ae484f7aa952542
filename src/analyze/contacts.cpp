#include "analyze/contacts.hpp"

#include <cmath>
#include <limits>

#include "geometry/box.hpp"
#include "geometry/cell_grid.hpp"

namespace granpack {

ContactNetwork contact_network(const Packing& p, double gap_tolerance) {
  ContactNetwork net;
  net.n = p.size();
  net.degree.assign(p.size(), 0);
  const double cutoff = 1.0 + gap_tolerance;
  auto add = [&](std::size_t i, std::size_t j) {
    net.contacts.emplace_back(std::uint32_t(i), std::uint32_t(j));
    ++net.degree[i];
    ++net.degree[j];
  };
  if (p.box && *p.box < 2.0 * cutoff + 1e-9) {
    // Tiny periodic box: every image within reach counts (the cell grid's minimum image would miss some).
    const double L = *p.box;
    const int reach = int(std::ceil(cutoff / L)) + 1;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j)
        for (int a = -reach; a <= reach; ++a)
          for (int b = -reach; b <= reach; ++b)
            for (int c = -reach; c <= reach; ++c) {
              const Vec3 d = p.positions[j] + L * Vec3(a, b, c) - p.positions[i];
              if (d.norm() < cutoff) add(i, j);
            }
    return net;
  }
  CellGrid grid(p.positions, p.box, cutoff, 4 * p.size() + 27);  // dilute packings: no huge empty grid
  grid.for_each_pair(cutoff, [&](std::size_t i, std::size_t j, const Vec3&) { add(i, j); });
  return net;
}

RigidBackbone rigid_backbone(const ContactNetwork& network, unsigned min_contacts) {
  const std::size_t n = network.n;
  // Adjacency in compressed rows (a pair touching through two images appears twice, as it should).
  std::vector<std::uint32_t> start(n + 1, 0), adjacent(2 * network.contacts.size());
  for (const auto& c : network.contacts) {
    ++start[c.first + 1];
    ++start[c.second + 1];
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& c : network.contacts) {
    adjacent[fill[c.first]++] = c.second;
    adjacent[fill[c.second]++] = c.first;
  }
  std::vector<std::uint32_t> degree = network.degree;
  RigidBackbone out;
  out.member.assign(n, 1);
  std::vector<std::uint32_t> doomed;
  for (std::size_t i = 0; i < n; ++i)
    if (degree[i] < min_contacts) {
      out.member[i] = 0;
      doomed.push_back(std::uint32_t(i));
    }
  while (!doomed.empty()) {
    const std::uint32_t i = doomed.back();
    doomed.pop_back();
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::uint32_t j = adjacent[k];
      if (!out.member[j]) continue;
      if (--degree[j] < min_contacts) {
        out.member[j] = 0;
        doomed.push_back(j);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) out.size += out.member[i];
  for (const auto& c : network.contacts) out.contacts += (out.member[c.first] && out.member[c.second]) ? 1 : 0;
  out.mean_contacts = out.size ? 2.0 * double(out.contacts) / double(out.size) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace granpack
