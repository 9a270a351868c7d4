#include "contour/image_header.hpp"

#include <algorithm>
#include <string>

namespace contour {
namespace {

uint32_t read_be32(const uint8_t* p) { return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3]; }
uint32_t read_be16(const uint8_t* p) { return (uint32_t{p[0]} << 8) | p[1]; }
int32_t read_le32(const uint8_t* p)
{
    return static_cast<int32_t>(uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24));
}

uint32_t read_le16(const uint8_t* p) { return uint32_t{p[0]} | (uint32_t{p[1]} << 8); }

Status truncated(const char* what) { return Status::error(Errc::parse, std::string(what) + " header is truncated"); }

Result<ImageHeader> read_png(std::span<const uint8_t> b)
{
    // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4).
    if (b.size() < 24) return truncated("PNG");
    if (b[12] != 'I' || b[13] != 'H' || b[14] != 'D' || b[15] != 'R')
        return Status::error(Errc::parse, "PNG does not start with an IHDR chunk");
    ImageHeader h;
    h.type = ImageFileType::png;
    h.width = read_be32(&b[16]);
    h.height = read_be32(&b[20]);
    // Deflate packs at most 1032 bytes into one, and a row is at least its
    // filter byte and one bit a pixel; half of that leaves room for rounding.
    h.min_encoded_bytes = h.height * (1 + (h.width + 7) / 8) / (2 * 1032);
    // Every PNG ends with an IEND chunk: its absence means the file was cut short.
    static const uint8_t iend[8] = {'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    h.complete = b.size() >= 12 && std::equal(iend, iend + 8, b.end() - 8);
    return h;
}

// SOF9..SOF15 (but DAC): arithmetic coding, which can spend far less than a
// bit on a block, so no size bound holds.
bool is_arithmetic_sof(uint8_t marker) { return marker >= 0xC9 && marker != 0xCC; }

bool is_jpeg_sof(uint8_t marker)
{
    // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
    return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

Result<ImageHeader> read_jpeg(std::span<const uint8_t> b)
{
    size_t at = 2;  // after SOI
    while (at + 4 <= b.size()) {
        if (b[at] != 0xFF) return Status::error(Errc::parse, "JPEG marker expected at byte " + std::to_string(at));
        const uint8_t marker = b[at + 1];
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // markers without a length
            at += 2;
            continue;
        }
        const size_t length = read_be16(&b[at + 2]);
        if (length < 2) return Status::error(Errc::parse, "JPEG segment length below 2 at byte " + std::to_string(at));
        if (is_jpeg_sof(marker)) {
            if (at + 9 > b.size()) return truncated("JPEG");
            ImageHeader h;
            h.type = ImageFileType::jpeg;
            h.height = read_be16(&b[at + 5]);
            h.width = read_be16(&b[at + 7]);
            // Huffman coding spends at least one bit on every 8 x 8 block of the
            // full-resolution component (its DC code); half of that for margin.
            if (!is_arithmetic_sof(marker)) h.min_encoded_bytes = ((h.width + 7) / 8) * ((h.height + 7) / 8) / 16;
            // A complete JPEG ends with EOI (FF D9); a camera may pad after it.
            h.complete = false;
            const size_t tail_start = b.size() > 4096 ? b.size() - 4096 : 0;
            for (size_t i = b.size() - 1; i > tail_start; --i) {
                if (b[i - 1] == 0xFF && b[i] == 0xD9) {
                    h.complete = true;
                    break;
                }
            }
            return h;
        }
        if (marker == 0xDA) return Status::error(Errc::parse, "JPEG has scan data before a frame header");
        at += 2 + length;
    }
    return truncated("JPEG");
}

Result<ImageHeader> read_bmp(std::span<const uint8_t> b)
{
    if (b.size() < 26) return truncated("BMP");
    ImageHeader h;
    h.type = ImageFileType::bmp;
    h.width = read_le32(&b[18]);
    const int32_t height = read_le32(&b[22]);
    h.height = height < 0 ? -int64_t{height} : height;  // negative: rows stored top-down
    const uint32_t declared_size = static_cast<uint32_t>(read_le32(&b[2]));
    h.complete = declared_size == 0 || b.size() >= declared_size;
    // Uncompressed rows (BI_RGB, BI_BITFIELDS) are stored whole, padded to 4 bytes;
    // run-length coding may end the bitmap early, so it has no bound.
    if (b.size() >= 34) {
        const uint32_t bits = read_le16(&b[28]);
        const uint32_t compression = static_cast<uint32_t>(read_le32(&b[30]));
        constexpr int64_t kSide = int64_t{1} << 24;  // beyond it the size gate refuses the image anyway
        if ((compression == 0 || compression == 3) && h.width > 0 && h.width < kSide && h.height < kSide)
            h.min_encoded_bytes = h.height * ((h.width * std::clamp<uint32_t>(bits, 1, 64) + 31) / 32 * 4);
    }
    return h;
}

}  // namespace

Result<ImageHeader> read_image_header(std::span<const uint8_t> b)
{
    if (b.empty()) return Status::error(Errc::parse, "empty data is not an image");
    static const uint8_t png_signature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    Result<ImageHeader> header = Status::error(Errc::parse, "not an image: unrecognised file signature (PNG, JPEG and BMP are read)");
    if (b.size() >= 8 && std::equal(png_signature, png_signature + 8, b.begin()))
        header = read_png(b);
    else if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF)
        header = read_jpeg(b);
    else if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M')
        header = read_bmp(b);
    if (!header.ok()) return header;
    if (header->width <= 0 || header->height <= 0)
        return Status::error(Errc::parse, "image header gives an empty size " + std::to_string(header->width) + " x " +
                                              std::to_string(header->height));
    return header;
}

}  // namespace contour
