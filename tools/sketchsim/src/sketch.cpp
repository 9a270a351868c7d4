// The simulated-sketch generator (see sketch.hpp).
#include "contour/sketchsim/sketch.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <stdexcept>

namespace contour::sketchsim {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double a, double b)
{
    return std::uniform_real_distribution<double>(a, b)(rng);
}
int uniform_int(Rng& rng, int a, int b)
{
    return std::uniform_int_distribution<int>(a, b)(rng);
}

// Everything drawn on the page, in page pixels, before the photograph.
struct Page {
    cv::Mat ink;       // CV_8U coverage of strokes, 0..255 (anti-aliased)
    cv::Mat keep_out;  // where nothing else may be placed (lines and labels, widened)
    std::vector<Polyline2> lines;
    std::vector<std::pair<std::string, cv::Rect2d>> labels;
    int thickness = 3;
    double s = 1000;  // the shorter side
};

std::vector<cv::Point> to_cv(const std::vector<Vec2>& pts)
{
    // 4 fractional bits: sub-pixel placement, as a hand does not draw on a grid.
    std::vector<cv::Point> out;
    for (const Vec2& p : pts)
        out.emplace_back(static_cast<int>(std::lround(p.x() * 16)), static_cast<int>(std::lround(p.y() * 16)));
    return out;
}

void draw_line(Page& page, std::vector<Vec2> pts, bool closed, LineKind kind)
{
    const std::vector<cv::Point> cv_pts = to_cv(pts);
    cv::polylines(page.ink, cv_pts, closed, cv::Scalar(255), page.thickness, cv::LINE_AA, 4);
    cv::polylines(page.keep_out, cv_pts, closed, cv::Scalar(255), page.thickness + static_cast<int>(0.03 * page.s),
                  cv::LINE_8, 4);
    Polyline2 line;
    line.id = static_cast<int64_t>(page.lines.size());
    line.points = std::move(pts);
    line.closed = closed;
    line.kind = kind;
    page.lines.push_back(std::move(line));
}

bool free_at(const Page& page, const cv::Rect& r)
{
    const cv::Rect inside = r & cv::Rect(0, 0, page.ink.cols, page.ink.rows);
    return inside == r && cv::countNonZero(page.keep_out(r)) == 0;
}

// A wavy hand-drawn curve from a to b.
std::vector<Vec2> wavy(Rng& rng, const Vec2& a, const Vec2& b, double amplitude)
{
    const Vec2 d = b - a;
    const Vec2 n(-d.y(), d.x());
    const double len = d.norm();
    const int steps = std::max(8, static_cast<int>(len / 6.0));
    const double f1 = uniform(rng, 0.5, 1.5), f2 = uniform(rng, 1.5, 3.0), ph = uniform(rng, 0, 6.28);
    const double a1 = uniform(rng, -1, 1) * amplitude, a2 = uniform(rng, -0.3, 0.3) * amplitude;
    std::vector<Vec2> pts;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        const double envelope = std::sin(M_PI * t);  // ends stay where they are
        const double off = envelope * (a1 * std::sin(M_PI * f1 * t + ph) + a2 * std::sin(2 * M_PI * f2 * t));
        pts.push_back(a + t * d + off / len * n);
    }
    return pts;
}

// A drift face: vertical walls, an arched back, a flat floor; contacts run
// from wall to wall and so meet the outline at junctions.
void draw_face(Rng& rng, Page& page, double cx, double cy, double half_w, double wall_h)
{
    const double floor_y = cy + wall_h / 2, spring_y = cy - wall_h / 2;
    const double arch_h = half_w * uniform(rng, 0.35, 0.6);
    std::vector<Vec2> outline;
    outline.emplace_back(cx - half_w, floor_y);
    for (int i = 0; i <= 4; ++i) outline.emplace_back(cx - half_w, floor_y - (floor_y - spring_y) * i / 4.0);
    for (int i = 1; i < 24; ++i) {
        const double a = M_PI - M_PI * i / 24.0;
        outline.emplace_back(cx + half_w * std::cos(a), spring_y - arch_h * std::sin(a));
    }
    for (int i = 0; i <= 4; ++i) outline.emplace_back(cx + half_w, spring_y + (floor_y - spring_y) * i / 4.0);
    outline.erase(outline.begin());  // the floor's left corner is the first wall point
    draw_line(page, outline, true, LineKind::drift_outline);
    const int contacts = uniform_int(rng, 1, 3);
    for (int k = 0; k < contacts; ++k) {
        const double t = (k + uniform(rng, 0.25, 0.75)) / contacts;
        const double y0 = spring_y + (floor_y - spring_y) * t;
        const double y1 =
            std::clamp(y0 + uniform(rng, -0.25, 0.25) * wall_h, spring_y + 0.05 * wall_h, floor_y - 0.05 * wall_h);
        draw_line(page, wavy(rng, {cx - half_w, y0}, {cx + half_w, y1}, 0.08 * half_w), false, LineKind::contact);
    }
}

void draw_free_contact(Rng& rng, Page& page)
{
    for (int attempt = 0; attempt < 30; ++attempt) {
        const Vec2 a(uniform(rng, 0.05, 0.95) * page.ink.cols, uniform(rng, 0.05, 0.95) * page.ink.rows);
        const double angle = uniform(rng, 0, M_PI), len = uniform(rng, 0.2, 0.45) * page.s;
        const Vec2 b = a + len * Vec2(std::cos(angle), std::sin(angle));
        const cv::Rect box =
            cv::Rect(cv::Point(static_cast<int>(std::min(a.x(), b.x())), static_cast<int>(std::min(a.y(), b.y()))),
                     cv::Point(static_cast<int>(std::max(a.x(), b.x())), static_cast<int>(std::max(a.y(), b.y())))) +
            cv::Size(1, 1);
        const int pad = static_cast<int>(0.05 * page.s);
        const cv::Rect padded(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad);
        if (!free_at(page, padded)) continue;
        draw_line(page, wavy(rng, a, b, 0.06 * len), false, LineKind::contact);
        return;
    }
}

void draw_hatching(Rng& rng, Page& page)
{
    const double len = uniform(rng, 0.065, 0.09) * page.s, gap = uniform(rng, 0.022, 0.03) * page.s;
    const int count = uniform_int(rng, 4, 7);
    const double angle = uniform(rng, 0.6, 1.0);
    const Vec2 dir(std::cos(angle), -std::sin(angle)), step(gap, 0.0);
    for (int attempt = 0; attempt < 40; ++attempt) {
        const Vec2 o(uniform(rng, 0.05, 0.8) * page.ink.cols, uniform(rng, 0.15, 0.9) * page.ink.rows);
        const Vec2 far = o + (count - 1) * step + len * dir;
        const int pad = static_cast<int>(0.03 * page.s);
        const cv::Rect box(static_cast<int>(o.x()) - pad, static_cast<int>(far.y()) - pad,
                           static_cast<int>(far.x() - o.x()) + 2 * pad, static_cast<int>(o.y() - far.y()) + 2 * pad);
        if (!free_at(page, box)) continue;
        for (int k = 0; k < count; ++k) {
            const Vec2 a = o + k * step;
            draw_line(page, {a, a + len * dir}, false, LineKind::hatching);
        }
        return;
    }
}

bool place_label(Rng& rng, Page& page, const std::string& text, double height, cv::Point* at = nullptr)
{
    static const int kFonts[] = {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_PLAIN,
                                 cv::FONT_HERSHEY_SCRIPT_SIMPLEX, cv::FONT_HERSHEY_COMPLEX};
    const int font = kFonts[uniform_int(rng, 0, 4)];
    // Legible: a geologist writes labels to be read, not as blots.
    const int thickness = std::clamp(static_cast<int>(std::lround(height / 8.0)), 1, page.thickness);
    const double scale = cv::getFontScaleFromHeight(font, static_cast<int>(height), thickness);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
    const int pad = thickness + static_cast<int>(0.01 * page.s);
    for (int attempt = 0; attempt < 60; ++attempt) {
        cv::Point origin = at != nullptr
                               ? *at
                               : cv::Point(uniform_int(rng, pad, page.ink.cols - size.width - pad),
                                           uniform_int(rng, size.height + pad, page.ink.rows - baseline - pad));
        const cv::Rect box(origin.x - pad, origin.y - size.height - pad, size.width + 2 * pad,
                           size.height + baseline + 2 * pad);
        if (!free_at(page, box)) {
            if (at != nullptr) return false;
            continue;
        }
        cv::putText(page.ink, text, origin, font, scale, cv::Scalar(255), thickness, cv::LINE_AA);
        cv::rectangle(page.keep_out, box, cv::Scalar(255), cv::FILLED);
        page.labels.emplace_back(text, cv::Rect2d(origin.x - thickness, origin.y - size.height - thickness,
                                                  size.width + 2 * thickness, size.height + baseline + 2 * thickness));
        return true;
    }
    return false;
}

void draw_scale_bar(Rng& rng, Page& page)
{
    const double len = uniform(rng, 0.15, 0.25) * page.s, tick = uniform(rng, 0.03, 0.04) * page.s;
    const int ticks = uniform_int(rng, 3, 5);
    for (int attempt = 0; attempt < 40; ++attempt) {
        const Vec2 o(uniform(rng, 0.05, 0.7) * page.ink.cols, uniform(rng, 0.8, 0.93) * page.ink.rows);
        const int pad = static_cast<int>(0.02 * page.s);
        const cv::Rect box(static_cast<int>(o.x()) - pad, static_cast<int>(o.y() - tick) - pad,
                           static_cast<int>(len) + 2 * pad, static_cast<int>(tick) + 2 * pad);
        if (!free_at(page, box)) continue;
        draw_line(page, {o, o + Vec2(len, 0)}, false, LineKind::scale_bar);
        for (int k = 0; k < ticks; ++k) {
            const Vec2 a = o + Vec2(len * k / (ticks - 1), 0);
            draw_line(page, {a, a - Vec2(0, tick)}, false, LineKind::scale_bar);
        }
        const double text_h = 0.018 * page.s;
        cv::Point at(static_cast<int>(o.x() + len + 0.02 * page.s), static_cast<int>(o.y()));
        place_label(rng, page, uniform_int(rng, 0, 1) ? "5 m" : "10m", text_h, &at);
        return;
    }
}

void draw_specks_and_smudges(Rng& rng, Page& page, const SketchOptions& o, cv::Mat& dirt)
{
    for (int k = 0; k < o.specks; ++k) {
        const int r = std::max(1, static_cast<int>(uniform(rng, 0.0008, 0.0025) * page.s));
        for (int attempt = 0; attempt < 20; ++attempt) {
            const cv::Point c(uniform_int(rng, 4 * r, page.ink.cols - 4 * r),
                              uniform_int(rng, 4 * r, page.ink.rows - 4 * r));
            if (!free_at(page, cv::Rect(c.x - 3 * r, c.y - 3 * r, 6 * r, 6 * r))) continue;
            cv::circle(dirt, c, r, cv::Scalar(uniform(rng, 150, 230)), cv::FILLED, cv::LINE_AA);
            break;
        }
    }
    for (int k = 0; k < o.smudges; ++k) {
        const int r = static_cast<int>(uniform(rng, 0.025, 0.05) * page.s);
        for (int attempt = 0; attempt < 30; ++attempt) {
            const cv::Point c(uniform_int(rng, 2 * r, page.ink.cols - 2 * r),
                              uniform_int(rng, 2 * r, page.ink.rows - 2 * r));
            if (!free_at(page, cv::Rect(c.x - 2 * r, c.y - 2 * r, 4 * r, 4 * r))) continue;
            cv::Mat blob = cv::Mat::zeros(dirt.size(), CV_8U);
            cv::ellipse(blob, c, cv::Size(r, static_cast<int>(r * uniform(rng, 0.4, 0.9))), uniform(rng, 0, 180), 0,
                        360, cv::Scalar(uniform(rng, 120, 200)), cv::FILLED);
            cv::GaussianBlur(blob, blob, cv::Size(), r * 0.3);
            cv::max(dirt, blob, dirt);
            cv::rectangle(page.keep_out, cv::Rect(c.x - 2 * r, c.y - 2 * r, 4 * r, 4 * r), cv::Scalar(255), cv::FILLED);
            break;
        }
    }
}

Vec2 apply(const cv::Matx33d& h, const Vec2& p)
{
    const cv::Vec3d q = h * cv::Vec3d(p.x(), p.y(), 1.0);
    return {q[0] / q[2], q[1] / q[2]};
}

Page blank_page(const SketchOptions& o)
{
    Page page;
    page.s = std::min(o.width, o.height);
    page.thickness = std::max(2, static_cast<int>(std::lround(page.s * (o.pencil ? 0.0019 : 0.0027))));
    page.ink = cv::Mat::zeros(o.height, o.width, CV_8U);
    page.keep_out = cv::Mat::zeros(o.height, o.width, CV_8U);
    return page;
}

SimulatedSketch photograph(Rng& rng, Page& page, const SketchOptions& o);

}  // namespace

SketchOptions varied_sketch_options(uint64_t seed, int32_t width, int32_t height)
{
    Rng rng(seed * 0x9E3779B97F4A7C15ull + 17);
    SketchOptions o;
    o.seed = seed;
    o.width = width;
    o.height = height;
    o.pencil = uniform(rng, 0, 1) < 0.4;
    o.squared_paper = uniform(rng, 0, 1) < 0.5;
    o.perspective = uniform(rng, 0, 1) < 0.6 ? uniform(rng, 0.01, 0.07) : 0.0;
    o.light_falloff = uniform(rng, 0.0, 0.55);
    o.shadow = uniform(rng, 0, 1) < 0.4 ? uniform(rng, 0.15, 0.4) : 0.0;
    o.blur_sigma = uniform(rng, 0.4, 1.2);
    o.noise_sigma = uniform(rng, 2.0, 7.0);
    o.jpeg_quality = uniform(rng, 0, 1) < 0.8 ? uniform_int(rng, 60, 92) : 0;
    o.labels = uniform_int(rng, 2, 4);
    o.specks = uniform_int(rng, 5, 30);
    o.smudges = uniform_int(rng, 0, 2);
    o.hatching = uniform(rng, 0, 1) < 0.7;
    o.scale_bar = uniform(rng, 0, 1) < 0.7;
    o.face_outline = uniform(rng, 0, 1) < 0.8;
    return o;
}

SimulatedSketch generate_sketch(const SketchOptions& o)
{
    if (o.width < 64 || o.height < 64) throw std::invalid_argument("sketchsim: a page needs at least 64 x 64 pixels");
    Rng rng(o.seed);
    Page page = blank_page(o);

    if (o.face_outline) {
        const double half_w = uniform(rng, 0.18, 0.26) * o.width, wall_h = uniform(rng, 0.3, 0.4) * o.height;
        draw_face(rng, page, o.width * uniform(rng, 0.4, 0.6), o.height * uniform(rng, 0.45, 0.55), half_w, wall_h);
    }
    const int free_contacts = uniform_int(rng, o.face_outline ? 0 : 2, o.face_outline ? 2 : 4);
    for (int k = 0; k < free_contacts; ++k) draw_free_contact(rng, page);
    if (o.hatching) draw_hatching(rng, page);
    if (o.scale_bar) draw_scale_bar(rng, page);
    return photograph(rng, page, o);
}

Result<SimulatedSketch> render_given_lines(std::span<const Polyline2> lines, const SketchOptions& o)
{
    if (o.width < 64 || o.height < 64)
        return Status::error(Errc::invalid_argument, "sketchsim: a page needs at least 64 x 64 pixels");
    for (const Polyline2& line : lines) {
        if (line.points.size() < 2)
            return Status::error(Errc::invalid_argument,
                                 "sketchsim: line " + std::to_string(line.id) + " has fewer than two points");
        for (const Vec2& p : line.points)
            if (!p.allFinite() || std::abs(p.x()) > kMaxImageSide || std::abs(p.y()) > kMaxImageSide)
                return Status::error(Errc::invalid_argument,
                                     "sketchsim: line " + std::to_string(line.id) + " has a point off any page");
    }
    try {
        Rng rng(o.seed);
        // Paper texture and noise come from OpenCV's thread RNG: seed it too, so a seed is a photo.
        cv::theRNG() = cv::RNG(o.seed);
        Page page = blank_page(o);
        for (const Polyline2& line : lines) draw_line(page, line.points, line.closed, line.kind);
        SimulatedSketch sketch = photograph(rng, page, o);
        // The given ids, not the drawing order.
        for (size_t k = 0; k < lines.size(); ++k) sketch.lines[k].id = lines[k].id;
        return sketch;
    } catch (const std::exception& e) {  // OpenCV reports by throwing; the caller gets a Status
        return Status::error(Errc::internal, std::string("sketchsim: ") + e.what());
    }
}

namespace {

// Labels, dirt, then the page on paper and photographed.
SimulatedSketch photograph(Rng& rng, Page& page, const SketchOptions& o)
{
    static const char* const kLabels[] = {"Qtz-Py", "HW 35/047", "FW",       "Ore",      "Sh 12",
                                          "Bx",     "Po+Cpy",    "Qtz-Carb", "FW 40/052"};
    for (int k = 0; k < o.labels; ++k)
        place_label(rng, page, kLabels[uniform_int(rng, 0, 8)], uniform(rng, 0.016, 0.026) * page.s);
    cv::Mat dirt = cv::Mat::zeros(o.height, o.width, CV_8U);
    draw_specks_and_smudges(rng, page, o, dirt);

    // The page: off-white paper with texture, the grid, graphite or ink.
    cv::Mat paper(o.height, o.width, CV_32FC3,
                  cv::Scalar(uniform(rng, 225, 240), uniform(rng, 232, 242), uniform(rng, 236, 248)));
    cv::Mat texture(o.height / 4 + 1, o.width / 4 + 1, CV_32F);
    cv::randn(texture, 0.0, 6.0);
    cv::resize(texture, texture, paper.size(), 0, 0, cv::INTER_CUBIC);
    {
        std::vector<cv::Mat> ch;
        cv::split(paper, ch);
        for (cv::Mat& c : ch) c += texture;
        cv::merge(ch, paper);
    }
    if (o.squared_paper) {
        const int step = static_cast<int>(page.s / uniform(rng, 24, 36));
        const cv::Scalar grid(uniform(rng, 215, 230), uniform(rng, 200, 212), uniform(rng, 180, 195));
        for (int x = step / 2; x < o.width; x += step) cv::line(paper, {x, 0}, {x, o.height - 1}, grid, 1, cv::LINE_AA);
        for (int y = step / 2; y < o.height; y += step) cv::line(paper, {0, y}, {o.width - 1, y}, grid, 1, cv::LINE_AA);
    }
    cv::Mat coverage;
    page.ink.convertTo(coverage, CV_32F, 1.0 / 255.0);
    const cv::Scalar ink_colour = o.pencil
                                      ? cv::Scalar::all(uniform(rng, 95, 125))
                                      : cv::Scalar(uniform(rng, 40, 90), uniform(rng, 20, 40), uniform(rng, 15, 35));
    if (o.pencil) {  // graphite is grainy: coverage varies from grain to grain
        cv::Mat grain(o.height, o.width, CV_32F);
        cv::randu(grain, 0.75, 1.0);
        coverage = coverage.mul(grain);
    }
    cv::Mat dirt_f;
    dirt.convertTo(dirt_f, CV_32F, 1.0 / 255.0);
    cv::Mat drawn(paper.size(), CV_32FC3);
    for (int y = 0; y < o.height; ++y) {
        const cv::Vec3f* pp = paper.ptr<cv::Vec3f>(y);
        const float* cp = coverage.ptr<float>(y);
        const float* dp = dirt_f.ptr<float>(y);
        cv::Vec3f* out = drawn.ptr<cv::Vec3f>(y);
        for (int x = 0; x < o.width; ++x) {
            cv::Vec3f v =
                pp[x] * (1.0f - cp[x]) + cv::Vec3f(static_cast<float>(ink_colour[0]), static_cast<float>(ink_colour[1]),
                                                   static_cast<float>(ink_colour[2])) *
                                             cp[x];
            out[x] = v * (1.0f - 0.75f * dp[x]);
        }
    }

    // The photograph: the page somewhere in the frame, on a dark table.
    std::array<Vec2, 4> corners = {Vec2(0, 0), Vec2(o.width - 1, 0), Vec2(o.width - 1, o.height - 1),
                                   Vec2(0, o.height - 1)};
    if (o.perspective > 0) {
        const double inset = 0.04;
        for (size_t k = 0; k < 4; ++k) {
            const Vec2 towards = Vec2(o.width / 2.0, o.height / 2.0) - corners[k];
            corners[k] += inset * towards * 2.0 + Vec2(uniform(rng, -1, 1) * o.perspective * o.width,
                                                       uniform(rng, -1, 1) * o.perspective * o.height) *
                                                      0.5;
            corners[k].x() = std::clamp(corners[k].x(), 1.0, o.width - 2.0);
            corners[k].y() = std::clamp(corners[k].y(), 1.0, o.height - 2.0);
        }
    }
    const cv::Point2f from[4] = {
        {0.f, 0.f}, {o.width - 1.f, 0.f}, {o.width - 1.f, o.height - 1.f}, {0.f, o.height - 1.f}};
    cv::Point2f to[4];
    for (size_t k = 0; k < 4; ++k)
        to[k] = cv::Point2f(static_cast<float>(corners[k].x()), static_cast<float>(corners[k].y()));
    const cv::Matx33d h = cv::getPerspectiveTransform(from, to);
    cv::Mat photo(o.height, o.width, CV_32FC3);
    cv::Mat table(o.height, o.width, CV_32FC3, cv::Scalar(45, 55, 65));
    cv::Mat table_noise(o.height, o.width, CV_32FC3);
    cv::randn(table_noise, cv::Scalar::all(0), cv::Scalar::all(10));
    table += table_noise;
    table.copyTo(photo);
    // A page that fills the frame has no table at its edges.
    cv::warpPerspective(drawn, photo, h, photo.size(), cv::INTER_LINEAR,
                        o.perspective > 0 ? cv::BORDER_TRANSPARENT : cv::BORDER_REPLICATE);

    // Cap-lamp light: bright where the lamp points, falling off around; a shadow.
    cv::Mat light(o.height, o.width, CV_32F);
    const Vec2 spot(uniform(rng, 0.2, 0.8) * o.width, uniform(rng, 0.2, 0.8) * o.height);
    const double diag = std::hypot(o.width, o.height);
    const double shadow_angle = uniform(rng, 0, 2 * M_PI), shadow_at = uniform(rng, -0.2, 0.3) * diag;
    const Vec2 shadow_dir(std::cos(shadow_angle), std::sin(shadow_angle));
    const Vec2 centre(o.width / 2.0, o.height / 2.0);
    for (int y = 0; y < o.height; ++y) {
        float* lp = light.ptr<float>(y);
        for (int x = 0; x < o.width; ++x) {
            const double r = (Vec2(x, y) - spot).norm() / diag;
            double v = 1.0 - o.light_falloff * std::min(1.0, 2.0 * r * r + r);
            const double side = (Vec2(x, y) - centre).dot(shadow_dir) - shadow_at;
            v *= 1.0 - o.shadow / (1.0 + std::exp(-side / (0.02 * diag)));
            lp[x] = static_cast<float>(v);
        }
    }
    {
        std::vector<cv::Mat> ch;
        cv::split(photo, ch);
        for (cv::Mat& c : ch) c = c.mul(light);
        cv::merge(ch, photo);
    }
    if (o.blur_sigma > 0) cv::GaussianBlur(photo, photo, cv::Size(), o.blur_sigma);
    if (o.noise_sigma > 0) {
        cv::Mat noise(photo.size(), CV_32FC3);
        cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(o.noise_sigma));
        photo += noise;
    }
    cv::Mat photo8;
    photo.convertTo(photo8, CV_8UC3);

    SimulatedSketch sketch;
    if (o.jpeg_quality > 0) {
        cv::imencode(".jpg", photo8, sketch.encoded, {cv::IMWRITE_JPEG_QUALITY, o.jpeg_quality});
        photo8 = cv::imdecode(sketch.encoded, cv::IMREAD_COLOR);
    } else {
        cv::imencode(".png", photo8, sketch.encoded);
    }
    auto image = Image::allocate(o.width, o.height, PixelFormat::bgr8);
    if (!image.ok()) throw std::runtime_error(image.status().to_string());
    sketch.photo = std::move(*image);
    for (int y = 0; y < o.height; ++y)
        std::memcpy(sketch.photo.row(y), photo8.ptr(y), static_cast<size_t>(o.width) * 3);

    for (Polyline2 line : page.lines) {
        for (Vec2& p : line.points) p = apply(h, p);
        sketch.lines.push_back(std::move(line));
    }
    for (const auto& [text, r] : page.labels) {
        LabelBox box;
        box.text = text;
        box.corners = {apply(h, {r.x, r.y}), apply(h, {r.x + r.width, r.y}), apply(h, {r.x + r.width, r.y + r.height}),
                       apply(h, {r.x, r.y + r.height})};
        sketch.labels.push_back(box);
    }
    sketch.page_corners = corners;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) sketch.page_to_photo(r, c) = h(r, c);
    sketch.stroke_width = page.thickness;
    return sketch;
}

}  // namespace

}  // namespace contour::sketchsim
