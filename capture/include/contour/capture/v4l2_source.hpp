// V4L2 capture with mmap streaming: QUERYCAP, ENUM_FMT, ENUM_FRAMESIZES,
// S_FMT, REQBUFS, QUERYBUF + mmap, QBUF/DQBUF, STREAMON/STREAMOFF and poll.
//
// Every system call goes through V4l2Device, so the tests can put a fake
// driver behind it; the default calls the real syscalls.
#pragma once

#include "contour/capture/frame_source.hpp"

#include <poll.h>
#include <sys/types.h>

#include <cstddef>
#include <memory>
#include <string>

namespace contour::capture {

// The seam. `context` is handed back to every call (the fake's state).
// Each function follows its syscall's contract: -1 (or MAP_FAILED) and errno.
struct V4l2Device {
    void* context = nullptr;
    int (*open)(void* context, const char* path, int flags) = nullptr;
    int (*close)(void* context, int fd) = nullptr;
    int (*ioctl)(void* context, int fd, unsigned long request, void* arg) = nullptr;
    void* (*mmap)(void* context, size_t length, int prot, int flags, int fd, off_t offset) = nullptr;
    int (*munmap)(void* context, void* address, size_t length) = nullptr;
    int (*poll)(void* context, struct pollfd* fds, nfds_t count, int timeout_ms) = nullptr;
};

// open(2), close(2), ioctl(2) (retried on EINTR), mmap(2), munmap(2), poll(2).
V4l2Device system_v4l2_device();

std::unique_ptr<FrameSource> make_v4l2_source(const std::string& path, V4l2Device device = system_v4l2_device());

// V4L2 four-character codes of the formats converted here (V4L2_PIX_FMT_*).
bool frame_format_of_fourcc(uint32_t fourcc, FrameFormat& format) noexcept;
uint32_t fourcc_of(FrameFormat format) noexcept;

}  // namespace contour::capture
