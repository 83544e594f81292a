// The one number formatter: %.*g.
#include "src/common/format_number.h"

#include <cstdio>

namespace strata {

std::string FormatNumber(double value, int significantDigits) {
    char text[48];  // %.17g of any double fits
    std::snprintf(text, sizeof text, "%.*g", significantDigits, value);
    return text;
}

}  // namespace strata
