// A radix heap (Ahuja, Mehlhorn, Orlin & Tarjan 1990, "Faster algorithms for the shortest path
// problem", J. ACM 37:213-223): a monotone priority queue on 32-bit keys. Every key pushed
// must be >= the last key popped, which Priority-Flood guarantees (it only pushes cells higher
// than the level it floods at). Push is O(1), pop amortised O(32) bucket moves per entry, on
// contiguous vectors: several times faster than a binary heap of a million cells.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

namespace strata::hydro {

/// A float height as a key whose unsigned order is the float's order (finite values; -0 and
/// +0 give the same key).
inline uint32_t OrderedKey(float z) {
    if (z == 0.0f) z = 0.0f;  // -0 -> +0
    uint32_t bits;
    std::memcpy(&bits, &z, sizeof bits);
    return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

class RadixHeap {
  public:
    struct Entry {
        uint32_t key;
        uint32_t value;
    };

    bool Empty() const { return size_ == 0; }
    size_t Size() const { return size_; }

    /// key must be >= the last key popped (0 before the first pop).
    void Push(uint32_t key, uint32_t value) {
        buckets_[Bucket(key)].push_back({key, value});
        ++size_;
    }

    /// Removes and returns an entry of the smallest key (the latest pushed among equal keys).
    Entry Pop() {
        if (buckets_[0].empty()) {
            // Refill bucket 0 from the first non-empty bucket: its smallest key becomes `last_`
            // and its entries move to lower buckets (they agree with it above their bit).
            int i = 1;
            while (buckets_[i].empty()) ++i;
            uint32_t smallest = buckets_[i].front().key;
            for (const Entry& e : buckets_[i]) smallest = e.key < smallest ? e.key : smallest;
            last_ = smallest;
            for (const Entry& e : buckets_[i]) buckets_[Bucket(e.key)].push_back(e);
            buckets_[i].clear();
        }
        const Entry e = buckets_[0].back();
        buckets_[0].pop_back();
        --size_;
        return e;
    }

  private:
    /// 0 for keys equal to last_, else 1 + the highest bit in which they differ from it.
    int Bucket(uint32_t key) const { return key == last_ ? 0 : 32 - std::countl_zero(key ^ last_); }

    std::vector<Entry> buckets_[33];
    uint32_t last_ = 0;
    size_t size_ = 0;
};

}  // namespace strata::hydro
