// The contact network of a packing of unit spheres and its rigid backbone.
//
// Two grains touch when their centres are closer than 1 + gap_tolerance (d = 1); the default 1e-8 d is far
// above the gaps of a packing jammed at reduced pressure 1e12 (~1e-12 d) and far below those of a merely dense
// one. The rigid backbone is what is left after repeatedly removing every grain with fewer than 4 contacts
// (the k-core with k = 4: a grain with 3 or fewer contacts cannot be held rigidly by hard frictionless
// neighbours, and removing it can loosen others). Its mean contact number is 6 for an isostatic jammed packing;
// an empty backbone means that the packing has no rigid contact network at that tolerance.
//
// In a periodic box smaller than two diameters a pair can touch through two images; each touching image is a
// contact (handled by an all-images search for such small boxes).
#pragma once
#include <cstdint>
#include <vector>

#include "io/packing.hpp"

namespace granpack {

struct ContactNetwork {
  std::size_t n = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> contacts;  // i < j, one entry per touching image
  std::vector<std::uint32_t> degree;                              // contacts per grain
  double mean_contacts() const { return n ? 2.0 * double(contacts.size()) / double(n) : 0.0; }
};

ContactNetwork contact_network(const Packing& p, double gap_tolerance = 1e-8);

struct RigidBackbone {
  std::size_t size = 0;          // grains in the backbone
  std::size_t contacts = 0;      // contacts between backbone grains
  double mean_contacts = 0;      // 2 contacts / size; NaN when the backbone is empty
  std::vector<std::uint8_t> member;  // per grain: 1 if in the backbone
};

// Iteratively removes grains with fewer than min_contacts contacts (among the remaining grains).
RigidBackbone rigid_backbone(const ContactNetwork& network, unsigned min_contacts = 4);

}  // namespace granpack
