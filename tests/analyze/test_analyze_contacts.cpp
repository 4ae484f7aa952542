// analyze/contacts: contact counts of lattices (exact), the iterative removal of the rigid backbone, and
// contacts through several images in tiny periodic boxes.
#include <catch2/catch.hpp>
#include <cmath>

#include "analyze/contacts.hpp"

using namespace granpack;

namespace {

Packing lattice(const std::vector<Vec3>& basis, int cells, double a, double jitter = 0) {
  Packing p;
  p.box = cells * a;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const auto& b : basis) {
          Vec3 x = (Vec3(i, j, k) + b) * a;
          x[0] += jitter * std::sin(double(p.positions.size()));
          p.positions.push_back(x);
        }
  return p;
}

}  // namespace

TEST_CASE("test_analyze_contacts lattices have their coordination numbers", "[analyze]") {
  const std::vector<Vec3> fcc = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  const Packing f = lattice(fcc, 4, std::sqrt(2.0));  // touching at d = 1
  const ContactNetwork nf = contact_network(f);
  CHECK(nf.mean_contacts() == 12.0);
  const RigidBackbone bf = rigid_backbone(nf);
  CHECK(bf.size == f.size());
  CHECK(bf.mean_contacts == 12.0);
  // Simple cubic touching: 6 each; 1e-9 apart still touches, 1e-7 apart does not (tolerance 1e-8 d).
  CHECK(contact_network(lattice({{0, 0, 0}}, 5, 1.0 + 1e-9)).mean_contacts() == 6.0);
  CHECK(contact_network(lattice({{0, 0, 0}}, 5, 1.0 + 1e-7)).mean_contacts() == 0.0);
}

TEST_CASE("test_analyze_contacts backbone removal cascades", "[analyze]") {
  // A 4-core is a set where everyone has >= 4 neighbours inside. Build by hand: K5 (each 4 contacts) plus a
  // tail: grain 5 touches 0..3 (4 contacts, stays), grain 6 touches 5 and 0 (2: goes), grain 7 touches 6 only.
  ContactNetwork net;
  net.n = 8;
  net.degree.assign(8, 0);
  auto add = [&](std::uint32_t i, std::uint32_t j) {
    net.contacts.push_back({i, j});
    ++net.degree[i];
    ++net.degree[j];
  };
  for (std::uint32_t i = 0; i < 5; ++i)
    for (std::uint32_t j = i + 1; j < 5; ++j) add(i, j);
  for (std::uint32_t i = 0; i < 4; ++i) add(i, 5);
  add(6, 5);
  add(6, 0);
  add(7, 6);
  const RigidBackbone b = rigid_backbone(net);
  CHECK(b.size == 6);
  CHECK(b.contacts == 14);
  CHECK(b.mean_contacts == Approx(14.0 * 2 / 6));
  CHECK(b.member[6] == 0);
  CHECK(b.member[7] == 0);
  // A chain loses everyone: the removal propagates.
  ContactNetwork chain;
  chain.n = 10;
  chain.degree.assign(10, 0);
  for (std::uint32_t i = 0; i + 1 < 10; ++i) {
    chain.contacts.push_back({i, i + 1});
    ++chain.degree[i];
    ++chain.degree[i + 1];
  }
  CHECK(rigid_backbone(chain, 2).size == 0);
  CHECK(std::isnan(rigid_backbone(chain, 2).mean_contacts));
}

TEST_CASE("test_analyze_contacts counts every touching image in tiny boxes", "[analyze]") {
  // BCC with 2 grains in a cube of side 2/sqrt(3): each touches the other through 8 images.
  Packing p;
  p.box = 2.0 / std::sqrt(3.0);
  p.positions = {{0, 0, 0}, Vec3::Constant(*p.box / 2)};
  const ContactNetwork n = contact_network(p);
  CHECK(n.contacts.size() == 8);
  CHECK(n.mean_contacts() == 8.0);
}
