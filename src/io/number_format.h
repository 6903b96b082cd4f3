#pragma once

#include <string>

namespace apfield::detail {

/// The shortest decimal form of x that reads back to the same double ("0.1", "2", "1e-05").
std::string shortest(double x);

/// x rounded to 12 significant digits: what arithmetic on decimal inputs meant, 1.91 for the
/// 1.9100000000000001 that 191 * 0.01 lands on.
double tidy(double x);

}  // namespace apfield::detail
