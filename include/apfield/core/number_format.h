#pragma once

#include <string>

namespace apfield {

/// The shortest decimal form of x that reads back to the same double ("0.1", "2", "1e-05"): for
/// files (CSV, YAML) and for messages that quote what the user wrote.
std::string shortest(double x);

/// x to six significant digits, trailing zeros dropped ("0.333333", "20", "1e+06"): for text a
/// person reads in a figure or a summary, where shortest() would spell out 0.30000000000000004.
std::string readable(double x);

/// x rounded to 12 significant digits: what arithmetic on decimal inputs meant, 1.91 for the
/// 1.9100000000000001 that 191 * 0.01 lands on.
double tidy(double x);

/// The most characters to_chars_tidy writes (a sign, 17 digits, a point, an exponent).
inline constexpr int kMaxTidyChars = 32;

/// Writes shortest(tidy(x)) at `first` without allocating, about three times as fast, for files of
/// millions of numbers (basin CSVs); returns the end of what it wrote. Precondition: kMaxTidyChars
/// characters of room.
char* to_chars_tidy(char* first, double x);

}  // namespace apfield
