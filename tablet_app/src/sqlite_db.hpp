// A thin owner of an SQLite connection and its prepared statements, reporting
// every failure as a contour::Status with SQLite's own message.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace contour::tablet {

class SqliteStatement {
public:
    SqliteStatement() = default;
    SqliteStatement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
    SqliteStatement(SqliteStatement&& other) noexcept;
    SqliteStatement& operator=(SqliteStatement&& other) noexcept;
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;
    ~SqliteStatement();

    // Parameters are 1-based, as in SQLite.
    SqliteStatement& bind(int index, int64_t value);
    SqliteStatement& bind(int index, double value);
    SqliteStatement& bind(int index, const std::string& value);
    SqliteStatement& bind_blob(int index, std::span<const double> values);

    // true: a row is ready; false: done.
    Result<bool> step();
    // Runs to completion, for statements that return no rows.
    Status run();

    int64_t column_int(int index) const;
    double column_double(int index) const;
    std::string column_text(int index) const;
    std::vector<double> column_doubles(int index) const;
    bool column_is_null(int index) const;

private:
    sqlite3* db_ = nullptr;
    sqlite3_stmt* stmt_ = nullptr;
};

class SqliteDb {
public:
    SqliteDb() = default;
    SqliteDb(SqliteDb&& other) noexcept;
    SqliteDb& operator=(SqliteDb&& other) noexcept;
    SqliteDb(const SqliteDb&) = delete;
    SqliteDb& operator=(const SqliteDb&) = delete;
    ~SqliteDb();

    // Opens (create: creating) the file read-write.
    static Result<SqliteDb> open(const std::string& path, bool create);

    Status exec(const std::string& sql);
    Result<SqliteStatement> prepare(const std::string& sql);
    // The single integer a PRAGMA or SELECT returns.
    Result<int64_t> query_int(const std::string& sql);
    int64_t last_insert_rowid() const;
    std::string last_error() const;

private:
    explicit SqliteDb(sqlite3* db) : db_(db) {}
    sqlite3* db_ = nullptr;
};

// Runs BEGIN IMMEDIATE now and ROLLBACK on destruction unless commit() succeeded:
// an edit that fails halfway leaves nothing behind.
class SqliteTransaction {
public:
    explicit SqliteTransaction(SqliteDb& db) : db_(db) {}
    SqliteTransaction(const SqliteTransaction&) = delete;
    SqliteTransaction& operator=(const SqliteTransaction&) = delete;
    ~SqliteTransaction();
    Status begin();
    Status commit();

private:
    SqliteDb& db_;
    bool open_ = false;
};

}  // namespace contour::tablet
