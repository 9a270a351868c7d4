#include "contour/capture/sim_source.hpp"

#include "contour/image_io.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <thread>
#include <vector>

namespace contour::capture {
namespace {

bool is_image_file(const std::filesystem::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// Gray files become three equal channels, so every frame is bgr8.
Result<Frame> frame_of(const Image& image)
{
    Frame frame;
    frame.format = FrameFormat::bgr8;
    frame.width = image.width();
    frame.height = image.height();
    frame.stride = 3 * image.width();
    frame.data.resize(static_cast<size_t>(frame.stride) * frame.height);
    const int channels = channel_count(image.format());
    if (channels != 1 && channels != 3)
        return Status::error(Errc::unsupported, "images must be gray or BGR");
    for (int32_t y = 0; y < image.height(); ++y) {
        const uint8_t* in = image.view().row(y);
        uint8_t* out = frame.data.data() + static_cast<size_t>(y) * frame.stride;
        if (channels == 3) {
            std::memcpy(out, in, static_cast<size_t>(frame.stride));
            continue;
        }
        for (int32_t x = 0; x < image.width(); ++x) out[3 * x] = out[3 * x + 1] = out[3 * x + 2] = in[x];
    }
    return frame;
}

class SimSource final : public FrameSource {
public:
    SimSource(std::string directory, SimOptions options)
        : name_("sim:" + directory), directory_(std::move(directory)), options_(options) {}

    const std::string& name() const override { return name_; }

    Status open() override
    {
        std::error_code error;
        std::filesystem::directory_iterator it(directory_, error);
        if (error) return Status::error(Errc::device, name_ + ": cannot read the folder: " + error.message());
        files_.clear();
        for (const std::filesystem::directory_entry& entry : it) {
            if (entry.is_regular_file(error) && is_image_file(entry.path())) files_.push_back(entry.path().string());
        }
        if (files_.empty()) return Status::error(Errc::not_found, name_ + ": no PNG or JPEG files in the folder");
        std::sort(files_.begin(), files_.end());
        CT_ASSIGN_OR_RETURN(const Image first, load_image(files_[0]));
        size_ = {first.width(), first.height()};
        return Status::success();
    }

    Result<std::vector<FormatDescription>> list_formats() override
    {
        if (files_.empty()) return Status::error(Errc::invalid_argument, name_ + ": list formats before open");
        FormatDescription format;
        format.format = FrameFormat::bgr8;
        format.fourcc = 0x33524742;  // 'BGR3', V4L2_PIX_FMT_BGR24
        format.description = "image files";
        format.sizes = {size_};
        return std::vector<FormatDescription>{format};
    }

    // The files are played as they are: the only format is bgr8 and the only
    // size that of the first file.
    Result<CaptureConfig> configure(const CaptureConfig& wanted) override
    {
        if (files_.empty()) return Status::error(Errc::invalid_argument, name_ + ": configure before open");
        if (wanted.format != FrameFormat::bgr8)
            return Status::error(Errc::unsupported, name_ + ": plays bgr8 frames, not " +
                                                        frame_format_name(wanted.format));
        config_ = wanted;
        config_.size = size_;
        configured_ = true;
        return config_;
    }

    Status start() override
    {
        if (!configured_) return Status::error(Errc::invalid_argument, name_ + ": start before configure");
        started_ = true;
        sequence_ = 0;
        start_ = std::chrono::steady_clock::now();
        return Status::success();
    }

    Result<std::optional<Frame>> next_frame(std::chrono::milliseconds timeout) override
    {
        if (!started_) return Status::error(Errc::invalid_argument, name_ + ": next_frame before start");
        const auto now = std::chrono::steady_clock::now();
        const auto due = start_ + options_.frame_interval * static_cast<int64_t>(sequence_);
        if (due > now + timeout) {
            std::this_thread::sleep_for(timeout);
            return std::optional<Frame>();
        }
        std::this_thread::sleep_until(due);
        const std::string& file = files_[sequence_ % files_.size()];
        Result<Image> image = load_image(file);
        if (!image.ok()) return image.status().with_context(name_);
        CT_ASSIGN_OR_RETURN(Frame frame, frame_of(*image));
        frame.role = config_.role;
        frame.sequence = sequence_++;
        frame.timestamp = std::chrono::steady_clock::now().time_since_epoch();  // steady_clock is CLOCK_MONOTONIC
        return std::optional<Frame>(std::move(frame));
    }

    Status stop() override
    {
        started_ = false;
        return Status::success();
    }

private:
    std::string name_;
    std::string directory_;
    SimOptions options_;
    std::vector<std::string> files_;
    FrameSize size_;
    CaptureConfig config_;
    bool configured_ = false;
    bool started_ = false;
    uint64_t sequence_ = 0;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

std::unique_ptr<FrameSource> make_sim_source(const std::string& directory, SimOptions options)
{
    return std::make_unique<SimSource>(directory, options);
}

}  // namespace contour::capture
