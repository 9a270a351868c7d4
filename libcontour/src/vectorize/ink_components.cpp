#include "ink_components.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace contour::detail {
namespace {

int32_t find_root(std::vector<int32_t>& parent, int32_t i)
{
    while (parent[static_cast<size_t>(i)] != i) {
        parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
        i = parent[static_cast<size_t>(i)];
    }
    return i;
}

}  // namespace

int32_t InkComponents::component_at(int32_t x, int32_t y) const
{
    const auto first = runs.begin() + static_cast<ptrdiff_t>(row_start[static_cast<size_t>(y)]);
    const auto last = runs.begin() + static_cast<ptrdiff_t>(row_start[static_cast<size_t>(y) + 1]);
    const auto it = std::upper_bound(first, last, x, [](int32_t v, const InkRun& r) { return v < r.end; });
    return it != last && it->begin <= x ? it->component : 0;
}

Result<InkComponents> label_ink_components(const Image& ink)
{
    if (ink.format() != PixelFormat::gray8 || ink.empty())
        return Status::error(Errc::invalid_argument, "components: needs a binary gray image");
    const int32_t w = ink.width(), h = ink.height();
    InkComponents c;
    c.row_start.assign(static_cast<size_t>(h) + 1, 0);
    std::vector<int32_t> parent;
    size_t previous_begin = 0;
    for (int32_t y = 0; y < h; ++y) {
        const uint8_t* row = ink.data() + static_cast<ptrdiff_t>(y) * ink.stride();
        const size_t row_begin = c.runs.size();
        c.row_start[static_cast<size_t>(y)] = row_begin;
        int32_t x = 0;
        while (x < w) {
            // Skip paper eight bytes at a time: most of a page is paper.
            while (x + 8 <= w) {
                uint64_t word;
                std::memcpy(&word, row + x, 8);
                if (word != 0) break;
                x += 8;
            }
            while (x < w && !row[x]) ++x;
            if (x >= w) break;
            const int32_t begin = x;
            while (x < w && row[x]) ++x;
            const auto id = static_cast<int32_t>(parent.size());
            parent.push_back(id);
            c.runs.push_back({begin, x, id});
        }
        // 8-connected: a run touches the runs above that overlap [begin - 1, end + 1).
        size_t k = previous_begin;
        for (size_t r = row_begin; r < c.runs.size(); ++r) {
            const InkRun& run = c.runs[r];
            while (k < row_begin && c.runs[k].end < run.begin) ++k;
            for (size_t j = k; j < row_begin && c.runs[j].begin <= run.end; ++j) {
                const int32_t a = find_root(parent, run.component), b = find_root(parent, c.runs[j].component);
                if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
            }
        }
        previous_begin = row_begin;
    }
    c.row_start[static_cast<size_t>(h)] = c.runs.size();

    // Number the roots 1, 2, ... and gather boxes and areas.
    std::vector<int32_t> number(parent.size(), 0);
    c.boxes.push_back({});
    std::vector<int32_t> right, bottom;
    right.push_back(0);
    bottom.push_back(0);
    for (int32_t y = 0; y < h; ++y)
        for (size_t r = c.row_start[static_cast<size_t>(y)]; r < c.row_start[static_cast<size_t>(y) + 1]; ++r) {
            InkRun& run = c.runs[r];
            const auto root = static_cast<size_t>(find_root(parent, run.component));
            if (number[root] == 0) {
                number[root] = static_cast<int32_t>(c.boxes.size());
                c.boxes.push_back({run.begin, y, 0, 0, 0});
                right.push_back(run.end);
                bottom.push_back(y + 1);
            }
            run.component = number[root];
            const auto i = static_cast<size_t>(run.component);
            ComponentBox& box = c.boxes[i];
            box.x = std::min(box.x, run.begin);
            right[i] = std::max(right[i], run.end);
            bottom[i] = y + 1;
            box.area += run.end - run.begin;
        }
    for (size_t i = 1; i < c.boxes.size(); ++i) {
        c.boxes[i].width = right[i] - c.boxes[i].x;
        c.boxes[i].height = bottom[i] - c.boxes[i].y;
    }
    return c;
}

}  // namespace contour::detail
