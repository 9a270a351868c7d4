// Status and Result<T>: the core's only way of reporting failure.
//
// The core never throws (it builds with -fno-exceptions); every operation that
// can fail returns a Status or a Result<T>. Codes mirror the C ABI's published
// values (capi/include/contour.h), so the C layer maps them one to one.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace contour {

// Values are part of the C ABI: never renumber, only append.
enum class Errc : int {
    ok = 0,
    invalid_argument = -1,  // a caller-supplied value is out of range, NaN, NULL, ...
    out_of_memory = -2,     // an allocation failed or would exceed a documented limit
    io = -3,                // a file could not be opened, read or written
    parse = -4,             // a file or buffer is not in the expected format
    unsupported = -5,       // valid input the library does not handle (yet)
    numerical = -6,         // a solve is singular or too ill-conditioned to trust
    degenerate = -7,        // geometry too degenerate for the operation (collinear, empty)
    cancelled = -8,         // the caller's progress callback asked to stop
    not_found = -9,         // an id or handle that does not exist
    internal = -10,         // a bug or an unexpected failure in a dependency
    device = -11,           // a camera or other device failed
};

const char* errc_name(Errc code) noexcept;

class [[nodiscard]] Status {
public:
    Status() = default;  // ok
    static Status success() { return Status(); }
    static Status error(Errc code, std::string message)
    {
        assert(code != Errc::ok);
        return Status(code, std::move(message));
    }

    bool ok() const noexcept { return code_ == Errc::ok; }
    Errc code() const noexcept { return code_; }
    const std::string& message() const noexcept { return message_; }

    // "parse: P.csv:12: expected 4 fields, got 3"
    std::string to_string() const;

    // Prefixes context to the message, keeping the code: errors gain the
    // caller's view ("reading P.csv: ...") as they travel up.
    Status with_context(const std::string& context) const;

private:
    Status(Errc code, std::string message) : code_(code), message_(std::move(message)) {}

    Errc code_ = Errc::ok;
    std::string message_;
};

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
    Result(Status status) : status_(std::move(status))  // NOLINT(google-explicit-constructor)
    {
        assert(!status_.ok() && "a Result built from a Status must carry an error");
    }

    bool ok() const noexcept { return value_.has_value(); }
    const Status& status() const noexcept { return status_; }

    // Accessing the value of a failed Result is a bug, not an input error.
    T& value() & { assert(ok()); return *value_; }
    const T& value() const& { assert(ok()); return *value_; }
    T&& value() && { assert(ok()); return std::move(*value_); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

private:
    Status status_;
    std::optional<T> value_;
};

}  // namespace contour

// Propagate a failed Status from an expression that yields a Status.
#define CT_RETURN_IF_ERROR(expr)                 \
    do {                                         \
        ::contour::Status ct_status_ = (expr);   \
        if (!ct_status_.ok()) return ct_status_; \
    } while (0)

#define CT_CONCAT_INNER_(a, b) a##b
#define CT_CONCAT_(a, b) CT_CONCAT_INNER_(a, b)

// `CT_ASSIGN_OR_RETURN(auto x, make_x());` declares x from a Result or returns its Status.
#define CT_ASSIGN_OR_RETURN(decl, expr) CT_ASSIGN_OR_RETURN_IMPL_(CT_CONCAT_(ct_result_, __LINE__), decl, expr)
#define CT_ASSIGN_OR_RETURN_IMPL_(tmp, decl, expr) \
    auto tmp = (expr);                             \
    if (!tmp.ok()) return tmp.status();            \
    decl = std::move(tmp).value()
