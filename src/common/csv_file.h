// CSV tables of numbers (a validation's series, `strata calibrate --csv`), written atomically.
#pragma once

#include <string>
#include <vector>

namespace strata {

/// Writes `header` and then one line per row, 9 significant digits, to `path` atomically (temp +
/// rename); throws strata::Error on failure.
void WriteCsv(const std::string& path, const std::string& header,
              const std::vector<std::vector<double>>& rows);

}  // namespace strata
