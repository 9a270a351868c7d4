// contour georef --lines LINES.csv --sketch SKETCH.json --out P.csv
//
// A public contract (issue 6): keep the options, formats and exit codes as documented in kHelp.
#include "georef_command.hpp"

#include "command_line.hpp"

#include "contour/georef/georeference.hpp"
#include "contour/georef/sketch_json.hpp"
#include "contour/io/lines_csv.hpp"
#include "contour/io/polyline_csv.hpp"

#include <cstdio>

namespace contour::cli {
namespace {

const char kHelp[] =
    "usage: contour georef --lines LINES.csv --sketch SKETCH.json --out P.csv\n"
    "\n"
    "Places a sketch's 2D polylines in the mine grid (paper section 2.1, step 4): image pixels to\n"
    "metres on the sketch's plane by a scale or a least-squares fit to control points, then onto\n"
    "the plane of the face, rib, back, floor or surveyed plane. The output feeds 'contour model'.\n"
    "\n"
    "  --lines LINES.csv     header 'polyline_id,x,y': pixels of the image, x right, y down\n"
    "                        (what 'contour vectorize' writes).\n"
    "  --sketch SKETCH.json  where the sketch lies (below; docs/GEOREF.md has the pictures).\n"
    "  --out P.csv           header 'polyline_id,x,y,z': Easting, Northing, RL in metres; ids are\n"
    "                        LINES.csv's plus polyline_id_offset.\n"
    "\n"
    "SKETCH.json, strict JSON (unknown keys, duplicate keys and comments are errors):\n"
    "  sketch_id           integer >= 0, kept with every line (provenance)\n"
    "  station             survey station name, kept with every line\n"
    "  kind                face | left_rib | right_rib | back | floor | plane\n"
    "  drift               (all kinds but plane) {station_point: [E, N, RL] on the floor centre line,\n"
    "                      azimuth_deg: direction of advance clockwise from grid north, plunge_deg:\n"
    "                      positive up (default 0, at most 60), face_distance: station to face (face),\n"
    "                      width (ribs), height: floor to back, vertical (back)}\n"
    "  plane               (kind plane) [[E, N, RL], [E, N, RL], [E, N, RL]]: right = first->second,\n"
    "                      up towards the third\n"
    "  view                (back only) plan (default: seen from above) | from_below (as seen looking up)\n"
    "  scale               {metres_per_pixel: m | bar: {from: [x, y], to: [x, y], metres: m},\n"
    "                       reference: {pixel: [x, y], point: [E, N, RL] | sketch: [s, t]}}:\n"
    "                      the sketch's axes are the image's; the reference pixel shows a surveyed point\n"
    "                      or a point s metres right and t metres up of the sketch origin\n"
    "  control_points      [{name: optional, pixel: [x, y], point: [E, N, RL]}, ...] instead of scale\n"
    "  fit                 similarity (default, >= 2 points) | affine (>= 3) | projective (>= 4: the\n"
    "                      pixels of a photo taken at an angle)\n"
    "  max_off_plane       metres a surveyed point may lie off the plane (default 0.5)\n"
    "  polyline_id_offset  integer added to every id, so sketches can share one P.csv (default 0)\n"
    "\n"
    "In the sketch (s right, t up; image y runs down), as the geologist facing the face sees it:\n"
    "  face: right = the geologist's right, up = vertical, origin = the face's floor centre.\n"
    "  left_rib: right = towards the face; right_rib: right = back towards the station; up = vertical;\n"
    "            origin = the station's point on the rib, at floor level.\n"
    "  back (plan): up = towards the face, right = the right rib; from_below: right = the left rib.\n"
    "  floor: a plan, up = towards the face, right = the right rib. Origin of back and floor: above\n"
    "         (below) the station.\n"
    "\n"
    "Standard output: the fit, each control point's residual in the plane and distance off it, RMS.\n"
    "Exit status: 0 success; 1 bad input (one line on standard error, '<file>:<line>:<column>:\n"
    "<problem>' or '<file>: <problem>'; no output file is left behind); 2 a usage error.\n";

int fail(const std::string& message)
{
    std::fprintf(stderr, "contour georef: %s\n", message.c_str());
    return 1;
}

void print_placement(const georef::SketchDescription& sketch, const georef::GeorefResult& placement)
{
    if (sketch.scale) {
        std::printf("placement: scale %.6g m/px\n", sketch.scale->metres_per_pixel);
        for (const georef::PointResidual& r : placement.residuals)
            std::printf("  %-12s off plane %+.3f m\n", r.name.c_str(), r.off_plane);
        return;
    }
    std::printf("placement: %s fit to %zu control points, RMS %.4f m", georef::fit_model_name(sketch.fit),
                sketch.control_points.size(), placement.rms);
    if (placement.redundancy == 0) std::printf(" (the minimum number of points: residuals are zero and check nothing)");
    std::printf("\n");
    for (size_t i = 0; i < placement.residuals.size(); ++i) {
        const georef::PointResidual& r = placement.residuals[i];
        std::string name = r.name;
        if (name.empty()) name.append("#").append(std::to_string(i + 1));  // append: GCC 12 -Wrestrict on "#" + string
        std::printf("  %-12s in plane %.4f m  off plane %+.4f m\n", name.c_str(), r.in_plane, r.off_plane);
    }
}

}  // namespace

int run_georef_command(const std::vector<std::string>& args)
{
    const ParsedOptions options =
        parse_options(args, {"--lines", "--sketch", "--out"}, {"--lines", "--sketch", "--out"});
    if (options.help) {
        std::fputs(kHelp, stdout);
        return 0;
    }
    if (!options.error.empty()) {
        std::fprintf(stderr, "contour georef: %s\n\n%s", options.error.c_str(), kHelp);
        return 2;
    }
    const std::string sketch_path = options.get("--sketch");
    Result<georef::SketchDescription> sketch = georef::read_sketch_json(sketch_path);
    if (!sketch.ok()) return fail(sketch.status().message());
    Result<georef::GeorefResult> placement = georef::place_sketch(*sketch);
    if (!placement.ok()) return fail(sketch_path + ": " + placement.status().message());

    const std::string lines_path = options.get("--lines");
    Result<std::vector<Polyline2>> lines = io::read_lines_csv(lines_path);
    if (!lines.ok()) return fail(lines.status().message());
    Result<std::vector<Polyline3>> polylines = georef::map_lines(*sketch, *placement, *lines);
    if (!polylines.ok()) return fail(lines_path + ": " + polylines.status().message());

    const std::string out = options.get("--out");
    if (const Status written = io::write_polylines_csv(out, *polylines); !written.ok()) return fail(written.message());

    size_t vertices = 0;
    for (const Polyline3& p : *polylines) vertices += p.points.size();
    std::printf("georef: sketch %lld (%s, station %s): %zu polylines, %zu vertices\n",
                static_cast<long long>(sketch->sketch_id), georef::sketch_kind_name(sketch->kind),
                sketch->station.c_str(), polylines->size(), vertices);
    print_placement(*sketch, *placement);
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

}  // namespace contour::cli
