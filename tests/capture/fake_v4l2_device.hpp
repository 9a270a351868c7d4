// A fake V4L2 capture driver behind the V4l2Device seam: it keeps the state a
// real mmap-streaming driver keeps (negotiated format, buffer queue, sequence
// numbers, monotonic timestamps), fills each frame with a simulated sketch
// photo in the negotiated format, and misbehaves on demand.
#pragma once

#include "contour/capture/v4l2_source.hpp"
#include "contour/image.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <vector>

namespace contour::testing {

struct FakeFormat {
    uint32_t fourcc = 0;
    std::vector<capture::FrameSize> sizes;  // discrete sizes
};

struct FakeFaults {
    bool substitute_format = false;  // S_FMT answers every request with the first format listed
    int32_t eagain_before_frame = 0; // DQBUF says EAGAIN this many times before each frame
    bool never_ready = false;        // poll() always times out
    int32_t unplug_after = -1;       // after this many frames: POLLERR, and ENODEV from every ioctl
    int32_t unplug_in_poll = -1;     // the same, but while poll() waits for frame N (the requeue before it works)
    int32_t short_frame = -1;        // this frame's bytesused is half what it should be
    int32_t row_padding = 0;         // bytes added to every row (bytesperline > width * bpp)
};

class FakeV4l2Device {
public:
    explicit FakeV4l2Device(std::vector<FakeFormat> formats, FakeFaults faults = {});
    static std::vector<FakeFormat> webcam_formats();  // YUYV, NV12, MJPG at 320x240, 640x480, 1280x720

    capture::V4l2Device seam();

    // The BGR picture every frame shows at this size (a simulated sketch).
    const Image& picture(int32_t width, int32_t height);

    // For leak checks: every open and mmap must be matched.
    int32_t opens = 0, closes = 0, maps = 0, unmaps = 0;
    int32_t frames_delivered = 0;
    bool streaming() const { return streaming_; }

    int open(const char* path, int flags);
    int close(int fd);
    int ioctl(int fd, unsigned long request, void* arg);
    void* mmap(size_t length, int fd, off_t offset);
    int munmap(void* address, size_t length);
    int poll(struct pollfd* fds, nfds_t count, int timeout_ms);

private:
    struct Buffer {
        std::vector<uint8_t> memory;
        bool queued = false;
        int32_t mappings = 0;
    };
    bool unplugged() const
    {
        return gone_ || (faults_.unplug_after >= 0 && frames_delivered >= faults_.unplug_after);
    }
    const FakeFormat* find_format(uint32_t fourcc) const;
    void set_format(uint32_t fourcc, uint32_t width, uint32_t height);
    void fill(Buffer& buffer, uint32_t& bytesused);

    std::vector<FakeFormat> formats_;
    FakeFaults faults_;
    std::set<int> fds_;
    int next_fd_ = 100;
    uint32_t fourcc_ = 0, width_ = 0, height_ = 0, bytesperline_ = 0, sizeimage_ = 0;
    std::vector<Buffer> buffers_;
    std::deque<uint32_t> queue_;  // queued buffer indexes, in order
    bool streaming_ = false;
    bool gone_ = false;  // unplugged during a poll
    uint32_t sequence_ = 0;
    int64_t start_ns_ = 0;
    int32_t eagain_left_ = 0;
    std::map<std::pair<int32_t, int32_t>, Image> pictures_;
    std::map<std::pair<int32_t, int32_t>, std::vector<uint8_t>> jpegs_;
};

// BT.601 limited-range encoders, the inverse of the source's decoders.
std::vector<uint8_t> bgr_to_yuyv(const Image& bgr, int32_t stride);
std::vector<uint8_t> bgr_to_nv12(const Image& bgr, int32_t stride);

}  // namespace contour::testing
