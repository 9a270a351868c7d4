#include "contour/testdata/claudius.hpp"

#include "contour/atomic_file.hpp"
#include "plane_geometry.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

namespace contour::testdata {
namespace {

constexpr std::string_view kSectionHeader = "X;Y;Z;Strati;Cutoff";
constexpr std::string_view kDipsHeader = "X;Y;Z;OrientX;OrientY;OrientZ;Cutoff";

Status error_at(std::string_view name, size_t line, const std::string& problem)
{
    std::string message(name);
    message += ':';
    message += std::to_string(line);
    message += ": ";
    message += problem;
    return Status::error(Errc::parse, std::move(message));
}

// The numbers of every data row, after checking the header. Rows with the
// wrong number of fields, or fields that are not finite numbers, are errors.
Result<std::vector<std::vector<double>>> read_rows(std::string_view text, std::string_view name,
                                                   std::string_view header)
{
    std::vector<std::vector<double>> rows;
    size_t line = 0;
    while (!text.empty()) {
        const size_t end = std::min(text.find('\n'), text.size());
        std::string_view row = text.substr(0, end);
        text.remove_prefix(std::min(end + 1, text.size()));
        ++line;
        if (row.ends_with('\r')) row.remove_suffix(1);
        if (line == 1) {
            if (row != header) return error_at(name, line, "header must be '" + std::string(header) + "'");
            continue;
        }
        if (row.empty()) continue;
        std::vector<double>& values = rows.emplace_back();
        while (true) {
            const size_t semicolon = std::min(row.find(';'), row.size());
            double value = 0.0;
            const auto [stop, ec] = std::from_chars(row.data(), row.data() + semicolon, value);
            if (ec != std::errc() || stop != row.data() + semicolon || !std::isfinite(value)) {
                return error_at(name, line, "field " + std::to_string(values.size() + 1) + " is not a finite number");
            }
            values.push_back(value);
            if (semicolon == row.size()) break;
            row.remove_prefix(semicolon + 1);
        }
        const size_t expected = static_cast<size_t>(std::count(header.begin(), header.end(), ';')) + 1;
        if (values.size() != expected) {
            return error_at(name, line,
                            "expected " + std::to_string(expected) + " fields, got " + std::to_string(values.size()));
        }
    }
    if (line == 0) return error_at(name, 1, "header must be '" + std::string(header) + "'");
    return rows;
}

std::string shortest(double value)
{
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
}

}  // namespace

Status parse_claudius_section(std::string_view text, std::string_view name, ReferenceSet& set)
{
    CT_ASSIGN_OR_RETURN(const auto rows, read_rows(text, name, kSectionHeader));
    if (rows.size() < 2) return Status::error(Errc::parse, std::string(name) + ": fewer than 2 picks");

    // The section's horizontal direction: the principal axis of the picks' X, Y.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& row : rows) mean += Eigen::Vector2d(row[0], row[1]);
    mean /= static_cast<double>(rows.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const auto& row : rows) {
        const Eigen::Vector2d d = Eigen::Vector2d(row[0], row[1]) - mean;
        scatter += d * d.transpose();
    }
    Eigen::Vector2d along = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1);
    const int major_axis = std::abs(along.x()) >= std::abs(along.y()) ? 0 : 1;
    if (along[major_axis] < 0) along = -along;  // a fixed sense: the larger component positive
    const Vec3 direction(along.x(), along.y(), 0.0);
    const Vec3 normal(-along.y(), along.x(), 0.0);  // horizontal: the section is vertical
    const Vec3 origin(mean.x(), mean.y(), 0.0);

    std::map<double, std::vector<Vec3>> horizons;  // by Strati
    for (const auto& row : rows) horizons[row[3]].emplace_back(row[0], row[1], row[2]);

    int32_t section = 0;
    for (const int32_t index : set.plane_index) section = std::max(section, index + 1);
    const std::string stem = std::filesystem::path(name).stem().string();
    for (auto& [strati, points] : horizons) {
        if (points.size() < 2) {
            return Status::error(
                Errc::parse, std::string(name) + ": horizon Strati " + shortest(strati) + " has fewer than 2 picks");
        }
        std::stable_sort(points.begin(), points.end(), [&](const Vec3& a, const Vec3& b) {
            return (a - origin).dot(direction) < (b - origin).dot(direction);
        });
        std::vector<Vec3> up;
        for (size_t j = 0; j + 1 < points.size(); ++j) {
            const Vec3 left = detail::left_perpendicular(normal, points[j], points[j + 1]);
            if (left.z() == 0.0) {
                return Status::error(Errc::parse, std::string(name) + ": horizon Strati " + shortest(strati) +
                                                      " has a vertical or zero-length step");
            }
            up.push_back(left.z() > 0.0 ? left : Vec3(-left));
        }
        Polyline3& polyline = set.polylines.emplace_back();
        polyline.id = static_cast<int64_t>(set.polylines.size()) - 1;
        polyline.points = std::move(points);
        set.outward_in_plane.push_back(std::move(up));
        set.plane_normal.push_back(normal);
        set.plane_index.push_back(section);
        set.description.push_back(stem + " Strati " + shortest(strati));
        set.horizon_value.push_back(strati);
    }
    return Status::success();
}

Status parse_claudius_dips(std::string_view text, std::string_view name, ReferenceSet& set)
{
    CT_ASSIGN_OR_RETURN(const auto rows, read_rows(text, name, kDipsHeader));
    for (size_t i = 0; i < rows.size(); ++i) {
        const Vec3 gradient(rows[i][3], rows[i][4], rows[i][5]);
        if (gradient.norm() == 0.0) return Status::error(Errc::parse, std::string(name) + ": a zero orientation");
        // The file's vectors are the gradient of Strati, which grows downward with age.
        set.orientations.push_back({Vec3(rows[i][0], rows[i][1], rows[i][2]), -gradient.normalized()});
    }
    return Status::success();
}

Result<ReferenceSet> load_claudius(const std::string& directory)
{
    std::vector<std::filesystem::path> sections;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
        const std::string file = entry.path().filename().string();
        if (file.starts_with("claudius-") && file.ends_with("Section.csv")) sections.push_back(entry.path());
    }
    if (ec) return Status::error(Errc::io, "cannot list " + directory + ": " + ec.message());
    if (sections.empty()) return Status::error(Errc::io, "no claudius-*Section.csv in " + directory);
    std::sort(sections.begin(), sections.end());

    ReferenceSet set;
    set.name = "claudius";
    for (const auto& path : sections) {
        CT_ASSIGN_OR_RETURN(const std::string text, read_file(path.string()));
        CT_RETURN_IF_ERROR(parse_claudius_section(text, path.string(), set));
    }
    const std::string dips = (std::filesystem::path(directory) / "claudius-Dips.csv").string();
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(dips));
    CT_RETURN_IF_ERROR(parse_claudius_dips(text, dips, set));
    return set;
}

}  // namespace contour::testdata
