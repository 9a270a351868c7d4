#include "project_store.hpp"

#include "contour/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <system_error>

namespace contour::tablet {

namespace {

namespace fs = std::filesystem;

// Version 1; kUpgrades below bring it to kProjectSchemaVersion, for new and old projects alike.
constexpr const char* kSchema = R"sql(
CREATE TABLE stations(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  easting REAL NOT NULL, northing REAL NOT NULL, rl REAL NOT NULL);
CREATE TABLE sketches(
  id INTEGER PRIMARY KEY,
  image_path TEXT NOT NULL,
  corners BLOB,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')));
CREATE TABLE polylines(
  sketch_id INTEGER NOT NULL REFERENCES sketches(id) ON DELETE CASCADE,
  line_id INTEGER NOT NULL,
  kind TEXT NOT NULL CHECK (kind IN ('contact', 'drift_outline')),
  xy BLOB NOT NULL,
  PRIMARY KEY (sketch_id, line_id));
CREATE TABLE georefs(
  sketch_id INTEGER PRIMARY KEY REFERENCES sketches(id) ON DELETE CASCADE,
  station_id INTEGER NOT NULL REFERENCES stations(id),
  kind TEXT NOT NULL, fit TEXT NOT NULL,
  azimuth_deg REAL NOT NULL, plunge_deg REAL NOT NULL,
  face_distance REAL NOT NULL, width REAL NOT NULL, height REAL NOT NULL,
  rms REAL, redundancy INTEGER);
CREATE TABLE control_points(
  sketch_id INTEGER NOT NULL REFERENCES georefs(sketch_id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  px REAL NOT NULL, py REAL NOT NULL, easting REAL NOT NULL, northing REAL NOT NULL, rl REAL NOT NULL,
  PRIMARY KEY (sketch_id, idx));
CREATE TABLE pins(
  sketch_id INTEGER NOT NULL, line_id INTEGER NOT NULL, segment INTEGER NOT NULL,
  nx REAL NOT NULL, ny REAL NOT NULL, nz REAL NOT NULL,
  PRIMARY KEY (sketch_id, line_id, segment),
  FOREIGN KEY (sketch_id, line_id) REFERENCES polylines(sketch_id, line_id) ON DELETE CASCADE);
CREATE TABLE model_versions(
  id INTEGER PRIMARY KEY,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  mesh_path TEXT NOT NULL, polylines INTEGER NOT NULL, triangles INTEGER NOT NULL, note TEXT NOT NULL);
CREATE TABLE app_state(key TEXT PRIMARY KEY, value TEXT NOT NULL);
)sql";

// kUpgrades[i] takes user_version i + 1 to i + 2.
constexpr const char* kUpgrades[] = {
    // 2: the Georeference form saved as it is typed; points: px, py, E, N, RL per control point.
    R"sql(
CREATE TABLE georef_drafts(
  sketch_id INTEGER PRIMARY KEY REFERENCES sketches(id) ON DELETE CASCADE,
  station_id INTEGER NOT NULL,
  kind TEXT NOT NULL, fit TEXT NOT NULL,
  azimuth_deg REAL NOT NULL, plunge_deg REAL NOT NULL,
  face_distance REAL NOT NULL, width REAL NOT NULL, height REAL NOT NULL,
  points BLOB);
)sql",
    // 3: how each model version was solved; NULL for the versions saved before.
    R"sql(
ALTER TABLE model_versions ADD COLUMN incremental INTEGER;
ALTER TABLE model_versions ADD COLUMN cells_solved INTEGER;
ALTER TABLE model_versions ADD COLUMN cells INTEGER;
)sql",
};
static_assert(std::size(kUpgrades) == kProjectSchemaVersion - 1);

// Runs each upgrade from `version` on, each with its user_version in one transaction.
Status upgrade(SqliteDb& db, int64_t version)
{
    for (; version < kProjectSchemaVersion; ++version) {
        SqliteTransaction tx(db);
        CT_RETURN_IF_ERROR(tx.begin());
        CT_RETURN_IF_ERROR(db.exec(kUpgrades[version - 1]));
        CT_RETURN_IF_ERROR(db.exec("PRAGMA user_version=" + std::to_string(version + 1)));
        CT_RETURN_IF_ERROR(tx.commit());
    }
    return Status::success();
}

Status refuse(const std::string& path, const std::string& why)
{
    return Status::error(Errc::parse, path + " is not a libcontour project: " + why);
}

std::string kind_text(LineKind kind) { return line_kind_name(kind); }

Result<LineKind> parse_kind(const std::string& text)
{
    if (text == "contact") return LineKind::contact;
    if (text == "drift_outline") return LineKind::drift_outline;
    return Status::error(Errc::parse, "unknown line kind '" + text + "' in the project");
}

}  // namespace

const char* line_kind_name(LineKind kind) { return kind == LineKind::contact ? "contact" : "drift_outline"; }

std::string solved_text(bool incremental, int64_t cells_solved, int64_t cells)
{
    if (cells < 0) return "";
    if (cells == 0) return incremental ? "updated in place" : "solved afresh";
    const std::string of = std::to_string(cells_solved) + " of " + std::to_string(cells) + " cells";
    return incremental ? "re-solved " + of : "solved afresh: " + of;
}

Result<ProjectStore> ProjectStore::open(const std::string& db_path)
{
    std::error_code ec;
    const bool exists = fs::exists(db_path, ec);
    CT_ASSIGN_OR_RETURN(SqliteDb db, SqliteDb::open(db_path, !exists));

    // The first read of the header tells SQLite files from other files.
    Result<int64_t> application_id = db.query_int("PRAGMA application_id");
    if (!application_id.ok())
        return refuse(db_path, "the file is not an SQLite database, or its header is damaged (" +
                                   application_id.status().message() + ")");
    CT_ASSIGN_OR_RETURN(const int64_t tables, db.query_int("SELECT count(*) FROM sqlite_schema"));
    const bool fresh = *application_id == 0 && tables == 0;
    if (!fresh && *application_id != kProjectApplicationId) {
        char id[32];
        std::snprintf(id, sizeof id, "0x%08llx", static_cast<unsigned long long>(*application_id));
        return refuse(db_path, "it is an SQLite database of another program (application_id " + std::string(id) +
                                   ", " + std::to_string(tables) + " tables)");
    }
    CT_RETURN_IF_ERROR(db.exec("PRAGMA journal_mode=WAL"));
    CT_RETURN_IF_ERROR(db.exec("PRAGMA synchronous=FULL"));
    CT_RETURN_IF_ERROR(db.exec("PRAGMA foreign_keys=ON"));
    if (fresh) {
        SqliteTransaction tx(db);
        CT_RETURN_IF_ERROR(tx.begin());
        CT_RETURN_IF_ERROR(db.exec(kSchema));
        CT_RETURN_IF_ERROR(db.exec("PRAGMA application_id=" + std::to_string(kProjectApplicationId)));
        CT_RETURN_IF_ERROR(db.exec("PRAGMA user_version=1"));
        CT_RETURN_IF_ERROR(tx.commit());
        CT_RETURN_IF_ERROR(upgrade(db, 1));
    } else {
        CT_ASSIGN_OR_RETURN(const int64_t version, db.query_int("PRAGMA user_version"));
        if (version > kProjectSchemaVersion)
            return Status::error(Errc::unsupported, db_path + " was written by a newer version of the app (schema " +
                                                        std::to_string(version) + ", this one reads up to " +
                                                        std::to_string(kProjectSchemaVersion) + ")");
        if (version < 1) return refuse(db_path, "its schema version is missing (damaged)");
        CT_ASSIGN_OR_RETURN(SqliteStatement check, db.prepare("PRAGMA quick_check"));
        Result<bool> row = check.step();
        if (!row.ok()) return refuse(db_path, "the database is damaged (" + row.status().message() + ")");
        if (*row && check.column_text(0) != "ok")
            return refuse(db_path, "the database is damaged (" + check.column_text(0) + ")");
        CT_RETURN_IF_ERROR(upgrade(db, version).with_context("upgrading " + db_path));
    }
    const std::string files_dir = db_path + ".files";
    fs::create_directories(files_dir, ec);
    if (ec) return Status::error(Errc::io, "creating " + files_dir + ": " + ec.message());
    return ProjectStore(std::move(db), db_path, files_dir);
}

std::string ProjectStore::absolute(const std::string& relative) const
{
    return (fs::path(path_).parent_path() / relative).string();
}

Result<int64_t> ProjectStore::add_station(const Station& station)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("INSERT INTO stations(name, easting, northing, rl) VALUES(?, ?, ?, ?) "
                                    "ON CONFLICT(name) DO UPDATE SET easting=excluded.easting, "
                                    "northing=excluded.northing, rl=excluded.rl"));
    CT_RETURN_IF_ERROR(stmt.bind(1, station.name).bind(2, station.easting).bind(3, station.northing)
                           .bind(4, station.rl).run());
    CT_ASSIGN_OR_RETURN(SqliteStatement id, db_.prepare("SELECT id FROM stations WHERE name = ?"));
    id.bind(1, station.name);
    CT_ASSIGN_OR_RETURN(const bool row, id.step());
    if (!row) return Status::error(Errc::internal, "station '" + station.name + "' vanished after saving");
    return id.column_int(0);
}

Result<std::vector<Station>> ProjectStore::stations()
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT id, name, easting, northing, rl FROM stations ORDER BY id"));
    std::vector<Station> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        out.push_back({stmt.column_int(0), stmt.column_text(1), stmt.column_double(2), stmt.column_double(3),
                       stmt.column_double(4)});
    }
}

Result<int64_t> ProjectStore::add_sketch(std::span<const uint8_t> image_bytes, const std::string& extension)
{
    CT_ASSIGN_OR_RETURN(const int64_t last, db_.query_int("SELECT coalesce(max(id), 0) FROM sketches"));
    const int64_t id = last + 1;
    // A photo left by a crash before its row was committed is simply overwritten.
    const std::string name = fs::path(files_dir_).filename().string() + "/sketch_" + std::to_string(id) + extension;
    CT_RETURN_IF_ERROR(write_file_atomically(absolute(name), image_bytes));
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("INSERT INTO sketches(id, image_path) VALUES(?, ?)"));
    CT_RETURN_IF_ERROR(stmt.bind(1, id).bind(2, name).run());
    return id;
}

Result<std::vector<StoredSketch>> ProjectStore::sketches()
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("SELECT id, image_path, corners FROM sketches ORDER BY id"));
    std::vector<StoredSketch> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        StoredSketch sketch{stmt.column_int(0), absolute(stmt.column_text(1)), std::nullopt};
        const std::vector<double> corners = stmt.column_doubles(2);
        if (corners.size() == 8) {
            sketch.corners.emplace();
            for (size_t i = 0; i < 8; ++i) (*sketch.corners)[i] = corners[i];
        }
        out.push_back(std::move(sketch));
    }
}

Status ProjectStore::set_crop(int64_t sketch_id, const std::array<double, 8>& corners)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("UPDATE sketches SET corners = ? WHERE id = ?"));
    return stmt.bind_blob(1, corners).bind(2, sketch_id).run();
}

Status ProjectStore::write_line(int64_t sketch_id, const StoredLine& line)
{
// An upsert, not INSERT OR REPLACE: a replace deletes the row first, and the delete cascades to its pins.
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("INSERT INTO polylines(sketch_id, line_id, kind, xy) VALUES(?, ?, ?, ?) "
                                    "ON CONFLICT(sketch_id, line_id) DO UPDATE SET kind=excluded.kind, xy=excluded.xy"));
    return stmt.bind(1, sketch_id).bind(2, line.line_id).bind(3, kind_text(line.kind)).bind_blob(4, line.xy).run();
}

Status ProjectStore::replace_lines(int64_t sketch_id, const std::vector<StoredLine>& lines)
{
    SqliteTransaction tx(db_);
    CT_RETURN_IF_ERROR(tx.begin());
    CT_ASSIGN_OR_RETURN(SqliteStatement clear, db_.prepare("DELETE FROM polylines WHERE sketch_id = ?"));
    CT_RETURN_IF_ERROR(clear.bind(1, sketch_id).run());
    for (const StoredLine& line : lines) CT_RETURN_IF_ERROR(write_line(sketch_id, line));
    return tx.commit();
}

Result<std::vector<StoredLine>> ProjectStore::lines(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT line_id, kind, xy FROM polylines WHERE sketch_id = ? ORDER BY line_id"));
    stmt.bind(1, sketch_id);
    std::vector<StoredLine> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        CT_ASSIGN_OR_RETURN(const LineKind kind, parse_kind(stmt.column_text(1)));
        out.push_back({stmt.column_int(0), kind, stmt.column_doubles(2)});
    }
}

Result<StoredLine> ProjectStore::line(int64_t sketch_id, int64_t line_id)
{
    CT_ASSIGN_OR_RETURN(std::vector<StoredLine> all, lines(sketch_id));
    for (StoredLine& line : all)
        if (line.line_id == line_id) return std::move(line);
    return Status::error(Errc::not_found, "sketch " + std::to_string(sketch_id) + " has no line " +
                                              std::to_string(line_id));
}

Status ProjectStore::set_line_kind(int64_t sketch_id, int64_t line_id, LineKind kind)
{
    CT_ASSIGN_OR_RETURN(StoredLine found, line(sketch_id, line_id));
    found.kind = kind;
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("UPDATE polylines SET kind = ? WHERE sketch_id = ? AND line_id = ?"));
    return stmt.bind(1, kind_text(kind)).bind(2, sketch_id).bind(3, line_id).run();
}

Status ProjectStore::delete_line(int64_t sketch_id, int64_t line_id)
{
    CT_RETURN_IF_ERROR(line(sketch_id, line_id).status());
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("DELETE FROM polylines WHERE sketch_id = ? AND line_id = ?"));
    return stmt.bind(1, sketch_id).bind(2, line_id).run();
}

Result<int64_t> ProjectStore::split_line(int64_t sketch_id, int64_t line_id, size_t vertex)
{
    CT_ASSIGN_OR_RETURN(StoredLine first, line(sketch_id, line_id));
    const size_t count = first.xy.size() / 2;
    if (vertex == 0 || vertex + 1 >= count)
        return Status::error(Errc::invalid_argument, "a line is split at an inner vertex (1.." +
                                                         std::to_string(count >= 2 ? count - 2 : 0) + ")");
    CT_ASSIGN_OR_RETURN(const int64_t last, [&]() -> Result<int64_t> {
        CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("SELECT max(line_id) FROM polylines WHERE sketch_id = ?"));
        stmt.bind(1, sketch_id);
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        return row ? stmt.column_int(0) : int64_t{0};
    }());
    StoredLine second{last + 1, first.kind, std::vector<double>(first.xy.begin() + static_cast<ptrdiff_t>(2 * vertex),
                                                               first.xy.end())};
    first.xy.resize(2 * (vertex + 1));
    SqliteTransaction tx(db_);
    CT_RETURN_IF_ERROR(tx.begin());
    // Pins name segments of the old line: those beyond the cut now belong to the new line.
    CT_ASSIGN_OR_RETURN(SqliteStatement clear,
                        db_.prepare("DELETE FROM pins WHERE sketch_id = ? AND line_id = ? AND segment >= ?"));
    CT_RETURN_IF_ERROR(clear.bind(1, sketch_id).bind(2, line_id).bind(3, static_cast<int64_t>(vertex)).run());
    CT_RETURN_IF_ERROR(write_line(sketch_id, first));
    CT_RETURN_IF_ERROR(write_line(sketch_id, second));
    CT_RETURN_IF_ERROR(tx.commit());
    return second.line_id;
}

Status ProjectStore::join_lines(int64_t sketch_id, int64_t a, int64_t b)
{
    if (a == b) return Status::error(Errc::invalid_argument, "a line cannot be joined to itself");
    CT_ASSIGN_OR_RETURN(StoredLine first, line(sketch_id, a));
    CT_ASSIGN_OR_RETURN(StoredLine second, line(sketch_id, b));
    const auto vertex = [](const StoredLine& l, size_t i) { return std::array<double, 2>{l.xy[2 * i], l.xy[2 * i + 1]}; };
    const auto distance = [](std::array<double, 2> p, std::array<double, 2> q) { return std::hypot(p[0] - q[0], p[1] - q[1]); };
    const size_t na = first.xy.size() / 2, nb = second.xy.size() / 2;
    if (na == 0 || nb == 0) return Status::error(Errc::invalid_argument, "an empty line cannot be joined");
    // Orient both so that a's end meets b's start at the closest pair of ends.
    const double d_end_start = distance(vertex(first, na - 1), vertex(second, 0));
    const double d_end_end = distance(vertex(first, na - 1), vertex(second, nb - 1));
    const double d_start_start = distance(vertex(first, 0), vertex(second, 0));
    const double d_start_end = distance(vertex(first, 0), vertex(second, nb - 1));
    const auto reverse = [](std::vector<double>& xy) {
        for (size_t i = 0, j = xy.size() / 2 - 1; i < j; ++i, --j) {
            std::swap(xy[2 * i], xy[2 * j]);
            std::swap(xy[2 * i + 1], xy[2 * j + 1]);
        }
    };
    const double best = std::min(std::min(d_end_start, d_end_end), std::min(d_start_start, d_start_end));
    if (best == d_end_end) reverse(second.xy);
    else if (best == d_start_start) reverse(first.xy);
    else if (best == d_start_end) { reverse(first.xy); reverse(second.xy); }
    first.xy.insert(first.xy.end(), second.xy.begin(), second.xy.end());
    SqliteTransaction tx(db_);
    CT_RETURN_IF_ERROR(tx.begin());
    // The joined line's segments are renumbered: its old pins no longer name the same segments.
    CT_ASSIGN_OR_RETURN(SqliteStatement clear, db_.prepare("DELETE FROM pins WHERE sketch_id = ? AND line_id IN (?, ?)"));
    CT_RETURN_IF_ERROR(clear.bind(1, sketch_id).bind(2, a).bind(3, b).run());
    CT_ASSIGN_OR_RETURN(SqliteStatement drop, db_.prepare("DELETE FROM polylines WHERE sketch_id = ? AND line_id = ?"));
    CT_RETURN_IF_ERROR(drop.bind(1, sketch_id).bind(2, b).run());
    CT_RETURN_IF_ERROR(write_line(sketch_id, first));
    return tx.commit();
}

Status ProjectStore::save_georef(int64_t sketch_id, const Georef& georef, const std::vector<ControlPoint>& points)
{
    SqliteTransaction tx(db_);
    CT_RETURN_IF_ERROR(tx.begin());
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("INSERT OR REPLACE INTO georefs(sketch_id, station_id, kind, fit, azimuth_deg, "
                                    "plunge_deg, face_distance, width, height) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    CT_RETURN_IF_ERROR(stmt.bind(1, sketch_id).bind(2, georef.station_id).bind(3, georef.kind).bind(4, georef.fit)
                           .bind(5, georef.azimuth_deg).bind(6, georef.plunge_deg).bind(7, georef.face_distance)
                           .bind(8, georef.width).bind(9, georef.height).run());
    CT_ASSIGN_OR_RETURN(SqliteStatement clear, db_.prepare("DELETE FROM control_points WHERE sketch_id = ?"));
    CT_RETURN_IF_ERROR(clear.bind(1, sketch_id).run());
    for (size_t i = 0; i < points.size(); ++i) {
        CT_ASSIGN_OR_RETURN(SqliteStatement add,
                            db_.prepare("INSERT INTO control_points VALUES(?, ?, ?, ?, ?, ?, ?)"));
        const ControlPoint& p = points[i];
        CT_RETURN_IF_ERROR(add.bind(1, sketch_id).bind(2, static_cast<int64_t>(i)).bind(3, p.px).bind(4, p.py)
                               .bind(5, p.easting).bind(6, p.northing).bind(7, p.rl).run());
    }
    return tx.commit();
}

// The placement's columns, as both georefs and georef_drafts keep them first
// (station_id, kind, fit, azimuth_deg, plunge_deg, face_distance, width, height).
static Georef georef_columns(const SqliteStatement& stmt)
{
    Georef g;
    g.station_id = stmt.column_int(0);
    g.kind = stmt.column_text(1);
    g.fit = stmt.column_text(2);
    g.azimuth_deg = stmt.column_double(3);
    g.plunge_deg = stmt.column_double(4);
    g.face_distance = stmt.column_double(5);
    g.width = stmt.column_double(6);
    g.height = stmt.column_double(7);
    return g;
}

Result<std::optional<Georef>> ProjectStore::georef(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT station_id, kind, fit, azimuth_deg, plunge_deg, face_distance, width, "
                                    "height FROM georefs WHERE sketch_id = ?"));
    stmt.bind(1, sketch_id);
    CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
    if (!row) return std::optional<Georef>();
    return std::optional<Georef>(georef_columns(stmt));
}

Result<std::vector<ControlPoint>> ProjectStore::control_points(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT px, py, easting, northing, rl FROM control_points WHERE sketch_id = ? "
                                    "ORDER BY idx"));
    stmt.bind(1, sketch_id);
    std::vector<ControlPoint> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        out.push_back({stmt.column_double(0), stmt.column_double(1), stmt.column_double(2), stmt.column_double(3),
                       stmt.column_double(4)});
    }
}

Status ProjectStore::save_georef_draft(int64_t sketch_id, const GeorefDraft& draft)
{
    std::vector<double> points;
    for (const ControlPoint& p : draft.points) points.insert(points.end(), {p.px, p.py, p.easting, p.northing, p.rl});
    const Georef& g = draft.georef;
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("INSERT OR REPLACE INTO georef_drafts(sketch_id, station_id, kind, fit, azimuth_deg, "
                                    "plunge_deg, face_distance, width, height, points) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    return stmt.bind(1, sketch_id).bind(2, g.station_id).bind(3, g.kind).bind(4, g.fit).bind(5, g.azimuth_deg)
        .bind(6, g.plunge_deg).bind(7, g.face_distance).bind(8, g.width).bind(9, g.height).bind_blob(10, points)
        .run();
}

Result<std::optional<GeorefDraft>> ProjectStore::georef_draft(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT station_id, kind, fit, azimuth_deg, plunge_deg, face_distance, width, "
                                    "height, points FROM georef_drafts WHERE sketch_id = ?"));
    stmt.bind(1, sketch_id);
    CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
    if (!row) return std::optional<GeorefDraft>();
    GeorefDraft draft;
    draft.georef = georef_columns(stmt);
    const std::vector<double> points = stmt.column_doubles(8);
    if (points.size() % 5 != 0) return Status::error(Errc::parse, "sketch " + std::to_string(sketch_id) +
                                                                       ": the saved control points are damaged");
    for (size_t i = 0; i < points.size(); i += 5)
        draft.points.push_back({points[i], points[i + 1], points[i + 2], points[i + 3], points[i + 4]});
    return std::optional<GeorefDraft>(std::move(draft));
}

Status ProjectStore::set_georef_result(int64_t sketch_id, const GeorefResult& result)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("UPDATE georefs SET rms = ?, redundancy = ? WHERE sketch_id = ?"));
    return stmt.bind(1, result.rms).bind(2, result.redundancy).bind(3, sketch_id).run();
}

Result<std::optional<GeorefResult>> ProjectStore::georef_result(int64_t sketch_id)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT rms, redundancy FROM georefs WHERE sketch_id = ? AND rms IS NOT NULL"));
    stmt.bind(1, sketch_id);
    CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
    if (!row) return std::optional<GeorefResult>();
    return std::optional<GeorefResult>(GeorefResult{stmt.column_double(0), stmt.column_int(1)});
}

Status ProjectStore::set_pin(const Pin& pin)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("INSERT OR REPLACE INTO pins VALUES(?, ?, ?, ?, ?, ?)"));
    return stmt.bind(1, pin.sketch_id).bind(2, pin.line_id).bind(3, static_cast<int64_t>(pin.segment))
        .bind(4, pin.nx).bind(5, pin.ny).bind(6, pin.nz).run();
}

Status ProjectStore::remove_pin(int64_t sketch_id, int64_t line_id, int32_t segment)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("DELETE FROM pins WHERE sketch_id = ? AND line_id = ? AND segment = ?"));
    return stmt.bind(1, sketch_id).bind(2, line_id).bind(3, static_cast<int64_t>(segment)).run();
}

Result<std::vector<Pin>> ProjectStore::pins()
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT sketch_id, line_id, segment, nx, ny, nz FROM pins "
                                    "ORDER BY sketch_id, line_id, segment"));
    std::vector<Pin> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        out.push_back({stmt.column_int(0), stmt.column_int(1), static_cast<int32_t>(stmt.column_int(2)),
                       stmt.column_double(3), stmt.column_double(4), stmt.column_double(5)});
    }
}

Result<int64_t> ProjectStore::add_model_version(const ModelVersion& version)
{
    const fs::path base = fs::path(path_).parent_path();
    const std::string relative = fs::path(version.mesh_path).lexically_relative(base).string();
    SqliteTransaction tx(db_);
    CT_RETURN_IF_ERROR(tx.begin());
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("INSERT INTO model_versions(mesh_path, polylines, triangles, note, incremental, "
                                    "cells_solved, cells) VALUES(?, ?, ?, ?, ?, ?, ?)"));
    CT_RETURN_IF_ERROR(stmt.bind(1, relative).bind(2, version.polylines).bind(3, version.triangles)
                           .bind(4, version.note).bind(5, int64_t{version.incremental ? 1 : 0})
                           .bind(6, version.cells_solved).bind(7, version.cells).run());
    const int64_t id = db_.last_insert_rowid();
    CT_ASSIGN_OR_RETURN(SqliteStatement current,
                        db_.prepare("INSERT OR REPLACE INTO app_state VALUES('model_version', ?)"));
    CT_RETURN_IF_ERROR(current.bind(1, std::to_string(id)).run());
    CT_RETURN_IF_ERROR(tx.commit());
    return id;
}

Result<std::vector<ModelVersion>> ProjectStore::model_versions()
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt,
                        db_.prepare("SELECT id, created_at, mesh_path, polylines, triangles, note, "
                                    "coalesce(incremental, 0), coalesce(cells_solved, 0), coalesce(cells, -1) "
                                    "FROM model_versions ORDER BY id"));
    std::vector<ModelVersion> out;
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
        if (!row) return out;
        out.push_back({stmt.column_int(0), stmt.column_text(1), absolute(stmt.column_text(2)), stmt.column_int(3),
                       stmt.column_int(4), stmt.column_text(5), stmt.column_int(6) != 0, stmt.column_int(7),
                       stmt.column_int(8)});
    }
}

Status ProjectStore::set_state(const std::string& key, const std::string& value)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("INSERT OR REPLACE INTO app_state VALUES(?, ?)"));
    return stmt.bind(1, key).bind(2, value).run();
}

Result<std::string> ProjectStore::state(const std::string& key)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, db_.prepare("SELECT value FROM app_state WHERE key = ?"));
    stmt.bind(1, key);
    CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
    return row ? stmt.column_text(0) : std::string();
}

}  // namespace contour::tablet
