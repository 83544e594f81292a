// The one number formatter of tables, messages and reports: significant digits or fixed decimals.
#pragma once

#include <string>

namespace strata {

/// `value` with `significantDigits` significant digits, printf's %g: "0.45", "16", "1.5e+06",
/// "nan", "inf". strata calls no setlocale, so the decimal point is always '.'.
std::string FormatNumber(double value, int significantDigits);
/// `value` with `decimals` digits after the point, printf's %f: "0.7", "12", "1076.000".
std::string FormatFixed(double value, int decimals);

}  // namespace strata
