// SHA-256 (FIPS 180-4), so that provenance can name every input file by content without a crypto library.
#pragma once
#include <cstdint>
#include <string>

namespace granpack {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t len);
  std::string hex_digest();  // finalises; lowercase hex, as sha256sum prints

 private:
  void block(const unsigned char* p);
  std::uint32_t h_[8];
  unsigned char buf_[64];
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;
};

std::string sha256_hex(const std::string& bytes);
std::string sha256_file(const std::string& path);  // throws Error if unreadable

}  // namespace granpack
