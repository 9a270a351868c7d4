// Storage for the narrow band's node values, built for lookups of neighbouring nodes:
// 4 x 4 x 4 bricks of nodes found through an open-addressing table, with the last brick
// remembered. A hash table per node (std::unordered_map, or even a flat one) spent more time
// in cache misses than an analytic field spends being evaluated.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace contour::detail {

// Open addressing with linear probing from 64-bit keys (never all ones) to small values.
template <class Value>
class FlatTable {
public:
    static constexpr uint64_t empty_key = ~uint64_t{0};

    // Inserts key -> value unless the key is present; returns the stored value's address and
    // whether it was inserted.
    std::pair<Value*, bool> insert(uint64_t key, Value value)
    {
        if ((size_ + 1) * 2 > slots_.size()) grow();
        Slot& slot = slots_[find_slot(key)];
        if (slot.key == key) return {&slot.value, false};
        slot = {key, value};
        ++size_;
        return {&slot.value, true};
    }
    Value* find(uint64_t key)
    {
        if (slots_.empty()) return nullptr;
        Slot& slot = slots_[find_slot(key)];
        return slot.key == key ? &slot.value : nullptr;
    }
    size_t size() const { return size_; }
    size_t bytes() const { return slots_.size() * sizeof(Slot); }

private:
    struct Slot {
        uint64_t key = empty_key;
        Value value{};
    };

    size_t find_slot(uint64_t key) const
    {
        const size_t mask = slots_.size() - 1;
        size_t at = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 24) & mask;
        while (slots_[at].key != key && slots_[at].key != empty_key) at = (at + 1) & mask;
        return at;
    }

    void grow()
    {
        std::vector<Slot> old;
        old.swap(slots_);
        slots_.assign(old.empty() ? 256 : old.size() * 2, Slot{});
        for (const Slot& s : old)
            if (s.key != empty_key) slots_[find_slot(s.key)] = s;
    }

    std::vector<Slot> slots_;
    size_t size_ = 0;
};

// Node values by grid index (i, j, k), each node either absent or present (requested).
class NodeBricks {
public:
    // Marks the node present with value 0; returns false if it already was.
    bool insert(int64_t i, int64_t j, int64_t k)
    {
        Brick& brick = brick_for(i, j, k);
        const size_t n = local(i, j, k);
        uint64_t& word = brick.present[n >> 6];
        const uint64_t bit = uint64_t{1} << (n & 63);
        if ((word & bit) != 0) return false;
        word |= bit;
        ++size_;
        return true;
    }
    // nullptr when absent.
    double* find(int64_t i, int64_t j, int64_t k)
    {
        Brick* brick = find_brick(i, j, k);
        if (brick == nullptr) return nullptr;
        const size_t n = local(i, j, k);
        return (brick->present[n >> 6] >> (n & 63)) & 1 ? &brick->values[n] : nullptr;
    }
    size_t size() const { return size_; }
    size_t bytes() const { return bricks_.size() * (sizeof(Brick) + sizeof(void*)) + directory_.bytes(); }

private:
    static constexpr int shift = 2;  // 4 nodes a side
    static constexpr int64_t side = int64_t{1} << shift;

    struct Brick {
        std::array<double, side * side * side> values{};
        std::array<uint64_t, side * side * side / 64> present{};
    };

    static size_t local(int64_t i, int64_t j, int64_t k)
    {
        return static_cast<size_t>((i & (side - 1)) + side * ((j & (side - 1)) + side * (k & (side - 1))));
    }
    static uint64_t brick_key(int64_t i, int64_t j, int64_t k)
    {
        return (static_cast<uint64_t>(k >> shift) << 42) | (static_cast<uint64_t>(j >> shift) << 21) |
               static_cast<uint64_t>(i >> shift);
    }
    Brick* find_brick(int64_t i, int64_t j, int64_t k)
    {
        const uint64_t key = brick_key(i, j, k);
        if (key == last_key_) return last_;
        const uint32_t* index = directory_.find(key);
        if (index == nullptr) return nullptr;
        last_key_ = key;
        last_ = bricks_[*index].get();
        return last_;
    }
    Brick& brick_for(int64_t i, int64_t j, int64_t k)
    {
        if (Brick* found = find_brick(i, j, k)) return *found;
        const uint64_t key = brick_key(i, j, k);
        directory_.insert(key, static_cast<uint32_t>(bricks_.size()));
        bricks_.push_back(std::make_unique<Brick>());
        last_key_ = key;
        last_ = bricks_.back().get();
        return *last_;
    }

    FlatTable<uint32_t> directory_;
    std::vector<std::unique_ptr<Brick>> bricks_;
    uint64_t last_key_ = FlatTable<uint32_t>::empty_key;
    Brick* last_ = nullptr;
    size_t size_ = 0;
};

}  // namespace contour::detail
