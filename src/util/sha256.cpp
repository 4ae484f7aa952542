#include "util/sha256.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "util/error.hpp"

namespace granpack {
namespace {

using detail::kSha256K;

inline std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

detail::Sha256Blocks best_blocks() {
  static const detail::Sha256Blocks best =
      detail::sha256_shani_supported() ? detail::sha256_blocks_shani : detail::sha256_blocks_portable;
  return best;
}

void block(std::uint32_t H[8], const unsigned char* p) {
  std::uint32_t w[64];
  for (int i = 0; i < 16; ++i)
    w[i] = (std::uint32_t(p[4 * i]) << 24) | (std::uint32_t(p[4 * i + 1]) << 16) |
           (std::uint32_t(p[4 * i + 2]) << 8) | std::uint32_t(p[4 * i + 3]);
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = H[0], b = H[1], c = H[2], d = H[3], e = H[4], f = H[5], g = H[6], h = H[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kSha256K[i] + w[i];
    const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    h = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
  }
  H[0] += a; H[1] += b; H[2] += c; H[3] += d; H[4] += e; H[5] += f; H[6] += g; H[7] += h;
}

}  // namespace

void detail::sha256_blocks_portable(std::uint32_t state[8], const unsigned char* p, std::size_t blocks) {
  for (; blocks > 0; --blocks, p += 64) block(state, p);
}

Sha256::Sha256() : Sha256(best_blocks()) {}

Sha256::Sha256(detail::Sha256Blocks blocks)
    : blocks_(blocks),
      h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19} {}

// Whole blocks straight from the input; only a partial block at either end goes through buf_.
void Sha256::update(const void* data, std::size_t len) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += len;
  if (len == 0) return;  // p may be null
  if (buf_len_ > 0) {
    const std::size_t take = std::min(len, sizeof buf_ - buf_len_);
    std::memcpy(buf_ + buf_len_, p, take);
    buf_len_ += take; p += take; len -= take;
    if (buf_len_ < 64) return;
    blocks_(h_, buf_, 1);
    buf_len_ = 0;
  }
  blocks_(h_, p, len / 64);
  p += len / 64 * 64;
  len %= 64;
  std::memcpy(buf_, p, len);
  buf_len_ = len;
}

std::string Sha256::hex_digest() {
  const std::uint64_t bits = total_ * 8;
  const unsigned char pad = 0x80;
  update(&pad, 1);
  const unsigned char zero = 0;
  while (buf_len_ != 56) update(&zero, 1);
  unsigned char len_be[8];
  for (int i = 0; i < 8; ++i) len_be[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
  update(len_be, 8);
  char out[65];
  for (int i = 0; i < 8; ++i) std::snprintf(out + 8 * i, 9, "%08x", h_[i]);
  return std::string(out, 64);
}

std::string sha256_hex(const std::string& bytes) {
  Sha256 s;
  s.update(bytes.data(), bytes.size());
  return s.hex_digest();
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'");
  Sha256 s;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    s.update(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return s.hex_digest();
}

}  // namespace granpack
