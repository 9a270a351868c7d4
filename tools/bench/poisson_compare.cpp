// The route a user would otherwise take from the same polylines to a surface (issue 8, item 3):
// their vertices as a point cloud, PCA normals from the k nearest neighbours, orientation by a
// minimum spanning tree (Hoppe et al.), and Poisson surface reconstruction, all from CGAL 5.5
// (Debian's libcgal-dev). Prints JSON for report.py: orientation accuracy against the true
// outward normals, the surface's error against the true surface (synthetic_cases.hpp, the same
// measure as table1), and the time of each step.
//
//   poisson_compare [--cases NAME,NAME...]
//
// CGAL reports failures by exceptions: they are caught here, at the only place CGAL is called,
// and turned into a Status. Points go to CGAL relative to the data's centre, so the mine grid's
// large coordinates cost no precision.
#include "synthetic_cases.hpp"
#include "contour/freed_memory.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/poisson_surface_reconstruction.h>
#include <CGAL/property_map.h>
#include <CGAL/version_macros.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

namespace contour::bench {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using PointNormalIndex = std::tuple<Point, Vector, size_t>;  // the index of the vertex in the case
using PointMap = CGAL::Nth_of_tuple_property_map<0, PointNormalIndex>;
using NormalMap = CGAL::Nth_of_tuple_property_map<1, PointNormalIndex>;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// CGAL's own examples use 18 neighbours for the PCA and the orientation, 6 for the spacing.
constexpr unsigned pca_neighbours = 18;
constexpr unsigned spacing_neighbours = 6;

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Reconstruction {
    std::vector<Vec3> normals;  // per vertex of the case, flattened line by line, after orientation
    size_t unoriented = 0;      // points the spanning tree did not reach (left out of the Poisson)
    Mesh mesh;
    double pca_seconds = 0;
    double orient_seconds = 0;
    double poisson_seconds = 0;
};

Status reconstruct(const std::vector<Vec3>& points, const Vec3& centre, Reconstruction& out)
{
    try {
        std::vector<PointNormalIndex> cloud;
        cloud.reserve(points.size());
        for (size_t i = 0; i < points.size(); ++i) {
            const Vec3 p = points[i] - centre;
            cloud.emplace_back(Point(p.x(), p.y(), p.z()), Vector(0, 0, 0), i);
        }
        const auto parameters = CGAL::parameters::point_map(PointMap()).normal_map(NormalMap());

        auto start = std::chrono::steady_clock::now();
        CGAL::pca_estimate_normals<CGAL::Sequential_tag>(cloud, pca_neighbours, parameters);
        out.pca_seconds = seconds_since(start);

        start = std::chrono::steady_clock::now();
        const auto unoriented = CGAL::mst_orient_normals(cloud, pca_neighbours, parameters);
        out.orient_seconds = seconds_since(start);
        out.unoriented = static_cast<size_t>(std::distance(unoriented, cloud.end()));

        out.normals.assign(points.size(), Vec3::Zero());
        for (const PointNormalIndex& p : cloud) {
            const Vector& n = std::get<1>(p);
            out.normals[std::get<2>(p)] = Vec3(n.x(), n.y(), n.z());
        }
        // As CGAL's example does: the points without an orientation stay out of the surface.
        cloud.erase(unoriented, cloud.end());

        start = std::chrono::steady_clock::now();
        const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
            cloud, spacing_neighbours, CGAL::parameters::point_map(PointMap()));
        SurfaceMesh surface;
        const bool built = CGAL::poisson_surface_reconstruction_delaunay(cloud.begin(), cloud.end(), PointMap(),
                                                                        NormalMap(), surface, spacing);
        out.poisson_seconds = seconds_since(start);
        if (!built || surface.number_of_faces() == 0)
            return Status::error(Errc::numerical, "CGAL's Poisson reconstruction produced no surface");

        out.mesh.origin = centre;
        for (const auto v : surface.vertices()) {
            const Point& p = surface.point(v);
            out.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
        }
        for (const auto f : surface.faces()) {
            std::array<uint32_t, 3> triangle{};
            size_t corner = 0;
            for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
                if (corner == 3) return Status::error(Errc::unsupported, "CGAL returned a face of more than 3 sides");
                triangle[corner++] = static_cast<uint32_t>(v.idx());
            }
            out.mesh.triangles.push_back(triangle);
        }
        return Status::success();
    } catch (const std::exception& e) {
        return Status::error(Errc::internal, std::string("CGAL: ") + e.what());
    }
}

// A JSON string of one line: CGAL's messages span several lines and may quote.
std::string json_string(const std::string& text)
{
    std::string out = "\"";
    for (const char ch : text) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += static_cast<unsigned char>(ch) < 0x20 ? ' ' : ch;
    }
    return out + "\"";
}

Result<std::string> run_case(const std::string& name)
{
    CT_ASSIGN_OR_RETURN(const SyntheticCase c, make_synthetic_case(name));
    std::vector<Vec3> points;
    Eigen::AlignedBox3d box;
    for (const Polyline3& line : c.lines)
        for (const Vec3& p : line.points) {
            points.push_back(p);
            box.extend(p);
        }
    Reconstruction r;
    const Status status = reconstruct(points, box.center(), r);
    std::string json = "{\"name\": \"" + c.name + "\", \"points\": " + std::to_string(points.size());
    // The normals are oriented before the Poisson step can fail: report them either way.
    std::vector<std::vector<Vec3>> per_line;
    if (r.normals.size() == points.size()) {
        size_t next = 0;
        for (const Polyline3& line : c.lines) {
            per_line.emplace_back(r.normals.begin() + static_cast<std::ptrdiff_t>(next),
                                  r.normals.begin() + static_cast<std::ptrdiff_t>(next + line.points.size()));
            next += line.points.size();
        }
        json += ", \"unoriented\": " + std::to_string(r.unoriented);
        json += ", \"within_15_deg\": " + json_number(share_within(c, per_line, 15.0)) +
                ", \"outward\": " + json_number(share_within(c, per_line, 90.0));
    }
    if (!status.ok()) return json + ", \"failed\": " + json_string(status.message()) + "}";
    CT_ASSIGN_OR_RETURN(const TruthReference truth, TruthReference::create(c));
    CT_ASSIGN_OR_RETURN(const TruthError error, truth.error_of(r.mesh));
    json += ", \"rms_pct\": " + json_number(error.rms_percent) +
            ", \"hausdorff_pct\": " + json_number(error.hausdorff_percent);
    json += ", \"triangles\": " + std::to_string(r.mesh.triangles.size());
    json += ", \"pca_s\": " + json_number(r.pca_seconds) + ", \"orient_s\": " + json_number(r.orient_seconds) +
            ", \"poisson_s\": " + json_number(r.poisson_seconds) +
            ", \"total_s\": " + json_number(r.pca_seconds + r.orient_seconds + r.poisson_seconds) + "}";
    return json;
}

int run(int argc, char** argv)
{
    std::vector<std::string> names = synthetic_case_names();
    if (argc == 3 && std::string(argv[1]) == "--cases") {
        names = split_case_list(argv[2]);
    } else if (argc != 1) {
        std::fprintf(stderr, "usage: poisson_compare [--cases NAME,NAME...]\n");
        return 2;
    }
    const Result<std::string> cases = cases_json(names, "poisson_compare", run_case);
    if (!cases.ok()) {
        std::fprintf(stderr, "poisson_compare: %s\n", cases.status().to_string().c_str());
        return 1;
    }
    const std::string json = "{\"cgal\": \"" CGAL_VERSION_STR "\", \"cases\": " + *cases + "}\n";
    std::fputs(json.c_str(), stdout);
    return 0;
}

}  // namespace
}  // namespace contour::bench

int main(int argc, char** argv) { contour::keep_freed_memory(); return contour::bench::run(argc, argv); }
