#pragma once

#include <string>

namespace apfield::detail {

/// The shortest decimal form of x that reads back to the same double ("0.1", "2", "1e-05").
std::string shortest(double x);

}  // namespace apfield::detail
