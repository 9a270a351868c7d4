#include "still_source.hpp"

#include "contour/atomic_file.hpp"

#include <algorithm>
#include <filesystem>

namespace contour::tablet {

Result<StillSource> StillSource::open(const std::string& dir)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    StillSource source;
    source.dir_ = dir;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") source.files_.push_back(it->path().filename().string());
    }
    if (ec) return Status::error(Errc::io, "reading the camera folder " + dir + ": " + ec.message());
    std::sort(source.files_.begin(), source.files_.end());
    return source;
}

Result<std::string> StillSource::path_of(const std::string& name) const
{
    for (const std::string& file : files_)
        if (file == name) return (std::filesystem::path(dir_) / file).string();
    return Status::error(Errc::not_found, "no photo " + name + " in " + dir_);
}

Result<std::vector<uint8_t>> read_bytes(const std::string& path)
{
    CT_ASSIGN_OR_RETURN(const std::string text, read_file(path, int64_t{256} << 20));
    return std::vector<uint8_t>(text.begin(), text.end());
}

}  // namespace contour::tablet
