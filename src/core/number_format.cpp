#include "apfield/core/number_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace apfield {
namespace {

/// The significant digits tidy() keeps.
constexpr int kTidyDigits = 12;

/// A decimal as to_chars writes it: its significant digits and the power of ten of the first one.
struct Decimal {
  std::array<char, 20> digits{};
  int count = 0;     ///< significant digits, without leading or trailing zeros
  int exponent = 0;  ///< the value is d.ddd x 10^exponent
  bool negative = false;
};

/// The digits and exponent of to_chars's text for a finite double ("-0.00125", "1.5e-07").
Decimal read_decimal(const char* first, const char* last) {
  Decimal decimal;
  decimal.negative = *first == '-';
  if (decimal.negative) ++first;
  const char* e = std::find(first, last, 'e');
  int point = -1;  // digits before the point, counted from the first digit written
  int written = 0;
  bool leading = true;
  int leading_zeros = 0;
  for (const char* c = first; c != e; ++c) {
    if (*c == '.') {
      point = written;
      continue;
    }
    ++written;
    if (leading && *c == '0') {
      ++leading_zeros;
      continue;
    }
    leading = false;
    decimal.digits[static_cast<std::size_t>(decimal.count++)] = *c;
  }
  if (point < 0) point = written;
  while (decimal.count > 0 && decimal.digits[static_cast<std::size_t>(decimal.count - 1)] == '0') {
    --decimal.count;
  }
  int power = 0;
  if (e != last) std::from_chars(e + (e[1] == '+' ? 2 : 1), last, power);
  decimal.exponent = point - leading_zeros - 1 + power;
  return decimal;
}

/// How many characters an exponent takes in to_chars's scientific form: "e+05", "e-123".
int exponent_chars(int exponent) { return std::abs(exponent) >= 100 ? 5 : 4; }

/// Writes `decimal` the way to_chars writes the shortest form of a double: fixed or scientific,
/// whichever is shorter, fixed on a tie.
char* write_decimal(char* out, const Decimal& decimal) {
  if (decimal.negative) *out++ = '-';
  const int count = decimal.count;
  const int exponent = decimal.exponent;
  const int scientific = count + (count > 1 ? 1 : 0) + exponent_chars(exponent);
  const int fixed = exponent >= 0 ? std::max(count, exponent + 1) + (count > exponent + 1 ? 1 : 0)
                                  : count + 1 - exponent;
  const char* digits = decimal.digits.data();
  if (fixed <= scientific) {
    if (exponent < 0) {
      *out++ = '0';
      *out++ = '.';
      out = std::fill_n(out, -exponent - 1, '0');
      return std::copy_n(digits, count, out);
    }
    const int whole = std::min(count, exponent + 1);
    out = std::copy_n(digits, whole, out);
    out = std::fill_n(out, exponent + 1 - whole, '0');
    if (count <= whole) return out;
    *out++ = '.';
    return std::copy_n(digits + whole, count - whole, out);
  }
  *out++ = digits[0];
  if (count > 1) {
    *out++ = '.';
    out = std::copy_n(digits + 1, count - 1, out);
  }
  *out++ = 'e';
  *out++ = exponent < 0 ? '-' : '+';
  const int magnitude = std::abs(exponent);
  if (magnitude < 10) *out++ = '0';
  return std::to_chars(out, out + 4, magnitude).ptr;
}

/// Rounds the decimal to tidy()'s digits, or says it cannot tell: the shortest digits of a double
/// are within 11 units of its 17th digit of its exact value, so a tail within 20 of a half may
/// round the other way from the exact value.
bool round_to_tidy_digits(Decimal& decimal) {
  std::uint64_t tail = 0;
  for (int i = kTidyDigits; i < kTidyDigits + 5; ++i) {
    const char digit = i < decimal.count ? decimal.digits[static_cast<std::size_t>(i)] : '0';
    tail = tail * 10 + static_cast<std::uint64_t>(digit - '0');
  }
  if (tail >= 50000 - 20 && tail <= 50000 + 20) return false;
  decimal.count = kTidyDigits;
  if (tail > 50000) {
    int i = kTidyDigits - 1;
    while (i >= 0 && decimal.digits[static_cast<std::size_t>(i)] == '9') {
      decimal.digits[static_cast<std::size_t>(i--)] = '0';
    }
    if (i < 0) {
      decimal.digits[0] = '1';
      ++decimal.exponent;
    } else {
      ++decimal.digits[static_cast<std::size_t>(i)];
    }
  }
  while (decimal.count > 0 && decimal.digits[static_cast<std::size_t>(decimal.count - 1)] == '0') {
    --decimal.count;
  }
  return true;
}

}  // namespace

std::string shortest(double x) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return error == std::errc{} ? std::string(buffer.data(), end) : std::string("?");
}

std::string readable(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%g", x);
  return text.data();
}

double tidy(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.12g", x);
  return std::strtod(text.data(), nullptr);
}

char* to_chars_tidy(char* first, double x) {
  char* const end = std::to_chars(first, first + kMaxTidyChars, x).ptr;
  // Outside the normal range of magnitudes below 2^53 a 12-digit decimal can sit on a midpoint
  // between doubles, where the shortest digits of tidy(x) need not be those 12: take the long way.
  const double magnitude = std::abs(x);
  if (!std::isfinite(x) || (magnitude != 0 && magnitude < 1e-290) || magnitude >= 0x1p53) {
    return std::to_chars(first, first + kMaxTidyChars, tidy(x)).ptr;
  }
  Decimal decimal = read_decimal(first, end);
  // A double whose shortest form has at most 12 digits is what tidy() makes of it.
  if (decimal.count <= kTidyDigits) return end;
  if (!round_to_tidy_digits(decimal)) {
    return std::to_chars(first, first + kMaxTidyChars, tidy(x)).ptr;
  }
  return write_decimal(first, decimal);
}

}  // namespace apfield
