#include "apfield/core/number_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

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

/// 10^k for k in [0, 330), each the double nearest it.
const std::array<double, 330>& powers_of_ten() {
  static const std::array<double, 330> powers = [] {
    std::array<double, 330> table{};
    for (std::size_t k = 0; k < table.size(); ++k) {
      const std::string text = "1e" + std::to_string(k);
      std::from_chars(text.data(), text.data() + text.size(), table[k]);
    }
    return table;
  }();
  return powers;
}

/// magnitude * 10^power, within two roundings of the exact product.
double scaled(double magnitude, int power) {
  const auto& powers = powers_of_ten();
  return power >= 0 ? magnitude * powers[static_cast<std::size_t>(power)]
                    : magnitude / powers[static_cast<std::size_t>(-power)];
}

/// `magnitude` (finite, normal, below 2^53) rounded to tidy()'s 12 significant digits, or nothing
/// when its exact value is too near a half of the last digit to tell from a scaled double: the
/// scaling is within 3e-4 of a unit of the 12th digit, so a fraction within 1e-3 of a half could
/// round the other way from the exact value, which is what snprintf rounds.
std::optional<Decimal> tidy_digits(double magnitude) {
  // 10^exponent <= magnitude < 10^(exponent + 1), found from the binary exponent to within one.
  int exponent = static_cast<int>(std::floor(std::ilogb(magnitude) * 0.30102999566398120));
  double value = scaled(magnitude, kTidyDigits - 1 - exponent);
  if (value >= 1e12) value = scaled(magnitude, kTidyDigits - 1 - ++exponent);
  if (value < 1e11) value = scaled(magnitude, kTidyDigits - 1 - --exponent);
  const double whole = std::floor(value);
  const double fraction = value - whole;
  if (std::abs(fraction - 0.5) < 1e-3) return std::nullopt;
  auto digits = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
  if (digits == 1'000'000'000'000) {
    digits /= 10;
    ++exponent;
  }
  Decimal decimal;
  decimal.exponent = exponent;
  std::to_chars(decimal.digits.data(), decimal.digits.data() + decimal.digits.size(), digits);
  decimal.count = kTidyDigits;
  while (decimal.digits[static_cast<std::size_t>(decimal.count - 1)] == '0') --decimal.count;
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
  // Outside the normal range of magnitudes below 2^53 a 12-digit decimal can sit on a midpoint
  // between doubles, where the shortest digits of tidy(x) need not be those 12: take the long way.
  if (x == 0) return std::to_chars(first, first + kMaxTidyChars, x).ptr;  // "0" or "-0"
  const double magnitude = std::abs(x);
  if (!std::isfinite(x) || magnitude < 1e-290 || magnitude >= 0x1p53) {
    return std::to_chars(first, first + kMaxTidyChars, tidy(x)).ptr;
  }
  // tidy(x) is the double nearest the 12 digits, and no shorter decimal reads back to it, so its
  // shortest form has those digits.
  std::optional<Decimal> decimal = tidy_digits(magnitude);
  if (!decimal) return std::to_chars(first, first + kMaxTidyChars, tidy(x)).ptr;
  decimal->negative = x < 0;
  return write_decimal(first, *decimal);
}

}  // namespace apfield
