#include "kicker/env/mdp/selector.h"

#include <stdexcept>

namespace kicker {

MdpAction RandomSelector::choose(MdpState, const ActionMask& mask) {
  const int n = mask.count();
  if (n == 0) throw std::invalid_argument("RandomSelector: no action applies");
  int k = std::uniform_int_distribution<int>(0, n - 1)(rng_);
  for (int a = 0; a < mask.size(); ++a)
    if (mask.test(MdpAction{a}) && k-- == 0) return MdpAction{a};
  return MdpAction{0};
}

}  // namespace kicker
