// Which node seed lies near a point (a uniform grid), and the linear sort
// that orders network construction's pairs and incidences.
#pragma once

#include "contour/polyline.hpp"


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace contour::normals {

struct CellCoord {
    int32_t x, y, z;
    friend bool operator==(const CellCoord& a, const CellCoord& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
};

// Floor without a libm call: baseline x86-64 has no rounding instruction,
// and cell lookups are the inner loop of network construction.
inline int32_t floor_to_int(double v)
{
    const auto i = static_cast<int32_t>(v);
    return v < static_cast<double>(i) ? i - 1 : i;
}

// The cell holding p, for cells of size 1 / inverse_cell from origin. Every
// lookup of one grid goes through here, so a point is always found in the
// cell it was filed in.
inline CellCoord cell_of(const Vec3& p, const Vec3& origin, double inverse_cell)
{
    const Vec3 q = (p - origin) * inverse_cell;
    return {floor_to_int(q.x()), floor_to_int(q.y()), floor_to_int(q.z())};
}

// Sorts (key, index) entries by key (every key below key_count), keeping
// their order within a key: an LSD radix sort over only the bits the keys use,
// so linear in the entries (comparison sorts were most of network construction).
// The indices must ascend as given: then the result is the pairs' sorted order.
inline void radix_sort_by_key(std::vector<std::pair<uint64_t, int32_t>>& entries, uint64_t key_count)
{
    if (key_count <= 1 || entries.size() < 2) return;  // already in order
    // Few keys against the entries (a node's polylines): one counting pass,
    // a bucket a key, beats both comparing and several digits.
    if (key_count <= 4 * entries.size() + 1024) {
        std::vector<uint32_t> start(static_cast<size_t>(key_count) + 1, 0u);
        for (const auto& e : entries) ++start[static_cast<size_t>(e.first) + 1];
        for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
        std::vector<std::pair<uint64_t, int32_t>> sorted(entries.size());
        for (const auto& e : entries) sorted[start[static_cast<size_t>(e.first)]++] = e;
        entries.swap(sorted);
        return;
    }
    int bits = 0;
    while (bits < 64 && (key_count - 1) >> bits) ++bits;
    // Few entries: clearing the buckets would cost more than comparing.
    if (entries.size() < 512 && entries.size() < (size_t{1} << std::min(bits, 20))) {
        std::sort(entries.begin(), entries.end());
        return;
    }
    // Digits of at most 11 bits (the counts stay in cache), as few passes as that allows.
    const int passes = (bits + 10) / 11;
    const int digit = (bits + passes - 1) / passes;
    const uint64_t mask = (uint64_t{1} << digit) - 1;
    std::vector<std::pair<uint64_t, int32_t>> scratch(entries.size());
    std::vector<uint32_t> start(static_cast<size_t>(mask) + 2);
    for (int shift = 0; shift < bits; shift += digit) {
        std::fill(start.begin(), start.end(), 0u);
        for (const auto& e : entries) ++start[((e.first >> shift) & mask) + 1];
        for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
        for (const auto& e : entries) scratch[start[(e.first >> shift) & mask]++] = e;
        entries.swap(scratch);
    }
}

// Points filed in every cell that their radius-ball meets, so that a query
// reads the one cell holding it: network construction asks far more often
// (once a crossing) than it files (once a node). Cells are four radii wide,
// so a point is filed in about three of them. Cells live in one
// open-addressing table, their entries in chains through one array, so a
// network's thousands of seeds cost no allocation each.
class PointGrid {
public:
    PointGrid(double radius, size_t expected) : radius_(radius), inverse_cell_(1.0 / (4.0 * radius))
    {
        size_t capacity = 16;
        shift_ = 60;
        while (capacity < 4 * expected) capacity *= 2, --shift_;
        keys_ = std::make_unique_for_overwrite<uint64_t[]>(capacity);  // read only where heads_ >= 0
        heads_.assign(capacity, -1);
        entries_.reserve(4 * expected);
    }

    void insert(const Vec3& p, int32_t index)
    {
        // A hair beyond the radius, so that rounding cannot leave out a cell
        // that a point within the radius falls in.
        const Vec3 reach = Vec3::Constant(radius_ * (1.0 + 1e-9));
        const CellCoord lo = cell_of(p - reach, Vec3::Zero(), inverse_cell_);
        const CellCoord hi = cell_of(p + reach, Vec3::Zero(), inverse_cell_);
        for (int32_t x = lo.x; x <= hi.x; ++x)
            for (int32_t y = lo.y; y <= hi.y; ++y)
                for (int32_t z = lo.z; z <= hi.z; ++z) {
                    if (2 * (used_ + 1) > heads_.size()) grow();
                    const size_t slot = slot_of(key({x, y, z}));
                    if (heads_[slot] < 0) ++used_;
                    entries_.push_back({index, heads_[slot]});
                    heads_[slot] = static_cast<int32_t>(entries_.size()) - 1;
                }
    }

    // The nearest point within radius of p (radius at most the one the grid
    // was made for), the lowest index among equally near ones, or -1.
    int32_t nearest_within(const Vec3& p, double radius, const std::vector<Vec3>& points) const
    {
        int32_t best = -1;
        double best_distance = radius;
        for (int32_t e = heads_[slot_of(key(cell_of(p, Vec3::Zero(), inverse_cell_)))]; e >= 0;
             e = entries_[static_cast<size_t>(e)].next) {
            const int32_t i = entries_[static_cast<size_t>(e)].point;
            const double d = (points[static_cast<size_t>(i)] - p).norm();
            if (d < best_distance || (d == best_distance && best >= 0 && i < best)) {
                best_distance = d;
                best = i;
            }
        }
        return best;
    }

private:
    static uint64_t key(const CellCoord& c)
    {
        return (static_cast<uint64_t>(static_cast<uint32_t>(c.x)) << 42) ^
               (static_cast<uint64_t>(static_cast<uint32_t>(c.y)) << 21) ^ static_cast<uint64_t>(static_cast<uint32_t>(c.z));
    }
    // The slot holding `k`, or the empty one where it would go (linear
    // probing). The product's top bits depend on every bit of the key (its
    // low ones would ignore x, filed at bit 42, and chain cells along x).
    size_t slot_of(uint64_t k) const
    {
        const size_t mask = heads_.size() - 1;
        size_t slot = static_cast<size_t>((k * 0x9E3779B97F4A7C15ULL) >> shift_);
        while (heads_[slot] >= 0 && keys_[slot] != k) slot = (slot + 1) & mask;
        return slot;
    }
    // Writes the key too: slot_of on an empty slot is where insert puts it.
    size_t slot_of(uint64_t k)
    {
        const size_t slot = static_cast<const PointGrid*>(this)->slot_of(k);
        keys_[slot] = k;
        return slot;
    }
    void grow()
    {
        std::unique_ptr<uint64_t[]> keys = std::make_unique_for_overwrite<uint64_t[]>(heads_.size() * 2);
        std::vector<int32_t> heads(heads_.size() * 2, -1);
        --shift_;
        keys.swap(keys_);
        heads.swap(heads_);
        for (size_t s = 0; s < heads.size(); ++s) {
            if (heads[s] < 0) continue;
            const size_t slot = slot_of(keys[s]);
            heads_[slot] = heads[s];
        }
    }

    struct Entry {
        int32_t point;
        int32_t next;  // the next older entry of the cell, -1 at the end
    };
    double radius_;
    double inverse_cell_;
    int shift_ = 60;  // 64 - log2(slots)
    std::unique_ptr<uint64_t[]> keys_;  // per slot: its cell's key, where heads_ is not -1
    std::vector<int32_t> heads_;  // per slot: the newest entry of its cell, -1 for an empty slot
    std::vector<Entry> entries_;
    size_t used_ = 0;
};

}  // namespace contour::normals
