// Betti numbers of a voxel solid by flood fills and a local Euler count; arch location.
#include "src/export/solid_topology.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "src/common/error.h"
#include "src/common/format_number.h"

namespace strata {
namespace {

// Per-voxel states of the arch search.
constexpr uint8_t kOther = 0;
constexpr uint8_t kOutside = 1;  // air connected to the grid border
constexpr uint8_t kCovered = 2;  // outside air with rock above it in its column
constexpr uint8_t kGrouped = 3;  // covered air already grouped into a region

void CheckGrid(const OccupancyGrid& g) {
    if (g.nx < 0 || g.ny < 0 || g.nz < 0 || g.solid.size() != g.Size()) {
        throw Error("OccupancyGrid", "solid has " + std::to_string(g.solid.size()) +
                                         " voxels, dimensions need " + std::to_string(g.Size()));
    }
    if (g.Size() > std::numeric_limits<uint32_t>::max()) {
        throw Error("OccupancyGrid", "grid too large for topology analysis");
    }
}

// Maximal runs of rock (or air) voxels along x, row by row (row = j + ny * k). Labelling runs
// instead of voxels keeps the connected-component passes fast on large, compact solids.
struct Runs {
    std::vector<int32_t> begin, end;  // voxels [begin, end) of the row
    std::vector<uint32_t> rowStart;   // runs of row r: rowStart[r] .. rowStart[r + 1] - 1
};

Runs MakeRuns(const OccupancyGrid& g, bool rock) {
    Runs r;
    const uint8_t want = rock ? 1 : 0;
    r.rowStart.reserve(static_cast<size_t>(g.ny) * g.nz + 1);
    for (int k = 0; k < g.nz; ++k) {
        for (int j = 0; j < g.ny; ++j) {
            r.rowStart.push_back(static_cast<uint32_t>(r.begin.size()));
            const uint8_t* row = g.nx > 0 ? &g.solid[g.Index(0, j, k)] : nullptr;
            for (int i = 0; i < g.nx;) {
                if ((row[i] != 0) != (want != 0)) {
                    ++i;
                    continue;
                }
                const int b = i;
                while (i < g.nx && (row[i] != 0) == (want != 0)) ++i;
                r.begin.push_back(b);
                r.end.push_back(i);
            }
        }
    }
    r.rowStart.push_back(static_cast<uint32_t>(r.begin.size()));
    if (r.begin.size() >= std::numeric_limits<uint32_t>::max()) {
        throw Error("OccupancyGrid", "too many runs for topology analysis");
    }
    return r;
}

// Union-find over run indices (path halving, the smaller index becomes the root).
class DisjointSets {
  public:
    explicit DisjointSets(size_t n) : parent_(n) {
        for (size_t i = 0; i < n; ++i) parent_[i] = static_cast<uint32_t>(i);
    }
    uint32_t Find(uint32_t x) {
        while (parent_[x] != x) {
            parent_[x] = parent_[parent_[x]];
            x = parent_[x];
        }
        return x;
    }
    void Union(uint32_t a, uint32_t b) {
        a = Find(a);
        b = Find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

  private:
    std::vector<uint32_t> parent_;
};

// Unites touching runs: 26-connected for rock (rows one apart in y and/or z, x ranges touching
// diagonally), 6-connected for air (face-adjacent rows, x ranges overlapping).
void ConnectRuns(const OccupancyGrid& g, const Runs& runs, bool rock, DisjointSets& sets) {
    static constexpr std::array<std::array<int, 2>, 4> kRockRows = {
        {{-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};
    static constexpr std::array<std::array<int, 2>, 2> kAirRows = {{{-1, 0}, {0, -1}}};
    const int slack = rock ? 1 : 0;
    const size_t nRows = rock ? kRockRows.size() : kAirRows.size();
    for (int k = 0; k < g.nz; ++k) {
        for (int j = 0; j < g.ny; ++j) {
            const size_t row = static_cast<size_t>(k) * g.ny + j;
            for (size_t q = 0; q < nRows; ++q) {
                const auto& d = rock ? kRockRows[q] : kAirRows[q];
                const int jj = j + d[0], kk = k + d[1];
                if (jj < 0 || kk < 0 || jj >= g.ny) continue;
                const size_t other = static_cast<size_t>(kk) * g.ny + jj;
                // Sweep both sorted run lists; runs widened right by `slack` stay disjoint.
                uint32_t a = runs.rowStart[row], b = runs.rowStart[other];
                const uint32_t aEnd = runs.rowStart[row + 1], bEnd = runs.rowStart[other + 1];
                while (a < aEnd && b < bEnd) {
                    if (runs.begin[b] < runs.end[a] + slack &&
                        runs.begin[a] < runs.end[b] + slack) {
                        sets.Union(a, b);
                    }
                    if (runs.end[a] < runs.end[b]) {
                        ++a;
                    } else {
                        ++b;
                    }
                }
            }
        }
    }
}

// Labels the 26-connected rock components; returns the root run of the largest one (or the run
// count when there is no rock).
uint32_t LabelRock(const OccupancyGrid& g, const Runs& runs, DisjointSets& sets,
                   TopologyReport& r) {
    ConnectRuns(g, runs, true, sets);
    const uint32_t n = static_cast<uint32_t>(runs.begin.size());
    std::vector<long long> voxels(n, 0);
    for (uint32_t a = 0; a < n; ++a) voxels[sets.Find(a)] += runs.end[a] - runs.begin[a];
    uint32_t largest = n;
    for (uint32_t a = 0; a < n; ++a) {
        if (sets.Find(a) != a) continue;
        ++r.components;
        r.solidVoxels += voxels[a];
        if (largest == n || voxels[a] > voxels[largest]) largest = a;
    }
    if (largest < n) r.largestComponentVoxels = static_cast<int>(voxels[largest]);
    return largest;
}

// Counts the enclosed air regions (b2); marks outside air kOutside in `mark` when given.
void LabelAir(const OccupancyGrid& g, TopologyReport& r, std::vector<uint8_t>* mark) {
    const Runs runs = MakeRuns(g, false);
    const uint32_t n = static_cast<uint32_t>(runs.begin.size());
    DisjointSets sets(n + 1);  // node n: everything beyond the grid border
    ConnectRuns(g, runs, false, sets);
    for (int k = 0; k < g.nz; ++k) {
        for (int j = 0; j < g.ny; ++j) {
            const size_t row = static_cast<size_t>(k) * g.ny + j;
            const bool face = k == 0 || j == 0 || k == g.nz - 1 || j == g.ny - 1;
            for (uint32_t a = runs.rowStart[row]; a < runs.rowStart[row + 1]; ++a) {
                if (face || runs.begin[a] == 0 || runs.end[a] == g.nx) sets.Union(a, n);
            }
        }
    }
    const uint32_t outside = sets.Find(n);
    for (uint32_t a = 0; a < n; ++a) {
        if (sets.Find(a) == a && a != outside) ++r.cavities;
    }
    if (!mark) return;
    mark->assign(g.Size(), kOther);
    for (size_t row = 0; row + 1 < runs.rowStart.size(); ++row) {
        for (uint32_t a = runs.rowStart[row]; a < runs.rowStart[row + 1]; ++a) {
            if (sets.Find(a) != outside) continue;
            const size_t base = row * g.nx;
            std::fill(mark->begin() + base + runs.begin[a], mark->begin() + base + runs.end[a],
                      kOutside);
        }
    }
}

// Full analysis; with `mark`, also leaves the outside air marked kOutside there.
TopologyReport Analyze(const OccupancyGrid& g, std::vector<uint8_t>* mark) {
    CheckGrid(g);
    TopologyReport r;
    {
        const Runs runs = MakeRuns(g, true);
        DisjointSets sets(runs.begin.size());
        LabelRock(g, runs, sets, r);
    }
    LabelAir(g, r, mark);
    r.euler = EulerCharacteristic(g);
    r.tunnels = static_cast<int>(r.components + r.cavities - r.euler);
    return r;
}

// Iterative 6-connected flood fill from `seed` (already claimed). claim(n) tests a neighbour and,
// when it belongs to the region, marks it and returns true; visit(v) sees each voxel once.
template <class Claim, class Visit>
void Flood6(const OccupancyGrid& g, uint32_t seed, std::vector<uint32_t>& stack, Claim&& claim,
            Visit&& visit) {
    const uint32_t sy = static_cast<uint32_t>(g.nx), sz = static_cast<uint32_t>(g.nx) * g.ny;
    stack.clear();
    stack.push_back(seed);
    while (!stack.empty()) {
        const uint32_t v = stack.back();
        stack.pop_back();
        visit(v);
        const int i = static_cast<int>(v % sy), j = static_cast<int>((v / sy) % g.ny);
        const int k = static_cast<int>(v / sz);
        auto push = [&](bool inside, uint32_t n) {
            if (inside && claim(n)) stack.push_back(n);
        };
        push(i > 0, v - 1);
        push(i < g.nx - 1, v + 1);
        push(j > 0, v - sy);
        push(j < g.ny - 1, v + sy);
        push(k > 0, v - sz);
        push(k < g.nz - 1, v + sz);
    }
}

// Euler contribution of the lattice vertex whose 8 surrounding cubes are `cfg` (bit dx + 2 dy +
// 4 dz for cube (i-1+dx, j-1+dy, k-1+dz)): the vertex itself, the +x/+y/+z edges, the faces
// spanned by pairs of them and the cube of which it is the lowest corner, each present when a
// solid cube contains it.
std::array<int8_t, 256> MakeEulerTable() {
    std::array<int8_t, 256> t{};
    for (int c = 0; c < 256; ++c) {
        auto has = [c](int mask) { return (c & mask) != 0 ? 1 : 0; };
        t[c] = static_cast<int8_t>(has(0xFF) - has(0xAA) - has(0xCC) - has(0xF0) + has(0x88) +
                                   has(0xA0) + has(0xC0) - has(0x80));
    }
    return t;
}

// 1D morphology along one axis, in place: forward AND over [c, c + w) or backward OR over
// (c - w, c] of the coordinate c; voxels beyond the grid count as 1 (air / a fitting box). The
// sweep order makes the in-place update read only values not yet overwritten.
void Sweep(std::vector<uint8_t>& v, const OccupancyGrid& g, int axis, int w, bool forwardAnd) {
    const int dir = forwardAnd ? 1 : -1;
    const int64_t rows = static_cast<int64_t>(g.ny) * g.nz;
    for (int64_t t = 0; t < rows; ++t) {
        const int64_t row = forwardAnd ? t : rows - 1 - t;
        const int j = static_cast<int>(row % g.ny), k = static_cast<int>(row / g.ny);
        uint8_t* p = &v[static_cast<size_t>(row) * g.nx];
        if (axis == 0) {
            for (int u = 0; u < g.nx; ++u) {
                const int i = forwardAnd ? u : g.nx - 1 - u;
                for (int s = 1; s < w; ++s) {
                    const int c = i + dir * s;
                    const uint8_t val = (c < 0 || c >= g.nx) ? 1 : p[c];
                    p[i] = forwardAnd ? (p[i] & val) : (p[i] | val);
                }
            }
            continue;
        }
        const int c0 = axis == 1 ? j : k, n = axis == 1 ? g.ny : g.nz;
        const int64_t stride = axis == 1 ? g.nx : static_cast<int64_t>(g.nx) * g.ny;
        for (int s = 1; s < w; ++s) {
            const int c = c0 + dir * s;
            if (c < 0 || c >= n) {
                if (!forwardAnd) std::fill(p, p + g.nx, uint8_t{1});
                continue;
            }
            const uint8_t* q = p + dir * s * stride;
            for (int i = 0; i < g.nx; ++i) p[i] = forwardAnd ? (p[i] & q[i]) : (p[i] | q[i]);
        }
    }
}

// Tunnels removed by filling the covered air region `region` (box lo..hi), judged on the rock
// cropped to that box grown by one voxel.
int TunnelsClosedByFilling(const OccupancyGrid& rock, const std::vector<uint32_t>& region,
                           const std::array<int, 3>& lo, const std::array<int, 3>& hi) {
    OccupancyGrid c;
    c.nx = hi[0] - lo[0] + 3;
    c.ny = hi[1] - lo[1] + 3;
    c.nz = hi[2] - lo[2] + 3;
    c.voxel = rock.voxel;
    c.originX = rock.originX + (lo[0] - 1) * rock.voxel;
    c.originY = rock.originY + (lo[1] - 1) * rock.voxel;
    c.originZ = rock.originZ + (lo[2] - 1) * rock.voxel;
    c.solid.assign(c.Size(), 0);
    for (int k = 0; k < c.nz; ++k) {
        for (int j = 0; j < c.ny; ++j) {
            for (int i = 0; i < c.nx; ++i) {
                c.solid[c.Index(i, j, k)] = rock.At(lo[0] - 1 + i, lo[1] - 1 + j, lo[2] - 1 + k);
            }
        }
    }
    const int before = Analyze(c, nullptr).tunnels;
    for (uint32_t v : region) {
        const int i = static_cast<int>(v % rock.nx);
        const int j = static_cast<int>((v / rock.nx) % rock.ny);
        const int k = static_cast<int>(v / rock.nx / rock.ny);
        c.solid[c.Index(i - lo[0] + 1, j - lo[1] + 1, k - lo[2] + 1)] = 1;
    }
    return before - Analyze(c, nullptr).tunnels;
}

std::string Range(double a, double b) {
    // Appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on const char* + string&&.
    std::string s = "[";
    s += FormatNumber(a, 6);
    s += ", ";
    s += FormatNumber(b, 6);
    s += "]";
    return s;
}

}  // namespace

long long EulerCharacteristic(const OccupancyGrid& g) {
    static const std::array<int8_t, 256> table = MakeEulerTable();
    // Spreads 4 bits q = dy + 2 dz to bit positions 2q (dx = 0).
    static constexpr std::array<uint8_t, 16> spread = {0,  1,  4,  5,  16, 17, 20, 21,
                                                       64, 65, 68, 69, 80, 81, 84, 85};
    CheckGrid(g);
    const std::vector<uint8_t> empty(static_cast<size_t>(g.nx), 0);
    long long chi = 0;
    for (int k = 0; k <= g.nz; ++k) {
        for (int j = 0; j <= g.ny; ++j) {
            // Rows of cubes (j - 1 + dy, k - 1 + dz), q = dy + 2 dz; empty beyond the grid.
            std::array<const uint8_t*, 4> row;
            bool any = false;
            for (int q = 0; q < 4; ++q) {
                const int b = j - 1 + (q & 1), c = k - 1 + (q >> 1);
                const bool in = b >= 0 && c >= 0 && b < g.ny && c < g.nz;
                row[q] = in ? &g.solid[g.Index(0, b, c)] : empty.data();
                any = any || in;
            }
            if (!any) continue;
            unsigned prev = 0;
            for (int i = 0; i <= g.nx; ++i) {
                unsigned cur = 0;
                if (i < g.nx) {
                    cur = (row[0][i] ? 1u : 0u) | (row[1][i] ? 2u : 0u) | (row[2][i] ? 4u : 0u) |
                          (row[3][i] ? 8u : 0u);
                }
                chi += table[spread[prev] | (spread[cur] << 1)];
                prev = cur;
            }
        }
    }
    return chi;
}

TopologyReport AnalyzeTopology(const OccupancyGrid& g) { return Analyze(g, nullptr); }

OccupancyGrid LargestComponent(const OccupancyGrid& g) {
    CheckGrid(g);
    OccupancyGrid out = g;
    std::fill(out.solid.begin(), out.solid.end(), 0);
    const Runs runs = MakeRuns(g, true);
    DisjointSets sets(runs.begin.size());
    TopologyReport r;
    const uint32_t largest = LabelRock(g, runs, sets, r);
    for (size_t row = 0; row + 1 < runs.rowStart.size(); ++row) {
        for (uint32_t a = runs.rowStart[row]; a < runs.rowStart[row + 1]; ++a) {
            if (sets.Find(a) != largest) continue;
            const size_t base = row * g.nx;
            std::fill(out.solid.begin() + base + runs.begin[a],
                      out.solid.begin() + base + runs.end[a], uint8_t{1});
        }
    }
    return out;
}

OccupancyGrid CloseOpenings(const OccupancyGrid& g, int width) {
    CheckGrid(g);
    if (width <= 1) return g;
    OccupancyGrid c;
    c.nx = g.nx + 2 * width;
    c.ny = g.ny + 2 * width;
    c.nz = g.nz + 2 * width;
    c.voxel = g.voxel;
    c.originX = g.originX - width * g.voxel;
    c.originY = g.originY - width * g.voxel;
    c.originZ = g.originZ - width * g.voxel;
    if (c.Size() > std::numeric_limits<uint32_t>::max()) {
        throw Error("OccupancyGrid", "grid too large for topology analysis");
    }
    // air[v] = 1 for air; then fits = an air box of width^3 starts at v; then open = some fitting
    // box covers v. Separable, because a box is a product of intervals.
    std::vector<uint8_t> air(c.Size(), 1);
    for (int k = 0; k < g.nz; ++k) {
        for (int j = 0; j < g.ny; ++j) {
            for (int i = 0; i < g.nx; ++i) {
                air[c.Index(i + width, j + width, k + width)] = g.solid[g.Index(i, j, k)] ? 0 : 1;
            }
        }
    }
    for (int axis = 0; axis < 3; ++axis) Sweep(air, c, axis, width, true);
    for (int axis = 0; axis < 3; ++axis) Sweep(air, c, axis, width, false);
    c.solid.resize(c.Size());
    for (size_t v = 0; v < c.solid.size(); ++v) c.solid[v] = air[v] ? 0 : 1;
    return c;
}

ArchReport FindArch(const OccupancyGrid& g, int minOpeningVoxels) {
    ArchReport a;
    const OccupancyGrid rock = LargestComponent(CloseOpenings(g, minOpeningVoxels));
    std::vector<uint8_t> mark;
    const TopologyReport t = Analyze(rock, &mark);
    a.tunnels = t.tunnels;
    if (t.tunnels <= 0) {
        a.summary = "no arch: the largest rock component has no tunnel";
        return a;
    }
    // Outside air under rock: sweep the layers downwards, remembering the columns that met rock.
    std::vector<uint8_t> under(static_cast<size_t>(rock.nx) * rock.ny, 0);
    for (int k = rock.nz - 1; k >= 0; --k) {
        const size_t layer = rock.Index(0, 0, k);
        for (size_t c = 0; c < under.size(); ++c) {
            under[c] |= rock.solid[layer + c];
            if (under[c] && mark[layer + c] == kOutside) mark[layer + c] = kCovered;
        }
    }
    std::vector<uint32_t> stack, region;
    std::array<int, 3> boxLo{rock.nx, rock.ny, rock.nz}, boxHi{-1, -1, -1};
    auto claim = [&](uint32_t n) {
        if (mark[n] != kCovered) return false;
        mark[n] = kGrouped;
        return true;
    };
    const uint32_t size = static_cast<uint32_t>(rock.Size());
    for (uint32_t v = 0; v < size; ++v) {
        if (!claim(v)) continue;
        region.clear();
        std::array<int, 3> lo{rock.nx, rock.ny, rock.nz}, hi{-1, -1, -1};
        Flood6(rock, v, stack, claim, [&](uint32_t u) {
            region.push_back(u);
            const std::array<int, 3> c{static_cast<int>(u % rock.nx),
                                       static_cast<int>((u / rock.nx) % rock.ny),
                                       static_cast<int>(u / rock.nx / rock.ny)};
            for (int q = 0; q < 3; ++q) {
                lo[q] = std::min(lo[q], c[q]);
                hi[q] = std::max(hi[q], c[q]);
            }
        });
        if (TunnelsClosedByFilling(rock, region, lo, hi) <= 0) continue;
        ++a.openings;
        for (int q = 0; q < 3; ++q) {
            boxLo[q] = std::min(boxLo[q], lo[q]);
            boxHi[q] = std::max(boxHi[q], hi[q]);
        }
    }
    if (a.openings == 0) {
        a.summary = "no arch: " + std::to_string(t.tunnels) +
                    " tunnel(s), but none passes under rock (vertical shafts only)";
        return a;
    }
    a.found = true;
    a.spanX0 = rock.originX + boxLo[0] * rock.voxel;
    a.spanX1 = rock.originX + (boxHi[0] + 1) * rock.voxel;
    a.spanY0 = rock.originY + boxLo[1] * rock.voxel;
    a.spanY1 = rock.originY + (boxHi[1] + 1) * rock.voxel;
    a.openingMinZ = rock.originZ + boxLo[2] * rock.voxel;
    a.openingMaxZ = rock.originZ + (boxHi[2] + 1) * rock.voxel;
    a.summary = "arch: " + std::to_string(t.tunnels) + " tunnel(s), " + std::to_string(a.openings) +
                " opening(s) under rock at x " + Range(a.spanX0, a.spanX1) + " y " +
                Range(a.spanY0, a.spanY1) + " z " + Range(a.openingMinZ, a.openingMaxZ) + " m";
    return a;
}

}  // namespace strata
