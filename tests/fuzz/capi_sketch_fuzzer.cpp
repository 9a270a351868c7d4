// The sketch half of the C API (capi/include/contour.h): the fuzz bytes are a
// little program on one sketch and one model: vectorize small caller images
// (any size, format, row stride and crop, pixels from the input), add hand-made
// lines (NaN, huge values, odd strides, NULL buffers), read lines and lettering
// back into heap buffers of exactly the size claimed, georeference the sketch
// into the model with a description built from the input (every kind, scale or
// control points, each fit) or with raw text, and read the model's polylines
// and values back. Nothing may crash, every call returns CT_OK or a published
// error, and a failure is what ct_last_error_code() reports.
#include "capi_fuzz.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using contour::fuzz::Bytes;
using contour::fuzz::check_status;

// Images stay small: vectorizing one is then a millisecond, and the limits
// (sizes, strides, formats) are where the argument checks are.
constexpr int32_t kMaxSide = 48;

struct Session {
    ct_sketch* sketch = nullptr;
    ct_model* model = nullptr;
};

int32_t channels_of(int32_t format) {
    switch (format) {
    case CT_PIXELS_GRAY8: return 1;
    case CT_PIXELS_BGR8:
    case CT_PIXELS_RGB8: return 3;
    case CT_PIXELS_BGRA8: return 4;
    default: return 1;
    }
}

void vectorize(Session& s, Bytes& in) {
    const int32_t width = static_cast<int32_t>(in.u8() % (kMaxSide + 2)) - 1;  // -1 and 0 are refused
    const int32_t height = static_cast<int32_t>(in.u8() % (kMaxSide + 2)) - 1;
    const int32_t format = in.u8() % 6;  // 0 and 5 are no format
    const size_t row = static_cast<size_t>(width > 0 ? width : 0) * static_cast<size_t>(channels_of(format));
    size_t stride = row + in.u8() % 8;
    const uint8_t shape = in.u8();
    if (shape % 8 == 1 && row > 0) stride = row - 1;                                    // too short
    if (shape % 8 == 2) stride = std::numeric_limits<size_t>::max() / (1 + in.u8() % 4);  // overflows
    // The buffer holds what a valid call reads; a refused stride reads nothing.
    const size_t rows = static_cast<size_t>(height > 0 ? height : 0);
    const size_t stored = stride <= row + 8 ? stride : row;
    std::vector<uint8_t> pixels(stored * rows + 1, 255);
    if (shape & 0x10) {
        for (uint8_t& p : pixels) p = in.u8();
    } else {
        // A few dark strokes on white paper.
        for (int stroke = in.u8() % 4; stroke > 0; --stroke) {
            const size_t y = rows > 0 ? in.u8() % rows : 0;
            for (size_t x = 0; x + 2 < stored && y < rows; ++x) pixels[y * stored + x] = 10;
        }
    }
    ct_vectorize_options options = CT_VECTORIZE_OPTIONS_INIT;
    const uint8_t crop = in.u8();
    options.crop = crop % 4;  // 3 is no crop mode
    options.crop_x = static_cast<int8_t>(in.u8());
    options.crop_y = static_cast<int8_t>(in.u8());
    options.crop_width = in.u8() % 64;
    options.crop_height = in.u8() % 64;
    if (options.crop == CT_CROP_CORNERS)
        for (double& c : options.corners) c = crop & 0x10 ? in.number(60) : std::fabs(in.number(60));
    if (crop & 0x20) options.struct_size = in.u8();
    const uint8_t* buffer = shape % 8 == 3 ? nullptr : pixels.data();
    ct_sketch* out = nullptr;
    const int status = ct_vectorize(buffer, width, height, stride, format, crop & 0x40 ? nullptr : &options, &out);
    check_status(status);
    FUZZ_CHECK((status == CT_OK) == (out != nullptr));
    if (out != nullptr) {
        ct_sketch_free(s.sketch);
        s.sketch = out;
    }
}

void add_line(Session& s, Bytes& in) {
    const int64_t id = in.u8() % 8;
    const size_t count = in.u8() % 16;
    const uint8_t shape = in.u8();
    size_t stride = 0;
    if (shape % 4 == 1) stride = 2 + in.u8() % 3;
    if (shape % 4 == 2) stride = in.u8() % 2;  // 0 (packed) or 1 (refused)
    const size_t step = stride < 2 ? 2 : stride;
    std::vector<double> xy(count * step + 2, 0.0);
    for (size_t i = 0; i < count; ++i) {
        xy[i * step] = shape & 0x10 ? in.number(3000) : 100.0 + 40.0 * static_cast<double>(i) + in.u8();
        xy[i * step + 1] = shape & 0x10 ? in.number(3000) : 300.0 + in.u8();
    }
    if (shape & 0x20 && count > 1) {  // closed: ends where it starts
        xy[(count - 1) * step] = xy[0];
        xy[(count - 1) * step + 1] = xy[1];
    }
    if ((shape & 0xC0) == 0xC0 && count > 2) stride = std::numeric_limits<size_t>::max() / 2;  // refused before reading
    const double* buffer = (shape & 0xC0) == 0x80 ? nullptr : xy.data();
    check_status(ct_sketch_add_line(s.sketch, id, buffer, count, stride));
}

// count/capacity reads into a buffer of exactly `capacity` elements of `width` doubles.
template <typename Call>
void read_back(Bytes& in, size_t width, Call call) {
    size_t count = 0;
    const int first = call(static_cast<double*>(nullptr), size_t{0}, &count);
    check_status(first);
    if (first != CT_OK) return;
    const size_t capacity = in.u8() % 2 == 0 ? count : in.u8() % (count + 2);
    std::vector<double> buffer(capacity * width);
    const int status = call(capacity == 0 ? nullptr : buffer.data(), capacity, &count);
    check_status(status);
    if (capacity > 0) FUZZ_CHECK((status == CT_OK) == (capacity >= count));  // NULL and 0 ask for the count
    if (status == CT_OK && capacity > 0) {
        for (size_t i = 0; i < count * width; ++i) FUZZ_CHECK(std::isfinite(buffer[i]));
    }
}

void read_sketch(Session& s, Bytes& in) {
    size_t lines = 0;
    check_status(ct_sketch_line_count(s.sketch, &lines));
    const size_t index = in.u8() % (lines + 1);  // lines itself is past the end
    read_back(in, 2, [&](double* xy, size_t capacity, size_t* count) {
        int64_t id = 0;
        return ct_sketch_line(s.sketch, index, &id, xy, capacity, count);
    });
    read_back(in, 8, [&](double* corners, size_t capacity, size_t* count) {
        return ct_sketch_text_regions(s.sketch, corners, capacity, count);
    });
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
void append_number(std::string& text, Bytes& in, double scale, double offset) {
    char number[40];
    std::snprintf(number, sizeof number, "%.17g", offset + in.number(scale));  // nan and inf are not JSON
    text += number;
}

void append_point(std::string& text, Bytes& in) {
    text += '[';
    append_number(text, in, 20, 520000);
    text += ", ";
    append_number(text, in, 20, 6700000);
    text += ", ";
    append_number(text, in, 10, 1000);
    text += ']';
}

void append_pixel(std::string& text, Bytes& in) {
    text += '[';
    append_number(text, in, 1000, 1000);
    text += ", ";
    append_number(text, in, 1000, 1000);
    text += ']';
}

// A SKETCH.json description (docs/GEOREF.md) of any kind and placement, its numbers from the input.
std::string description(Bytes& in) {
    static const char* const kinds[] = {"face", "left_rib", "right_rib", "back", "floor", "plane"};
    static const char* const fits[] = {"similarity", "affine", "projective"};
    const uint8_t choice = in.u8();
    std::string text = "{\"sketch_id\": ";
    text += std::to_string(in.u8() % 4);
    text += ", \"station\": \"S\", \"kind\": \"";
    text += kinds[choice % 6];
    text += '"';
    if (choice % 6 == 5) {
        text += ", \"plane\": [";
        append_point(text, in);
        text += ", ";
        append_point(text, in);
        text += ", ";
        append_point(text, in);
        text += ']';
    } else {
        text += ", \"drift\": {\"station_point\": [520000, 6700000, 1000], \"azimuth_deg\": ";
        append_number(text, in, 180, 180);
        text += ", \"plunge_deg\": ";
        append_number(text, in, 20, 0);
        text += ", \"face_distance\": ";
        append_number(text, in, 10, 12);
        text += ", \"width\": ";
        append_number(text, in, 2, 5);
        text += ", \"height\": ";
        append_number(text, in, 2, 5);
        text += '}';
    }
    if (choice & 0x40 && choice % 6 == 3 && !(choice & 0x20)) text += ", \"view\": \"from_below\"";
    if (choice & 0x80) {
        text += ", \"fit\": \"";
        text += fits[in.u8() % 3];
        text += "\", \"control_points\": [";
        for (int k = 2 + in.u8() % 4; k > 0; --k) {
            text += "{\"pixel\": ";
            append_pixel(text, in);
            text += ", \"point\": ";
            append_point(text, in);
            text += k > 1 ? "}, " : "}";
        }
        text += ']';
    } else if (choice & 0x20) {
        text += ", \"scale\": {\"bar\": {\"from\": ";
        append_pixel(text, in);
        text += ", \"to\": ";
        append_pixel(text, in);
        text += ", \"metres\": ";
        append_number(text, in, 2, 2);
        text += "}, \"reference\": {\"pixel\": ";
        append_pixel(text, in);
        if (choice & 0x40) {
            text += ", \"sketch\": [0, 0]}}";
        } else {
            text += ", \"point\": ";
            append_point(text, in);
            text += "}}";
        }
    } else {
        text += ", \"scale\": {\"metres_per_pixel\": ";
        append_number(text, in, 0.01, 0.01);
        text += ", \"reference\": {\"pixel\": ";
        append_pixel(text, in);
        text += ", \"sketch\": [0, 0]}}";
    }
    text += ", \"polyline_id_offset\": ";
    text += std::to_string(static_cast<int>(in.u8()) * 100);
    text += '}';
    return text;
}

void add_sketch(Session& s, Bytes& in, bool raw_text) {
    std::string text;
    if (raw_text) {
        for (size_t length = in.u8() * 2u; length > 0 && !in.empty(); --length) text.push_back(static_cast<char>(in.u8()));
    } else {
        text = description(in);
    }
    size_t before = 0;
    check_status(ct_model_polyline_count(s.model, &before));
    ct_georef_report report = CT_GEOREF_REPORT_INIT;
    if (in.u8() % 8 == 0) report.struct_size = in.u8() % 8;
    const int status = ct_model_add_sketch(s.model, s.sketch, text.c_str(), in.u8() % 4 == 0 ? nullptr : &report);
    check_status(status);
    size_t after = 0;
    check_status(ct_model_polyline_count(s.model, &after));
    if (status != CT_OK) FUZZ_CHECK(after == before);  // nothing is added on failure
}

void read_model(Session& s, Bytes& in) {
    size_t polylines = 0;
    check_status(ct_model_polyline_count(s.model, &polylines));
    const size_t index = in.u8() % (polylines + 1);
    read_back(in, 3, [&](double* xyz, size_t capacity, size_t* count) {
        int64_t id = 0;
        int closed = 0;
        return ct_model_polyline(s.model, index, &id, in.u8() % 2 ? &closed : nullptr, xyz, capacity, count);
    });
    // Never updated here: the values are refused whatever the points.
    double xyz[6] = {520000, 6700000, 1000, in.number(1e6), in.number(1e7), in.number(1e3)};
    double values[2] = {0, 0};
    const size_t stride = in.u8() % 4;  // 1 and 2 are refused
    check_status(ct_model_values(s.model, xyz, stride % 3 == 0 ? 2 : 1, stride, values));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    Bytes in(data, size);
    Session s;
    check_status(ct_sketch_create(&s.sketch));
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / 20;
    check_status(ct_model_create(&options, &s.model));
    FUZZ_CHECK(s.sketch != nullptr && s.model != nullptr);
    int images = 0;  // a few vectorizations an input keep runs fast
    while (!in.empty()) {
        switch (in.u8() % 8) {
        case 0:
            if (images++ < 4) vectorize(s, in);
            break;
        case 1:
        case 2: add_line(s, in); break;
        case 3: read_sketch(s, in); break;
        case 4: add_sketch(s, in, false); break;
        case 5: add_sketch(s, in, true); break;
        case 6: read_model(s, in); break;
        case 7:
            check_status(ct_model_remove_polyline(s.model, static_cast<int64_t>(in.u8()) * 100 + in.u8() % 4));
            break;
        }
    }
    ct_sketch_free(s.sketch);
    ct_model_free(s.model);
    return 0;
}
