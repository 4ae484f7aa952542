// util/: the two SHA-256 block functions (portable, x86 SHA extensions) against each other and the FIPS
// 180-2 vectors, and the whole-block path of update() against byte-by-byte feeding.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "util/rng.hpp"
#include "util/sha256.hpp"

using namespace granpack;

static std::string digest(detail::Sha256Blocks blocks, const std::string& bytes) {
  Sha256 s(blocks);
  s.update(bytes.data(), bytes.size());
  return s.hex_digest();
}

static std::string random_bytes(Rng& rng, std::size_t n) {
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng.next() >> 56);
  return s;
}

// Both paths, or only the portable one where the processor lacks the extensions.
static std::vector<detail::Sha256Blocks> paths() {
  if (detail::sha256_shani_supported()) return {detail::sha256_blocks_portable, detail::sha256_blocks_shani};
  WARN("no SHA extensions here: the portable path only");
  return {detail::sha256_blocks_portable};
}

TEST_CASE("test_util_sha256 both block functions give the FIPS 180-2 digests", "[util]") {
  for (auto blocks : paths()) {
    CHECK(digest(blocks, "") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(digest(blocks, "abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(digest(blocks, "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(digest(blocks, std::string(1000000, 'a')) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  }
}

TEST_CASE("test_util_sha256 the SHA extensions match the portable code", "[util]") {
  if (!detail::sha256_shani_supported()) {
    WARN("no SHA extensions here: nothing to compare");
    return;
  }
  Rng rng(256);
  SECTION("random messages of every length 0..300 bytes, and a few MB") {
    for (std::size_t n = 0; n <= 300; ++n) {
      for (int t = 0; t < 4; ++t) {
        const std::string m = random_bytes(rng, n);
        INFO("length " << n);
        CHECK(digest(detail::sha256_blocks_shani, m) == digest(detail::sha256_blocks_portable, m));
      }
    }
    for (std::size_t n : {std::size_t(3) << 20, (std::size_t(5) << 20) + 37}) {
      const std::string m = random_bytes(rng, n);
      CHECK(digest(detail::sha256_blocks_shani, m) == digest(detail::sha256_blocks_portable, m));
    }
  }
  SECTION("the block functions alone, from random states, many blocks at once") {
    for (int t = 0; t < 200; ++t) {
      const std::size_t n = rng.below(20);
      const std::string m = random_bytes(rng, 64 * n);
      std::uint32_t a[8], b[8];
      for (int i = 0; i < 8; ++i) a[i] = b[i] = static_cast<std::uint32_t>(rng.next());
      const auto* p = reinterpret_cast<const unsigned char*>(m.data());
      detail::sha256_blocks_portable(a, p, n);
      detail::sha256_blocks_shani(b, p, n);
      CHECK(std::memcmp(a, b, sizeof a) == 0);
    }
  }
}

TEST_CASE("test_util_sha256 update in pieces equals update at once", "[util]") {
  Rng rng(257);
  const std::string m = random_bytes(rng, 2000);
  for (auto blocks : paths()) {
    const std::string whole = digest(blocks, m);
    for (int t = 0; t < 100; ++t) {
      Sha256 s(blocks);
      for (std::size_t at = 0; at < m.size();) {
        const std::size_t take = std::min<std::size_t>(m.size() - at, rng.below(t % 2 ? 200 : 70));
        s.update(m.data() + at, take);  // zero-length pieces included
        at += take;
      }
      s.update(nullptr, 0);
      CHECK(s.hex_digest() == whole);
    }
  }
}
