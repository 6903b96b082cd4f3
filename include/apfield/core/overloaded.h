#pragma once

namespace apfield {

/// One visitor from several lambdas: std::visit then fails to compile on an unhandled alternative.
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};

}  // namespace apfield
