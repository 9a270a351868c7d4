#include "contour/capture/frame_source.hpp"

#include "contour/capture/sim_source.hpp"
#include "contour/capture/v4l2_source.hpp"
#ifdef CONTOUR_HAVE_LIBCAMERA
#include "contour/capture/libcamera_source.hpp"
#endif

namespace contour::capture {

Result<std::unique_ptr<FrameSource>> make_frame_source(const std::string& spec)
{
    if (spec.empty()) return Status::error(Errc::invalid_argument, "empty camera source");
    if (spec.rfind("sim:", 0) == 0) {
        if (spec.size() == 4) return Status::error(Errc::invalid_argument, "sim: needs a folder (sim:DIR)");
        return make_sim_source(spec.substr(4));
    }
    if (spec.rfind("libcamera:", 0) == 0) {
#ifdef CONTOUR_HAVE_LIBCAMERA
        return make_libcamera_source(spec.substr(10));
#else
        return Status::error(Errc::unsupported, spec + ": this build has no libcamera support");
#endif
    }
    return make_v4l2_source(spec);
}

}  // namespace contour::capture
