// make_sections: writes the mine-like sections of one of the synthetic bodies
// (tools/synth) as P.csv, for demos, tests and benchmarks of `contour model`.
//
//   make_sections BODY OUT.csv [--drifts] [--noise METRES] [--levels METRES] [--cross-cuts METRES]
//
// BODY: ellipsoidal_lens, folded_vein, merged_lenses, thin_steep_tabular, bent_lens.
#include "contour/io/polyline_csv.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/drift_windows.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv)
{
    using namespace contour;
    if (argc < 3) {
        std::fputs("usage: make_sections BODY OUT.csv [--drifts] [--noise METRES] [--levels METRES] [--cross-cuts METRES]\n",
                   stderr);
        return 2;
    }
    std::unique_ptr<synth::Body> body;
    for (auto& b : synth::standard_bodies())
        if (std::strcmp(b->name(), argv[1]) == 0) body = std::move(b);
    if (!body) {
        std::fprintf(stderr, "make_sections: unknown body '%s'\n", argv[1]);
        return 2;
    }
    bool drifts = false;
    double noise = 0.05;
    synth::MineSectionOptions sections;
    for (int i = 3; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--drifts") drifts = true;
        else if (arg == "--noise" && i + 1 < argc) noise = std::atof(argv[++i]);
        else if (arg == "--levels" && i + 1 < argc) sections.level_spacing = std::atof(argv[++i]);
        else if (arg == "--cross-cuts" && i + 1 < argc) sections.cross_cut_spacing = std::atof(argv[++i]);
        else {
            std::fprintf(stderr, "make_sections: unknown option '%s'\n", arg.c_str());
            return 2;
        }
    }
    Result<std::vector<synth::SampledPolyline>> sampled = Status::error(Errc::internal, "not sampled");
    if (drifts) {
        Result<std::vector<synth::DriftWindow>> windows = synth::drift_windows(*body);
        if (!windows.ok()) return std::fprintf(stderr, "make_sections: %s\n", windows.status().message().c_str()), 1;
        synth::SliceOptions slice;
        slice.spacing = 0.5;
        sampled = synth::slice_drift_windows(*body, *windows, slice);
    } else {
        sampled = synth::mine_sections_of(*body, sections);
    }
    if (!sampled.ok()) return std::fprintf(stderr, "make_sections: %s\n", sampled.status().message().c_str()), 1;
    if (noise > 0.0) {
        const Status s = synth::add_digitisation_noise(*sampled, noise, 7);
        if (!s.ok()) return std::fprintf(stderr, "make_sections: %s\n", s.message().c_str()), 1;
    }
    std::vector<Polyline3> lines;
    for (const auto& s : *sampled) lines.push_back(s.line);
    const Status written = io::write_polylines_csv(argv[2], lines);
    if (!written.ok()) return std::fprintf(stderr, "make_sections: %s\n", written.message().c_str()), 1;
    std::printf("%s: %zu polylines\n", argv[2], lines.size());
    return 0;
}
