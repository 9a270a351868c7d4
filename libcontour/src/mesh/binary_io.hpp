// Little-endian scalars in byte buffers, independent of the host's byte order, for the
// binary mesh formats (PLY, STL).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace contour::detail {

inline void put_u32(std::string& out, uint32_t v)
{
    for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xFF));
}
inline void put_u16(std::string& out, uint16_t v)
{
    out.push_back(static_cast<char>(v & 0xFF));
    out.push_back(static_cast<char>(v >> 8));
}
inline void put_f32(std::string& out, float v)
{
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put_u32(out, bits);
}

inline uint64_t get_uint(const unsigned char* p, int bytes)
{
    uint64_t v = 0;
    for (int b = bytes - 1; b >= 0; --b) v = (v << 8) | p[b];
    return v;
}
inline float get_f32(const unsigned char* p)
{
    const uint32_t bits = static_cast<uint32_t>(get_uint(p, 4));
    float v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}
inline double get_f64(const unsigned char* p)
{
    const uint64_t bits = get_uint(p, 8);
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

}  // namespace contour::detail
