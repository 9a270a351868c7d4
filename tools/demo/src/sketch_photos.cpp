#include "contour/demo/sketch_photos.hpp"

#include "contour/demo/sketch_json_writer.hpp"
#include "contour/sketchsim/sketch.hpp"
#include "contour/synth/noise.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <span>
#include <string>

namespace contour::demo {
namespace {

// A photo taken in a drift: a little perspective, a cap lamp, ink, JPEG.
sketchsim::SketchOptions photo_options(const SketchPhotoOptions& options, int64_t sketch_id)
{
    sketchsim::SketchOptions o;
    o.seed = options.seed * 1000003u + static_cast<uint64_t>(sketch_id);
    o.width = options.sketch.width;
    o.height = options.sketch.height;
    o.perspective = 0.03;
    o.light_falloff = 0.3;
    o.blur_sigma = 0.6;
    o.noise_sigma = 3.0;
    o.jpeg_quality = 85;
    o.labels = 2;
    o.specks = 8;
    o.smudges = 0;
    return o;
}

// Generated input, made afresh on every run: a plain write, without the fsyncs
// of write_file_atomically (three per sketch, hundreds of sketches).
Status write_generated_file(const std::string& path, std::span<const uint8_t> bytes)
{
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) return Status::error(Errc::io, "cannot create " + path);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    if (std::fclose(file) != 0 || !written) return Status::error(Errc::io, "cannot write " + path);
    return Status::success();
}

Status write_generated_file(const std::string& path, std::string_view text)
{
    return write_generated_file(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::string sketch_name(int64_t id)
{
    char name[32];
    std::snprintf(name, sizeof name, "sketch_%03lld", static_cast<long long>(id));
    return name;
}

}  // namespace

std::string format_page_corners(const std::array<Vec2, 4>& corners)
{
    std::string text = "x1,y1,x2,y2,x3,y3,x4,y4\n";
    for (size_t k = 0; k < 4; ++k) {
        char value[80];
        std::snprintf(value, sizeof value, "%s%.17g,%.17g", k == 0 ? "" : ",", corners[k].x(), corners[k].y());
        text += value;
    }
    return text + "\n";
}

Result<std::array<Vec2, 4>> parse_page_corners(std::string_view text, std::string_view display_name)
{
    const auto fail = [&](const char* what) {
        return Status::error(Errc::parse, std::string(display_name) + ": " + what);
    };
    const size_t header_end = text.find('\n');
    if (header_end == std::string_view::npos || text.substr(0, header_end) != "x1,y1,x2,y2,x3,y3,x4,y4")
        return fail("expected the header x1,y1,x2,y2,x3,y3,x4,y4");
    std::string_view rest = text.substr(header_end + 1);
    while (!rest.empty() && (rest.back() == '\n' || rest.back() == '\r')) rest.remove_suffix(1);
    std::array<double, 8> values{};
    const char* at = rest.data();
    const char* const end = rest.data() + rest.size();
    for (size_t k = 0; k < values.size(); ++k) {
        const auto [next, ec] = std::from_chars(at, end, values[k]);
        if (ec != std::errc() || !std::isfinite(values[k])) return fail("expected 8 numbers");
        at = next;
        if (k + 1 < values.size()) {
            if (at == end || *at != ',') return fail("expected 8 comma-separated numbers");
            ++at;
        }
    }
    if (at != end) return fail("trailing text after 8 numbers");
    return std::array<Vec2, 4>{Vec2(values[0], values[1]), Vec2(values[2], values[3]), Vec2(values[4], values[5]),
                               Vec2(values[6], values[7])};
}

Result<SketchPhotoSet> write_sketch_photos(const synth::Body& body, const std::string& dir,
                                           const SketchPhotoOptions& options)
{
    CT_ASSIGN_OR_RETURN(const std::vector<synth::DriftWindow> windows,
                        synth::drift_windows(body, options.sketch.layout));
    synth::SliceOptions slice;
    slice.spacing = 0.5;  // a vertex every half metre, as in make_sections: the hand wobble stays a wobble
    CT_ASSIGN_OR_RETURN(std::vector<synth::SampledPolyline> arcs, synth::slice_drift_windows(body, windows, slice));
    if (options.noise_m > 0.0) CT_RETURN_IF_ERROR(synth::add_digitisation_noise(arcs, options.noise_m, options.seed));
    std::map<int64_t, std::vector<synth::SampledPolyline>> by_window;
    for (synth::SampledPolyline& arc : arcs) by_window[arc.line.provenance.sketch_id].push_back(std::move(arc));

    std::vector<std::string> stations;
    for (const auto& [index, window_arcs] : by_window) {
        const std::string& station = windows[static_cast<size_t>(index)].station;
        if (std::find(stations.begin(), stations.end(), station) == stations.end()) stations.push_back(station);
    }
    if (options.max_drifts > 0 && stations.size() > static_cast<size_t>(options.max_drifts))
        stations.resize(static_cast<size_t>(options.max_drifts));

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return Status::error(Errc::io, "creating " + dir + ": " + ec.message());
    SketchPhotoSet set;
    set.stations = stations;
    for (const auto& [index, window_arcs] : by_window) {
        const synth::DriftWindow& window = windows[static_cast<size_t>(index)];
        if (std::find(stations.begin(), stations.end(), window.station) == stations.end()) continue;
        const int64_t sketch_id = set.sketches + 1;
        CT_ASSIGN_OR_RETURN(DriftSketch sketch, drift_sketch(window, window_arcs, sketch_id, options.sketch));
        CT_ASSIGN_OR_RETURN(const sketchsim::SimulatedSketch photo,
                            sketchsim::render_given_lines(sketch.page_lines, photo_options(options, sketch_id)));
        place_pegs_in_photo(sketch, photo.page_to_photo);
        CT_ASSIGN_OR_RETURN(const std::string json, format_sketch_json(sketch.description));
        const std::string base = (std::filesystem::path(dir) / sketch_name(sketch_id)).string();
        CT_RETURN_IF_ERROR(write_generated_file(base + ".jpg", photo.encoded));
        CT_RETURN_IF_ERROR(write_generated_file(base + ".json", json));
        CT_RETURN_IF_ERROR(write_generated_file(base + ".corners.csv", format_page_corners(photo.page_corners)));
        ++set.sketches;
        set.contact_arcs += static_cast<int32_t>(sketch.page_lines.size()) - 1;
        for (const synth::SampledPolyline& arc : window_arcs) set.contact_length_m += arc.line.length();
    }
    return set;
}

}  // namespace contour::demo
