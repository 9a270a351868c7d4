// Shortening a line of text to a width by cutting out its middle ("…"), so
// that both a message's start and its end (usually a file name) stay readable.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace contour::tablet {

// `text` itself when measure(text) <= width; else its longest prefix and
// suffix of equal length (in bytes, never splitting a UTF-8 character) around
// "...", that fits; "..." alone when nothing else does.
std::string elide_middle(const std::string& text, float width, const std::function<float(std::string_view)>& measure);

}  // namespace contour::tablet
