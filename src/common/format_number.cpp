// The one number formatter: %.*g and %.*f.
#include "src/common/format_number.h"

#include <algorithm>
#include <cstdio>

namespace strata {

std::string FormatNumber(double value, int significantDigits) {
    char text[48];  // %.17g of any double fits
    std::snprintf(text, sizeof text, "%.*g", significantDigits, value);
    return text;
}

std::string FormatFixed(double value, int decimals) {
    char text[400];  // %.*f of 1e308 with up to 60 decimals fits
    std::snprintf(text, sizeof text, "%.*f", std::clamp(decimals, 0, 60), value);
    return text;
}

}  // namespace strata
