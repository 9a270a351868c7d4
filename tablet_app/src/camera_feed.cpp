#include "camera_feed.hpp"

#include "contour/capture/frame_conversion.hpp"

#include <stb_image_write.h>

namespace contour::tablet {

namespace {

// bgr8 needs no conversion; then the formats cheapest to convert.
int preference(capture::FrameFormat format)
{
    switch (format) {
    case capture::FrameFormat::bgr8: return 0;
    case capture::FrameFormat::yuyv: return 1;
    case capture::FrameFormat::nv12: return 2;
    default: return 3;
    }
}

// Room for a still and two previews: the UI shows the newest, older previews are dropped.
constexpr size_t kQueuedFrames = 3;

}  // namespace

Result<CameraFeed> CameraFeed::open(const std::string& spec)
{
    CT_ASSIGN_OR_RETURN(std::unique_ptr<capture::FrameSource> source, capture::make_frame_source(spec));
    CT_RETURN_IF_ERROR(source->open());
    CT_ASSIGN_OR_RETURN(const std::vector<capture::FormatDescription> formats, source->list_formats());
    if (formats.empty()) return Status::error(Errc::device, spec + " offers no formats");
    const capture::FormatDescription* best = &formats[0];
    for (const auto& f : formats)
        if (preference(f.format) < preference(best->format)) best = &f;
    capture::CaptureConfig wanted;
    wanted.format = best->format;
    wanted.role = capture::StreamRole::still;
    if (!best->sizes.empty()) wanted.size = best->sizes.back();
    CT_RETURN_IF_ERROR(source->configure(wanted).status());
    CT_RETURN_IF_ERROR(source->start());
    CameraFeed feed(source->name(), std::make_unique<capture::FrameQueue>(kQueuedFrames));
    feed.thread_ = std::make_unique<capture::CaptureThread>(std::move(source), *feed.queue_);
    return feed;
}

Status CameraFeed::ended()
{
    const Status status = thread_->stop();
    return status.ok() ? Status::error(Errc::device, name_ + ": the camera stopped") : status;
}

Result<bool> CameraFeed::poll(std::chrono::milliseconds timeout)
{
    std::optional<capture::Frame> newest = queue_->pop(timeout);
    if (!newest) {
        if (!thread_->running()) return ended();
        return false;
    }
    // Older frames are stale by now: show only the newest.
    while (std::optional<capture::Frame> next = queue_->pop(std::chrono::milliseconds(0))) newest = std::move(next);
    CT_RETURN_IF_ERROR(show(*newest));
    return true;
}

Status CameraFeed::take_still(std::chrono::milliseconds timeout)
{
    thread_->request_still();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        std::optional<capture::Frame> frame = queue_->pop(left);
        if (!frame) {
            if (!thread_->running()) return ended();
            continue;
        }
        if (frame->role == capture::StreamRole::still) return show(*frame);
    }
    CT_RETURN_IF_ERROR(thread_->take_still_error());
    return Status::error(Errc::device, name_ + ": no still within " + std::to_string(timeout.count()) + " ms");
}

Status CameraFeed::show(const capture::Frame& frame)
{
    CT_ASSIGN_OR_RETURN(const Image bgr, capture::frame_to_bgr(frame));
    width_ = bgr.width();
    height_ = bgr.height();
    const size_t pixels = static_cast<size_t>(width_) * static_cast<size_t>(height_);
    rgb_.resize(3 * pixels);
    rgba_.resize(4 * pixels);
    for (int32_t y = 0; y < height_; ++y) {
        const uint8_t* row = bgr.data() + y * bgr.stride();
        for (int32_t x = 0; x < width_; ++x) {
            const size_t i = static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
            const uint8_t* p = row + 3 * x;
            rgb_[3 * i] = rgba_[4 * i] = p[2];
            rgb_[3 * i + 1] = rgba_[4 * i + 1] = p[1];
            rgb_[3 * i + 2] = rgba_[4 * i + 2] = p[0];
            rgba_[4 * i + 3] = 255;
        }
    }
    ++sequence_;
    return Status::success();
}

Result<std::vector<uint8_t>> CameraFeed::latest_png() const
{
    if (!has_frame()) return Status::error(Errc::device, name() + ": no frame yet");
    std::vector<uint8_t> png;
    const auto sink = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
    };
    if (stbi_write_png_to_func(sink, &png, width_, height_, 3, rgb_.data(), width_ * 3) == 0)
        return Status::error(Errc::internal, "encoding the snapped frame as PNG");
    return png;
}

}  // namespace contour::tablet
