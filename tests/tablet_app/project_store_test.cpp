// The project store: what is saved reads back, edits keep their pins honest,
// and files that are not projects are refused with a message saying why.
#include "project_store.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <fstream>

using namespace contour::tablet;
using contour::Errc;

namespace {

std::string db_in(const std::string& test)
{
    return (contour::testing::scratch_dir("tablet_store_" + test) / "P.db").string();
}

StoredLine line(int64_t id, std::vector<double> xy) { return {id, LineKind::contact, std::move(xy)}; }

}  // namespace

TEST(ProjectStore, CreatesAVersionedWalDatabase)
{
    const std::string path = db_in("create");
    ASSERT_TRUE(ProjectStore::open(path).ok());
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const auto pragma = [&](const char* sql) {
        sqlite3_stmt* stmt = nullptr;
        EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr), SQLITE_OK);
        EXPECT_EQ(sqlite3_step(stmt), SQLITE_ROW);
        std::string value = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
        sqlite3_finalize(stmt);
        return value;
    };
    EXPECT_EQ(pragma("PRAGMA journal_mode"), "wal");
    EXPECT_EQ(pragma("PRAGMA user_version"), std::to_string(kProjectSchemaVersion));
    EXPECT_EQ(pragma("PRAGMA application_id"), std::to_string(kProjectApplicationId));
    sqlite3_close(db);
}

TEST(ProjectStore, EverythingSavedReadsBackAfterReopening)
{
    const std::string path = db_in("roundtrip");
    {
        auto store = ProjectStore::open(path);
        ASSERT_TRUE(store.ok()) << store.status().to_string();
        auto station = store->add_station({0, "L1000-XC03", 520012.37, 6700031.81, 1000.25});
        ASSERT_TRUE(station.ok());
        const std::vector<uint8_t> photo = {1, 2, 3, 4, 5};
        auto sketch = store->add_sketch(photo, ".png");
        ASSERT_TRUE(sketch.ok()) << sketch.status().to_string();
        ASSERT_TRUE(store->set_crop(*sketch, {1, 2, 3, 4, 5, 6, 7, 8}).ok());
        ASSERT_TRUE(store->replace_lines(*sketch, {line(1, {0, 0, 10, 0, 20, 5}), line(2, {0, 50, 30, 60})}).ok());
        ASSERT_TRUE(store->set_line_kind(*sketch, 2, LineKind::drift_outline).ok());
        Georef g;
        g.station_id = *station;
        g.azimuth_deg = 30;
        g.face_distance = 12.5;
        ASSERT_TRUE(store->save_georef(*sketch, g, {{10, 20, 520000.5, 6700000.25, 1001}}).ok());
        ASSERT_TRUE(store->set_georef_result(*sketch, {0.0125, 1}).ok());
        ASSERT_TRUE(store->set_pin({*sketch, 1, 1, 0, 0, 1}).ok());
        ASSERT_TRUE(store->add_model_version({0, "", store->files_dir() + "/model_1.ply", 3, 100, "first"}).ok());
        ASSERT_TRUE(store->set_state("screen", "Normals").ok());
    }
    auto store = ProjectStore::open(path);
    ASSERT_TRUE(store.ok()) << store.status().to_string();
    auto stations = store->stations();
    ASSERT_TRUE(stations.ok());
    ASSERT_EQ(stations->size(), 1u);
    EXPECT_EQ((*stations)[0].northing, 6700031.81);  // a double, to the last bit
    auto sketches = store->sketches();
    ASSERT_TRUE(sketches.ok());
    ASSERT_EQ(sketches->size(), 1u);
    ASSERT_TRUE((*sketches)[0].corners.has_value());
    EXPECT_EQ((*(*sketches)[0].corners)[7], 8.0);
    std::ifstream photo((*sketches)[0].image_path, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(photo), {}), std::string("\1\2\3\4\5"));
    auto lines = store->lines(1);
    ASSERT_TRUE(lines.ok());
    ASSERT_EQ(lines->size(), 2u);
    EXPECT_EQ((*lines)[0].xy, (std::vector<double>{0, 0, 10, 0, 20, 5}));
    EXPECT_EQ((*lines)[1].kind, LineKind::drift_outline);
    auto g = store->georef(1);
    ASSERT_TRUE(g.ok() && g->has_value());
    EXPECT_EQ((*g)->face_distance, 12.5);
    auto points = store->control_points(1);
    ASSERT_TRUE(points.ok());
    ASSERT_EQ(points->size(), 1u);
    EXPECT_EQ((*points)[0].northing, 6700000.25);
    auto result = store->georef_result(1);
    ASSERT_TRUE(result.ok() && result->has_value());
    EXPECT_EQ((*result)->rms, 0.0125);
    auto pins = store->pins();
    ASSERT_TRUE(pins.ok());
    ASSERT_EQ(pins->size(), 1u);
    auto versions = store->model_versions();
    ASSERT_TRUE(versions.ok());
    ASSERT_EQ(versions->size(), 1u);
    EXPECT_EQ((*versions)[0].mesh_path, store->files_dir() + "/model_1.ply");
    EXPECT_EQ(*store->state("model_version"), std::to_string((*versions)[0].id));
    EXPECT_EQ(*store->state("screen"), "Normals");
}

TEST(ProjectStore, SplitAndJoinKeepTheVerticesAndDropStalePins)
{
    auto store = ProjectStore::open(db_in("split_join"));
    ASSERT_TRUE(store.ok());
    auto sketch = store->add_sketch(std::vector<uint8_t>{0}, ".png");
    ASSERT_TRUE(sketch.ok());
    ASSERT_TRUE(store->replace_lines(*sketch, {line(4, {0, 0, 1, 0, 2, 0, 3, 0})}).ok());
    ASSERT_TRUE(store->set_pin({*sketch, 4, 0, 0, 1, 0}).ok());
    ASSERT_TRUE(store->set_pin({*sketch, 4, 2, 0, 1, 0}).ok());
    auto second = store->split_line(*sketch, 4, 2);
    ASSERT_TRUE(second.ok()) << second.status().to_string();
    EXPECT_EQ(*second, 5);
    auto lines = store->lines(*sketch);
    ASSERT_EQ(lines->size(), 2u);
    EXPECT_EQ((*lines)[0].xy, (std::vector<double>{0, 0, 1, 0, 2, 0}));
    EXPECT_EQ((*lines)[1].xy, (std::vector<double>{2, 0, 3, 0}));
    ASSERT_EQ(store->pins()->size(), 1u);  // segment 0 stays on line 4; segment 2 moved
    EXPECT_EQ(store->split_line(*sketch, 4, 0).status().code(), Errc::invalid_argument);

    // Joined at the nearest ends, whichever way the lines were drawn.
    ASSERT_TRUE(store->replace_lines(*sketch, {line(1, {0, 0, 1, 0}), line(2, {3, 0, 2, 0})}).ok());
    ASSERT_TRUE(store->join_lines(*sketch, 1, 2).ok());
    lines = store->lines(*sketch);
    ASSERT_EQ(lines->size(), 1u);
    EXPECT_EQ((*lines)[0].xy, (std::vector<double>{0, 0, 1, 0, 2, 0, 3, 0}));
    EXPECT_EQ(store->join_lines(*sketch, 1, 9).code(), Errc::not_found);
}

TEST(ProjectStore, ReplacingTheLinesDropsTheirPins)
{
    auto store = ProjectStore::open(db_in("replace"));
    ASSERT_TRUE(store.ok());
    auto sketch = store->add_sketch(std::vector<uint8_t>{0}, ".png");
    ASSERT_TRUE(store->replace_lines(*sketch, {line(1, {0, 0, 1, 0})}).ok());
    ASSERT_TRUE(store->set_pin({*sketch, 1, 0, 0, 1, 0}).ok());
    ASSERT_TRUE(store->replace_lines(*sketch, {line(1, {0, 0, 2, 0})}).ok());
    EXPECT_TRUE(store->pins()->empty());
    EXPECT_EQ(store->delete_line(*sketch, 1).code(), Errc::ok);
    EXPECT_EQ(store->delete_line(*sketch, 1).code(), Errc::not_found);
}

TEST(ProjectStore, AFileThatIsNotADatabaseIsRefusedClearly)
{
    const std::string path = db_in("garbage");
    std::ofstream(path, std::ios::binary) << std::string(8192, '\x5a');
    auto store = ProjectStore::open(path);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.status().code(), Errc::parse);
    EXPECT_NE(store.status().message().find("not a libcontour project"), std::string::npos);
    EXPECT_NE(store.status().message().find("not an SQLite database"), std::string::npos) << store.status().message();
}

TEST(ProjectStore, ADamagedProjectIsRefusedClearly)
{
    const std::string path = db_in("damaged");
    {
        auto store = ProjectStore::open(path);
        ASSERT_TRUE(store.ok());
        for (int i = 0; i < 200; ++i) {
            std::string name = "S";
            name += std::to_string(i);
            ASSERT_TRUE(store->add_station({0, name, 1, 2, 3}).ok());
        }
    }
    // Fold the WAL in, then overwrite a page in the middle of the file.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    {
        std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(4096 + 100);
        file << std::string(3000, '\xff');
    }
    auto store = ProjectStore::open(path);
    ASSERT_FALSE(store.ok());
    EXPECT_NE(store.status().message().find("damaged"), std::string::npos) << store.status().message();
}

TEST(ProjectStore, ASqliteFileOfAnotherProgramIsRefusedAndLeftAlone)
{
    const std::string path = db_in("foreign");
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE contacts(name TEXT); INSERT INTO contacts VALUES('x');", nullptr, nullptr,
                           nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    auto store = ProjectStore::open(path);
    ASSERT_FALSE(store.ok());
    EXPECT_NE(store.status().message().find("another program"), std::string::npos) << store.status().message();
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, "SELECT * FROM contacts", nullptr, nullptr, nullptr), SQLITE_OK);
    EXPECT_NE(sqlite3_exec(db, "SELECT * FROM sketches", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
}

TEST(ProjectStore, AProjectFromANewerVersionIsRefused)
{
    const std::string path = db_in("newer");
    ASSERT_TRUE(ProjectStore::open(path).ok());
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version=99", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    auto store = ProjectStore::open(path);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.status().code(), Errc::unsupported);
    EXPECT_NE(store.status().message().find("newer version"), std::string::npos);
}

TEST(ProjectStore, TheGeorefFormAsTypedIsKeptApartFromTheAppliedPlacement)
{
    const std::string path = db_in("draft");
    {
        auto store = ProjectStore::open(path);
        ASSERT_TRUE(store.ok());
        auto sketch = store->add_sketch(std::vector<uint8_t>{0}, ".png");
        ASSERT_TRUE(sketch.ok());
        EXPECT_FALSE(store->georef_draft(*sketch)->has_value());
        GeorefDraft draft;  // no station chosen yet, no control points: still worth keeping
        draft.georef.azimuth_deg = 31.5;
        ASSERT_TRUE(store->save_georef_draft(*sketch, draft).ok());
        draft.georef.kind = "left_rib";
        draft.points = {{10, 20, 520000.5, 6700000.25, 1001}, {30, 40, 520001.5, 6700001.25, 1002}};
        ASSERT_TRUE(store->save_georef_draft(*sketch, draft).ok());  // replaces the first
    }
    auto store = ProjectStore::open(path);
    ASSERT_TRUE(store.ok());
    auto draft = store->georef_draft(1);
    ASSERT_TRUE(draft.ok() && draft->has_value()) << draft.status().to_string();
    EXPECT_EQ((*draft)->georef.station_id, 0);
    EXPECT_EQ((*draft)->georef.azimuth_deg, 31.5);
    EXPECT_EQ((*draft)->georef.kind, "left_rib");
    ASSERT_EQ((*draft)->points.size(), 2u);
    EXPECT_EQ((*draft)->points[1], (ControlPoint{30, 40, 520001.5, 6700001.25, 1002}));
    // A draft is not a placement.
    EXPECT_FALSE(store->georef(1)->has_value());
    EXPECT_TRUE(store->control_points(1)->empty());
}

TEST(ProjectStore, AVersionOneProjectIsUpgradedInPlace)
{
    const std::string path = db_in("upgrade");
    {
        auto store = ProjectStore::open(path);
        ASSERT_TRUE(store.ok());
        ASSERT_TRUE(store->add_station({0, "S1", 1, 2, 3}).ok());
    }
    // What a version 1 app wrote: no georef_drafts table, model versions without how they were solved.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db,
                           "DROP TABLE georef_drafts; ALTER TABLE model_versions DROP COLUMN incremental; "
                           "ALTER TABLE model_versions DROP COLUMN cells_solved; "
                           "ALTER TABLE model_versions DROP COLUMN cells; "
                           "INSERT INTO model_versions(mesh_path, polylines, triangles, note) "
                           "VALUES('P.db.files/model_1.ply', 3, 100, 'update'); PRAGMA user_version=1",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    auto store = ProjectStore::open(path);
    ASSERT_TRUE(store.ok()) << store.status().to_string();
    EXPECT_EQ(store->stations()->size(), 1u);
    // The old version reads as not recorded; a new one keeps its stats.
    ASSERT_TRUE(store->add_model_version({0, "", store->files_dir() + "/model_2.ply", 3, 90, "update", true, 4, 20}).ok());
    auto versions = store->model_versions();
    ASSERT_TRUE(versions.ok());
    ASSERT_EQ(versions->size(), 2u);
    EXPECT_EQ((*versions)[0].cells, -1);
    EXPECT_EQ(solved_text((*versions)[0].incremental, (*versions)[0].cells_solved, (*versions)[0].cells), "");
    EXPECT_TRUE((*versions)[1].incremental);
    EXPECT_EQ((*versions)[1].cells_solved, 4);
    EXPECT_EQ((*versions)[1].cells, 20);
    EXPECT_EQ(solved_text(true, 4, 20), "re-solved 4 of 20 cells");
    EXPECT_EQ(solved_text(false, 20, 20), "solved afresh: 20 of 20 cells");
    auto sketch = store->add_sketch(std::vector<uint8_t>{0}, ".png");
    ASSERT_TRUE(sketch.ok());
    ASSERT_TRUE(store->save_georef_draft(*sketch, GeorefDraft{}).ok());
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* stmt = nullptr;
    ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &stmt, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
    EXPECT_EQ(sqlite3_column_int64(stmt, 0), kProjectSchemaVersion);
    sqlite3_finalize(stmt);
    sqlite3_close(db);
}
