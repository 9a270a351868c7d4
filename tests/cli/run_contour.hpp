// Runs the `contour` program as a user would (CONTOUR_CLI is its path) and
// captures its exit code, stdout and stderr. Shared by the command tests.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace contour::testing {

struct CliRun {
    int exit_code = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// `arguments` are passed through the shell; dir holds the captured streams while it runs.
inline CliRun run_contour(const std::string& arguments, const std::filesystem::path& dir)
{
    const auto out_file = dir / "stdout.txt";
    const auto err_file = dir / "stderr.txt";
    const std::string command =
        std::string(CONTOUR_CLI) + " " + arguments + " >" + out_file.string() + " 2>" + err_file.string();
    const int status = std::system(command.c_str());
    CliRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(out_file);
    run.err = slurp(err_file);
    std::filesystem::remove(out_file);
    std::filesystem::remove(err_file);
    return run;
}

}  // namespace contour::testing
