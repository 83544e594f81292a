// The radix heap pops keys in order under monotone use, and float keys keep the float order.
#include "src/hydro/radix_heap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace strata::hydro {
namespace {

TEST(RadixHeap, OrderedKeyKeepsTheFloatOrder) {
    const std::vector<float> z = {-1e30f, -500.25f, -1.0f,  -1e-30f, 0.0f, 1e-30f,
                                  0.5f,   1.0f,     236.0f, 8848.0f, 1e30f};
    for (size_t k = 1; k < z.size(); ++k) EXPECT_LT(OrderedKey(z[k - 1]), OrderedKey(z[k]));
    EXPECT_EQ(OrderedKey(-0.0f), OrderedKey(0.0f));
}

TEST(RadixHeap, PopsEverythingInOrderUnderMonotoneUse) {
    // Random seeds, then pushes at or above the last popped key interleaved with the pops,
    // as Priority-Flood does.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> height(-100.0f, 100.0f);
    std::uniform_int_distribution<uint32_t> rise(0, 1u << 20), pushes(0, 2);
    RadixHeap heap;
    std::vector<uint32_t> pushed, popped;
    auto push = [&](uint32_t key) {
        heap.Push(key, uint32_t(pushed.size()));
        pushed.push_back(key);
    };
    for (int k = 0; k < 300; ++k) push(OrderedKey(height(rng)));
    while (!heap.Empty()) {
        const RadixHeap::Entry e = heap.Pop();
        ASSERT_EQ(pushed[e.value], e.key);
        if (!popped.empty()) {
            ASSERT_GE(e.key, popped.back());
        }
        popped.push_back(e.key);
        if (pushed.size() > 20000) continue;
        for (uint32_t n = pushes(rng); n > 0; --n) push(e.key + (n == 2 ? 0 : rise(rng)));
    }
    EXPECT_GT(popped.size(), 10000u);
    std::sort(pushed.begin(), pushed.end());
    EXPECT_EQ(popped, pushed);  // each entry popped once, in order
}

}  // namespace
}  // namespace strata::hydro
