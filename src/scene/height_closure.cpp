#include "src/scene/height_closure.h"

#include <algorithm>
#include <cstddef>

namespace strata {

std::vector<uint8_t> CloseInvalidHeights(std::vector<float>& z, int nx, int ny) {
    std::vector<uint8_t> closed(z.size(), 0);
    bool anyValid = false;
    for (size_t c = 0; c < z.size(); ++c) {
        closed[c] = z[c] != z[c];
        anyValid = anyValid || !closed[c];
    }
    if (!anyValid) return closed;
    auto at = [nx](int i, int j) { return size_t(j) * size_t(nx) + size_t(i); };
    for (bool open = true; open;) {
        open = false;
        std::vector<float> next = z;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                if (z[at(i, j)] == z[at(i, j)]) continue;
                double sum = 0.0;
                int n = 0;
                for (int b = std::max(j - 1, 0); b <= std::min(j + 1, ny - 1); ++b)
                    for (int a = std::max(i - 1, 0); a <= std::min(i + 1, nx - 1); ++a) {
                        const float s = z[at(a, b)];
                        if (s == s) sum += s, ++n;
                    }
                if (n > 0)
                    next[at(i, j)] = float(sum / n);
                else
                    open = true;
            }
        z.swap(next);
    }
    return closed;
}

}  // namespace strata
