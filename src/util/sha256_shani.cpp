// The SHA-256 compression with the x86 SHA extensions (sha256rnds2: two rounds; sha256msg1/msg2: the message
// schedule's sigma0 and sigma1 parts), compiled for them alone so that the binary still runs, on the portable
// code, where they are missing. Written from Intel's descriptions of the instructions.
#include "util/sha256.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <immintrin.h>

namespace granpack::detail {

// sha256rnds2 keeps the working variables as two vectors, dwords high to low (a, b, e, f) and (c, d, g, h),
// and takes two rounds' W + K in its low dwords; after the two rounds the old (a, b, e, f) is (c, d, g, h).
// Vectors of the state are named by their dwords, high to low.
[[gnu::target("sha,sse4.1,ssse3")]] void sha256_blocks_shani(std::uint32_t state[8], const unsigned char* p,
                                                            std::size_t blocks) {
  const __m128i bswap = _mm_set_epi64x(0x0c0d0e0f08090a0bLL, 0x0405060700010203LL);  // big-endian words
  const __m128i dcba = _mm_loadu_si128(reinterpret_cast<const __m128i*>(state));
  const __m128i hgfe = _mm_loadu_si128(reinterpret_cast<const __m128i*>(state + 4));
  const __m128i cdab = _mm_shuffle_epi32(dcba, 0xB1), efgh = _mm_shuffle_epi32(hgfe, 0x1B);
  __m128i abef = _mm_alignr_epi8(cdab, efgh, 8), cdgh = _mm_blend_epi16(efgh, cdab, 0xF0);
  for (; blocks > 0; --blocks, p += 64) {
    const __m128i abef0 = abef, cdgh0 = cdgh;
    __m128i w[4];  // W[4j .. 4j+3] of the last four groups, group j in w[j % 4]
#pragma GCC unroll 16
    for (int j = 0; j < 16; ++j) {
      if (j < 4) {
        w[j] = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * j)), bswap);
      } else {
        // W[t] = sigma1(W[t-2]) + W[t-7] + sigma0(W[t-15]) + W[t-16] for t = 4j .. 4j+3
        const __m128i w16 = w[j & 3], w12 = w[(j + 1) & 3], w8 = w[(j + 2) & 3], w4 = w[(j + 3) & 3];
        const __m128i t = _mm_add_epi32(_mm_sha256msg1_epu32(w16, w12), _mm_alignr_epi8(w4, w8, 4));
        w[j & 3] = _mm_sha256msg2_epu32(t, w4);
      }
      __m128i wk = _mm_add_epi32(w[j & 3], _mm_load_si128(reinterpret_cast<const __m128i*>(kSha256K + 4 * j)));
      __m128i next = _mm_sha256rnds2_epu32(cdgh, abef, wk);
      cdgh = abef;
      abef = next;
      wk = _mm_shuffle_epi32(wk, 0x0E);  // the group's last two W + K to the low dwords
      next = _mm_sha256rnds2_epu32(cdgh, abef, wk);
      cdgh = abef;
      abef = next;
    }
    abef = _mm_add_epi32(abef, abef0);
    cdgh = _mm_add_epi32(cdgh, cdgh0);
  }
  const __m128i feba = _mm_shuffle_epi32(abef, 0x1B), dchg = _mm_shuffle_epi32(cdgh, 0xB1);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(state), _mm_blend_epi16(feba, dchg, 0xF0));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(state + 4), _mm_alignr_epi8(dchg, feba, 8));
}

// CPUID itself rather than __builtin_cpu_supports, which clang (the fuzz build) does not know "sha" for:
// leaf 1 ECX bits 9 (SSSE3) and 19 (SSE4.1), leaf 7 EBX bit 29 (SHA).
bool sha256_shani_supported() {
  unsigned a, b, c, d;
  if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & (1u << 9)) || !(c & (1u << 19))) return false;
  return __get_cpuid_count(7, 0, &a, &b, &c, &d) && (b & (1u << 29));
}

}  // namespace granpack::detail

#else

namespace granpack::detail {
void sha256_blocks_shani(std::uint32_t state[8], const unsigned char* p, std::size_t blocks) {
  sha256_blocks_portable(state, p, blocks);
}
bool sha256_shani_supported() { return false; }
}  // namespace granpack::detail

#endif
