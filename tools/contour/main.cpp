// contour: the command-line face of libcontour.
//
// Each subcommand is a public contract documented by its --help; keep the
// options and file formats exactly as the issues define them.
#include "contour/version.hpp"

#include <cstdio>
#include <cstring>

namespace {

const char kUsage[] =
    "usage: contour <command> [options]\n"
    "\n"
    "commands:\n"
    "  version      print the library version\n"
    "\n"
    "Run 'contour <command> --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
        std::strcmp(argv[1], "help") == 0) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (std::strcmp(argv[1], "version") == 0 || std::strcmp(argv[1], "--version") == 0) {
        std::printf("contour %s\n", contour::version_string());
        return 0;
    }
    std::fprintf(stderr, "contour: unknown command '%s'\n%s", argv[1], kUsage);
    return 2;
}
