// CSV tables of numbers through the atomic writer.
#include "src/common/csv_file.h"

#include <sstream>

#include "src/common/atomic_file.h"

namespace strata {

void WriteCsv(const std::string& path, const std::string& header,
              const std::vector<std::vector<double>>& rows) {
    std::ostringstream out;
    out << header << "\n";
    out.precision(9);
    for (const auto& row : rows) {
        for (size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
        out << "\n";
    }
    WriteFileAtomically(path, out.str());
}

}  // namespace strata
