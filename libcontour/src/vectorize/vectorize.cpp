// The vectorization pipeline: each step is its own file; this one only
// strings them together and maps the result back to input-image pixels.
#include "contour/vectorize/vectorize.hpp"

#include "bilateral_filter.hpp"
#include "component_classifier.hpp"
#include "crop.hpp"
#include "douglas_peucker.hpp"
#include "illumination.hpp"
#include "ink_components.hpp"
#include "morphology.hpp"
#include "otsu_threshold.hpp"
#include "sharp_turn_split.hpp"
#include "skeleton_graph.hpp"
#include "spur_removal.hpp"

#include "contour/vectorize/thinning.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace contour {

CropRegion CropRegion::rectangle_of(int32_t left, int32_t top, int32_t w, int32_t h)
{
    CropRegion c;
    c.mode = Mode::rectangle;
    c.x = left;
    c.y = top;
    c.width = w;
    c.height = h;
    return c;
}

CropRegion CropRegion::corners_of(const std::array<Vec2, 4>& corners)
{
    CropRegion c;
    c.mode = Mode::corners;
    c.corners = corners;
    return c;
}

namespace {

Status check_options(const VectorizeOptions& o)
{
    const bool ok =
        o.background_cell >= 1 && o.bilateral_diameter >= 1 && o.bilateral_diameter <= 31 &&
        o.bilateral_sigma_color > 0 && o.bilateral_sigma_space > 0 && o.max_threshold > 0 && o.max_threshold <= 255 &&
        o.morphology_size >= 1 && o.morphology_size <= 31 && o.morphology_size % 2 == 1 &&
        (o.thinning_rule == ThinningRule::zhang_suen || o.thinning_rule == ThinningRule::guo_hall) &&
        o.text_max_size >= 0 && o.min_line_length >= 0 && o.smudge_width_ratio > 0 && o.spur_width_ratio >= 0 &&
        o.simplify_tolerance >= 0 && o.split_angle_degrees > 0 && o.split_angle_degrees <= 180 &&
        o.border_margin >= 0 &&
        std::isfinite(o.bilateral_sigma_color + o.bilateral_sigma_space + o.text_max_size + o.min_line_length +
                      o.smudge_width_ratio + o.spur_width_ratio + o.simplify_tolerance + o.border_margin);
    return ok ? Status::success() : Status::error(Errc::invalid_argument, "vectorize options out of range");
}

// Thinning leaves the outermost ring as it was (as OpenCV does), and the edge
// of a cropped or rectified page is often dark (the table, the page's own
// edge): the skeleton within `band` pixels of the border is cleared.
void clear_border_band(Image& image, int32_t band)
{
    const int32_t w = image.width(), h = image.height();
    band = std::clamp(band, 1, std::min(w, h) / 4);
    for (int32_t y = 0; y < h; ++y) {
        uint8_t* row = image.row(y);
        if (y < band || y >= h - band) {
            std::fill(row, row + w, uint8_t{0});
            continue;
        }
        std::fill(row, row + band, uint8_t{0});
        std::fill(row + w - band, row + w, uint8_t{0});
    }
}

// Only the pixels of line components are traced.
void keep_lines_only(Image& skeleton, const detail::InkComponents& c, const std::vector<detail::InkClass>& classes)
{
    for (int32_t y = 0; y < skeleton.height(); ++y) {
        uint8_t* row = skeleton.row(y);
        for (size_t r = c.row_start[static_cast<size_t>(y)]; r < c.row_start[static_cast<size_t>(y) + 1]; ++r) {
            const detail::InkRun& run = c.runs[r];
            if (classes[static_cast<size_t>(run.component)] != detail::InkClass::line)
                std::fill(row + run.begin, row + run.end, uint8_t{0});
        }
    }
}

bool near_border(const Vec2& p, int32_t w, int32_t h, double margin)
{
    return p.x() <= margin || p.y() <= margin || p.x() >= w - 1 - margin || p.y() >= h - 1 - margin;
}

}  // namespace

Result<VectorizeResult> vectorize_image(const ImageView& image, const CropRegion& crop,
                                        const std::optional<VectorizeOptions>& options)
{
    CT_RETURN_IF_ERROR(validate_image(image));
    if (image.width < kMinVectorizeSide || image.height < kMinVectorizeSide)
        return Status::error(Errc::invalid_argument,
                             "image is " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                                 " pixels, too small for a sketch (at least " + std::to_string(kMinVectorizeSide) +
                                 " x " + std::to_string(kMinVectorizeSide) + ")");
    CT_ASSIGN_OR_RETURN(detail::Drawing drawing, detail::crop_to_gray(image, crop));
    const int32_t w = drawing.gray.width(), h = drawing.gray.height();
    if (w < kMinVectorizeSide || h < kMinVectorizeSide)
        return Status::error(Errc::invalid_argument, "the cropped drawing is " + std::to_string(w) + " x " +
                                                         std::to_string(h) + " pixels, too small for a sketch");
    const VectorizeOptions o = options ? *options : default_vectorize_options(w, h);
    CT_RETURN_IF_ERROR(check_options(o));

    CT_RETURN_IF_ERROR(detail::flatten_illumination(drawing.gray, o.background_cell));
    CT_ASSIGN_OR_RETURN(const Image smooth, detail::bilateral_filter(drawing.gray, o.bilateral_diameter,
                                                                     o.bilateral_sigma_color, o.bilateral_sigma_space));
    CT_ASSIGN_OR_RETURN(detail::Binarized binary, detail::otsu_threshold(smooth, o.max_threshold));
    CT_RETURN_IF_ERROR(detail::erode_and_dilate_page(binary.ink, o.morphology_size));
    CT_ASSIGN_OR_RETURN(const detail::InkComponents components, detail::label_ink_components(binary.ink));

    Image skeleton = std::move(binary.ink);
    CT_RETURN_IF_ERROR(thin(skeleton, o.thinning_rule));
    clear_border_band(skeleton, static_cast<int32_t>(std::ceil(o.border_margin)));
    CT_RETURN_IF_ERROR(remove_staircase_pixels(skeleton));

    const std::vector<detail::SkeletonCounts> counts = detail::count_skeleton(skeleton, components);
    const detail::Classification classes = detail::classify_components(components, counts, o);
    keep_lines_only(skeleton, components, classes.classes);

    VectorizeResult result;
    VectorizeStats& stats = result.stats;
    stats.threshold = binary.threshold;
    stats.stroke_width = classes.stroke_width;
    stats.components = static_cast<int32_t>(components.boxes.size()) - 1;
    for (const detail::InkClass c : classes.classes) {
        stats.line_components += c == detail::InkClass::line;
        stats.text_components += c == detail::InkClass::text;
        stats.specks += c == detail::InkClass::speck;
        stats.smudges += c == detail::InkClass::smudge;
    }

    const double spur_length = std::max(2.0, o.spur_width_ratio * classes.stroke_width);
    const std::vector<detail::Chain> chains =
        detail::prune_spurs_and_join(detail::trace_skeleton(skeleton), spur_length, o.min_line_length);
    for (const detail::Chain& chain : chains) {
        const detail::Chain simple{detail::douglas_peucker(chain.points, chain.closed, o.simplify_tolerance),
                                   chain.closed};
        for (const detail::Chain& piece : detail::split_at_sharp_turns(simple, o.split_angle_degrees, spur_length)) {
            if (!piece.closed && detail::chain_length(piece.points, false) < spur_length) continue;
            Polyline2 line;
            line.id = static_cast<int64_t>(result.polylines.size());
            line.closed = piece.closed;
            const double margin = std::ceil(o.border_margin) + 2.0;  // the cleared band and a step
            line.touches_border = !piece.closed && (near_border(piece.points.front(), w, h, margin) ||
                                                    near_border(piece.points.back(), w, h, margin));
            line.points.reserve(piece.points.size());
            for (const Vec2& p : piece.points) line.points.push_back(detail::to_input_pixels(drawing.to_input, p));
            result.polylines.push_back(std::move(line));
        }
    }
    for (const detail::InkBox& box : classes.text) {
        TextRegion region;
        region.components = box.components;
        const Vec2 corners[4] = {
            {box.left, box.top}, {box.right, box.top}, {box.right, box.bottom}, {box.left, box.bottom}};
        for (int k = 0; k < 4; ++k)
            region.corners[static_cast<size_t>(k)] = detail::to_input_pixels(drawing.to_input, corners[k]);
        result.text_regions.push_back(region);
    }
    return result;
}

}  // namespace contour
