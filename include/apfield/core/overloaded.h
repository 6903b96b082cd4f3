#pragma once

namespace apfield {

/// One visitor from several lambdas: std::visit then fails to compile on an unhandled alternative.
template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};

/// Clang 14 deduces an aggregate's template arguments only with a guide (C++20's P1816 came in
/// Clang 17).
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;

}  // namespace apfield
