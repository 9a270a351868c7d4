// The benchmark programs' main: Google Benchmark's own, after keeping freed memory for reuse as
// the programs built here do (contour/freed_memory.hpp), so that the figures are what contour and
// the tablet app see rather than what glibc's defaults cost on a machine with slow page faults.
#pragma once

#include "contour/freed_memory.hpp"

#include <benchmark/benchmark.h>

#define CONTOUR_BENCHMARK_MAIN()                                                  \
    int main(int argc, char** argv)                                               \
    {                                                                             \
        contour::keep_freed_memory();                                             \
        ::benchmark::Initialize(&argc, argv);                                     \
        if (::benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;       \
        ::benchmark::RunSpecifiedBenchmarks();                                    \
        ::benchmark::Shutdown();                                                  \
        return 0;                                                                 \
    }
