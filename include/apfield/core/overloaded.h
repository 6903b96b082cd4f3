#pragma once

namespace apfield {

/// A visitor made of lambdas, one per alternative: std::visit(overloaded{...}, variant).
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};

}  // namespace apfield
