// The C API (capi/include/contour.h): the fuzz bytes are a little program of
// ct_* calls on one model: add polylines (mine-like rings, or raw doubles with
// NaN and huge values, odd strides, NULL buffers), remove them, pin and unpin,
// update (cancelled before the solve, see on_progress), and read everything back
// into heap buffers of exactly the size claimed, so that ASan sees any write
// past a capacity or a struct_size. Nothing may crash, every call returns CT_OK
// or a published error, and a failure is what ct_last_error_code() reports.
#include "capi_fuzz.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using contour::fuzz::Bytes;
using contour::fuzz::check_status;

// Options with cells coarse enough that one update stays in milliseconds;
// the odd values must be refused by ct_model_create.
ct_model* create_model(Bytes& in) {
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    options.cell_fraction = 1.0 / (10 + in.u8() % 20);
    const uint8_t variant = in.u8();
    if (variant % 8 == 1) options.normal_method = CT_NORMALS_STANDARD_PCA;
    if (variant % 8 == 2) options.surface = CT_SURFACE_OPEN;
    if (variant % 8 == 3) options.simplify_error_fraction = 0;
    if (variant % 8 == 4) options.crossing_tolerance = in.number(10);
    if (variant % 8 == 5) options.cell_size = std::fabs(in.number(100)) + 2;
    if (variant % 8 == 6) options.cell_fraction = in.number(1);
    if (variant % 8 == 7) options.struct_size = in.u8();
    ct_model* model = nullptr;
    const int status = ct_model_create(variant % 32 == 31 ? nullptr : &options, &model);
    check_status(status);
    FUZZ_CHECK((status == CT_OK) == (model != nullptr));
    if (model != nullptr && variant % 32 == 31) {
        // The defaults' fine cells are too slow to fuzz: start again coarse.
        ct_model_free(model);
        options = CT_MODEL_OPTIONS_INIT;
        options.cell_fraction = 1.0 / 20;
        check_status(ct_model_create(&options, &model));
    }
    return model;
}

// A horizontal ring of a section, near mine-grid coordinates, or raw numbers.
void add_polyline(ct_model* model, Bytes& in) {
    const int64_t id = in.u8() % 8;
    const size_t count = in.u8() % 24;
    const uint8_t shape = in.u8();
    size_t stride = 0;
    if (shape % 4 == 1) stride = 3 + in.u8() % 3;
    if (shape % 4 == 2) stride = in.u8() % 3;  // 0 (packed), 1 and 2 (refused)
    const size_t step = stride < 3 ? 3 : stride;
    std::vector<double> xyz(count * step + 3, 0.0);
    const double rl = 1000.0 - 10.0 * (in.u8() % 6);
    const double radius = 5.0 + in.u8() % 40;
    for (size_t i = 0; i < count; ++i) {
        const double angle = 2.0 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(count);
        double* v = &xyz[i * step];
        if (shape % 8 == 7) {
            v[0] = in.number(1e6);
            v[1] = in.number(1e7);
            v[2] = in.number(1e3);
        } else {
            v[0] = 520000.0 + radius * std::cos(angle) + (shape & 0x10 ? in.number(2) : 0.0);
            v[1] = 6700000.0 + radius * std::sin(angle);
            v[2] = rl;
        }
    }
    if (shape % 4 == 3 && count > 0) xyz[in.u8() % (count * 3)] = in.number(1e6);  // one bad coordinate
    const double* buffer = (shape & 0x20) && (shape & 0x40) ? nullptr : xyz.data();
    // A stride that overflows count * stride must be refused before any read.
    if ((shape & 0xE0) == 0xA0 && count > 2) stride = std::numeric_limits<size_t>::max() / 2;
    check_status(ct_model_add_polyline(model, id, buffer, count, stride, shape & 0x80 ? 1 : 0));
}

void pin(ct_model* model, Bytes& in) {
    const int64_t id = in.u8() % 8;
    const int32_t segment = static_cast<int32_t>(in.u8()) - 8;
    const uint8_t which = in.u8();
    if (which % 4 == 0) {
        check_status(ct_model_unpin(model, id, segment));
        return;
    }
    double n[3] = {0, 0, 0};
    if (which % 4 == 1) {
        n[which / 4 % 3] = which & 0x80 ? -1.0 : 1.0;
    } else {
        for (double& c : n) c = in.number(2);
    }
    check_status(ct_model_pin(model, id, segment, n[0], n[1], n[2]));
}

struct Progress {
    int calls_left;  // 0: never cancel
};

// Under ASan, UBSan and coverage one full update of two small rings takes
// seconds (the RBF solve), too slow to fuzz: every update is cancelled when
// the solve starts, if the fuzz bytes have not cancelled it earlier, so the
// normals run in full and the cancellation path is taken every time.
int on_progress(void* user, const char* stage, double fraction) {
    FUZZ_CHECK(stage != nullptr);
    FUZZ_CHECK(fraction >= 0.0 && fraction <= 1.0);
    if (std::strcmp(stage, "normals") != 0) return 0;
    auto* progress = static_cast<Progress*>(user);
    if (progress->calls_left == 0) return 1;
    return --progress->calls_left > 0 ? 1 : 0;
}

void update(ct_model* model, Bytes& in) {
    Progress progress{in.u8() % 6};
    const int status = ct_model_update(model, on_progress, &progress);
    check_status(status);
    FUZZ_CHECK(status != CT_OK);
}

// count/capacity reads into a buffer of exactly `capacity` elements.
template <typename T, typename Call>
void read_back(Bytes& in, Call call) {
    size_t count = 0;
    const int first = call(static_cast<T*>(nullptr), size_t{0}, &count);
    check_status(first);
    if (first != CT_OK && first != CT_EINVAL) return;
    const size_t capacity = in.u8() % 2 == 0 ? count : in.u8() % (count + 2);
    std::vector<T> buffer(capacity);
    check_status(call(capacity == 0 ? nullptr : buffer.data(), capacity, &count));
}

void query(ct_model* model, Bytes& in) {
    size_t polylines = 0;
    check_status(ct_model_polyline_count(model, &polylines));
    const uint32_t sizes[] = {static_cast<uint32_t>(sizeof(ct_model_stats)), 0, 4, 24, 1000};
    const uint32_t size = sizes[in.u8() % 5];
    void* stats = std::calloc(1, size < 4 ? 4 : size);
    std::memcpy(stats, &size, sizeof size);
    check_status(ct_model_stats_get(model, static_cast<ct_model_stats*>(stats)));
    std::free(stats);

    const int64_t id = in.u8() % 8;
    size_t count = 0;
    const int status = ct_model_vertex_normals(model, id, nullptr, 0, &count);
    check_status(status);
    if (status == CT_OK || status == CT_EINVAL) {
        const size_t capacity = in.u8() % 2 == 0 ? count : in.u8() % (count + 2);
        std::vector<double> normals(capacity * 3);
        check_status(ct_model_vertex_normals(model, id, capacity == 0 ? nullptr : normals.data(), capacity, &count));
    }
    read_back<ct_node>(in, [model](ct_node* out, size_t capacity, size_t* n) {
        return ct_model_nodes(model, out, capacity, n);
    });
    read_back<ct_pin_suggestion>(in, [model](ct_pin_suggestion* out, size_t capacity, size_t* n) {
        return ct_model_suggested_pins(model, out, capacity, n);
    });
}

void read_mesh(ct_model* model, Bytes& in) {
    ct_mesh* mesh = nullptr;
    const int status = ct_model_mesh(model, &mesh);
    check_status(status);
    FUZZ_CHECK((status == CT_OK) == (mesh != nullptr));
    if (mesh == nullptr) return;
    size_t vertices = 0, triangles = 0;
    check_status(ct_mesh_counts(mesh, &vertices, &triangles));
    const size_t vertex_capacity = in.u8() % 4 == 0 ? vertices / 2 : vertices;
    std::vector<double> xyz(vertex_capacity * 3);
    const int got_vertices = ct_mesh_vertices(mesh, xyz.data(), vertex_capacity);
    check_status(got_vertices);
    if (got_vertices == CT_OK) {
        for (const double c : xyz) FUZZ_CHECK(std::isfinite(c));
    }
    const size_t triangle_capacity = in.u8() % 4 == 0 ? triangles / 2 : triangles;
    std::vector<uint32_t> indices(triangle_capacity * 3);
    const int got_triangles = ct_mesh_triangles(mesh, indices.data(), triangle_capacity);
    check_status(got_triangles);
    if (got_triangles == CT_OK) {
        for (const uint32_t index : indices) FUZZ_CHECK(index < vertices);
    }
    if (in.u8() % 16 == 0) {
        // A round trip through a file in the working directory (the build tree).
        const char* extensions[] = {".ply", ".obj", ".stl", ".dxf", ".dtm"};
        const std::string path = std::string("fuzz_capi_mesh") + extensions[in.u8() % 5];
        if (ct_mesh_save(mesh, path.c_str()) == CT_OK) {
            ct_mesh* loaded = nullptr;
            check_status(ct_mesh_load(path.c_str(), &loaded));
            ct_mesh_free(loaded);
        }
    }
    ct_mesh_free(mesh);
}

// A sketch description of fuzzed text (length from the input) fitted on its
// own: the residual count is reported whatever the buffer, and is what fits.
void georef_residuals(Bytes& in) {
    std::string description;
    for (size_t length = in.u8() * 4u; length > 0 && !in.empty(); --length) description.push_back(static_cast<char>(in.u8()));
    size_t count = 0;
    const int probe = ct_georef_residuals(description.c_str(), nullptr, 0, &count);
    check_status(probe);
    if (probe != CT_OK && probe != CT_EINVAL) return;
    const size_t capacity = in.u8() % 2 == 0 ? count : in.u8() % (count + 2);
    std::vector<ct_georef_residual> residuals(capacity);
    size_t again = 0;
    const int status = ct_georef_residuals(description.c_str(), capacity == 0 ? nullptr : residuals.data(), capacity, &again);
    check_status(status);
    if (status == CT_OK) {
        FUZZ_CHECK(again <= capacity);
        for (size_t i = 0; i < again; ++i) FUZZ_CHECK(std::isfinite(residuals[i].in_plane) && residuals[i].in_plane >= 0.0);
    }
}

// Every entry point must refuse NULL handles and outputs.
void null_arguments() {
    size_t n = 0;
    double xyz[3] = {0, 0, 0};
    check_status(ct_model_options_init(nullptr));
    check_status(ct_model_create(nullptr, nullptr));
    check_status(ct_model_add_polyline(nullptr, 1, xyz, 1, 0, 0));
    check_status(ct_model_remove_polyline(nullptr, 1));
    check_status(ct_model_polyline_count(nullptr, &n));
    check_status(ct_model_add_polylines_csv(nullptr, nullptr));
    check_status(ct_model_pin(nullptr, 1, 0, 1, 0, 0));
    check_status(ct_model_unpin(nullptr, 1, 0));
    check_status(ct_model_add_pins_csv(nullptr, nullptr));
    check_status(ct_model_update(nullptr, nullptr, nullptr));
    check_status(ct_model_stats_get(nullptr, nullptr));
    check_status(ct_model_vertex_normals(nullptr, 1, nullptr, 0, &n));
    check_status(ct_model_write_normals_csv(nullptr, nullptr));
    check_status(ct_model_nodes(nullptr, nullptr, 0, &n));
    check_status(ct_model_suggested_pins(nullptr, nullptr, 0, &n));
    check_status(ct_model_mesh(nullptr, nullptr));
    check_status(ct_mesh_counts(nullptr, &n, &n));
    check_status(ct_mesh_vertices(nullptr, nullptr, 0));
    check_status(ct_mesh_triangles(nullptr, nullptr, 0));
    check_status(ct_mesh_save(nullptr, nullptr));
    check_status(ct_mesh_load(nullptr, nullptr));
    check_status(ct_georef_residuals(nullptr, nullptr, 0, &n));
    check_status(ct_georef_residuals("{}", nullptr, 0, nullptr));
    ct_model_free(nullptr);
    ct_mesh_free(nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > contour::fuzz::kMaxLen) return 0;
    Bytes in(data, size);
    ct_model* model = create_model(in);
    if (model == nullptr) return 0;
    int updates = 0;  // each update is a full solve: a few per input keep runs fast
    while (!in.empty()) {
        switch (in.u8() % 11) {
        case 0:
        case 1:
        case 2: add_polyline(model, in); break;
        case 3: check_status(ct_model_remove_polyline(model, in.u8() % 8)); break;
        case 4: pin(model, in); break;
        case 5:
            if (updates++ < 3) update(model, in);
            break;
        case 6: query(model, in); break;
        case 7: read_mesh(model, in); break;
        case 8: null_arguments(); break;
        case 9: FUZZ_CHECK(ct_status_name(static_cast<int8_t>(in.u8())) != nullptr); break;
        case 10: georef_residuals(in); break;
        }
    }
    ct_model_free(model);
    return 0;
}
