#include "sqlite_db.hpp"

#include <sqlite3.h>

#include <cstring>
#include <utility>

namespace contour::tablet {

namespace {

Status sqlite_error(sqlite3* db, const std::string& what)
{
    const int code = db != nullptr ? sqlite3_extended_errcode(db) : SQLITE_ERROR;
    const std::string message = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
    const Errc errc = (code & 0xff) == SQLITE_NOMEM  ? Errc::out_of_memory
                      : (code & 0xff) == SQLITE_NOTADB || (code & 0xff) == SQLITE_CORRUPT ? Errc::parse
                                                                                           : Errc::io;
    return Status::error(errc, what + ": " + message);
}

}  // namespace

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), stmt_(std::exchange(other.stmt_, nullptr))
{
}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept
{
    if (this != &other) {
        sqlite3_finalize(stmt_);
        db_ = std::exchange(other.db_, nullptr);
        stmt_ = std::exchange(other.stmt_, nullptr);
    }
    return *this;
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement& SqliteStatement::bind(int index, int64_t value)
{
    sqlite3_bind_int64(stmt_, index, value);
    return *this;
}

SqliteStatement& SqliteStatement::bind(int index, double value)
{
    sqlite3_bind_double(stmt_, index, value);
    return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::string& value)
{
    sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
    return *this;
}

SqliteStatement& SqliteStatement::bind_blob(int index, std::span<const double> values)
{
    sqlite3_bind_blob64(stmt_, index, values.data(), values.size_bytes(), SQLITE_TRANSIENT);
    return *this;
}

Result<bool> SqliteStatement::step()
{
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    return sqlite_error(db_, "SQLite step");
}

Status SqliteStatement::run()
{
    for (;;) {
        CT_ASSIGN_OR_RETURN(const bool row, step());
        if (!row) return Status::success();
    }
}

int64_t SqliteStatement::column_int(int index) const { return sqlite3_column_int64(stmt_, index); }
double SqliteStatement::column_double(int index) const { return sqlite3_column_double(stmt_, index); }
bool SqliteStatement::column_is_null(int index) const { return sqlite3_column_type(stmt_, index) == SQLITE_NULL; }

std::string SqliteStatement::column_text(int index) const
{
    const unsigned char* text = sqlite3_column_text(stmt_, index);
    return text != nullptr ? std::string(reinterpret_cast<const char*>(text),
                                         static_cast<size_t>(sqlite3_column_bytes(stmt_, index)))
                           : std::string();
}

std::vector<double> SqliteStatement::column_doubles(int index) const
{
    const void* blob = sqlite3_column_blob(stmt_, index);
    const size_t bytes = static_cast<size_t>(sqlite3_column_bytes(stmt_, index));
    std::vector<double> values(bytes / sizeof(double));
    if (blob != nullptr && !values.empty()) std::memcpy(values.data(), blob, values.size() * sizeof(double));
    return values;
}

SqliteDb::SqliteDb(SqliteDb&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}

SqliteDb& SqliteDb::operator=(SqliteDb&& other) noexcept
{
    if (this != &other) {
        sqlite3_close(db_);
        db_ = std::exchange(other.db_, nullptr);
    }
    return *this;
}

SqliteDb::~SqliteDb() { sqlite3_close(db_); }

Result<SqliteDb> SqliteDb::open(const std::string& path, bool create)
{
    sqlite3* db = nullptr;
    const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_NOMUTEX;
    const int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
    SqliteDb owner(db);
    if (rc != SQLITE_OK) return sqlite_error(db, "opening " + path);
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 5000);
    return owner;
}

Status SqliteDb::exec(const std::string& sql)
{
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) return sqlite_error(db_, "SQLite");
    return Status::success();
}

Result<SqliteStatement> SqliteDb::prepare(const std::string& sql)
{
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
        sqlite3_finalize(stmt);
        return sqlite_error(db_, "SQLite prepare");
    }
    return SqliteStatement(db_, stmt);
}

Result<int64_t> SqliteDb::query_int(const std::string& sql)
{
    CT_ASSIGN_OR_RETURN(SqliteStatement stmt, prepare(sql));
    CT_ASSIGN_OR_RETURN(const bool row, stmt.step());
    return row ? stmt.column_int(0) : int64_t{0};
}

int64_t SqliteDb::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
std::string SqliteDb::last_error() const { return db_ != nullptr ? sqlite3_errmsg(db_) : ""; }

SqliteTransaction::~SqliteTransaction()
{
    if (open_) (void)db_.exec("ROLLBACK");
}

Status SqliteTransaction::begin()
{
    CT_RETURN_IF_ERROR(db_.exec("BEGIN IMMEDIATE"));
    open_ = true;
    return Status::success();
}

Status SqliteTransaction::commit()
{
    CT_RETURN_IF_ERROR(db_.exec("COMMIT"));
    open_ = false;
    return Status::success();
}

}  // namespace contour::tablet
