// Many short lists (one per piece of the network) in one array: a piece's
// controls, relations, signs and normals. A vector per piece cost an
// allocation and a free each, which was a large part of estimating a small
// network. A list keeps its slot while it fits; one that outgrows it moves to
// the end (its old slot becomes garbage, reclaimed by compact()).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace contour::normals {

template <class T>
class FlatLists {
public:
    // `lists` empty lists; `expected` elements in all are reserved up front,
    // with room to spare for lists that move (a pin after the first estimate
    // should not copy the whole array to move one list).
    void reset(size_t lists, size_t expected = 0)
    {
        slots_.assign(lists, {});
        data_.clear();
        data_.reserve(expected + expected / 8 + 64);
        garbage_ = 0;
    }

    size_t size(size_t list) const { return slots_[list].size; }
    std::span<T> operator[](size_t list) { return {data_.data() + slots_[list].offset, slots_[list].size}; }
    std::span<const T> operator[](size_t list) const { return {data_.data() + slots_[list].offset, slots_[list].size}; }

    // Sets the list's length, keeping its first elements; the caller writes
    // the new ones. Spans from before a call may be invalid after it.
    std::span<T> resize(size_t list, size_t length)
    {
        Slot& slot = slots_[list];
        if (length > slot.capacity) {
            const auto offset = static_cast<uint32_t>(data_.size());
            data_.resize(data_.size() + length);
            std::copy_n(data_.begin() + slot.offset, slot.size, data_.begin() + offset);
            garbage_ += slot.capacity;
            slot.offset = offset;
            slot.capacity = static_cast<uint32_t>(length);
        }
        slot.size = static_cast<uint32_t>(length);
        return (*this)[list];
    }

    void assign(size_t list, std::span<const T> values)
    {
        Slot& slot = slots_[list];
        if (values.size() > slot.capacity) {
            // Moves to the end, copied in directly (resize would first
            // default-construct the new elements).
            garbage_ += slot.capacity;
            slot.offset = static_cast<uint32_t>(data_.size());
            slot.capacity = static_cast<uint32_t>(values.size());
            data_.insert(data_.end(), values.begin(), values.end());
        } else {
            std::copy(values.begin(), values.end(), data_.begin() + slot.offset);
        }
        slot.size = static_cast<uint32_t>(values.size());
    }

    void clear(size_t list) { slots_[list].size = 0; }

    // Packs the lists once garbage outweighs what is kept (after re-estimation
    // moved many). Invalidates every span.
    void compact()
    {
        if (garbage_ * 2 <= data_.size()) return;
        std::vector<T> packed;
        packed.reserve(data_.size() - garbage_);
        for (Slot& slot : slots_) {
            const auto offset = static_cast<uint32_t>(packed.size());
            packed.insert(packed.end(), data_.begin() + slot.offset, data_.begin() + slot.offset + slot.capacity);
            slot.offset = offset;
        }
        data_ = std::move(packed);
        garbage_ = 0;
    }

private:
    struct Slot {
        uint32_t offset = 0, size = 0, capacity = 0;
    };
    std::vector<Slot> slots_;
    std::vector<T> data_;
    size_t garbage_ = 0;
};

}  // namespace contour::normals
