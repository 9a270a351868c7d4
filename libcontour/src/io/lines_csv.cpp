#include "contour/io/lines_csv.hpp"

#include "contour/atomic_file.hpp"
#include "contour/io/csv_limits.hpp"
#include "polyline_table.hpp"

namespace contour::io {

Result<std::vector<Polyline2>> read_lines_csv(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path, kMaxCsvBytes));
    return parse_lines_csv(text, path);
}

Result<std::vector<Polyline2>> parse_lines_csv(std::string_view text, std::string_view display_name)
{
    return detail::parse_polyline_table<Polyline2>(text, display_name);
}

Result<std::string> format_lines_csv(std::span<const Polyline2> polylines)
{
    return detail::format_polyline_table(polylines);
}

Status write_lines_csv(const std::string& path, std::span<const Polyline2> polylines)
{
    CT_ASSIGN_OR_RETURN(const std::string text, format_lines_csv(polylines));
    return write_file_atomically(path, std::string_view(text));
}

}  // namespace contour::io
