#include "contour/io/polyline_csv.hpp"

#include "contour/atomic_file.hpp"
#include "contour/io/csv_limits.hpp"
#include "polyline_table.hpp"

namespace contour::io {

Result<std::vector<Polyline3>> read_polylines_csv(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path, kMaxCsvBytes));
    return parse_polylines_csv(text, path);
}

Result<std::vector<Polyline3>> parse_polylines_csv(std::string_view text, std::string_view display_name)
{
    return detail::parse_polyline_table<Polyline3>(text, display_name);
}

Result<std::string> format_polylines_csv(std::span<const Polyline3> polylines)
{
    return detail::format_polyline_table(polylines);
}

Status write_polylines_csv(const std::string& path, std::span<const Polyline3> polylines)
{
    CT_ASSIGN_OR_RETURN(const std::string text, format_polylines_csv(polylines));
    return write_file_atomically(path, std::string_view(text));
}

}  // namespace contour::io
