// contour: the command-line face of libcontour.
//
// Each subcommand is a public contract documented by its --help; keep the
// options and file formats exactly as the issues define them.
#ifdef CONTOUR_WITH_CAPTURE
#include "capture_command.hpp"
#include "contour/freed_memory.hpp"
#endif
#include "georef_command.hpp"
#include "model_command.hpp"
#include "vectorize_command.hpp"

#include "contour/version.hpp"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char kUsage[] =
    "usage: contour <command> [options]\n"
    "\n"
    "commands:\n"
    "  capture      one still from a camera or sim:DIR to an image file\n"
    "  georef       a sketch's pixel polylines to mine-grid 3D (LINES.csv + SKETCH.json -> P.csv)\n"
    "  model        polylines (and pins) to an oriented orebody mesh\n"
    "  vectorize    a photographed sketch to pixel polylines (IMG -> LINES.csv)\n"
    "  version      print the library version\n"
    "\n"
    "Run 'contour <command> --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv)
{
    contour::keep_freed_memory();  // reuse what each stage frees (contour/freed_memory.hpp)
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
        std::strcmp(argv[1], "help") == 0) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (command == "version" || command == "--version") {
        std::printf("contour %s\n", contour::version_string());
        return 0;
    }
#ifdef CONTOUR_WITH_CAPTURE
    if (command == "capture") return contour::cli::run_capture_command(args);
#endif
    if (command == "georef") return contour::cli::run_georef_command(args);
    if (command == "model") return contour::cli::run_model_command(args);
    if (command == "vectorize") return contour::cli::run_vectorize_command(args);
    std::fprintf(stderr, "contour: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
}
