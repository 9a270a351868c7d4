// contour capture --source /dev/videoN | libcamera:ID | sim:DIR --out frame.png
//                 [--timeout-ms N] [--format yuyv|mjpeg|nv12] [--size WxH]
//
// A public contract (issue 9): keep the options and exit codes as documented in kHelp.
#include "capture_command.hpp"

#include "command_line.hpp"

#include "contour/capture/frame_conversion.hpp"
#include "contour/capture/frame_source.hpp"
#include "contour/image_io.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace contour::cli {
namespace {

const char kHelp[] =
    "usage: contour capture --source /dev/videoN | libcamera:ID | sim:DIR --out frame.png\n"
    "                       [--timeout-ms N] [--format yuyv|mjpeg|nv12] [--size WxH]\n"
    "\n"
    "Takes one still frame from a camera and writes it as an 8-bit BGR image.\n"
    "\n"
    "  --source SRC      /dev/videoN: a V4L2 device (mmap streaming);\n"
    "                    libcamera:ID: a libcamera camera by id (builds with libcamera only);\n"
    "                    sim:DIR: the simulated camera, which plays the PNG and JPEG files in DIR\n"
    "                    in name order (its frames are bgr8, at the size of the first file).\n"
    "  --out FILE        the frame, by extension: .png or .jpg; written to a temporary file,\n"
    "                    synced and renamed, so no partial file is ever left under FILE.\n"
    "  --timeout-ms N    how long to wait for the frame (default 5000).\n"
    "  --format F        the camera format to ask for: yuyv, mjpeg or nv12 (default: the first\n"
    "                    the camera offers; sim:DIR offers bgr8 only).\n"
    "  --size WxH        the frame size to ask for; the camera grants the nearest it offers\n"
    "                    (default: the largest it offers).\n"
    "\n"
    "One line (source, format, size, sequence number) goes to standard output.\n"
    "Exit status: 0 success; 1 the camera failed, offers no such format, or sent no frame in time\n"
    "(one line on standard error); 2 a usage error.\n";

int fail(const std::string& message)
{
    std::fprintf(stderr, "contour capture: %s\n", message.c_str());
    return 1;
}

int usage(const std::string& message)
{
    std::fprintf(stderr, "contour capture: %s\n\n%s", message.c_str(), kHelp);
    return 2;
}

bool parse_int(std::string_view text, int32_t& value)
{
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && value > 0;
}

bool parse_size(const std::string& text, capture::FrameSize& size)
{
    const size_t x = text.find('x');
    if (x == std::string::npos) return false;
    const std::string_view view(text);
    return parse_int(view.substr(0, x), size.width) && parse_int(view.substr(x + 1), size.height) &&
           size.width <= kMaxImageSide && size.height <= kMaxImageSide;
}

// The format and size to ask for: the user's, else the camera's first format at its largest size.
Status choose_config(capture::FrameSource& source, const std::optional<capture::FrameFormat>& format,
                     const std::optional<capture::FrameSize>& size, capture::CaptureConfig& config)
{
    CT_ASSIGN_OR_RETURN(const std::vector<capture::FormatDescription> offered, source.list_formats());
    if (offered.empty()) return Status::error(Errc::unsupported, source.name() + ": offers no format we convert");
    const capture::FormatDescription* chosen = &offered[0];
    if (format) {
        const auto match = std::find_if(offered.begin(), offered.end(),
                                        [&](const capture::FormatDescription& f) { return f.format == *format; });
        // An unoffered format goes to configure, which names what the camera offers.
        chosen = match == offered.end() ? nullptr : &*match;
    }
    config.format = format ? *format : chosen->format;
    config.role = capture::StreamRole::still;
    if (size) config.size = *size;
    else if (chosen != nullptr && !chosen->sizes.empty()) config.size = chosen->sizes.back();
    return Status::success();
}

}  // namespace

int run_capture_command(const std::vector<std::string>& args)
{
    const ParsedOptions options =
        parse_options(args, {"--source", "--out", "--timeout-ms", "--format", "--size"}, {"--source", "--out"});
    if (options.help) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (!options.error.empty()) return usage(options.error);
    int32_t timeout_ms = 5000;
    if (options.has("--timeout-ms") && !parse_int(options.get("--timeout-ms"), timeout_ms))
        return usage("--timeout-ms must be a positive whole number, not '" + options.get("--timeout-ms") + "'");
    std::optional<capture::FrameFormat> format;
    if (options.has("--format")) {
        capture::FrameFormat parsed = capture::FrameFormat::yuyv;
        if (!capture::parse_frame_format(options.get("--format"), parsed))
            return usage("--format must be yuyv, mjpeg or nv12, not '" + options.get("--format") + "'");
        format = parsed;
    }
    std::optional<capture::FrameSize> size;
    if (options.has("--size")) {
        capture::FrameSize parsed;
        if (!parse_size(options.get("--size"), parsed))
            return usage("--size must be WxH in pixels, like 1280x720, not '" + options.get("--size") + "'");
        size = parsed;
    }
    const std::string out = options.get("--out");
    const size_t dot = out.find_last_of('.');
    const std::string extension = dot == std::string::npos ? "" : out.substr(dot);
    if (extension != ".png" && extension != ".jpg" && extension != ".jpeg")
        return usage("--out must end in .png or .jpg, not '" + out + "'");

    Result<std::unique_ptr<capture::FrameSource>> made = capture::make_frame_source(options.get("--source"));
    if (!made.ok()) return fail(made.status().message());
    capture::FrameSource& source = **made;
    if (const Status opened = source.open(); !opened.ok()) return fail(opened.message());
    capture::CaptureConfig wanted;
    if (const Status chosen = choose_config(source, format, size, wanted); !chosen.ok()) return fail(chosen.message());
    const Result<capture::CaptureConfig> granted = source.configure(wanted);
    if (!granted.ok()) return fail(granted.status().message());
    if (const Status started = source.start(); !started.ok()) return fail(started.message());
    Result<std::optional<capture::Frame>> frame = source.next_frame(std::chrono::milliseconds(timeout_ms));
    const Status stopped = source.stop();
    if (!frame.ok()) return fail(frame.status().message());
    if (!frame->has_value())
        return fail(source.name() + ": no frame within " + std::to_string(timeout_ms) + " ms");
    if (!stopped.ok()) return fail(stopped.message());
    const Result<Image> image = capture::frame_to_bgr(**frame);
    if (!image.ok()) return fail(source.name() + ": " + image.status().message());
    if (const Status saved = save_image(out, image->view()); !saved.ok()) return fail(saved.message());
    std::printf("captured %s %s %dx%d frame %llu -> %s\n", source.name().c_str(),
                capture::frame_format_name((*frame)->format), image->width(), image->height(),
                static_cast<unsigned long long>((*frame)->sequence), out.c_str());
    return 0;
}

}  // namespace contour::cli
