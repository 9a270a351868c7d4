#include "camera_feed.hpp"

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

Result<CameraFeed> CameraFeed::open(const std::string& spec, std::function<void()> on_frame)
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
    feed.converter_ = std::make_unique<PreviewConverter>(*feed.queue_, std::move(on_frame));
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
    std::optional<ConvertedFrame> newest = converter_->take_preview(timeout);
    CT_RETURN_IF_ERROR(converter_->take_preview_error());
    if (!newest) {
        if (converter_->ended()) return ended();
        return false;
    }
    show(std::move(*newest));
    return true;
}

Status CameraFeed::take_still(std::chrono::milliseconds timeout)
{
    converter_->discard_still();  // one asked for earlier and given up on is not this one
    thread_->request_still();
    if (std::optional<Result<ConvertedFrame>> still = converter_->take_still(timeout)) {
        CT_RETURN_IF_ERROR(still->status());
        show(std::move(**still));
        return Status::success();
    }
    if (converter_->ended()) return ended();
    CT_RETURN_IF_ERROR(thread_->take_still_error());
    return Status::error(Errc::device, name_ + ": no still within " + std::to_string(timeout.count()) + " ms");
}

void CameraFeed::show(ConvertedFrame frame)
{
    shown_ = std::move(frame);
    ++sequence_;
}

Result<std::vector<uint8_t>> CameraFeed::latest_png() const
{
    if (!has_frame()) return Status::error(Errc::device, name() + ": no frame yet");
    std::vector<uint8_t> png;
    const auto sink = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
    };
    // RGB, not RGBA: the camera has no alpha. Converted here, once a snap, not for every preview.
    std::vector<uint8_t> rgb(shown_.rgba.size() / 4 * 3);
    for (size_t i = 0, j = 0; i < shown_.rgba.size(); i += 4, j += 3) {
        rgb[j] = shown_.rgba[i];
        rgb[j + 1] = shown_.rgba[i + 1];
        rgb[j + 2] = shown_.rgba[i + 2];
    }
    if (stbi_write_png_to_func(sink, &png, shown_.width, shown_.height, 3, rgb.data(), shown_.width * 3) == 0)
        return Status::error(Errc::internal, "encoding the snapped frame as PNG");
    return png;
}

}  // namespace contour::tablet
