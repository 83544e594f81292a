// BodyIslands against every pair tested (the grouping it replaced), on random scattered and
// clustered bodies of mixed sizes, some retired.
#include "src/rigid/body_islands.h"

#include <gtest/gtest.h>

#include <random>

namespace strata {
namespace {

std::vector<std::vector<size_t>> EveryPair(const std::vector<BodySphere>& s) {
    const size_t n = s.size();
    std::vector<size_t> root(n);
    for (size_t b = 0; b < n; ++b) root[b] = b;
    auto find = [&](size_t b) {
        while (root[b] != b) b = root[b];
        return b;
    };
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b)
            if (s[a].reach >= 0.0 && s[b].reach >= 0.0 &&
                (s[a].centre - s[b].centre).norm() < s[a].reach + s[b].reach)
                root[find(b)] = find(a);
    std::vector<std::vector<size_t>> groups;
    std::vector<long> groupOf(n, -1);
    for (size_t b = 0; b < n; ++b) {
        if (s[b].reach < 0.0) continue;
        const size_t r = find(b);
        if (groupOf[r] < 0) groupOf[r] = long(groups.size()), groups.emplace_back();
        groups[size_t(groupOf[r])].push_back(b);
    }
    return groups;
}

TEST(BodyIslands, SameGroupsAsEveryPairTested) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int joined = 0;
    for (int trial = 0; trial < 50; ++trial) {
        const double box = trial % 2 ? 5.0 : 50.0;  // clustered, then scattered (negative too)
        std::vector<BodySphere> s(size_t(20 + trial * 10));
        for (BodySphere& b : s) {
            b.centre = {box * (unit(rng) - 0.3), box * (unit(rng) - 0.3), box * unit(rng)};
            b.reach = unit(rng) < 0.1 ? -1.0 : (unit(rng) < 0.05 ? 3.0 : 0.3 * unit(rng));
        }
        const std::vector<std::vector<size_t>> grid = BodyIslands(s), pairs = EveryPair(s);
        ASSERT_EQ(grid, pairs) << "trial " << trial;
        for (const auto& g : grid) joined += g.size() > 1;
    }
    EXPECT_GT(joined, 50);  // the comparison met many groups (89), not only lone bodies
    EXPECT_TRUE(BodyIslands({}).empty());
    EXPECT_EQ(BodyIslands({{Eigen::Vector3d::Zero(), 0.0}}).size(), 1u);  // a point: its own
}

}  // namespace
}  // namespace strata
