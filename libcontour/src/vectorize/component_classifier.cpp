#include "component_classifier.hpp"

#include "neighbourhood.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace contour::detail {
namespace {

double stroke_width_of(const ComponentBox& box, const SkeletonCounts& counts)
{
    return static_cast<double>(box.area) / static_cast<double>(std::max<int64_t>(counts.pixels, 1));
}

bool glyph_sized(const ComponentBox& box, const VectorizeOptions& options)
{
    return std::max(box.width, box.height) <= options.text_max_size;
}

// A glyph of more than one stroke ("K", "4", "Q") or a ring ("O", "0"): a
// line has two ends.
bool complex_shape(const SkeletonCounts& counts)
{
    return counts.ends + counts.junctions > 2 || (counts.ends == 0 && counts.pixels > 0);
}

// Letters of a word that touch make one piece, line-sized along the text but
// glyph-sized across it, with ends and junctions every few pixels; a drawn
// line (even a scale bar with its ticks) has far fewer per length.
bool word_shaped(const ComponentBox& box, const SkeletonCounts& counts, const VectorizeOptions& options)
{
    const double across = std::min(box.width, box.height), along = std::max(box.width, box.height);
    const int32_t features = counts.ends + counts.junctions;
    return across <= options.text_max_size && along <= 5.0 * options.text_max_size && features >= 4 &&
           features * options.text_max_size >= 2.0 * static_cast<double>(counts.pixels);
}

// Median stroke width, each component weighted by its skeleton length, over
// the components too large to be glyphs (or all, on a page of lettering only).
double median_stroke_width(const InkComponents& c, const std::vector<SkeletonCounts>& s, const VectorizeOptions& o)
{
    for (const bool large_only : {true, false}) {
        std::vector<std::pair<double, int64_t>> widths;
        int64_t total = 0;
        for (size_t i = 1; i < c.boxes.size(); ++i) {
            if (s[i].pixels < 3 || (large_only && glyph_sized(c.boxes[i], o))) continue;
            widths.emplace_back(stroke_width_of(c.boxes[i], s[i]), s[i].pixels);
            total += s[i].pixels;
        }
        if (widths.empty()) continue;
        std::sort(widths.begin(), widths.end());
        int64_t seen = 0;
        for (const auto& [width, weight] : widths) {
            seen += weight;
            if (2 * seen >= total) return std::max(1.0, width);
        }
    }
    return 1.0;
}

// Glyph-sized pieces whose boxes, widened by half their height sideways and a
// quarter upwards and downwards, overlap: one word or label.
std::vector<int32_t> group_glyphs(const InkComponents& c, const std::vector<size_t>& glyphs)
{
    std::vector<int32_t> parent(glyphs.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int32_t i) {
        while (parent[static_cast<size_t>(i)] != i) i = parent[static_cast<size_t>(i)];
        return i;
    };
    struct Span {
        double left, right, top, bottom;
        int32_t index;
    };
    std::vector<Span> spans;
    for (size_t k = 0; k < glyphs.size(); ++k) {
        const ComponentBox& b = c.boxes[glyphs[k]];
        const double gx = 0.5 * b.height + 1.0, gy = 0.25 * b.height + 1.0;
        spans.push_back({b.x - gx, b.x + b.width + gx, b.y - gy, b.y + b.height + gy, static_cast<int32_t>(k)});
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.left < b.left; });
    for (size_t i = 0; i < spans.size(); ++i)
        for (size_t j = i + 1; j < spans.size() && spans[j].left <= spans[i].right; ++j)
            if (spans[j].top <= spans[i].bottom && spans[i].top <= spans[j].bottom)
                parent[static_cast<size_t>(find(spans[i].index))] = find(spans[j].index);
    std::vector<int32_t> group(glyphs.size());
    for (size_t k = 0; k < glyphs.size(); ++k) group[k] = find(static_cast<int32_t>(k));
    return group;
}

}  // namespace

std::vector<SkeletonCounts> count_skeleton(const Image& skeleton, const InkComponents& components)
{
    std::vector<SkeletonCounts> counts(components.boxes.size());
    const ptrdiff_t stride = skeleton.stride();
    // The skeleton lies inside the ink: only the runs need looking at.
    for (int32_t y = 1; y < skeleton.height() - 1; ++y) {
        const uint8_t* row = skeleton.data() + y * stride;
        for (size_t r = components.row_start[static_cast<size_t>(y)];
             r < components.row_start[static_cast<size_t>(y) + 1]; ++r) {
            const InkRun& run = components.runs[r];
            SkeletonCounts& c = counts[static_cast<size_t>(run.component)];
            for (int32_t x = std::max(run.begin, 1); x < std::min(run.end, skeleton.width() - 1); ++x) {
                if (!(row[x] & 1u)) continue;
                ++c.pixels;
                const int degree = std::popcount(neighbour_code(row + x, stride));
                c.ends += degree <= 1;
                c.junctions += degree >= 3;
            }
        }
    }
    return counts;
}

Classification classify_components(const InkComponents& c, const std::vector<SkeletonCounts>& s,
                                   const VectorizeOptions& options)
{
    Classification result;
    result.classes.assign(c.boxes.size(), InkClass::speck);
    result.classes[0] = InkClass::paper;
    result.stroke_width = median_stroke_width(c, s, options);
    const double w = result.stroke_width;

    std::vector<size_t> glyphs;
    for (size_t i = 1; i < c.boxes.size(); ++i) {
        const ComponentBox& box = c.boxes[i];
        const double width = stroke_width_of(box, s[i]);
        // Thick pieces are smudges, unless glyph-sized with several strokes:
        // small handwriting whose letters ran together.
        const bool blob = width > options.smudge_width_ratio * w && box.area > 9.0 * w * w &&
                          !(glyph_sized(box, options) && complex_shape(s[i]));
        if (blob)
            result.classes[i] = InkClass::smudge;
        else if (!glyph_sized(box, options) && !word_shaped(box, s[i], options))
            result.classes[i] = InkClass::line;
        else if (s[i].pixels >= 2)
            glyphs.push_back(i);  // decided with its neighbours below
    }

    const std::vector<int32_t> group = group_glyphs(c, glyphs);
    std::vector<int32_t> members(glyphs.size(), 0);
    std::vector<int32_t> complex_members(glyphs.size(), 0);
    for (size_t k = 0; k < glyphs.size(); ++k) {
        ++members[static_cast<size_t>(group[k])];
        complex_members[static_cast<size_t>(group[k])] += complex_shape(s[glyphs[k]]);
    }
    std::vector<int32_t> region_of(glyphs.size(), -1);
    for (size_t k = 0; k < glyphs.size(); ++k) {
        const auto g = static_cast<size_t>(group[k]);
        const size_t i = glyphs[k];
        // Short parallel strokes without a glyph among them are hatching.
        const bool text = (members[g] >= 2 && complex_members[g] >= 1) || complex_shape(s[i]);
        if (!text) {
            // A lone simple stroke: a short line if long enough, else a speck.
            result.classes[i] =
                static_cast<double>(s[i].pixels) >= options.min_line_length ? InkClass::line : InkClass::speck;
            continue;
        }
        result.classes[i] = InkClass::text;
        if (region_of[g] < 0) {
            region_of[g] = static_cast<int32_t>(result.text.size());
            const ComponentBox& b = c.boxes[i];
            result.text.push_back({double(b.x), double(b.y), double(b.x + b.width), double(b.y + b.height), 0});
        }
        InkBox& box = result.text[static_cast<size_t>(region_of[g])];
        const ComponentBox& b = c.boxes[i];
        box.left = std::min(box.left, double(b.x));
        box.top = std::min(box.top, double(b.y));
        box.right = std::max(box.right, double(b.x + b.width));
        box.bottom = std::max(box.bottom, double(b.y + b.height));
        ++box.components;
    }
    return result;
}

}  // namespace contour::detail
