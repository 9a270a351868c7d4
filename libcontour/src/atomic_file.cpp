#include "contour/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace contour {
namespace {

Status errno_status(const std::string& what, const std::string& path)
{
    return Status::error(Errc::io, what + " " + path + ": " + std::strerror(errno));
}

std::string parent_directory(const std::string& path)
{
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

Status write_all(int fd, const uint8_t* data, size_t size, const std::string& path)
{
    while (size > 0) {
        const ssize_t written = ::write(fd, data, size);
        if (written < 0) {
            if (errno == EINTR) continue;
            return errno_status("cannot write", path);
        }
        data += written;
        size -= static_cast<size_t>(written);
    }
    return Status::success();
}

}  // namespace

Status write_file_atomically(const std::string& path, std::span<const uint8_t> bytes)
{
    if (path.empty()) return Status::error(Errc::invalid_argument, "empty output path");
    std::string temp = path + ".tmp-XXXXXX";
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) return errno_status("cannot create a temporary file for", path);

    Status status = write_all(fd, bytes.data(), bytes.size(), temp);
    if (status.ok() && ::fsync(fd) != 0) status = errno_status("cannot fsync", temp);
    // mkstemp creates 0600; an exported file should be as readable as any other.
    if (status.ok()) ::fchmod(fd, 0644);
    if (::close(fd) != 0 && status.ok()) status = errno_status("cannot close", temp);
    if (status.ok() && std::rename(temp.c_str(), path.c_str()) != 0) status = errno_status("cannot rename onto", path);
    if (!status.ok()) {
        ::unlink(temp.c_str());
        return status;
    }

    // The rename is only durable once the directory entry is on disk.
    const int dir = ::open(parent_directory(path).c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return Status::success();
}

Status write_file_atomically(const std::string& path, std::string_view text)
{
    return write_file_atomically(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

Result<std::string> read_file(const std::string& path, int64_t max_bytes)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return errno_status("cannot open", path);
    struct stat info {};
    if (::fstat(fd, &info) != 0) {
        Status status = errno_status("cannot stat", path);
        ::close(fd);
        return status;
    }
    if (S_ISDIR(info.st_mode)) {
        ::close(fd);
        return Status::error(Errc::io, path + " is a directory");
    }
    if (info.st_size > max_bytes) {
        ::close(fd);
        return Status::error(Errc::out_of_memory, path + " is larger than " + std::to_string(max_bytes) + " bytes");
    }
    std::string content;
    content.resize(static_cast<size_t>(info.st_size));
    size_t done = 0;
    while (done < content.size()) {
        const ssize_t got = ::read(fd, content.data() + done, content.size() - done);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            Status status = errno_status("cannot read", path);
            ::close(fd);
            return status;
        }
        if (got == 0) break;  // the file shrank while we read it
        done += static_cast<size_t>(got);
    }
    content.resize(done);
    ::close(fd);
    return content;
}

}  // namespace contour
