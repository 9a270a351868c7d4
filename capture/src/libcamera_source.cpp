#include "contour/capture/libcamera_source.hpp"

#include "libcamera_mapping.hpp"

#include <libcamera/camera_manager.h>
#include <libcamera/framebuffer.h>
#include <libcamera/framebuffer_allocator.h>
#include <libcamera/request.h>
#include <sys/mman.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>

namespace contour::capture {
namespace {

struct Mapping {
    void* address = nullptr;
    size_t length = 0;
};

class LibcameraSource final : public FrameSource {
public:
    explicit LibcameraSource(std::string id) : id_(std::move(id)), name_("libcamera:" + id_) {}
    ~LibcameraSource() override
    {
        (void)stop();
        if (acquired_) camera_->release();
        camera_.reset();
        if (manager_) manager_->stop();
    }
    LibcameraSource(const LibcameraSource&) = delete;
    LibcameraSource& operator=(const LibcameraSource&) = delete;

    const std::string& name() const override { return name_; }

    Status open() override
    {
        if (manager_) return Status::error(Errc::invalid_argument, name_ + ": already open");
        manager_ = std::make_unique<libcamera::CameraManager>();
        if (const int error = manager_->start(); error < 0) {
            manager_.reset();
            return Status::error(Errc::device, name_ + ": the camera manager did not start: " + std::strerror(-error));
        }
        camera_ = manager_->get(id_);
        if (!camera_) {
            std::string ids;
            for (const std::shared_ptr<libcamera::Camera>& c : manager_->cameras()) ids += (ids.empty() ? "" : ", ") + c->id();
            return Status::error(Errc::not_found, name_ + ": no such camera (cameras: " + (ids.empty() ? "none" : ids) + ")");
        }
        if (const int error = camera_->acquire(); error < 0)
            return Status::error(Errc::device, name_ + ": cannot acquire the camera: " + std::strerror(-error));
        acquired_ = true;
        return Status::success();
    }

    Result<std::vector<FormatDescription>> list_formats() override
    {
        if (!acquired_) return Status::error(Errc::invalid_argument, name_ + ": list formats before open");
        std::unique_ptr<libcamera::CameraConfiguration> config =
            camera_->generateConfiguration({libcamera::StreamRole::Viewfinder});
        if (!config || config->size() == 0) return Status::error(Errc::device, name_ + ": no viewfinder stream");
        return describe_formats(config->at(0).formats());
    }

    Result<CaptureConfig> configure(const CaptureConfig& wanted) override
    {
        if (!acquired_) return Status::error(Errc::invalid_argument, name_ + ": configure before open");
        if (started_) return Status::error(Errc::invalid_argument, name_ + ": configure while streaming");
        camera_config_ = camera_->generateConfiguration({libcamera_role(wanted.role)});
        if (!camera_config_ || camera_config_->size() != 1)
            return Status::error(Errc::unsupported, name_ + ": the camera has no stream for this role");
        libcamera::StreamConfiguration& stream = camera_config_->at(0);
        apply_config(wanted, stream);
        const libcamera::CameraConfiguration::Status status = camera_config_->validate();
        Result<CaptureConfig> granted = granted_config(wanted, status, stream);
        if (!granted.ok()) return granted.status().with_context(name_);
        if (const int error = camera_->configure(camera_config_.get()); error < 0)
            return Status::error(Errc::device, name_ + ": configure: " + std::strerror(-error));
        config_ = *granted;
        stride_ = static_cast<int32_t>(stream.stride);
        configured_ = true;
        return config_;
    }

    Status start() override
    {
        if (!configured_) return Status::error(Errc::invalid_argument, name_ + ": start before configure");
        if (started_) return Status::success();
        Status status = allocate_and_map();
        if (status.ok()) {
            camera_->requestCompleted.connect(this, &LibcameraSource::request_completed);
            started_ = true;
            if (const int error = camera_->start(); error < 0)
                status = Status::error(Errc::device, name_ + ": start: " + std::strerror(-error));
            for (size_t i = 0; status.ok() && i < requests_.size(); ++i)
                if (const int error = camera_->queueRequest(requests_[i].get()); error < 0)
                    status = Status::error(Errc::device, name_ + ": queueRequest: " + std::strerror(-error));
        }
        if (!status.ok()) (void)stop();
        return status;
    }

    Result<std::optional<Frame>> next_frame(std::chrono::milliseconds timeout) override
    {
        if (!started_) return Status::error(Errc::invalid_argument, name_ + ": next_frame before start");
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
            libcamera::Request* request = nullptr;
            {
                std::unique_lock lock(mutex_);
                if (!completed_changed_.wait_until(lock, deadline, [&] { return !completed_.empty(); }))
                    return std::optional<Frame>();
                request = completed_.front();
                completed_.pop_front();
            }
            if (request->status() == libcamera::Request::RequestCancelled)
                return Status::error(Errc::device, name_ + ": the camera cancelled its requests (unplugged?)");
            const libcamera::FrameBuffer* buffer = request->buffers().begin()->second;
            const libcamera::FrameMetadata& metadata = buffer->metadata();
            Result<Frame> frame = Status::error(Errc::device, name_ + ": the camera reported a failed frame");
            if (metadata.status == libcamera::FrameMetadata::FrameSuccess) frame = frame_of(*buffer, metadata);
            request->reuse(libcamera::Request::ReuseBuffers);
            if (const int error = camera_->queueRequest(request); error < 0)
                return Status::error(Errc::device, name_ + ": queueRequest: " + std::strerror(-error));
            if (!frame.ok()) return frame.status();
            return std::optional<Frame>(std::move(frame).value());
        }
    }

    Status stop() override
    {
        if (started_) {
            camera_->stop();  // completes every queued request as cancelled
            camera_->requestCompleted.disconnect(this);
            started_ = false;
        }
        {
            std::lock_guard lock(mutex_);
            completed_.clear();
        }
        requests_.clear();
        for (const Mapping& m : mappings_) munmap(m.address, m.length);
        mappings_.clear();
        planes_.clear();
        if (allocator_) {
            allocator_->free(camera_config_->at(0).stream());
            allocator_.reset();
        }
        return Status::success();
    }

private:
    // Runs on libcamera's thread: hand the request over, nothing more.
    void request_completed(libcamera::Request* request)
    {
        {
            std::lock_guard lock(mutex_);
            completed_.push_back(request);
        }
        completed_changed_.notify_one();
    }

    Status allocate_and_map()
    {
        libcamera::Stream* stream = camera_config_->at(0).stream();
        allocator_ = std::make_unique<libcamera::FrameBufferAllocator>(camera_);
        if (const int error = allocator_->allocate(stream); error < 0)
            return Status::error(Errc::device, name_ + ": cannot allocate buffers: " + std::strerror(-error));
        for (const std::unique_ptr<libcamera::FrameBuffer>& buffer : allocator_->buffers(stream)) {
            std::vector<std::span<const uint8_t>>& planes = planes_[buffer.get()];
            for (const libcamera::FrameBuffer::Plane& plane : buffer->planes()) {
                // Planes may share one dmabuf at different offsets: map from 0 to the plane's end.
                const size_t length = size_t{plane.offset} + plane.length;
                void* address = mmap(nullptr, length, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
                if (address == MAP_FAILED)
                    return Status::error(Errc::device, name_ + ": cannot map a buffer: " + std::strerror(errno));
                mappings_.push_back({address, length});
                planes.emplace_back(static_cast<const uint8_t*>(address) + plane.offset, plane.length);
            }
            std::unique_ptr<libcamera::Request> request = camera_->createRequest();
            if (!request || request->addBuffer(stream, buffer.get()) < 0)
                return Status::error(Errc::device, name_ + ": cannot create a request");
            requests_.push_back(std::move(request));
        }
        return Status::success();
    }

    Result<Frame> frame_of(const libcamera::FrameBuffer& buffer, const libcamera::FrameMetadata& metadata) const
    {
        const std::vector<std::span<const uint8_t>>& mapped = planes_.at(&buffer);
        std::vector<std::span<const uint8_t>> used;
        for (size_t i = 0; i < mapped.size() && i < metadata.planes().size(); ++i)
            used.push_back(mapped[i].first(std::min<size_t>(metadata.planes()[i].bytesused, mapped[i].size())));
        Result<Frame> frame = assemble_frame(config_, stride_, used, metadata.sequence, metadata.timestamp);
        if (!frame.ok()) return frame.status().with_context(name_);
        return frame;
    }

    std::string id_;
    std::string name_;
    std::unique_ptr<libcamera::CameraManager> manager_;
    std::shared_ptr<libcamera::Camera> camera_;
    bool acquired_ = false;
    bool configured_ = false;
    bool started_ = false;
    std::unique_ptr<libcamera::CameraConfiguration> camera_config_;
    std::unique_ptr<libcamera::FrameBufferAllocator> allocator_;
    std::vector<std::unique_ptr<libcamera::Request>> requests_;
    std::map<const libcamera::FrameBuffer*, std::vector<std::span<const uint8_t>>> planes_;
    std::vector<Mapping> mappings_;
    CaptureConfig config_;
    int32_t stride_ = 0;
    std::mutex mutex_;
    std::condition_variable completed_changed_;
    std::deque<libcamera::Request*> completed_;
};

}  // namespace

std::unique_ptr<FrameSource> make_libcamera_source(const std::string& camera_id)
{
    return std::make_unique<LibcameraSource>(camera_id);
}

Result<std::vector<std::string>> list_libcamera_cameras()
{
    libcamera::CameraManager manager;
    if (const int error = manager.start(); error < 0)
        return Status::error(Errc::device, std::string("the libcamera camera manager did not start: ") +
                                               std::strerror(-error));
    std::vector<std::string> ids;
    for (const std::shared_ptr<libcamera::Camera>& camera : manager.cameras()) ids.push_back(camera->id());
    manager.stop();
    return ids;
}

}  // namespace contour::capture
