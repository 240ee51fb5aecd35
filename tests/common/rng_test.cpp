#include "common/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace spotkick {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, SplitsByPurposeAreIndependentAndReproducible) {
  Rng noise = Rng::split(7, "noise");
  Rng keeper = Rng::split(7, "keeper");
  Rng noise2 = Rng::split(7, "noise");
  EXPECT_NE(noise.next_u64(), keeper.next_u64());
  Rng again = Rng::split(7, "noise");
  EXPECT_EQ(again.next_u64(), noise2.next_u64());
}

TEST(Rng, UniformAndNormalMomentsMatchTheirDistributions) {
  Rng rng(1);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sn += z;
    sn2 += z * z;
  }
  // Standard errors: uniform mean 1/sqrt(12 n) ~ 6.5e-4, normal mean 1/sqrt(n) ~ 2.2e-3.
  EXPECT_NEAR(su / n, 0.5, 4e-3);
  EXPECT_NEAR(sn / n, 0.0, 1.2e-2);
  EXPECT_NEAR(sn2 / n, 1.0, 1.5e-2);
}

// Reference values, computed independently of common/rng.cpp by this Python transcription of
// Vigna's published splitmix64.c / xoshiro256starstar.c (the xoshiro step reproduces the
// published state {1,2,3,4} sequence 11520, 0, 1509978240, 1215971899390074240) and of FNV-1a
// 64 (offset 0xcbf29ce484222325, prime 0x100000001b3). Seeding as documented in rng.hpp: the
// state words are successive mix64 outputs chained on themselves, s[i] = mix64(s[i-1]),
// s[-1] = seed; split(seed, purpose) seeds with mix64(seed) ^ fnv1a64(purpose).
//   M = 2**64 - 1
//   def mix64(z):
//       z = (z + 0x9e3779b97f4a7c15) & M
//       z = ((z ^ z >> 30) * 0xbf58476d1ce4e5b9) & M
//       z = ((z ^ z >> 27) * 0x94d049bb133111eb) & M
//       return z ^ z >> 31
//   rotl = lambda x, k: (x << k | x >> 64 - k) & M
//   def xoshiro(s):  # yields next_u64()
//       while True:
//           r = rotl(s[1] * 5 & M, 7) * 9 & M; t = s[1] << 17 & M
//           s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t
//           s[3] = rotl(s[3], 45); yield r
//   uniform = (next >> 11) * 2**-53; normal = Box-Muller with Python's math.log/cos/sin.
// If one of these changes, every seeded result of the project changes.

TEST(Rng, Mix64MatchesSplitMix64Reference) {
  // mix64(0) is the first output of splitmix64 seeded with 0, a widely published value.
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(1), 0x910a2dec89025cc1ULL);
  EXPECT_EQ(mix64(2026), 0xdb9c559891948d23ULL);
  EXPECT_EQ(mix64(~0ULL), 0xe4d971771b652c20ULL);
}

TEST(Rng, ReferenceValues) {
  const std::vector<std::pair<std::uint64_t, std::array<std::uint64_t, 4>>> streams = {
      {0,
       {0x1a70a846bd9cc2a9ULL, 0x6a0ef250cd2b9e80ULL, 0x61325a7589c2ff27ULL,
        0x21ccf8536a2bb70aULL}},
      {1,
       {0xc5883e370b0926c3ULL, 0x021b74b80f71f81cULL, 0x268df06749e5c8ceULL,
        0xe052757d667afef2ULL}},
      {2026,
       {0x528c4ea62ee2e3b4ULL, 0xeb3e1e82c6ae1663ULL, 0x00dafde674cb860bULL,
        0x2cc07366c9a42f81ULL}},
  };
  for (const auto& [seed, want] : streams) {
    Rng rng(seed);
    for (size_t i = 0; i < want.size(); ++i)
      EXPECT_EQ(rng.next_u64(), want[i]) << "seed " << seed << " draw " << i;
  }
}

TEST(Rng, SplitReferenceValues) {
  const std::vector<std::tuple<std::uint64_t, const char*, std::array<std::uint64_t, 3>>> splits = {
      {7, "noise", {0x498961ef961b0e93ULL, 0x15890973aac03856ULL, 0xb000cebe2ab7a448ULL}},
      {7, "keeper", {0xf1184eaf87b90547ULL, 0x9feecd1b2152f885ULL, 0xb2e5206478befbb1ULL}},
      {2026, "gait_slip", {0xcbedb6b63a7069edULL, 0x7f16eafb9c045f00ULL, 0x7ea98dba9cc2d42eULL}}};
  for (const auto& [seed, purpose, want] : splits) {
    Rng rng = Rng::split(seed, purpose);
    for (size_t i = 0; i < want.size(); ++i)
      EXPECT_EQ(rng.next_u64(), want[i]) << seed << " " << purpose << " draw " << i;
  }
}

TEST(Rng, UniformUsesTheTop53BitsExactly) {
  // Rng(1)'s draws >> 11, times 2^-53: exact in a double, so compared with ==.
  Rng rng(1);
  EXPECT_EQ(rng.uniform(), 6950046400602404.0 * 0x1.0p-53);
  EXPECT_EQ(rng.uniform(), 74142258949695.0 * 0x1.0p-53);
  EXPECT_EQ(rng.uniform(), 1356514097446073.0 * 0x1.0p-53);
  Rng ranged(2026);
  EXPECT_DOUBLE_EQ(ranged.uniform(-5.0, 5.0), -1.775465816764279);
}

TEST(Rng, NormalIsBoxMullerOfTwoUniforms) {
  // r cos(a), then the cached r sin(a); libm may differ in the last bits, hence the tolerance.
  Rng rng(1);
  EXPECT_NEAR(rng.normal(), 0.7191424243819763, 1e-12);
  EXPECT_NEAR(rng.normal(), 0.037227022264457434, 1e-12);
  EXPECT_NEAR(rng.normal(3.0, 2.0), 5.773472304933259, 1e-12);  // a fresh pair, draws 3 and 4
}

TEST(Rng, Fnv1a64PublishedVectors) {
  // From the FNV reference test suite (Fowler/Noll/Vo, "FNV-1a 64-bit" test vectors).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  // Continuing from a hash is hashing the concatenation.
  EXPECT_EQ(fnv1a64("bar", fnv1a64("foo")), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace spotkick
