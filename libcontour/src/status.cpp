#include "contour/status.hpp"

namespace contour {

const char* errc_name(Errc code) noexcept
{
    switch (code) {
    case Errc::ok: return "ok";
    case Errc::invalid_argument: return "invalid argument";
    case Errc::out_of_memory: return "out of memory";
    case Errc::io: return "i/o error";
    case Errc::parse: return "parse error";
    case Errc::unsupported: return "unsupported";
    case Errc::numerical: return "numerical failure";
    case Errc::degenerate: return "degenerate input";
    case Errc::cancelled: return "cancelled";
    case Errc::not_found: return "not found";
    case Errc::internal: return "internal error";
    case Errc::device: return "device error";
    }
    return "unknown error";
}

std::string Status::to_string() const
{
    if (ok()) return "ok";
    std::string text = errc_name(code_);
    if (!message_.empty()) {
        text += ": ";
        text += message_;
    }
    return text;
}

Status Status::with_context(const std::string& context) const
{
    if (ok()) return *this;
    return Status(code_, context + ": " + message_);
}

}  // namespace contour
