#pragma once
// OMPL's process-wide random numbers and messages, as a planner study uses them.
//
// OMPL 1.5 seeds every RNG from one process-wide seed generator. RNG::setSeed reseeds that
// generator; once any RNG exists it also logs an error ("changing seed now will not lead to
// deterministic sampling": RNGs made before keep their streams) but reseeds all the same, so
// the RNGs made after the call draw their seeds from the new stream. A study therefore reseeds
// (with OMPL's messages off) right before it makes the objects whose RNGs it wants repeatable.

#include <ompl/util/Console.h>

#include <cstdint>
#include <initializer_list>

namespace privmap::batch::detail {

/// OMPL's messages off for the scope, the previous output handler back at its end.
class QuietOmpl {
 public:
  QuietOmpl() : previous_(ompl::msg::getOutputHandler()) { ompl::msg::noOutputHandler(); }
  ~QuietOmpl() { ompl::msg::useOutputHandler(previous_); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  ompl::msg::OutputHandler* previous_;
};

/// A seed in [1, 2^31 − 1] from a base seed and the indices of what it seeds (splitmix64).
std::uint32_t deriveSeed(std::uint64_t seed, std::initializer_list<std::uint64_t> indices) noexcept;

/// ompl::RNG::setSeed(seed) with OMPL's messages off.
void reseedOmpl(std::uint32_t seed);

}  // namespace privmap::batch::detail
