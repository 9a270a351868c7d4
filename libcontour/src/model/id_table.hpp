// Constraint id -> constraint index, for the cells of an update asking which of their kept
// factor's constraints are still theirs: a flat open-addressing table, one probe or two a lookup
// where sorting each cell's ids cost n log n.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace contour::model_detail {

class IdTable {
public:
    IdTable() = default;
    // ids: unique, each constraint's id by index.
    explicit IdTable(std::span<const uint64_t> ids)
    {
        size_t size = 16;
        while (size < 2 * ids.size()) size *= 2;
        mask_ = size - 1;
        slots_.assign(size, Slot{});
        for (size_t i = 0; i < ids.size(); ++i) {
            size_t at = home(ids[i]);
            while (slots_[at].index >= 0) at = (at + 1) & mask_;
            slots_[at] = {ids[i], static_cast<int64_t>(i)};
        }
    }

    // The index of `id`, -1 if no constraint has it.
    int64_t find(uint64_t id) const
    {
        if (slots_.empty()) return -1;
        for (size_t at = home(id);; at = (at + 1) & mask_) {
            const Slot& slot = slots_[at];
            if (slot.index < 0 || slot.id == id) return slot.index;
        }
    }

private:
    struct Slot {
        uint64_t id = 0;
        int64_t index = -1;  // -1: empty
    };
    // Fibonacci hashing: ids are consecutive runs, which the multiplication spreads.
    size_t home(uint64_t id) const { return static_cast<size_t>((id * 0x9E3779B97F4A7C15ull) >> 32) & mask_; }

    std::vector<Slot> slots_;
    size_t mask_ = 0;
};

}  // namespace contour::model_detail
