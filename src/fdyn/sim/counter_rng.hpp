#pragma once
//! A counter-based random number generator: Philox4x32-10 (Salmon, Moraes, Dror & Shaw,
//! "Parallel random numbers: as easy as 1, 2, 3", SC'11). A block of four 32-bit words is a pure
//! function of a 128-bit counter and a 64-bit key, so the numbers of Monte Carlo run i are the
//! same whichever thread, process or machine computes run i, and in whatever order.
//! Tested against the published known-answer vectors (tests/unit/test_montecarlo.cpp).
#include <array>
#include <cmath>
#include <cstdint>

namespace fdyn {

using PhiloxCounter = std::array<std::uint32_t, 4>;
using PhiloxKey = std::array<std::uint32_t, 2>;

//! Ten Philox rounds of `ctr` under `key`.
constexpr PhiloxCounter philox4x32_10(PhiloxCounter ctr, PhiloxKey key) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;    // multipliers
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;    // Weyl key increments
  for (int round = 0; round < 10; ++round) {
    if (round > 0) key = {key[0] + kW0, key[1] + kW1};
    const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * ctr[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * ctr[2];
    ctr = {static_cast<std::uint32_t>(p1 >> 32) ^ ctr[1] ^ key[0], static_cast<std::uint32_t>(p1),
           static_cast<std::uint32_t>(p0 >> 32) ^ ctr[3] ^ key[1], static_cast<std::uint32_t>(p0)};
  }
  return ctr;
}

//! The random stream of one (seed, run, variable) triple: draw k is a function of the four only.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t run, std::uint32_t variable)
      : key_{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)},
        run_(run), variable_(variable) {}
  //! 64 random bits (draw number `k_`, then the next).
  std::uint64_t next_u64() {
    const PhiloxCounter c = philox4x32_10(
        {static_cast<std::uint32_t>(run_), static_cast<std::uint32_t>(run_ >> 32), variable_, k_++}, key_);
    return (static_cast<std::uint64_t>(c[0]) << 32) | c[1];
  }
  //! Uniform on the open interval (0, 1): 53 random bits, never 0 or 1.
  double uniform() { return (static_cast<double>(next_u64() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  //! Standard normal (Box-Muller; uses two uniforms per draw).
  double normal() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  PhiloxKey key_;
  std::uint64_t run_;
  std::uint32_t variable_;
  std::uint32_t k_ = 0;
};

}  // namespace fdyn
