// ct_vectorize, ct_sketch_* and ct_model_add_sketch: from a photographed
// sketch to mine-grid polylines in a model.
#include "capi_errors.hpp"
#include "capi_handles.hpp"
#include "capi_structs.hpp"

#include "contour/georef/georeference.hpp"
#include "contour/georef/sketch_json.hpp"
#include "contour/image_io.hpp"

#include <cmath>
#include <limits>
#include <new>
#include <string>

using contour::Errc;
using contour::Status;
using contour::capi::report;

namespace {

constexpr size_t kMaxLineVertices = size_t{1} << 24;
constexpr size_t kMaxSketchLines = size_t{1} << 20;
constexpr size_t kMaxDescriptionBytes = size_t{1} << 20;  // SKETCH.json text

Status invalid(const std::string& message) { return Status::error(Errc::invalid_argument, message); }

Status to_crop(const ct_vectorize_options& in, contour::CropRegion& out)
{
    switch (in.crop) {
    case CT_CROP_WHOLE: out = contour::CropRegion::whole_image(); return Status::success();
    case CT_CROP_RECTANGLE:
        out = contour::CropRegion::rectangle_of(in.crop_x, in.crop_y, in.crop_width, in.crop_height);
        return Status::success();
    case CT_CROP_CORNERS: {
        std::array<contour::Vec2, 4> corners;
        for (size_t k = 0; k < 4; ++k) {
            corners[k] = contour::Vec2(in.corners[2 * k], in.corners[2 * k + 1]);
            if (!corners[k].allFinite()) return invalid("corner " + std::to_string(k) + " is not finite");
        }
        out = contour::CropRegion::corners_of(corners);
        return Status::success();
    }
    default: return invalid("crop must be CT_CROP_WHOLE, CT_CROP_RECTANGLE or CT_CROP_CORNERS");
    }
}

int vectorize_view(const contour::ImageView& view, const ct_vectorize_options* options, ct_sketch** out)
{
    ct_vectorize_options in = CT_VECTORIZE_OPTIONS_INIT;
    Status status = contour::capi::read_versioned(options, in, "options");
    contour::CropRegion crop;
    if (status.ok()) status = to_crop(in, crop);
    if (!status.ok()) return report(status);
    auto result = contour::vectorize_image(view, crop);
    if (!result.ok()) return report(result.status());
    auto* sketch = new (std::nothrow) ct_sketch;
    if (sketch == nullptr) return report(Status::error(Errc::out_of_memory, "no memory for a sketch"));
    sketch->lines = std::move(result->polylines);
    sketch->text_regions = std::move(result->text_regions);
    *out = sketch;
    return report(Status::success());
}

Status fill_count(size_t n, const void* buffer, size_t capacity, size_t* count, const char* what)
{
    if (count == nullptr) return invalid("count is NULL");
    *count = n;
    if (buffer == nullptr && capacity != 0) return invalid(std::string(what) + " is NULL but capacity is not 0");
    if (buffer != nullptr && capacity < n)
        return invalid(std::string(what) + " holds " + std::to_string(capacity) + " but " + std::to_string(n) +
                       " are needed");
    return Status::success();
}

// The SKETCH.json text of ct_model_add_sketch and ct_georef_residuals (not NULL).
contour::Result<contour::georef::SketchDescription> parse_description(const char* description)
{
    const size_t length = strnlen(description, kMaxDescriptionBytes + 1);
    if (length > kMaxDescriptionBytes)
        return Status::error(Errc::out_of_memory, "the sketch description is larger than 1 MiB");
    return contour::georef::parse_sketch_json(std::string_view(description, length), "sketch description");
}

}  // namespace

extern "C" {

int ct_vectorize_options_init(ct_vectorize_options* options)
{
    if (options == nullptr) return report(invalid("options is NULL"));
    const ct_vectorize_options defaults = CT_VECTORIZE_OPTIONS_INIT;
    *options = defaults;
    return report(Status::success());
}

int ct_vectorize(const uint8_t* pixels, int32_t width, int32_t height, size_t stride, int32_t format,
                 const ct_vectorize_options* options, ct_sketch** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = nullptr;
    if (stride > static_cast<size_t>(std::numeric_limits<ptrdiff_t>::max()))
        return report(invalid("stride is too large"));
    const contour::ImageView view{pixels, width, height, static_cast<ptrdiff_t>(stride),
                                  static_cast<contour::PixelFormat>(format)};
    const Status valid = contour::validate_image(view);  // NULL, sizes, format, stride, pixel limit
    if (!valid.ok()) return report(valid);
    // The rows must fit in the address space, or stepping from row to row wraps around.
    if (view.stride > std::numeric_limits<ptrdiff_t>::max() / height)
        return report(invalid("stride x height overflows"));
    return vectorize_view(view, options, out);
}

int ct_vectorize_file(const char* path, const ct_vectorize_options* options, ct_sketch** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = nullptr;
    if (path == nullptr) return report(invalid("path is NULL"));
    auto image = contour::load_image(path);
    if (!image.ok()) return report(image.status());
    return vectorize_view(image->view(), options, out);
}

int ct_sketch_create(ct_sketch** out)
{
    if (out == nullptr) return report(invalid("out is NULL"));
    *out = new (std::nothrow) ct_sketch;
    if (*out == nullptr) return report(Status::error(Errc::out_of_memory, "no memory for a sketch"));
    return report(Status::success());
}

void ct_sketch_free(ct_sketch* sketch) { delete sketch; }

int ct_sketch_add_line(ct_sketch* sketch, int64_t id, const double* xy, size_t count, size_t stride)
{
    if (sketch == nullptr || xy == nullptr) return report(invalid("sketch and xy must not be NULL"));
    if (stride == 0) stride = 2;
    if (stride < 2) return report(invalid("stride must be 0 or at least 2 doubles"));
    if (count < 2) return report(invalid("a line needs at least 2 vertices"));
    if (count > kMaxLineVertices || stride > std::numeric_limits<size_t>::max() / count)
        return report(Status::error(Errc::out_of_memory, "line " + std::to_string(id) + " is larger than " +
                                                             std::to_string(kMaxLineVertices) + " vertices"));
    if (sketch->lines.size() >= kMaxSketchLines)
        return report(Status::error(Errc::out_of_memory, "the sketch holds the most lines it can"));
    for (const contour::Polyline2& line : sketch->lines)
        if (line.id == id) return report(invalid("line id " + std::to_string(id) + " is already in the sketch"));
    contour::Polyline2 line;
    line.id = id;
    line.points.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const contour::Vec2 p(xy[i * stride], xy[i * stride + 1]);
        if (!p.allFinite())
            return report(invalid("line " + std::to_string(id) + " vertex " + std::to_string(i) + " is not finite"));
        line.points.push_back(p);
    }
    // As in LINES.csv: a line that ends where it starts is closed.
    if (line.points.size() >= 4 && line.points.front() == line.points.back()) {
        line.points.pop_back();
        line.closed = true;
    }
    sketch->lines.push_back(std::move(line));
    return report(Status::success());
}

int ct_sketch_line_count(const ct_sketch* sketch, size_t* count)
{
    if (sketch == nullptr || count == nullptr) return report(invalid("sketch and count must not be NULL"));
    *count = sketch->lines.size();
    return report(Status::success());
}

int ct_sketch_line(const ct_sketch* sketch, size_t index, int64_t* id, double* xy, size_t capacity, size_t* count)
{
    if (sketch == nullptr || id == nullptr) return report(invalid("sketch and id must not be NULL"));
    if (index >= sketch->lines.size())
        return report(invalid("line index " + std::to_string(index) + " is past the sketch's " +
                              std::to_string(sketch->lines.size()) + " lines"));
    const contour::Polyline2& line = sketch->lines[index];
    *id = line.id;
    // Closed lines come back with their first vertex repeated at the end, as LINES.csv writes them.
    const size_t n = line.points.size() + (line.closed ? 1 : 0);
    const Status room = fill_count(n, xy, capacity, count, "xy");
    if (!room.ok() || xy == nullptr) return report(room);
    for (size_t i = 0; i < n; ++i) {
        const contour::Vec2& p = line.points[i % line.points.size()];
        xy[2 * i] = p.x();
        xy[2 * i + 1] = p.y();
    }
    return report(Status::success());
}

int ct_sketch_text_regions(const ct_sketch* sketch, double* corners, size_t capacity, size_t* count)
{
    if (sketch == nullptr) return report(invalid("sketch is NULL"));
    const Status room = fill_count(sketch->text_regions.size(), corners, capacity, count, "corners");
    if (!room.ok() || corners == nullptr) return report(room);
    for (size_t r = 0; r < sketch->text_regions.size(); ++r)
        for (size_t k = 0; k < 4; ++k) {
            corners[8 * r + 2 * k] = sketch->text_regions[r].corners[k].x();
            corners[8 * r + 2 * k + 1] = sketch->text_regions[r].corners[k].y();
        }
    return report(Status::success());
}

int ct_model_add_sketch(ct_model* model, const ct_sketch* sketch, const char* description, ct_georef_report* out)
{
    if (model == nullptr || sketch == nullptr || description == nullptr)
        return report(invalid("model, sketch and description must not be NULL"));
    // Checked before anything changes: nothing is added on failure.
    if (out != nullptr && out->struct_size < contour::capi::kFirstSize<ct_georef_report>)
        return report(invalid("report.struct_size is " + std::to_string(out->struct_size) +
                              "; set it with CT_GEOREF_REPORT_INIT"));
    auto parsed = parse_description(description);
    if (!parsed.ok()) return report(parsed.status());
    auto placed = contour::georef::georeference(*parsed, sketch->lines);
    if (!placed.ok()) return report(placed.status());

    // The new lines' ids must be free, but for those of the sketch they replace.
    std::vector<contour::Polyline3> lines = model->polylines;
    const size_t replaced = contour::georef::replace_sketch_lines(lines, parsed->sketch_id, {});
    for (const contour::Polyline3& fresh : placed->polylines)
        for (const contour::Polyline3& kept : lines)
            if (kept.id == fresh.id)
                return report(invalid("polyline id " + std::to_string(fresh.id) +
                                      " is already in the model from another source; set polyline_id_offset"));
    if (lines.size() + placed->polylines.size() > (size_t{1} << 20))
        return report(Status::error(Errc::out_of_memory, "the model holds the most polylines it can"));
    std::erase_if(model->pins, [&](const contour::SegmentPin& pin) {
        for (const contour::Polyline3& kept : lines)
            if (kept.id == pin.polyline_id) return false;
        return true;  // its polyline was replaced
    });
    for (contour::Polyline3& fresh : placed->polylines) lines.push_back(std::move(fresh));
    const size_t added = lines.size() + replaced - model->polylines.size();
    model->polylines = std::move(lines);
    if (out != nullptr) {
        ct_georef_report r = CT_GEOREF_REPORT_INIT;
        r.polylines_added = static_cast<int32_t>(added);
        r.polylines_replaced = static_cast<int32_t>(replaced);
        r.redundancy = placed->redundancy;
        r.rms = placed->rms;
        return report(contour::capi::write_versioned(r, out, "report"));
    }
    return report(Status::success());
}

int ct_georef_residuals(const char* description, ct_georef_residual* residuals, size_t capacity, size_t* count)
{
    if (description == nullptr) return report(invalid("description is NULL"));
    if (count == nullptr) return report(invalid("count is NULL"));
    *count = 0;
    auto parsed = parse_description(description);
    if (!parsed.ok()) return report(parsed.status());
    auto placed = contour::georef::place_sketch(*parsed);
    if (!placed.ok()) return report(placed.status());
    const Status room = fill_count(placed->residuals.size(), residuals, capacity, count, "residuals");
    if (!room.ok() || residuals == nullptr) return report(room);
    // place_sketch gives one residual per control point, in order, or the scale's surveyed reference alone.
    const bool by_scale = parsed->scale.has_value();
    for (size_t i = 0; i < placed->residuals.size(); ++i) {
        residuals[i].index = by_scale ? -1 : static_cast<int32_t>(i);
        residuals[i].in_plane = placed->residuals[i].in_plane;
        residuals[i].off_plane = placed->residuals[i].off_plane;
    }
    return report(Status::success());
}

}  // extern "C"
