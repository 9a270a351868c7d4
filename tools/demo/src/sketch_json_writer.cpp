#include "contour/demo/sketch_json_writer.hpp"

#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>

namespace contour::demo {
namespace {

// 17 significant digits: every double reads back to the same bits.
std::string number(double value)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "[" + std::string chains.
std::string triple(const Vec3& p)
{
    std::string out = "[";
    out += number(p.x());
    out += ", ";
    out += number(p.y());
    out += ", ";
    out += number(p.z());
    out += ']';
    return out;
}

std::string pair(const Vec2& p)
{
    std::string out = "[";
    out += number(p.x());
    out += ", ";
    out += number(p.y());
    out += ']';
    return out;
}

// Station names come from the mine's naming ("L1000-XC03"): escape what JSON requires anyway.
std::string quoted(const std::string& text)
{
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
            out += escape;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

}  // namespace

Result<std::string> format_sketch_json(const georef::SketchDescription& s)
{
    if (s.kind == georef::SketchKind::plane || s.kind == georef::SketchKind::unknown || s.scale.has_value())
        return Status::error(Errc::unsupported, "SKETCH.json writer: only drift sketches placed by control points");
    std::string out = "{\n";
    const auto add = [&out](std::initializer_list<std::string_view> pieces) {
        for (const std::string_view piece : pieces) out += piece;
    };
    add({"  \"sketch_id\": ", std::to_string(s.sketch_id), ",\n"});
    add({"  \"station\": ", quoted(s.station), ",\n"});
    add({"  \"kind\": \"", georef::sketch_kind_name(s.kind), "\",\n"});
    add({"  \"drift\": {\"station_point\": ", triple(s.drift.station),
         ", \"azimuth_deg\": ", number(s.drift.azimuth_deg), ", \"plunge_deg\": ", number(s.drift.plunge_deg),
         ", \"face_distance\": ", number(s.drift.face_distance), ", \"width\": ", number(s.drift.width),
         ", \"height\": ", number(s.drift.height), "},\n"});
    add({"  \"fit\": \"", georef::fit_model_name(s.fit), "\",\n"});
    add({"  \"control_points\": [\n"});
    for (size_t k = 0; k < s.control_points.size(); ++k) {
        const georef::SurveyedPoint& p = s.control_points[k];
        add({"    {\"name\": ", quoted(p.name), ", \"pixel\": ", pair(p.pixel), ", \"point\": ", triple(p.grid), "}",
             k + 1 < s.control_points.size() ? ",\n" : "\n"});
    }
    add({"  ],\n", "  \"polyline_id_offset\": ", std::to_string(s.polyline_id_offset), "\n}\n"});
    return out;
}

}  // namespace contour::demo
