// What the C API harnesses share: the fuzz bytes read as a program's
// arguments, and the check every ct_* call's status must pass.
#pragma once

#include "contour.h"
#include "fuzz_support.hpp"

#include <cstring>
#include <limits>

namespace contour::fuzz {

// Reads the program; past the end every value is 0.
class Bytes {
public:
    Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    bool empty() const { return at_ >= size_; }
    uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
    double raw_double() {
        uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = bits << 8 | u8();
        double value = 0;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    // Mostly ordinary numbers, sometimes the values that break arithmetic.
    double number(double scale) {
        switch (u8() % 16) {
        case 0: return std::numeric_limits<double>::quiet_NaN();
        case 1: return std::numeric_limits<double>::infinity();
        case 2: return 1e308;
        case 3: return raw_double();
        default: return (static_cast<double>(u8()) - 128.0) / 128.0 * scale;
        }
    }

private:
    const uint8_t* data_;
    size_t size_;
    size_t at_ = 0;
};

// A published code, and on failure the same code and a message as this thread's last error.
inline void check_status(int status) {
    FUZZ_CHECK(status <= CT_OK && status >= CT_EDEVICE);
    if (status != CT_OK) {
        FUZZ_CHECK(ct_last_error_code() == status);
        FUZZ_CHECK(ct_last_error() != nullptr && ct_last_error()[0] != '\0');
    }
    FUZZ_CHECK(ct_status_name(status) != nullptr);
}

}  // namespace contour::fuzz
