#include "ompl_seeding.hpp"

#include <ompl/util/RandomNumbers.h>

namespace privmap::batch::detail {

namespace {

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

std::uint32_t deriveSeed(std::uint64_t seed,
                         std::initializer_list<std::uint64_t> indices) noexcept {
  std::uint64_t h = splitmix64(seed);
  for (const std::uint64_t i : indices) h = splitmix64(h ^ splitmix64(i + 1));
  return static_cast<std::uint32_t>(h % 0x7fffffffULL) + 1;
}

void reseedOmpl(std::uint32_t seed) {
  const QuietOmpl quiet;
  ompl::RNG::setSeed(seed);
}

}  // namespace privmap::batch::detail
