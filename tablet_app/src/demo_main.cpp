// contour_tablet_demo DIR: writes the demo photos and the session script.
#include "demo_sketches.hpp"
#include "contour/freed_memory.hpp"

#include <cstdio>

int main(int argc, char** argv)
{
    contour::keep_freed_memory();  // reuse what each stage frees (contour/freed_memory.hpp)
    if (argc != 2) {
        std::fputs("usage: contour_tablet_demo DIR\n", stderr);
        return 2;
    }
    const contour::Status status = contour::tablet::write_demo(argv[1]);
    if (!status.ok()) {
        std::fprintf(stderr, "contour_tablet_demo: %s\n", status.to_string().c_str());
        return 1;
    }
    std::printf("wrote %s/photos/*.png, %s/views/*/ and %s/session.script\n", argv[1], argv[1], argv[1]);
    return 0;
}
