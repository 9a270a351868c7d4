#include "contour/capture/v4l2_source.hpp"

#include "contour/capture/frame_conversion.hpp"

#include <linux/videodev2.h>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

namespace contour::capture {
namespace {

int system_open(void*, const char* path, int flags) { return ::open(path, flags); }
int system_close(void*, int fd) { return ::close(fd); }
int system_ioctl(void*, int fd, unsigned long request, void* arg)
{
    int result = 0;
    do result = ::ioctl(fd, request, arg);
    while (result == -1 && errno == EINTR);
    return result;
}
void* system_mmap(void*, size_t length, int prot, int flags, int fd, off_t offset)
{
    return ::mmap(nullptr, length, prot, flags, fd, offset);
}
int system_munmap(void*, void* address, size_t length) { return ::munmap(address, length); }
int system_poll(void*, struct pollfd* fds, nfds_t count, int timeout_ms) { return ::poll(fds, count, timeout_ms); }

std::string fourcc_text(uint32_t fourcc)
{
    std::string text;
    for (int i = 0; i < 4; ++i) text += static_cast<char>((fourcc >> (8 * i)) & 0xff);
    return text;
}

std::string errno_text(int error) { return std::strerror(error); }

struct MappedBuffer {
    void* address = nullptr;
    size_t length = 0;
};

class V4l2Source final : public FrameSource {
public:
    V4l2Source(std::string path, V4l2Device device) : path_(std::move(path)), device_(device) {}
    ~V4l2Source() override
    {
        (void)stop();
        if (fd_ >= 0) device_.close(device_.context, fd_);
    }
    V4l2Source(const V4l2Source&) = delete;
    V4l2Source& operator=(const V4l2Source&) = delete;

    const std::string& name() const override { return path_; }

    Status open() override
    {
        if (fd_ >= 0) return Status::error(Errc::invalid_argument, path_ + ": already open");
        // Non-blocking: DQBUF must never hang; poll() does the waiting, with a timeout.
        fd_ = device_.open(device_.context, path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) return Status::error(Errc::device, path_ + ": cannot open: " + errno_text(errno));
        v4l2_capability cap{};
        if (xioctl(VIDIOC_QUERYCAP, &cap) < 0) return close_with(path_ + ": not a V4L2 device (QUERYCAP: " +
                                                                 errno_text(errno) + ")");
        const uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
        if ((caps & V4L2_CAP_VIDEO_CAPTURE) == 0) return close_with(path_ + ": not a video capture device");
        if ((caps & V4L2_CAP_STREAMING) == 0) return close_with(path_ + ": the driver cannot stream (no mmap I/O)");
        return Status::success();
    }

    Result<std::vector<FormatDescription>> list_formats() override
    {
        CT_RETURN_IF_ERROR(require_open("list formats"));
        std::vector<FormatDescription> formats;
        for (uint32_t index = 0;; ++index) {
            v4l2_fmtdesc desc{};
            desc.index = index;
            desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            if (xioctl(VIDIOC_ENUM_FMT, &desc) < 0) {
                if (errno == EINVAL) break;  // the end of the list
                return device_error("ENUM_FMT");
            }
            FormatDescription format;
            if (!frame_format_of_fourcc(desc.pixelformat, format.format)) continue;  // no converter for it
            format.fourcc = desc.pixelformat;
            format.description = reinterpret_cast<const char*>(desc.description);
            CT_ASSIGN_OR_RETURN(format.sizes, frame_sizes(desc.pixelformat));
            formats.push_back(std::move(format));
        }
        return formats;
    }

    Result<CaptureConfig> configure(const CaptureConfig& wanted) override
    {
        CT_RETURN_IF_ERROR(require_open("configure"));
        if (streaming_) return Status::error(Errc::invalid_argument, path_ + ": configure while streaming");
        if (wanted.size.width <= 0 || wanted.size.height <= 0 || wanted.buffer_count < 2 || wanted.buffer_count > 32)
            return Status::error(Errc::invalid_argument, path_ + ": size must be positive and 2..32 buffers");
        CT_ASSIGN_OR_RETURN(const std::vector<FormatDescription> offered, list_formats());
        const auto match = std::find_if(offered.begin(), offered.end(),
                                        [&](const FormatDescription& f) { return f.format == wanted.format; });
        if (match == offered.end()) {
            std::string names;
            for (const FormatDescription& f : offered) names += (names.empty() ? "" : ", ") + fourcc_text(f.fourcc);
            return Status::error(Errc::unsupported, path_ + ": the device does not offer " +
                                                        frame_format_name(wanted.format) + " (it offers " +
                                                        (names.empty() ? "nothing we convert" : names) + ")");
        }
        v4l2_format fmt{};
        fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        fmt.fmt.pix.width = static_cast<uint32_t>(wanted.size.width);
        fmt.fmt.pix.height = static_cast<uint32_t>(wanted.size.height);
        fmt.fmt.pix.pixelformat = fourcc_of(wanted.format);
        fmt.fmt.pix.field = V4L2_FIELD_NONE;
        if (xioctl(VIDIOC_S_FMT, &fmt) < 0) return device_error("S_FMT");
        // Drivers answer an impossible request with what they can do instead: check it.
        if (fmt.fmt.pix.pixelformat != fourcc_of(wanted.format))
            return Status::error(Errc::unsupported, path_ + ": asked for " + fourcc_text(fourcc_of(wanted.format)) +
                                                        ", the driver set " + fourcc_text(fmt.fmt.pix.pixelformat));
        const auto width = static_cast<int64_t>(fmt.fmt.pix.width);
        const auto height = static_cast<int64_t>(fmt.fmt.pix.height);
        if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
            return Status::error(Errc::device, path_ + ": the driver set an impossible size " +
                                                   std::to_string(width) + "x" + std::to_string(height));
        config_ = wanted;
        config_.size = {static_cast<int32_t>(width), static_cast<int32_t>(height)};
        stride_ = static_cast<int32_t>(std::min<uint32_t>(fmt.fmt.pix.bytesperline, 1u << 20));
        if (wanted.format != FrameFormat::mjpeg && stride_ < minimum_stride(wanted.format, config_.size.width))
            stride_ = minimum_stride(wanted.format, config_.size.width);  // some drivers leave bytesperline 0
        configured_ = true;
        return config_;
    }

    Status start() override
    {
        CT_RETURN_IF_ERROR(require_open("start"));
        if (!configured_) return Status::error(Errc::invalid_argument, path_ + ": start before configure");
        if (streaming_) return Status::success();
        Status status = map_and_queue_buffers();
        if (status.ok()) {
            v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            if (xioctl(VIDIOC_STREAMON, &type) < 0) status = device_error("STREAMON");
        }
        if (!status.ok()) {
            release_buffers();
            return status;
        }
        streaming_ = true;
        return Status::success();
    }

    Result<std::optional<Frame>> next_frame(std::chrono::milliseconds timeout) override
    {
        if (!streaming_) return Status::error(Errc::invalid_argument, path_ + ": next_frame before start");
        if (!requeue_error_.ok()) return requeue_error_;
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (true) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                                    std::chrono::steady_clock::now());
            pollfd fds{fd_, POLLIN, 0};
            const int ready = device_.poll(device_.context, &fds, 1, static_cast<int>(std::max<int64_t>(0, left.count())));
            if (ready < 0) {
                if (errno == EINTR) continue;
                return device_error("poll");
            }
            if (ready == 0) return std::optional<Frame>();
            // POLLERR: let DQBUF say what went wrong (ENODEV when unplugged).
            v4l2_buffer buf{};
            buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            buf.memory = V4L2_MEMORY_MMAP;
            if (xioctl(VIDIOC_DQBUF, &buf) < 0) {
                if (errno == EAGAIN) {  // woken without a frame: wait again until the deadline
                    if (std::chrono::steady_clock::now() >= deadline) return std::optional<Frame>();
                    continue;
                }
                if (errno == ENODEV) return Status::error(Errc::device, path_ + ": the device was unplugged");
                return device_error("DQBUF");
            }
            if (buf.index >= buffers_.size())
                return Status::error(Errc::device, path_ + ": the driver returned unknown buffer " +
                                                       std::to_string(buf.index));
            Result<Frame> frame = copy_frame(buf);
            const bool corrupt = (buf.flags & V4L2_BUF_FLAG_ERROR) != 0;
            if (xioctl(VIDIOC_QBUF, &buf) < 0) {
                // The frame in hand is good: deliver it, report the failure on the next call.
                requeue_error_ = errno == ENODEV ? Status::error(Errc::device, path_ + ": the device was unplugged")
                                                 : device_error("QBUF");
                if (!frame.ok() || corrupt) return requeue_error_;
            }
            if (corrupt) continue;  // the driver flagged it: skip
            if (!frame.ok()) return frame.status();
            return std::optional<Frame>(std::move(frame).value());
        }
    }

    // Releases the buffers even when the device has gone; STREAMOFF's failure
    // on a vanished device was already reported by next_frame.
    Status stop() override
    {
        if (!streaming_ && buffers_.empty()) return Status::success();
        Status status;
        if (streaming_) {
            v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            if (xioctl(VIDIOC_STREAMOFF, &type) < 0 && errno != ENODEV) status = device_error("STREAMOFF");
            streaming_ = false;
        }
        requeue_error_ = Status();
        release_buffers();
        return status;
    }

private:
    int xioctl(unsigned long request, void* arg) { return device_.ioctl(device_.context, fd_, request, arg); }

    Status device_error(const char* what) const
    {
        return Status::error(Errc::device, path_ + ": " + what + ": " + errno_text(errno));
    }

    Status require_open(const char* what) const
    {
        if (fd_ < 0) return Status::error(Errc::invalid_argument, path_ + ": " + what + " before open");
        return Status::success();
    }

    Status close_with(const std::string& message)
    {
        device_.close(device_.context, fd_);
        fd_ = -1;
        return Status::error(Errc::device, message);
    }

    Result<std::vector<FrameSize>> frame_sizes(uint32_t fourcc)
    {
        std::vector<FrameSize> sizes;
        for (uint32_t index = 0;; ++index) {
            v4l2_frmsizeenum size{};
            size.index = index;
            size.pixel_format = fourcc;
            if (xioctl(VIDIOC_ENUM_FRAMESIZES, &size) < 0) {
                if (errno == EINVAL || errno == ENOTTY) break;  // the end, or a driver without the ioctl
                return device_error("ENUM_FRAMESIZES");
            }
            if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
                sizes.push_back({static_cast<int32_t>(size.discrete.width), static_cast<int32_t>(size.discrete.height)});
                continue;
            }
            // Stepwise or continuous: the range's ends stand for it.
            sizes.push_back({static_cast<int32_t>(size.stepwise.min_width), static_cast<int32_t>(size.stepwise.min_height)});
            sizes.push_back({static_cast<int32_t>(size.stepwise.max_width), static_cast<int32_t>(size.stepwise.max_height)});
            break;
        }
        std::sort(sizes.begin(), sizes.end(), [](const FrameSize& a, const FrameSize& b) {
            return int64_t{a.width} * a.height < int64_t{b.width} * b.height;
        });
        return sizes;
    }

    Status map_and_queue_buffers()
    {
        v4l2_requestbuffers request{};
        request.count = static_cast<uint32_t>(config_.buffer_count);
        request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        request.memory = V4L2_MEMORY_MMAP;
        if (xioctl(VIDIOC_REQBUFS, &request) < 0) return device_error("REQBUFS");
        requested_ = true;
        if (request.count < 2 || request.count > 32)
            return Status::error(Errc::device, path_ + ": the driver granted " + std::to_string(request.count) +
                                                   " buffers (2..32 needed)");
        for (uint32_t index = 0; index < request.count; ++index) {
            v4l2_buffer buf{};
            buf.index = index;
            buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            buf.memory = V4L2_MEMORY_MMAP;
            if (xioctl(VIDIOC_QUERYBUF, &buf) < 0) return device_error("QUERYBUF");
            void* address = device_.mmap(device_.context, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_,
                                         static_cast<off_t>(buf.m.offset));
            if (address == MAP_FAILED) return device_error("mmap");
            buffers_.push_back({address, buf.length});
            if (xioctl(VIDIOC_QBUF, &buf) < 0) return device_error("QBUF");
        }
        return Status::success();
    }

    void release_buffers()
    {
        for (const MappedBuffer& b : buffers_) device_.munmap(device_.context, b.address, b.length);
        buffers_.clear();
        if (requested_) {
            v4l2_requestbuffers request{};
            request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            request.memory = V4L2_MEMORY_MMAP;
            (void)xioctl(VIDIOC_REQBUFS, &request);  // count 0 frees the driver's buffers; fails if unplugged
            requested_ = false;
        }
    }

    Result<Frame> copy_frame(const v4l2_buffer& buf) const
    {
        const MappedBuffer& mapped = buffers_[buf.index];
        if (buf.bytesused > mapped.length)
            return Status::error(Errc::device, path_ + ": the driver reported " + std::to_string(buf.bytesused) +
                                                   " bytes in a " + std::to_string(mapped.length) + "-byte buffer");
        const int64_t needed = required_frame_bytes(config_.format, config_.size.height, stride_);
        if (buf.bytesused == 0 || static_cast<int64_t>(buf.bytesused) < needed)
            return Status::error(Errc::device, path_ + ": short frame " + std::to_string(buf.sequence) + ": " +
                                                   std::to_string(buf.bytesused) + " bytes, " +
                                                   std::to_string(needed) + " expected");
        Frame frame;
        frame.format = config_.format;
        frame.role = config_.role;
        frame.width = config_.size.width;
        frame.height = config_.size.height;
        frame.stride = config_.format == FrameFormat::mjpeg ? 0 : stride_;
        frame.sequence = buf.sequence;
        frame.timestamp = std::chrono::seconds(buf.timestamp.tv_sec) + std::chrono::microseconds(buf.timestamp.tv_usec);
        const auto* bytes = static_cast<const uint8_t*>(mapped.address);
        frame.data.assign(bytes, bytes + buf.bytesused);
        return frame;
    }

    std::string path_;
    V4l2Device device_;
    int fd_ = -1;
    CaptureConfig config_;
    int32_t stride_ = 0;
    bool configured_ = false;
    bool requested_ = false;
    bool streaming_ = false;
    Status requeue_error_;  // a buffer could not be requeued: the stream is broken
    std::vector<MappedBuffer> buffers_;
};

}  // namespace

V4l2Device system_v4l2_device()
{
    V4l2Device device;
    device.open = system_open;
    device.close = system_close;
    device.ioctl = system_ioctl;
    device.mmap = system_mmap;
    device.munmap = system_munmap;
    device.poll = system_poll;
    return device;
}

std::unique_ptr<FrameSource> make_v4l2_source(const std::string& path, V4l2Device device)
{
    return std::make_unique<V4l2Source>(path, device);
}

bool frame_format_of_fourcc(uint32_t fourcc, FrameFormat& format) noexcept
{
    switch (fourcc) {
    case V4L2_PIX_FMT_YUYV: format = FrameFormat::yuyv; return true;
    case V4L2_PIX_FMT_NV12: format = FrameFormat::nv12; return true;
    case V4L2_PIX_FMT_MJPEG: format = FrameFormat::mjpeg; return true;
    case V4L2_PIX_FMT_BGR24: format = FrameFormat::bgr8; return true;
    default: return false;
    }
}

uint32_t fourcc_of(FrameFormat format) noexcept
{
    switch (format) {
    case FrameFormat::yuyv: return V4L2_PIX_FMT_YUYV;
    case FrameFormat::nv12: return V4L2_PIX_FMT_NV12;
    case FrameFormat::mjpeg: return V4L2_PIX_FMT_MJPEG;
    case FrameFormat::bgr8: return V4L2_PIX_FMT_BGR24;
    }
    return 0;
}

}  // namespace contour::capture
