// The one number formatter of tables, messages and reports.
#pragma once

#include <string>

namespace strata {

/// `value` with `significantDigits` significant digits, printf's %g: "0.45", "16", "1.5e+06",
/// "nan", "inf". strata calls no setlocale, so the decimal point is always '.'.
std::string FormatNumber(double value, int significantDigits);

}  // namespace strata
