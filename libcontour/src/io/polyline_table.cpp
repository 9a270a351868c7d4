#include "polyline_table.hpp"

#include "csv_format.hpp"
#include "csv_scanner.hpp"

#include <unordered_set>

namespace contour::io::detail {
namespace {

constexpr std::string_view kAxisNames[] = {"x", "y", "z"};

template <int Dims>
constexpr std::string_view table_header()
{
    if constexpr (Dims == 2) {
        return "polyline_id,x,y";
    } else {
        return "polyline_id,x,y,z";
    }
}

std::string polyline_name(int64_t id)
{
    return "polyline " + std::to_string(id);
}

// Applies the closing rule to a polyline whose rows are all read.
template <class Polyline>
Status finish_polyline(Polyline& polyline, int64_t first_line, const CsvScanner& scanner)
{
    auto& points = polyline.points;
    if (points.size() >= 2 && points.back() == points.front()) {
        points.pop_back();
        polyline.closed = true;
    }
    if (points.size() < 2) return scanner.error_at(first_line, polyline_name(polyline.id) + " has only one vertex");
    if (polyline.closed && points.size() < 3) {
        return scanner.error_at(first_line, polyline_name(polyline.id) + " is closed but has only 2 distinct vertices");
    }
    return Status::success();
}

}  // namespace

template <class Polyline>
Result<std::vector<Polyline>> parse_polyline_table(std::string_view text, std::string_view name)
{
    using Point = typename decltype(Polyline::points)::value_type;
    constexpr int kDims = Point::RowsAtCompileTime;

    CT_RETURN_IF_ERROR(check_csv_size(text, name));
    CsvScanner scanner(text, name);
    CT_RETURN_IF_ERROR(scanner.expect_header(table_header<kDims>()));

    std::vector<Polyline> polylines;
    std::unordered_set<int64_t> finished_ids;
    int64_t first_line = 0;  // of the polyline being read
    while (true) {
        CT_ASSIGN_OR_RETURN(const bool has_row, scanner.next_row(1 + kDims));
        if (!has_row) break;
        CT_ASSIGN_OR_RETURN(const int64_t id, scanner.integer(0, "polyline_id"));
        Point point;
        for (int axis = 0; axis < kDims; ++axis) {
            CT_ASSIGN_OR_RETURN(point[axis], scanner.number(1 + axis, kAxisNames[axis]));
        }
        if (!point.allFinite()) return scanner.error("coordinate is not finite");

        if (polylines.empty() || polylines.back().id != id) {
            if (!polylines.empty()) {
                CT_RETURN_IF_ERROR(finish_polyline(polylines.back(), first_line, scanner));
                finished_ids.insert(polylines.back().id);
            }
            if (finished_ids.contains(id)) {
                return scanner.error(polyline_name(id) + " appears again after other polylines");
            }
            polylines.emplace_back().id = id;
            first_line = scanner.line();
        }
        polylines.back().points.push_back(point);
    }
    if (polylines.empty()) return scanner.file_error("no polylines");
    CT_RETURN_IF_ERROR(finish_polyline(polylines.back(), first_line, scanner));
    return polylines;
}

template <class Polyline>
Result<std::string> format_polyline_table(std::span<const Polyline> polylines)
{
    using Point = typename decltype(Polyline::points)::value_type;
    constexpr int kDims = Point::RowsAtCompileTime;
    const auto refuse = [](const std::string& problem) { return Status::error(Errc::invalid_argument, problem); };

    if (polylines.empty()) return refuse("no polylines to write");
    size_t rows = 0;
    for (const Polyline& polyline : polylines) rows += polyline.points.size() + 1;

    std::string out;
    out.reserve(rows * (8 + 20 * kDims));
    out += table_header<kDims>();
    out += '\n';
    std::unordered_set<int64_t> ids;
    for (const Polyline& polyline : polylines) {
        const auto& points = polyline.points;
        const std::string which = polyline_name(polyline.id);
        if (!ids.insert(polyline.id).second) return refuse(which + " appears twice");
        if (points.size() < 2) return refuse(which + " has fewer than 2 vertices");
        if (polyline.closed && points.size() < 3) return refuse(which + " is closed but has fewer than 3 vertices");
        if (!polyline.closed && points.front() == points.back()) {
            return refuse(which + " is open but ends where it starts: it would read back as closed");
        }
        const size_t row_count = points.size() + (polyline.closed ? 1 : 0);
        for (size_t row = 0; row < row_count; ++row) {
            const Point& point = points[row % points.size()];
            if (!point.allFinite()) return refuse(which + " has a coordinate that is not finite");
            append_integer(out, polyline.id);
            for (int axis = 0; axis < kDims; ++axis) {
                out += ',';
                append_number(out, point[axis]);
            }
            out += '\n';
        }
    }
    return out;
}

template Result<std::vector<Polyline2>> parse_polyline_table<Polyline2>(std::string_view, std::string_view);
template Result<std::vector<Polyline3>> parse_polyline_table<Polyline3>(std::string_view, std::string_view);
template Result<std::string> format_polyline_table<Polyline2>(std::span<const Polyline2>);
template Result<std::string> format_polyline_table<Polyline3>(std::span<const Polyline3>);

}  // namespace contour::io::detail
