#include "fake_v4l2_device.hpp"

#include "contour/sketchsim/sketch.hpp"

#include <linux/videodev2.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace contour::testing {
namespace {

constexpr int64_t kFrameIntervalNs = 33'333'333;  // 30 frames a second
constexpr uint32_t kOffsetStep = 1u << 24;       // mmap offset of buffer i: i * step, as drivers hand out cookies

int64_t monotonic_ns()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

FakeV4l2Device& self(void* context) { return *static_cast<FakeV4l2Device*>(context); }

uint8_t clamp_byte(int32_t v) { return static_cast<uint8_t>(std::clamp(v, 0, 255)); }
uint8_t luma(const uint8_t* p) { return clamp_byte(16 + ((66 * p[2] + 129 * p[1] + 25 * p[0] + 128) >> 8)); }
uint8_t chroma_u(int32_t b, int32_t g, int32_t r) { return clamp_byte(128 + ((-38 * r - 74 * g + 112 * b + 128) >> 8)); }
uint8_t chroma_v(int32_t b, int32_t g, int32_t r) { return clamp_byte(128 + ((112 * r - 94 * g - 18 * b + 128) >> 8)); }

}  // namespace

std::vector<uint8_t> bgr_to_yuyv(const Image& bgr, int32_t stride)
{
    std::vector<uint8_t> out(static_cast<size_t>(stride) * bgr.height());
    for (int32_t y = 0; y < bgr.height(); ++y) {
        const uint8_t* in = bgr.view().row(y);
        uint8_t* o = out.data() + static_cast<size_t>(y) * stride;
        for (int32_t x = 0; x < bgr.width(); x += 2, in += 6, o += 4) {
            const int32_t b = (in[0] + in[3] + 1) / 2, g = (in[1] + in[4] + 1) / 2, r = (in[2] + in[5] + 1) / 2;
            o[0] = luma(in);
            o[1] = chroma_u(b, g, r);
            o[2] = luma(in + 3);
            o[3] = chroma_v(b, g, r);
        }
    }
    return out;
}

std::vector<uint8_t> bgr_to_nv12(const Image& bgr, int32_t stride)
{
    const int32_t w = bgr.width(), h = bgr.height();
    std::vector<uint8_t> out(static_cast<size_t>(stride) * (h + h / 2));
    for (int32_t y = 0; y < h; ++y)
        for (int32_t x = 0; x < w; ++x) out[static_cast<size_t>(y) * stride + x] = luma(bgr.view().row(y) + 3 * x);
    uint8_t* uv = out.data() + static_cast<size_t>(stride) * h;
    for (int32_t y = 0; y < h; y += 2) {
        for (int32_t x = 0; x < w; x += 2) {
            int32_t b = 0, g = 0, r = 0;
            for (int32_t dy = 0; dy < 2; ++dy)
                for (int32_t dx = 0; dx < 2; ++dx) {
                    const uint8_t* p = bgr.view().row(y + dy) + 3 * (x + dx);
                    b += p[0], g += p[1], r += p[2];
                }
            uint8_t* o = uv + static_cast<size_t>(y / 2) * stride + x;
            o[0] = chroma_u((b + 2) / 4, (g + 2) / 4, (r + 2) / 4);
            o[1] = chroma_v((b + 2) / 4, (g + 2) / 4, (r + 2) / 4);
        }
    }
    return out;
}

FakeV4l2Device::FakeV4l2Device(std::vector<FakeFormat> formats, FakeFaults faults)
    : formats_(std::move(formats)), faults_(faults)
{
    if (!formats_.empty() && !formats_[0].sizes.empty())
        set_format(formats_[0].fourcc, static_cast<uint32_t>(formats_[0].sizes[0].width),
                   static_cast<uint32_t>(formats_[0].sizes[0].height));
}

std::vector<FakeFormat> FakeV4l2Device::webcam_formats()
{
    const std::vector<capture::FrameSize> sizes{{320, 240}, {640, 480}, {1280, 720}};
    return {{V4L2_PIX_FMT_YUYV, sizes}, {V4L2_PIX_FMT_NV12, sizes}, {V4L2_PIX_FMT_MJPEG, sizes}};
}

capture::V4l2Device FakeV4l2Device::seam()
{
    capture::V4l2Device d;
    d.context = this;
    d.open = [](void* c, const char* path, int flags) { return self(c).open(path, flags); };
    d.close = [](void* c, int fd) { return self(c).close(fd); };
    d.ioctl = [](void* c, int fd, unsigned long request, void* arg) { return self(c).ioctl(fd, request, arg); };
    d.mmap = [](void* c, size_t length, int, int, int fd, off_t offset) { return self(c).mmap(length, fd, offset); };
    d.munmap = [](void* c, void* address, size_t length) { return self(c).munmap(address, length); };
    d.poll = [](void* c, struct pollfd* fds, nfds_t n, int timeout) { return self(c).poll(fds, n, timeout); };
    return d;
}

const Image& FakeV4l2Device::picture(int32_t width, int32_t height)
{
    const auto key = std::make_pair(width, height);
    auto it = pictures_.find(key);
    if (it == pictures_.end()) {
        sketchsim::SketchOptions options = sketchsim::varied_sketch_options(7, width, height);
        options.jpeg_quality = 90;  // MJPEG frames carry the same photo's JPEG
        sketchsim::SimulatedSketch sketch = sketchsim::generate_sketch(options);
        jpegs_[key] = sketch.encoded;
        it = pictures_.emplace(key, std::move(sketch.photo)).first;
    }
    return it->second;
}

int FakeV4l2Device::open(const char* path, int)
{
    if (std::strncmp(path, "/dev/video", 10) != 0) {
        errno = ENOENT;
        return -1;
    }
    ++opens;
    fds_.insert(next_fd_);
    return next_fd_++;
}

int FakeV4l2Device::close(int fd)
{
    if (fds_.erase(fd) == 0) {
        errno = EBADF;
        return -1;
    }
    ++closes;
    if (fds_.empty()) {  // the last close frees the queue, as a driver's release() does
        streaming_ = false;
        queue_.clear();
        for (Buffer& b : buffers_) b.queued = false;
    }
    return 0;
}

const FakeFormat* FakeV4l2Device::find_format(uint32_t fourcc) const
{
    for (const FakeFormat& f : formats_)
        if (f.fourcc == fourcc) return &f;
    return nullptr;
}

void FakeV4l2Device::set_format(uint32_t fourcc, uint32_t width, uint32_t height)
{
    const FakeFormat* format = find_format(fourcc);
    if (format == nullptr || faults_.substitute_format) format = &formats_[0];
    // The nearest offered size, as drivers negotiate.
    const capture::FrameSize* best = &format->sizes[0];
    for (const capture::FrameSize& s : format->sizes)
        if (std::abs(s.width - static_cast<int64_t>(width)) + std::abs(s.height - static_cast<int64_t>(height)) <
            std::abs(best->width - static_cast<int64_t>(width)) + std::abs(best->height - static_cast<int64_t>(height)))
            best = &s;
    fourcc_ = format->fourcc;
    width_ = static_cast<uint32_t>(best->width);
    height_ = static_cast<uint32_t>(best->height);
    const uint32_t padding = static_cast<uint32_t>(faults_.row_padding);
    switch (fourcc_) {
    case V4L2_PIX_FMT_YUYV: bytesperline_ = 2 * width_ + padding; sizeimage_ = bytesperline_ * height_; break;
    case V4L2_PIX_FMT_NV12: bytesperline_ = width_ + padding; sizeimage_ = bytesperline_ * height_ * 3 / 2; break;
    default: bytesperline_ = 0; sizeimage_ = width_ * height_ * 2; break;  // MJPEG: a worst-case bound
    }
}

void FakeV4l2Device::fill(Buffer& buffer, uint32_t& bytesused)
{
    const Image& bgr = picture(static_cast<int32_t>(width_), static_cast<int32_t>(height_));
    std::vector<uint8_t> bytes;
    if (fourcc_ == V4L2_PIX_FMT_YUYV) bytes = bgr_to_yuyv(bgr, static_cast<int32_t>(bytesperline_));
    else if (fourcc_ == V4L2_PIX_FMT_NV12) bytes = bgr_to_nv12(bgr, static_cast<int32_t>(bytesperline_));
    else bytes = jpegs_[{static_cast<int32_t>(width_), static_cast<int32_t>(height_)}];
    bytes.resize(std::min<size_t>(bytes.size(), buffer.memory.size()));
    std::copy(bytes.begin(), bytes.end(), buffer.memory.begin());
    bytesused = static_cast<uint32_t>(bytes.size());
    if (frames_delivered == faults_.short_frame) bytesused /= 2;
}

int FakeV4l2Device::ioctl(int fd, unsigned long request, void* arg)
{
    if (fds_.count(fd) == 0) {
        errno = EBADF;
        return -1;
    }
    if (unplugged()) {
        errno = ENODEV;
        return -1;
    }
    auto fail = [](int error) {
        errno = error;
        return -1;
    };
    switch (request) {
    case VIDIOC_QUERYCAP: {
        auto* cap = static_cast<v4l2_capability*>(arg);
        *cap = {};
        std::strcpy(reinterpret_cast<char*>(cap->driver), "fake");
        std::strcpy(reinterpret_cast<char*>(cap->card), "Fake sketch camera");
        cap->device_caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
        cap->capabilities = cap->device_caps | V4L2_CAP_DEVICE_CAPS;
        return 0;
    }
    case VIDIOC_ENUM_FMT: {
        auto* desc = static_cast<v4l2_fmtdesc*>(arg);
        if (desc->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || desc->index >= formats_.size()) return fail(EINVAL);
        desc->pixelformat = formats_[desc->index].fourcc;
        std::snprintf(reinterpret_cast<char*>(desc->description), sizeof desc->description, "fake %c%c%c%c",
                      static_cast<char>(desc->pixelformat & 0xff), static_cast<char>((desc->pixelformat >> 8) & 0xff),
                      static_cast<char>((desc->pixelformat >> 16) & 0xff), static_cast<char>(desc->pixelformat >> 24));
        return 0;
    }
    case VIDIOC_ENUM_FRAMESIZES: {
        auto* size = static_cast<v4l2_frmsizeenum*>(arg);
        const FakeFormat* format = find_format(size->pixel_format);
        if (format == nullptr || size->index >= format->sizes.size()) return fail(EINVAL);
        size->type = V4L2_FRMSIZE_TYPE_DISCRETE;
        size->discrete.width = static_cast<uint32_t>(format->sizes[size->index].width);
        size->discrete.height = static_cast<uint32_t>(format->sizes[size->index].height);
        return 0;
    }
    case VIDIOC_G_FMT:
    case VIDIOC_S_FMT: {
        auto* fmt = static_cast<v4l2_format*>(arg);
        if (fmt->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
        if (request == VIDIOC_S_FMT) {
            if (!buffers_.empty()) return fail(EBUSY);  // buffers allocated: the format is fixed
            set_format(fmt->fmt.pix.pixelformat, fmt->fmt.pix.width, fmt->fmt.pix.height);
        }
        fmt->fmt.pix.pixelformat = fourcc_;
        fmt->fmt.pix.width = width_;
        fmt->fmt.pix.height = height_;
        fmt->fmt.pix.bytesperline = bytesperline_;
        fmt->fmt.pix.sizeimage = sizeimage_;
        fmt->fmt.pix.field = V4L2_FIELD_NONE;
        return 0;
    }
    case VIDIOC_REQBUFS: {
        auto* req = static_cast<v4l2_requestbuffers*>(arg);
        if (req->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || req->memory != V4L2_MEMORY_MMAP) return fail(EINVAL);
        if (streaming_) return fail(EBUSY);
        for (const Buffer& b : buffers_)
            if (b.mappings > 0) return fail(EBUSY);  // freeing mapped memory would leave the caller dangling
        queue_.clear();
        buffers_.clear();
        req->count = std::min<uint32_t>(req->count, 8);
        buffers_.resize(req->count);
        for (Buffer& b : buffers_) b.memory.assign(sizeimage_, 0);
        return 0;
    }
    case VIDIOC_QUERYBUF:
    case VIDIOC_QBUF: {
        auto* buf = static_cast<v4l2_buffer*>(arg);
        if (buf->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || buf->memory != V4L2_MEMORY_MMAP ||
            buf->index >= buffers_.size())
            return fail(EINVAL);
        Buffer& b = buffers_[buf->index];
        if (request == VIDIOC_QBUF) {
            if (b.queued) return fail(EINVAL);
            b.queued = true;
            queue_.push_back(buf->index);
        }
        buf->length = static_cast<uint32_t>(b.memory.size());
        buf->m.offset = buf->index * kOffsetStep;
        buf->flags = b.queued ? V4L2_BUF_FLAG_QUEUED : 0;
        return 0;
    }
    case VIDIOC_DQBUF: {
        auto* buf = static_cast<v4l2_buffer*>(arg);
        if (!streaming_) return fail(EINVAL);
        if (queue_.empty()) return fail(EAGAIN);
        if (eagain_left_ > 0) {
            --eagain_left_;
            return fail(EAGAIN);
        }
        const uint32_t index = queue_.front();
        queue_.pop_front();
        Buffer& b = buffers_[index];
        b.queued = false;
        buf->index = index;
        fill(b, buf->bytesused);
        buf->length = static_cast<uint32_t>(b.memory.size());
        buf->m.offset = index * kOffsetStep;
        buf->sequence = sequence_++;
        const int64_t ns = start_ns_ + int64_t{buf->sequence} * kFrameIntervalNs;
        buf->timestamp.tv_sec = ns / 1'000'000'000;
        buf->timestamp.tv_usec = (ns % 1'000'000'000) / 1000;
        buf->flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
        buf->field = V4L2_FIELD_NONE;
        ++frames_delivered;
        eagain_left_ = faults_.eagain_before_frame;
        return 0;
    }
    case VIDIOC_STREAMON:
        if (buffers_.empty()) return fail(EINVAL);
        if (!streaming_) {
            streaming_ = true;
            sequence_ = 0;
            start_ns_ = monotonic_ns();
            eagain_left_ = faults_.eagain_before_frame;
        }
        return 0;
    case VIDIOC_STREAMOFF:
        streaming_ = false;
        queue_.clear();  // STREAMOFF returns every buffer to the caller
        for (Buffer& b : buffers_) b.queued = false;
        return 0;
    default:
        return fail(ENOTTY);
    }
}

void* FakeV4l2Device::mmap(size_t length, int fd, off_t offset)
{
    const auto index = static_cast<size_t>(offset / kOffsetStep);
    if (fds_.count(fd) == 0 || offset % kOffsetStep != 0 || index >= buffers_.size() ||
        length != buffers_[index].memory.size()) {
        errno = EINVAL;
        return MAP_FAILED;
    }
    ++maps;
    ++buffers_[index].mappings;
    return buffers_[index].memory.data();
}

int FakeV4l2Device::munmap(void* address, size_t length)
{
    for (Buffer& b : buffers_) {
        if (b.memory.data() == address && b.memory.size() == length && b.mappings > 0) {
            --b.mappings;
            ++unmaps;
            return 0;
        }
    }
    errno = EINVAL;
    return -1;
}

int FakeV4l2Device::poll(struct pollfd* fds, nfds_t count, int)
{
    if (count != 1 || fds_.count(fds[0].fd) == 0) {
        errno = EINVAL;
        return -1;
    }
    fds[0].revents = 0;
    if (faults_.unplug_in_poll >= 0 && frames_delivered >= faults_.unplug_in_poll) gone_ = true;
    if (unplugged()) fds[0].revents = POLLERR | POLLHUP;
    else if (!streaming_ || queue_.empty()) fds[0].revents = POLLERR;  // what vb2 says with nothing queued
    else if (!faults_.never_ready) fds[0].revents = POLLIN | POLLRDNORM;
    return fds[0].revents != 0 ? 1 : 0;
}

}  // namespace contour::testing
