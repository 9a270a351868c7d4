#include "contour/georef/sketch_json.hpp"

#include "json_value.hpp"

#include "contour/atomic_file.hpp"

#include <charconv>
#include <string>
#include <system_error>
#include <vector>

namespace contour::georef {
namespace {

using json::Type;
using json::Value;

// Reads one JSON object's members by name and refuses any it was not asked for,
// so that a misspelt key is an error instead of a silently ignored setting.
class Fields {
public:
    Fields(const Value& object, std::string context, std::string_view file, std::vector<std::string> known)
        : object_(object),
          context_(std::move(context)),
          file_(file),
          known_(std::move(known)),
          used_(object.members.size(), false)
    {
    }

    const Value* find(std::string_view key)
    {
        for (size_t i = 0; i < object_.members.size(); ++i)
            if (object_.members[i].key == key) {
                used_[i] = true;
                return &object_.members[i].value;
            }
        return nullptr;
    }

    Result<const Value*> require(std::string_view key)
    {
        const Value* v = find(key);
        if (v == nullptr) return error_at(object_.position, "missing key '" + std::string(key) + "' in " + context_);
        return v;
    }

    // A key that exists in the format but has no meaning here (e.g. "view" on a face).
    Status refuse(std::string_view key, const std::string& why)
    {
        if (const Value* v = find(key); v != nullptr)
            return error_at(member_position(key), "key '" + std::string(key) + "' " + why);
        return Status::success();
    }

    // Before anything else is read, so that a misspelt key is reported as such
    // and not as the missing key it was meant to be.
    Status check_known() const
    {
        for (const json::Member& m : object_.members) {
            bool is_known = false;
            std::string list;
            for (const std::string& k : known_) {
                is_known = is_known || m.key == k;
                if (!list.empty()) list += ", ";
                list += k;
            }
            if (!is_known)
                return error_at(m.position, "unknown key '" + m.key + "' in " + context_ + " (known: " + list + ")");
        }
        return Status::success();
    }

    // A known key that nothing asked for: it has no meaning in this combination.
    Status finish() const
    {
        for (size_t i = 0; i < used_.size(); ++i)
            if (!used_[i])
                return error_at(object_.members[i].position,
                                "key '" + object_.members[i].key + "' has no meaning in " + context_ + " here");
        return Status::success();
    }

    Status error_at(json::Position at, const std::string& problem) const
    {
        return Status::error(Errc::parse, std::string(file_) + ":" + std::to_string(at.line) + ":" +
                                              std::to_string(at.column) + ": " + problem);
    }

private:
    json::Position member_position(std::string_view key) const
    {
        for (const json::Member& m : object_.members)
            if (m.key == key) return m.position;
        return object_.position;
    }

    const Value& object_;
    std::string context_;
    std::string_view file_;
    std::vector<std::string> known_;
    std::vector<bool> used_;
};

class Reader {
public:
    explicit Reader(std::string_view file) : file_(file) {}

    Status error_at(const Value& v, const std::string& problem) const
    {
        return Status::error(Errc::parse, std::string(file_) + ":" + std::to_string(v.position.line) + ":" +
                                              std::to_string(v.position.column) + ": " + problem);
    }

    Status expect(const Value& v, Type type, const std::string& what) const
    {
        if (v.type != type)
            return error_at(v, what + " must be " + json::type_name(type) + ", not " + json::type_name(v.type));
        return Status::success();
    }

    Result<double> number(const Value& v, const std::string& what) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::number, what));
        return v.number;
    }

    Result<int64_t> integer(const Value& v, const std::string& what) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::number, what));
        int64_t out = 0;
        const char* begin = v.text.data();
        const char* end = begin + v.text.size();
        const auto [stop, ec] = std::from_chars(begin, end, out);
        if (ec == std::errc::result_out_of_range) return error_at(v, what + " is out of range: " + v.text);
        if (ec != std::errc() || stop != end) return error_at(v, what + " must be an integer, not " + v.text);
        return out;
    }

    Result<std::string> string(const Value& v, const std::string& what) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::string, what));
        return v.text;
    }

    template <int N>
    Result<Eigen::Matrix<double, N, 1>> vector(const Value& v, const std::string& what) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::array, what));
        if (v.items.size() != static_cast<size_t>(N))
            return error_at(
                v, what + " must have " + std::to_string(N) + " numbers, not " + std::to_string(v.items.size()));
        Eigen::Matrix<double, N, 1> out;
        for (int i = 0; i < N; ++i) {
            CT_ASSIGN_OR_RETURN(out(i),
                                number(v.items[static_cast<size_t>(i)], what + " entry " + std::to_string(i + 1)));
        }
        return out;
    }

    Result<Fields> fields(const Value& object, const std::string& context, std::vector<std::string> known) const
    {
        Fields f(object, context, file_, std::move(known));
        CT_RETURN_IF_ERROR(f.check_known());
        return f;
    }

    Status drift(const Value& v, SketchDescription& out) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::object, "drift"));
        CT_ASSIGN_OR_RETURN(
            Fields f,
            fields(v, "drift", {"station_point", "azimuth_deg", "plunge_deg", "face_distance", "width", "height"}));
        CT_ASSIGN_OR_RETURN(const Value* station, f.require("station_point"));
        CT_ASSIGN_OR_RETURN(out.drift.station, vector<3>(*station, "drift station_point"));
        CT_ASSIGN_OR_RETURN(const Value* azimuth, f.require("azimuth_deg"));
        CT_ASSIGN_OR_RETURN(out.drift.azimuth_deg, number(*azimuth, "drift azimuth_deg"));
        if (const Value* plunge = f.find("plunge_deg")) {
            CT_ASSIGN_OR_RETURN(out.drift.plunge_deg, number(*plunge, "drift plunge_deg"));
        }
        // A drift block may be copied between the sketches of one drift: every size is allowed,
        // the one the kind uses is required.
        const char* needed = out.kind == SketchKind::face    ? "face_distance"
                             : out.kind == SketchKind::back  ? "height"
                             : out.kind == SketchKind::floor ? nullptr
                                                             : "width";
        if (needed != nullptr) CT_RETURN_IF_ERROR(f.require(needed).status());
        if (const Value* d = f.find("face_distance")) {
            CT_ASSIGN_OR_RETURN(out.drift.face_distance, number(*d, "drift face_distance"));
        }
        if (const Value* w = f.find("width")) {
            CT_ASSIGN_OR_RETURN(out.drift.width, number(*w, "drift width"));
        }
        if (const Value* h = f.find("height")) {
            CT_ASSIGN_OR_RETURN(out.drift.height, number(*h, "drift height"));
        }
        CT_RETURN_IF_ERROR(f.finish());
        if (Result<SketchFrame> frame = drift_sketch_frame(out.drift, out.kind, out.view); !frame.ok())
            return error_at(v, frame.status().message());
        return Status::success();
    }

    Status plane(const Value& v, SketchDescription& out) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::array, "plane"));
        if (v.items.size() != 3)
            return error_at(v, "plane must list 3 surveyed points, not " + std::to_string(v.items.size()));
        for (size_t i = 0; i < 3; ++i) {
            CT_ASSIGN_OR_RETURN(out.plane_points[i], vector<3>(v.items[i], "plane point " + std::to_string(i + 1)));
        }
        if (Result<SketchFrame> frame =
                plane_sketch_frame(out.plane_points[0], out.plane_points[1], out.plane_points[2]);
            !frame.ok())
            return error_at(v, frame.status().message());
        return Status::success();
    }

    Status scale(const Value& v, SketchDescription& out) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::object, "scale"));
        CT_ASSIGN_OR_RETURN(Fields f, fields(v, "scale", {"metres_per_pixel", "bar", "reference"}));
        ScalePlacement placement;
        const Value* per_pixel = f.find("metres_per_pixel");
        const Value* bar = f.find("bar");
        if ((per_pixel == nullptr) == (bar == nullptr))
            return error_at(v, "scale needs exactly one of 'metres_per_pixel' and 'bar'");
        if (per_pixel != nullptr) {
            CT_ASSIGN_OR_RETURN(placement.metres_per_pixel, number(*per_pixel, "metres_per_pixel"));
            if (!(placement.metres_per_pixel > 0.0)) return error_at(*per_pixel, "metres_per_pixel must be positive");
        } else {
            CT_RETURN_IF_ERROR(expect(*bar, Type::object, "bar"));
            CT_ASSIGN_OR_RETURN(Fields b, fields(*bar, "bar", {"from", "to", "metres"}));
            CT_ASSIGN_OR_RETURN(const Value* from, b.require("from"));
            CT_ASSIGN_OR_RETURN(const Value* to, b.require("to"));
            CT_ASSIGN_OR_RETURN(const Value* metres, b.require("metres"));
            CT_ASSIGN_OR_RETURN(const Vec2 a, vector<2>(*from, "bar from"));
            CT_ASSIGN_OR_RETURN(const Vec2 c, vector<2>(*to, "bar to"));
            CT_ASSIGN_OR_RETURN(const double length, number(*metres, "bar metres"));
            CT_RETURN_IF_ERROR(b.finish());
            Result<double> m = scale_from_bar(a, c, length);
            if (!m.ok()) return error_at(*bar, m.status().message());
            placement.metres_per_pixel = *m;
        }
        CT_ASSIGN_OR_RETURN(const Value* reference, f.require("reference"));
        CT_RETURN_IF_ERROR(expect(*reference, Type::object, "reference"));
        CT_ASSIGN_OR_RETURN(Fields r, fields(*reference, "reference", {"pixel", "point", "sketch"}));
        CT_ASSIGN_OR_RETURN(const Value* pixel, r.require("pixel"));
        CT_ASSIGN_OR_RETURN(placement.reference_pixel, vector<2>(*pixel, "reference pixel"));
        const Value* point = r.find("point");
        const Value* sketch = r.find("sketch");
        if ((point == nullptr) == (sketch == nullptr))
            return error_at(*reference,
                            "reference needs exactly one of 'point' (mine grid) and 'sketch' (sketch metres)");
        if (point != nullptr) {
            CT_ASSIGN_OR_RETURN(placement.reference_grid, vector<3>(*point, "reference point"));
        } else {
            CT_ASSIGN_OR_RETURN(placement.reference_st, vector<2>(*sketch, "reference sketch"));
        }
        CT_RETURN_IF_ERROR(r.finish());
        CT_RETURN_IF_ERROR(f.finish());
        out.scale = placement;
        return Status::success();
    }

    Status control_points(const Value& v, SketchDescription& out) const
    {
        CT_RETURN_IF_ERROR(expect(v, Type::array, "control_points"));
        if (v.items.empty()) return error_at(v, "control_points is empty");
        for (size_t i = 0; i < v.items.size(); ++i) {
            const Value& item = v.items[i];
            const std::string label = "control point " + std::to_string(i + 1);
            CT_RETURN_IF_ERROR(expect(item, Type::object, label));
            CT_ASSIGN_OR_RETURN(Fields f, fields(item, label, {"name", "pixel", "point"}));
            SurveyedPoint p;
            if (const Value* name = f.find("name")) {
                CT_ASSIGN_OR_RETURN(p.name, string(*name, label + " name"));
            }
            CT_ASSIGN_OR_RETURN(const Value* pixel, f.require("pixel"));
            CT_ASSIGN_OR_RETURN(p.pixel, vector<2>(*pixel, label + " pixel"));
            CT_ASSIGN_OR_RETURN(const Value* point, f.require("point"));
            CT_ASSIGN_OR_RETURN(p.grid, vector<3>(*point, label + " point"));
            CT_RETURN_IF_ERROR(f.finish());
            out.control_points.push_back(std::move(p));
        }
        return Status::success();
    }

    Result<SketchDescription> document(const Value& root) const
    {
        CT_RETURN_IF_ERROR(expect(root, Type::object, "the document"));
        CT_ASSIGN_OR_RETURN(Fields f, fields(root, "the sketch",
                                             {"sketch_id", "station", "kind", "view", "drift", "plane", "scale",
                                              "control_points", "fit", "max_off_plane", "polyline_id_offset"}));
        SketchDescription out;
        CT_ASSIGN_OR_RETURN(const Value* id, f.require("sketch_id"));
        CT_ASSIGN_OR_RETURN(out.sketch_id, integer(*id, "sketch_id"));
        if (out.sketch_id < 0) return error_at(*id, "sketch_id must not be negative");
        CT_ASSIGN_OR_RETURN(const Value* station, f.require("station"));
        CT_ASSIGN_OR_RETURN(out.station, string(*station, "station"));
        if (out.station.empty()) return error_at(*station, "station must name the survey station");

        CT_ASSIGN_OR_RETURN(const Value* kind, f.require("kind"));
        CT_ASSIGN_OR_RETURN(const std::string kind_name, string(*kind, "kind"));
        const std::optional<SketchKind> parsed_kind = sketch_kind_from_name(kind_name);
        if (!parsed_kind)
            return error_at(*kind, "unknown kind '" + kind_name + "' (face, left_rib, right_rib, back, floor, plane)");
        out.kind = *parsed_kind;

        if (out.kind == SketchKind::back) {
            if (const Value* view = f.find("view")) {
                CT_ASSIGN_OR_RETURN(const std::string name, string(*view, "view"));
                if (name == "plan")
                    out.view = BackView::plan;
                else if (name == "from_below")
                    out.view = BackView::from_below;
                else
                    return error_at(*view, "unknown view '" + name + "' (plan, from_below)");
            }
        } else {
            CT_RETURN_IF_ERROR(f.refuse("view", "is for back sketches only"));
        }
        if (out.kind == SketchKind::plane) {
            CT_RETURN_IF_ERROR(f.refuse("drift", "is for drift sketches; a plane sketch gives 'plane'"));
            CT_ASSIGN_OR_RETURN(const Value* plane_value, f.require("plane"));
            CT_RETURN_IF_ERROR(plane(*plane_value, out));
        } else {
            CT_RETURN_IF_ERROR(f.refuse("plane", "is for kind 'plane' only"));
            CT_ASSIGN_OR_RETURN(const Value* drift_value, f.require("drift"));
            CT_RETURN_IF_ERROR(drift(*drift_value, out));
        }

        const Value* scale_value = f.find("scale");
        const Value* points_value = f.find("control_points");
        if ((scale_value == nullptr) == (points_value == nullptr))
            return error_at(root, "the sketch needs exactly one of 'scale' and 'control_points'");
        if (scale_value != nullptr) {
            CT_RETURN_IF_ERROR(scale(*scale_value, out));
            CT_RETURN_IF_ERROR(f.refuse("fit", "is for control_points only"));
        } else {
            CT_RETURN_IF_ERROR(control_points(*points_value, out));
            if (const Value* fit = f.find("fit")) {
                CT_ASSIGN_OR_RETURN(const std::string name, string(*fit, "fit"));
                if (name == "similarity")
                    out.fit = FitModel::similarity;
                else if (name == "affine")
                    out.fit = FitModel::affine;
                else if (name == "projective")
                    out.fit = FitModel::projective;
                else
                    return error_at(*fit, "unknown fit '" + name + "' (similarity, affine, projective)");
            }
        }
        if (const Value* limit = f.find("max_off_plane")) {
            CT_ASSIGN_OR_RETURN(out.max_off_plane, number(*limit, "max_off_plane"));
            if (out.max_off_plane < 0.0) return error_at(*limit, "max_off_plane must not be negative");
        }
        if (const Value* offset = f.find("polyline_id_offset")) {
            CT_ASSIGN_OR_RETURN(out.polyline_id_offset, integer(*offset, "polyline_id_offset"));
        }
        CT_RETURN_IF_ERROR(f.finish());
        return out;
    }

private:
    std::string_view file_;
};

}  // namespace

Result<SketchDescription> parse_sketch_json(std::string_view text, std::string_view display_name)
{
    if (static_cast<int64_t>(text.size()) > kMaxSketchJsonBytes)
        return Status::error(Errc::out_of_memory, std::string(display_name) + ": larger than the limit of " +
                                                      std::to_string(kMaxSketchJsonBytes) + " bytes");
    if (text.empty())
        return Status::error(Errc::parse, std::string(display_name) + ": empty file, expected a JSON object");
    CT_ASSIGN_OR_RETURN(const Value root, json::parse(text, display_name));
    return Reader(display_name).document(root);
}

Result<SketchDescription> read_sketch_json(const std::string& path)
{
    Result<std::string> text = read_file(path, kMaxSketchJsonBytes);
    if (!text.ok()) {
        if (text.status().code() == Errc::out_of_memory)
            return Status::error(Errc::out_of_memory,
                                 path + ": larger than the limit of " + std::to_string(kMaxSketchJsonBytes) + " bytes");
        return text.status();
    }
    return parse_sketch_json(*text, path);
}

}  // namespace contour::georef
