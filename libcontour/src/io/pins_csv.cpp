#include "contour/io/pins_csv.hpp"

#include "contour/atomic_file.hpp"
#include "contour/io/csv_limits.hpp"
#include "csv_format.hpp"
#include "csv_scanner.hpp"

#include <map>
#include <set>
#include <unordered_map>
#include <utility>

namespace contour::io {
namespace {

constexpr std::string_view kHeader = "polyline_id,vertex,nx,ny,nz";

std::string pin_name(int64_t polyline_id, int64_t vertex)
{
    return "polyline " + std::to_string(polyline_id) + " vertex " + std::to_string(vertex);
}

}  // namespace

Result<std::vector<PinRecord>> read_pins_csv(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path, kMaxCsvBytes));
    return parse_pins_csv(text, path);
}

Result<std::vector<PinRecord>> parse_pins_csv(std::string_view text, std::string_view display_name)
{
    CT_RETURN_IF_ERROR(detail::check_csv_size(text, display_name));
    detail::CsvScanner scanner(text, display_name);
    CT_RETURN_IF_ERROR(scanner.expect_header(kHeader));

    std::vector<PinRecord> pins;
    std::map<std::pair<int64_t, int64_t>, int64_t> line_of_segment;
    while (true) {
        CT_ASSIGN_OR_RETURN(const bool has_row, scanner.next_row(5));
        if (!has_row) break;
        PinRecord pin;
        pin.line = scanner.line();
        CT_ASSIGN_OR_RETURN(pin.polyline_id, scanner.integer(0, "polyline_id"));
        CT_ASSIGN_OR_RETURN(pin.vertex, scanner.integer(1, "vertex"));
        CT_ASSIGN_OR_RETURN(pin.normal.x(), scanner.number(2, "nx"));
        CT_ASSIGN_OR_RETURN(pin.normal.y(), scanner.number(3, "ny"));
        CT_ASSIGN_OR_RETURN(pin.normal.z(), scanner.number(4, "nz"));
        if (pin.vertex < 0) return scanner.error("vertex is negative: " + std::to_string(pin.vertex));
        if (!pin.normal.allFinite()) return scanner.error("normal is not finite");
        const auto [where, inserted] = line_of_segment.emplace(std::pair(pin.polyline_id, pin.vertex), pin.line);
        if (!inserted) {
            return scanner.error(pin_name(pin.polyline_id, pin.vertex) + " is pinned twice (also on line " +
                                 std::to_string(where->second) + ")");
        }
        pins.push_back(pin);
    }
    return pins;
}

Status validate_pins(std::span<const PinRecord> pins, std::span<const Polyline3> polylines,
                     std::string_view display_name)
{
    std::unordered_map<int64_t, const Polyline3*> by_id;
    for (const Polyline3& polyline : polylines) by_id.emplace(polyline.id, &polyline);
    for (const PinRecord& pin : pins) {
        const auto problem = [&](const std::string& text) { return detail::csv_error(display_name, pin.line, text); };
        const auto found = by_id.find(pin.polyline_id);
        if (found == by_id.end()) return problem("unknown polyline " + std::to_string(pin.polyline_id));
        const Polyline3& polyline = *found->second;
        const auto vertex_count = static_cast<int64_t>(polyline.points.size());
        if (pin.vertex < 0 || pin.vertex >= vertex_count) {
            return problem("vertex " + std::to_string(pin.vertex) + " is out of range: polyline " +
                           std::to_string(pin.polyline_id) + " has " + std::to_string(vertex_count) + " vertices");
        }
        if (!polyline.closed && pin.vertex == vertex_count - 1) {
            return problem("vertex " + std::to_string(pin.vertex) + " is the last of open polyline " +
                           std::to_string(pin.polyline_id) + ": it starts no segment");
        }
        if (!pin.normal.allFinite()) return problem("normal is not finite");
        if (pin.normal.squaredNorm() == 0.0) return problem("normal is zero");
    }
    return Status::success();
}

Result<std::string> format_pins_csv(std::span<const PinRecord> pins)
{
    const auto refuse = [](const PinRecord& pin, const std::string& problem) {
        return Status::error(Errc::invalid_argument, pin_name(pin.polyline_id, pin.vertex) + problem);
    };
    std::string out(kHeader);
    out += '\n';
    std::set<std::pair<int64_t, int64_t>> segments;
    for (const PinRecord& pin : pins) {
        if (pin.vertex < 0) return refuse(pin, ": vertex is negative");
        if (!pin.normal.allFinite()) return refuse(pin, ": normal is not finite");
        if (!segments.emplace(pin.polyline_id, pin.vertex).second) return refuse(pin, " is pinned twice");
        detail::append_integer(out, pin.polyline_id);
        out += ',';
        detail::append_integer(out, pin.vertex);
        for (int axis = 0; axis < 3; ++axis) {
            out += ',';
            detail::append_number(out, pin.normal[axis]);
        }
        out += '\n';
    }
    return out;
}

Status write_pins_csv(const std::string& path, std::span<const PinRecord> pins)
{
    CT_ASSIGN_OR_RETURN(const std::string text, format_pins_csv(pins));
    return write_file_atomically(path, std::string_view(text));
}

}  // namespace contour::io
