#pragma once
// The privacy-aware edge costs of the paper (Shome, Kingston, Kavraki, IROS 2023, eq. 1 and 2).
//
// An edge of length L whose camera sees a private region along a length V (0 ≤ V ≤ L) costs,
// for a privacy weight w with |w| ≥ 1:
//   w > 1,   preserving:                  c = w·V + (L − V)/w     (seen length is dear)
//   w < −1,  violating ("double agent"):   c = V/|w| + |w|·(L − V)  (unseen length is dear)
//   |w| = 1, agnostic:                     c = L                    (plain path length)
// The costs depend only on cached labels (L, V), so a weight costs one pass over the edges.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace privmap::batch {

namespace detail {
// One expression per formula, shared by the scalar and the bulk function so both round alike.
inline double preservingCost(double w, double length, double violation) noexcept {
  return w * violation + (length - violation) / w;
}
inline double violatingCost(double magnitude, double length, double violation) noexcept {
  return violation / magnitude + magnitude * (length - violation);
}
}  // namespace detail

/// The paper's seven weights (section V), the default of every sweep: agnostic, three
/// preserving and three violating.
inline const std::vector<double>& paperWeights() {
  static const std::vector<double> weights{1, 2, 5, 10, -2, -5, -10};
  return weights;
}

/// A weight list as the command line writes it: "1,2,5,10,-2,-5,-10".
std::string formatPrivacyWeights(std::span<const double> weights);

/// The largest |w| allowed. Beyond it a cost's two terms, |w|·V and U/|w| (or the reverse),
/// differ by more than double precision resolves on a path (2e-16 · 1e12), so larger weights
/// could not rank paths any differently, and at 1e308 the products overflow to infinity.
inline constexpr double kMaxPrivacyWeight = 1e6;

/// True iff w is finite and 1 ≤ |w| ≤ kMaxPrivacyWeight (the weights the cost model defines).
inline bool isValidPrivacyWeight(double w) noexcept {
  return std::isfinite(w) && std::abs(w) >= 1.0 && std::abs(w) <= kMaxPrivacyWeight;
}

/// Throws privmap::InputError "<field>: privacy weight <w> is not allowed: ..." unless
/// isValidPrivacyWeight(w).
void requireValidPrivacyWeight(double w, const std::string& field);

/// The cost of an edge of length `length` with violating length `violation` (0 ≤ V ≤ L) under
/// weight w. Precondition: isValidPrivacyWeight(w). |w| = 1 returns `length` itself, so the
/// agnostic cost is bit-identical to the path length.
inline double privacyCost(double w, double length, double violation) noexcept {
  if (w > 1.0) return detail::preservingCost(w, length, violation);
  if (w < -1.0) return detail::violatingCost(-w, length, violation);
  return length;
}

/// The cost of a targeted double agent (docs/cameras.md): the target's seen length V (0 ≤ V ≤
/// L) is costed by w as the paper costs seen length, and the rest of the edge, L − V, by the
/// others' weight w_o on the part O of it that sees someone else (0 ≤ O ≤ L − V):
///   c = a(w)·V + b(w)·privacyCost(w_o, L − V, O),
/// where privacyCost(w, L, V) = a(w)·V + b(w)·(L − V) defines a and b (w and 1/w for w > 1,
/// 1/|w| and |w| for w < −1). |w_o| = 1 ignores the others: it returns privacyCost(w, L, V)
/// itself, bit for bit. w_o > 1 makes seeing the others dear. Precondition: both weights valid.
inline double targetedCost(double w, double others_weight, double length, double target,
                           double others) noexcept {
  if (std::abs(others_weight) == 1.0) return privacyCost(w, length, target);
  const double rest = privacyCost(others_weight, length - target, others);
  if (w > 1.0) return w * target + rest / w;
  if (w < -1.0) return target / -w + -w * rest;
  return target + rest;
}

/// The least cost per unit length targetedCost can give (the search's straight-line bound):
/// the smallest of its factors, on target, on the others alone and on nobody. 1/|w| with
/// |w_o| = 1, as privacyCost.
inline double costPerLengthBound(double w, double others_weight) noexcept {
  const auto seen = [](double x) { return x > 1.0 ? x : x < -1.0 ? 1.0 / -x : 1.0; };
  const auto unseen = [](double x) { return x > 1.0 ? 1.0 / x : x < -1.0 ? -x : 1.0; };
  if (std::abs(others_weight) == 1.0) return 1.0 / std::abs(w);
  return std::min({seen(w), unseen(w) * seen(others_weight), unseen(w) * unseen(others_weight)});
}

/// out[i] = targetedCost(w, others_weight, lengths[i], targets[i], others[i]) (`others` may
/// be empty when |w_o| = 1).
void targetedCosts(double w, double others_weight, std::span<const double> lengths,
                   std::span<const double> targets, std::span<const double> others,
                   std::span<double> out) noexcept;

/// out[i] = privacyCost(w, lengths[i], violations[i]) for every edge, bit-identical to the
/// scalar function. The branch on w is taken once, outside the loop, so each loop vectorises.
/// Precondition: valid w; the three spans have the same size.
void privacyCosts(double w, std::span<const double> lengths, std::span<const double> violations,
                  std::span<double> out) noexcept;

/// Parses a comma-separated weight list such as "1,2,5,10,-2,-5,-10" (spaces around items
/// allowed, order kept). Throws privmap::InputError naming `field` and the offending item on an
/// empty item, something that is not a number, a repeated weight or an invalid weight.
std::vector<double> parsePrivacyWeights(std::string_view list, const std::string& field);

}  // namespace privmap::batch
