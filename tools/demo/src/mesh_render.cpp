#include "contour/demo/mesh_render.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace contour::demo {
namespace {

// Camera axes: `right`, `up` on the screen, `towards` the viewer.
struct View {
    Eigen::Vector3d right, up, towards;
};

View view_from(double azimuth_deg, double elevation_deg)
{
    const double a = azimuth_deg * std::numbers::pi / 180.0, e = elevation_deg * std::numbers::pi / 180.0;
    // The direction from the model to the eye, azimuth clockwise from north.
    const Eigen::Vector3d towards(std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), std::sin(e));
    Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(towards);
    if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();  // straight down: east is right
    right.normalize();
    return {right, towards.cross(right).normalized(), towards};
}

struct Panel {
    int32_t x0, width, height;
};

void draw_view(const Mesh& mesh, const View& view, const Panel& panel, Image& image, std::vector<float>& depth)
{
    const auto n = mesh.vertices.size();
    std::vector<Eigen::Vector3d> eye(n);  // screen x, screen y, depth (larger = nearer)
    Eigen::Vector2d low = Eigen::Vector2d::Constant(INFINITY), high = -low;
    for (size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d& p = mesh.vertices[k];
        eye[k] = {p.dot(view.right), p.dot(view.up), p.dot(view.towards)};
        low = low.cwiseMin(eye[k].head<2>());
        high = high.cwiseMax(eye[k].head<2>());
    }
    const double scale = 0.9 * std::min(panel.width / (high.x() - low.x()), panel.height / (high.y() - low.y()));
    const Eigen::Vector2d mid = 0.5 * (low + high);
    for (Eigen::Vector3d& e : eye) {
        e.x() = panel.x0 + 0.5 * panel.width + (e.x() - mid.x()) * scale;
        e.y() = 0.5 * panel.height - (e.y() - mid.y()) * scale;
    }
    const Eigen::Vector3d light = (view.towards + 0.5 * view.up + 0.3 * view.right).normalized();
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = eye[t[0]];
        const Eigen::Vector3d& b = eye[t[1]];
        const Eigen::Vector3d& c = eye[t[2]];
        const Eigen::Vector3d normal =
            (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        if (normal.norm() == 0.0) continue;
        const double facing = normal.normalized().dot(view.towards);
        const double shade = 0.25 + 0.75 * std::abs(normal.normalized().dot(light));
        // Outside ore-orange; an inside seen through a hole blue, so holes show.
        const double colour[3] = {facing >= 0 ? 40.0 : 200.0, facing >= 0 ? 140.0 : 120.0, facing >= 0 ? 235.0 : 60.0};
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (area == 0.0) continue;
        const int x_from = std::max(panel.x0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
        const int x_to =
            std::min(panel.x0 + panel.width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
        const int y_from = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
        const int y_to = std::min(panel.height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
        for (int y = y_from; y <= y_to; ++y) {
            for (int x = x_from; x <= x_to; ++x) {
                // Barycentric weights of the pixel centre; inside when all share the area's sign.
                const double wa = ((b.x() - x) * (c.y() - y) - (b.y() - y) * (c.x() - x)) / area;
                const double wb = ((c.x() - x) * (a.y() - y) - (c.y() - y) * (a.x() - x)) / area;
                const double wc = 1.0 - wa - wb;
                if (wa < 0 || wb < 0 || wc < 0) continue;
                const auto z = static_cast<float>(wa * a.z() + wb * b.z() + wc * c.z());
                const size_t at = static_cast<size_t>(y) * static_cast<size_t>(image.width()) + static_cast<size_t>(x);
                if (z <= depth[at]) continue;
                depth[at] = z;
                uint8_t* px = image.row(y) + 3 * x;
                for (int ch = 0; ch < 3; ++ch)
                    px[ch] = static_cast<uint8_t>(std::clamp(colour[ch] * shade, 0.0, 255.0));
            }
        }
    }
}

}  // namespace

Result<Image> render_mesh(const Mesh& mesh, int32_t width, int32_t height)
{
    if (mesh.empty() || mesh.vertices.empty())
        return Status::error(Errc::invalid_argument, "render: the mesh is empty");
    if (width < 64 || height < 32 || width > kMaxImageSide || height > kMaxImageSide)
        return Status::error(Errc::invalid_argument, "render: image size out of range");
    for (const auto& t : mesh.triangles)
        for (const uint32_t v : t)
            if (v >= mesh.vertices.size())
                return Status::error(Errc::invalid_argument, "render: triangle index out of range");
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
    if (!(box.diagonal().norm() > 0.0) || !box.diagonal().allFinite())
        return Status::error(Errc::invalid_argument, "render: the mesh has no extent");
    CT_ASSIGN_OR_RETURN(Image image, Image::allocate(width, height, PixelFormat::bgr8));
    for (int32_t y = 0; y < height; ++y) {
        uint8_t* row = image.row(y);
        for (int32_t x = 0; x < 3 * width; ++x) row[x] = static_cast<uint8_t>(x % 3 == 0 ? 48 : 38);
    }
    std::vector<float> depth(static_cast<size_t>(width) * static_cast<size_t>(height),
                             -std::numeric_limits<float>::infinity());
    const int32_t half = width / 2;
    draw_view(mesh, view_from(0.0, 90.0), Panel{0, half, height}, image, depth);
    draw_view(mesh, view_from(135.0, 25.0), Panel{half, width - half, height}, image, depth);
    return image;
}

}  // namespace contour::demo
