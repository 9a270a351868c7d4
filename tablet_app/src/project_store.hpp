// The project store: one SQLite file per project (WAL, synchronous=FULL), the
// sketch photos in a folder beside it. Every call is one committed transaction,
// so whatever a call reported as saved survives a kill -9 or a power cut.
#pragma once

#include "contour/status.hpp"
#include "sqlite_db.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace contour::tablet {

// PRAGMA application_id of a project file: "CTAB".
inline constexpr int64_t kProjectApplicationId = 0x43544142;
// PRAGMA user_version: the schema this code reads and writes (2 added georef_drafts,
// 3 how each model version was solved).
inline constexpr int64_t kProjectSchemaVersion = 3;

struct Station {
    int64_t id = 0;
    std::string name;
    double easting = 0, northing = 0, rl = 0;
};

struct StoredSketch {
    int64_t id = 0;
    std::string image_path;  // absolute
    std::optional<std::array<double, 8>> corners;  // crop: TL, TR, BR, BL (x, y) in photo pixels
};

enum class LineKind { contact, drift_outline };

struct StoredLine {
    int64_t line_id = 0;
    LineKind kind = LineKind::contact;
    std::vector<double> xy;  // x, y pairs, photo pixels
};

// How a sketch sits in the mine grid (docs/GEOREF.md), as the geologist entered it.
struct Georef {
    int64_t station_id = 0;
    std::string kind = "face";  // face, left_rib, right_rib, back, floor
    double azimuth_deg = 0, plunge_deg = 0, face_distance = 0, width = 5, height = 5;
    std::string fit = "similarity";
    friend bool operator==(const Georef&, const Georef&) = default;
};

struct ControlPoint {
    double px = 0, py = 0;           // photo pixels
    double easting = 0, northing = 0, rl = 0;
    friend bool operator==(const ControlPoint&, const ControlPoint&) = default;
};

struct GeorefResult {
    double rms = 0;
    int64_t redundancy = 0;
};

// The Georeference form as typed, saved before it is applied (the last Apply is in georefs).
struct GeorefDraft {
    Georef georef;  // station_id 0: none chosen yet
    std::vector<ControlPoint> points;
    friend bool operator==(const GeorefDraft&, const GeorefDraft&) = default;
};

struct Pin {
    int64_t sketch_id = 0, line_id = 0;
    int32_t segment = 0;
    double nx = 0, ny = 0, nz = 0;
};

struct ModelVersion {
    int64_t id = 0;
    std::string created_at;  // UTC, ISO 8601
    std::string mesh_path;   // absolute
    int64_t polylines = 0, triangles = 0;
    std::string note;
    // How the update solved it (ct_model_stats); cells -1 for a version saved before that was recorded.
    bool incremental = false;  // the previous solution was updated in place
    int64_t cells_solved = 0;
    int64_t cells = -1;        // 0: one dense system
};

// "re-solved 44 of 135 cells", "solved afresh: 135 cells", ...; empty when not recorded.
std::string solved_text(bool incremental, int64_t cells_solved, int64_t cells);

class ProjectStore {
public:
    // Opens the project, creating it when the file does not exist. A file that
    // is not SQLite, is damaged, belongs to another program or to a newer
    // version is refused with a message saying which.
    static Result<ProjectStore> open(const std::string& db_path);

    const std::string& path() const { return path_; }
    // Where sketch photos and model meshes live: "<db>.files/".
    const std::string& files_dir() const { return files_dir_; }

    Result<int64_t> add_station(const Station& station);
    Result<std::vector<Station>> stations();

    // Writes the photo (temp file, fsync, rename, directory fsync), then records it.
    Result<int64_t> add_sketch(std::span<const uint8_t> image_bytes, const std::string& extension);
    Result<std::vector<StoredSketch>> sketches();
    Status set_crop(int64_t sketch_id, const std::array<double, 8>& corners);

    // The vectorizer's lines replace the sketch's lines (and their pins).
    Status replace_lines(int64_t sketch_id, const std::vector<StoredLine>& lines);
    Result<std::vector<StoredLine>> lines(int64_t sketch_id);
    Status set_line_kind(int64_t sketch_id, int64_t line_id, LineKind kind);
    Status delete_line(int64_t sketch_id, int64_t line_id);
    // Cuts the line at vertex `vertex` (kept in both halves); returns the new second half's id.
    Result<int64_t> split_line(int64_t sketch_id, int64_t line_id, size_t vertex);
    // Appends line b to line a at their nearest ends; b is removed.
    Status join_lines(int64_t sketch_id, int64_t a, int64_t b);

    Status save_georef(int64_t sketch_id, const Georef& georef, const std::vector<ControlPoint>& points);
    Result<std::optional<Georef>> georef(int64_t sketch_id);
    Result<std::vector<ControlPoint>> control_points(int64_t sketch_id);
    // The form as typed: replaced whole by each save, kept when applied.
    Status save_georef_draft(int64_t sketch_id, const GeorefDraft& draft);
    Result<std::optional<GeorefDraft>> georef_draft(int64_t sketch_id);
    Status set_georef_result(int64_t sketch_id, const GeorefResult& result);
    Result<std::optional<GeorefResult>> georef_result(int64_t sketch_id);

    Status set_pin(const Pin& pin);
    Status remove_pin(int64_t sketch_id, int64_t line_id, int32_t segment);
    Result<std::vector<Pin>> pins();

    // Records a model already written to mesh_path and makes it the current one.
    Result<int64_t> add_model_version(const ModelVersion& version);
    Result<std::vector<ModelVersion>> model_versions();

    // Where the app was (screen, sketch, model version), so it reopens there.
    Status set_state(const std::string& key, const std::string& value);
    Result<std::string> state(const std::string& key);

private:
    ProjectStore(SqliteDb db, std::string path, std::string files_dir)
        : db_(std::move(db)), path_(std::move(path)), files_dir_(std::move(files_dir))
    {
    }
    Result<StoredLine> line(int64_t sketch_id, int64_t line_id);
    Status write_line(int64_t sketch_id, const StoredLine& line);
    std::string absolute(const std::string& relative) const;

    SqliteDb db_;
    std::string path_;
    std::string files_dir_;
};

const char* line_kind_name(LineKind kind);

}  // namespace contour::tablet
