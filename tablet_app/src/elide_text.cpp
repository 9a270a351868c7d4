#include "elide_text.hpp"

namespace contour::tablet {
namespace {

constexpr std::string_view kEllipsis = "...";

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// `keep` bytes from each end, moved inward off any UTF-8 continuation byte.
std::string cut(const std::string& text, size_t keep)
{
    size_t head = keep;
    while (head > 0 && is_continuation(text[head])) --head;
    size_t tail = text.size() - keep;
    while (tail < text.size() && is_continuation(text[tail])) ++tail;
    return text.substr(0, head) + std::string(kEllipsis) + text.substr(tail);
}

}  // namespace

std::string elide_middle(const std::string& text, float width, const std::function<float(std::string_view)>& measure)
{
    if (measure(text) <= width) return text;
    // The widest cut that fits: widths grow with what is kept, so bisect.
    size_t low = 0;
    size_t high = text.size() / 2;
    while (low < high) {
        const size_t middle = (low + high + 1) / 2;
        if (measure(cut(text, middle)) <= width) low = middle;
        else high = middle - 1;
    }
    return cut(text, low);
}

}  // namespace contour::tablet
