#include "preview_converter.hpp"

#include "contour/capture/frame_conversion.hpp"

namespace contour::tablet {

namespace {

Result<ConvertedFrame> convert(const capture::Frame& frame)
{
    CT_ASSIGN_OR_RETURN(const Image bgr, capture::frame_to_bgr(frame));
    ConvertedFrame out;
    out.width = bgr.width();
    out.height = bgr.height();
    out.rgba.resize(4 * static_cast<size_t>(out.width) * static_cast<size_t>(out.height));
    for (int32_t y = 0; y < out.height; ++y) {
        const uint8_t* row = bgr.data() + y * bgr.stride();
        uint8_t* to = out.rgba.data() + 4 * static_cast<size_t>(y) * static_cast<size_t>(out.width);
        for (int32_t x = 0; x < out.width; ++x, row += 3, to += 4) {
            to[0] = row[2];
            to[1] = row[1];
            to[2] = row[0];
            to[3] = 255;
        }
    }
    return out;
}

// How long one wait on the queue lasts; the destructor closes the queue, so it never waits this long.
constexpr std::chrono::milliseconds kQueueWait{200};

}  // namespace

PreviewConverter::PreviewConverter(capture::FrameQueue& queue, std::function<void()> on_frame)
    : queue_(queue), on_frame_(std::move(on_frame)), thread_(&PreviewConverter::run, this)
{
}

PreviewConverter::~PreviewConverter()
{
    queue_.close();
    thread_.join();
}

void PreviewConverter::run()
{
    for (;;) {
        std::optional<capture::Frame> frame = queue_.pop(kQueueWait);
        if (!frame) {
            if (!queue_.closed()) continue;
            std::lock_guard lock(mutex_);
            ended_ = true;
            changed_.notify_all();
            return;
        }
        // A preview with a newer one queued behind it is stale, and one nobody shows is wasted: skip its conversion.
        if (frame->role != capture::StreamRole::still && (queue_.size() > 0 || !previews_wanted_)) {
            std::lock_guard lock(mutex_);
            ++superseded_;
            continue;
        }
        Result<ConvertedFrame> converted = convert(*frame);
        {
            std::lock_guard lock(mutex_);
            if (frame->role == capture::StreamRole::still) {
                still_ = std::move(converted);
            } else if (!converted.ok()) {
                preview_error_ = converted.status();
            } else {
                if (preview_) ++superseded_;
                preview_ = std::move(*converted);
            }
            changed_.notify_all();
        }
        if (on_frame_) on_frame_();
    }
}

std::optional<ConvertedFrame> PreviewConverter::take_preview(std::chrono::milliseconds timeout)
{
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return preview_.has_value() || ended_; });
    std::optional<ConvertedFrame> out = std::move(preview_);
    preview_.reset();
    return out;
}

void PreviewConverter::discard_still()
{
    std::lock_guard lock(mutex_);
    still_.reset();
}

std::optional<Result<ConvertedFrame>> PreviewConverter::take_still(std::chrono::milliseconds timeout)
{
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return still_.has_value() || ended_; });
    std::optional<Result<ConvertedFrame>> out = std::move(still_);
    still_.reset();
    return out;
}

Status PreviewConverter::take_preview_error()
{
    std::lock_guard lock(mutex_);
    Status out = preview_error_;
    preview_error_ = Status::success();
    return out;
}

bool PreviewConverter::ended() const
{
    std::lock_guard lock(mutex_);
    return ended_;
}

uint64_t PreviewConverter::superseded() const
{
    std::lock_guard lock(mutex_);
    return superseded_;
}

}  // namespace contour::tablet
