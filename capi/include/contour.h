/*
 * contour.h - the stable C ABI of libcontour.
 *
 * Conventions (see capi/README.md):
 *  - every function returns int: CT_OK (0) on success, a negative CT_E* code on failure;
 *    ct_last_error() then describes the failure of the calling thread's last call.
 *  - published values never change meaning; new ones are only appended.
 *  - nothing ever throws, aborts or exits across this boundary.
 *  - one handle per thread unless a function says otherwise.
 */
#ifndef CONTOUR_H
#define CONTOUR_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(CONTOUR_BUILDING_CAPI)
#    define CT_API __declspec(dllexport)
#  else
#    define CT_API __declspec(dllimport)
#  endif
#else
#  define CT_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. Stable: values never change, new codes are appended. */
#define CT_OK 0
#define CT_EINVAL (-1)       /* an argument is NULL, out of range, NaN, ... */
#define CT_ENOMEM (-2)       /* out of memory, or beyond a documented size limit */
#define CT_EIO (-3)          /* a file could not be opened, read or written */
#define CT_EPARSE (-4)       /* a file or buffer is not in the expected format */
#define CT_EUNSUPPORTED (-5) /* valid input the library does not handle */
#define CT_ENUMERICAL (-6)   /* a solve is singular or too ill-conditioned to trust */
#define CT_EDEGENERATE (-7)  /* geometry too degenerate for the operation */
#define CT_ECANCELLED (-8)   /* a progress callback asked to stop */
#define CT_ENOTFOUND (-9)    /* an id that does not exist */
#define CT_EINTERNAL (-10)   /* a bug, or an unexpected failure in a dependency */
#define CT_EDEVICE (-11)     /* a camera or other device failed */

/* The ABI's version: bumped when a function or struct changes incompatibly.
 * It is also the shared library's soname number (libcontour.so.N). */
#define CT_ABI_VERSION 0

/* "0.1.0": the library's release. Never NULL. */
CT_API const char *ct_version(void);

/* CT_ABI_VERSION as the loaded library was built: compare with the header's. */
CT_API int ct_abi_version(void);

/* The message of the calling thread's last failed call, or "" if there was none.
 * Never NULL; valid until the same thread's next ct_* call. */
CT_API const char *ct_last_error(void);

/* The last failed call's status code on this thread (CT_OK if none). */
CT_API int ct_last_error_code(void);

/* A short constant name for a status code ("invalid argument"). Never NULL. */
CT_API const char *ct_status_name(int status);

/* ------------------------------------------------------------------------
 * Versioned structs. Every options or report struct starts with
 * `struct_size`: callers set it to sizeof the struct as their header knows
 * it (the *_INIT macros and *_init() functions do), so that fields appended
 * later never break a program built against an older header.
 * ------------------------------------------------------------------------ */

/* How normals are estimated (ct_model_options.normal_method). */
#define CT_NORMALS_IMPROVED 0     /* pins honoured, reliability-ordered orientation */
#define CT_NORMALS_STANDARD_PCA 1 /* the paper's baseline: pins ignored, plain BFS */

/* What the polylines outline (ct_model_options.surface). */
#define CT_SURFACE_CLOSED_BODY 0  /* normals point out of the enclosed volume */
#define CT_SURFACE_OPEN 1         /* normals point up (positive RL) */

typedef struct ct_model_options {
    uint32_t struct_size;
    int32_t normal_method;          /* CT_NORMALS_* */
    int32_t surface;                /* CT_SURFACE_* */
    double crossing_tolerance;      /* metres; 0: 0.5 % of the data's diagonal rounded to a quarter
                                       octave (so that a model updates in place, see ct_model_update) */
    double cell_size;               /* marching-cubes cell, metres; 0: cell_fraction of the diagonal */
    double cell_fraction;           /* default 1/150 */
    double simplify_error_fraction; /* remeshing error as a fraction of the cell; 0: no simplification */
    /* Added after the first release: a caller whose struct_size ends before it gets 0. */
    int32_t threads;                /* threads ct_model_update may use; 0: every hardware thread.
                                       The results do not depend on it. */
} ct_model_options;

#define CT_MODEL_OPTIONS_INIT \
    { sizeof(ct_model_options), CT_NORMALS_IMPROVED, CT_SURFACE_CLOSED_BODY, 0.0, 0.0, 1.0 / 150.0, 0.25, 0 }

/* Fills *options with the defaults (as CT_MODEL_OPTIONS_INIT). */
CT_API int ct_model_options_init(ct_model_options *options);

/* ------------------------------------------------------------------------
 * The model: polylines (3D, mine-grid metres), pins, and the orebody built
 * from them. Edit it freely, then call ct_model_update(); the query
 * functions report the state of the last successful update.
 * ------------------------------------------------------------------------ */

typedef struct ct_model ct_model;
typedef struct ct_mesh ct_mesh;

/* options may be NULL for the defaults. *out is NULL on failure. */
CT_API int ct_model_create(const ct_model_options *options, ct_model **out);
/* NULL is ignored. */
CT_API void ct_model_free(ct_model *model);

/* Adds polyline `id` (unique in the model) with `count` vertices read from
 * xyz: vertex i is at (xyz + i * stride), three doubles x, y, z (easting,
 * northing, RL). stride is in doubles; 0 means 3 (packed). closed != 0 makes
 * the last vertex connect to the first. Coordinates must be finite. */
CT_API int ct_model_add_polyline(ct_model *model, int64_t id, const double *xyz, size_t count, size_t stride,
                                 int closed);
/* CT_ENOTFOUND if there is no such polyline. Its pins go with it. */
CT_API int ct_model_remove_polyline(ct_model *model, int64_t id);
CT_API int ct_model_polyline_count(const ct_model *model, size_t *count);
/* Polyline `index` (0-based, in the order added, < ct_model_polyline_count):
 * its id, whether it is closed, and its vertices as x, y, z into
 * xyz[0 .. 3 * capacity); *count as for the buffers below. id and closed may be NULL. */
CT_API int ct_model_polyline(const ct_model *model, size_t index, int64_t *id, int *closed, double *xyz,
                             size_t capacity, size_t *count);
/* Reads a P.csv file (header polyline_id,x,y,z) and adds its polylines. */
CT_API int ct_model_add_polylines_csv(ct_model *model, const char *path);

/* An a-priori normal for the segment of polyline `id` that starts at vertex
 * `segment`; it never flips. Pinning a pinned segment replaces its normal. */
CT_API int ct_model_pin(ct_model *model, int64_t id, int32_t segment, double nx, double ny, double nz);
CT_API int ct_model_unpin(ct_model *model, int64_t id, int32_t segment);
/* Reads a PINS.csv file (header polyline_id,vertex,nx,ny,nz) and pins each row. */
CT_API int ct_model_add_pins_csv(ct_model *model, const char *path);

/* Progress of long work: stage is "normals", "solve", "mesh" or "remesh",
 * fraction in 0..1. Return non-zero to go on, 0 to cancel (CT_ECANCELLED). */
typedef int (*ct_progress_fn)(void *user, const char *stage, double fraction);

/* Estimates normals and brings the orebody surface up to date. progress may be NULL.
 * On failure or cancellation the previous result is kept.
 * The model keeps its implicit function between updates: normals are estimated
 * again for every polyline (a new line or pin can turn old ones), and only where
 * the interpolation constraints changed is the function solved again. The result
 * equals that of a new model given the same polylines and pins (to 1e-6 of the
 * function's values); when new data moves the model's frame (its origin, sample
 * spacing and offset, rounded so that data added within the body leaves them be),
 * the update solves afresh. ct_model_stats tells which it did. */
CT_API int ct_model_update(ct_model *model, ct_progress_fn progress, void *user);

typedef struct ct_model_stats {
    uint32_t struct_size;
    int32_t polylines;
    int32_t nodes;           /* intersections of the polylines */
    int32_t pieces;          /* polyline pieces between them */
    int32_t components;      /* connected parts of the network */
    int32_t pinned_segments;
    int32_t constraints;     /* interpolation constraints of the implicit model */
    double cell_size;        /* metres */
    double seconds_normals, seconds_solve, seconds_mesh, seconds_remesh;
    /* Added after the first release (not written for a caller whose struct_size
     * ends before them): how the last update solved the implicit function. */
    int32_t update_incremental;  /* 1: the previous solution was updated in place; 0: solved afresh */
    int32_t constraints_added;   /* constraints new to this update (all of them when solved afresh) */
    int32_t constraints_removed; /* constraints of the previous solution this update dropped or changed */
    int32_t cells;               /* local systems of the partition of unity (0: one dense system) */
    int32_t cells_solved;        /* of those, solved by this update: afresh ... */
    int32_t cells_bordered;      /* ... or (counted in cells_solved too) by bordering a kept factor */
    int32_t cells_reused;        /* kept from the previous solution unchanged */
    /* Added later still (not written for a caller whose struct_size ends before them). */
    int32_t cells_moved;         /* of cells_bordered: moved constraints solved iteratively on the kept factor */
    int32_t moved_iterations;    /* the conjugate-gradient iterations of those, in all */
} ct_model_stats;

#define CT_MODEL_STATS_INIT { sizeof(ct_model_stats), 0, 0, 0, 0, 0, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }

/* CT_EINVAL if the model was never updated. Set stats->struct_size first. */
CT_API int ct_model_stats_get(const ct_model *model, ct_model_stats *stats);

/* The unit outward normal at every vertex of polyline `id`, as three doubles
 * each, into normals[0 .. 3 * capacity). *count receives the vertex count
 * also when capacity is too small (then CT_EINVAL); normals may be NULL with
 * capacity 0 to ask for the count. */
CT_API int ct_model_vertex_normals(const ct_model *model, int64_t id, double *normals, size_t capacity,
                                   size_t *count);
/* Writes an N.csv file (header polyline_id,vertex,x,y,z,nx,ny,nz), atomically. */
CT_API int ct_model_write_normals_csv(const ct_model *model, const char *path);

typedef struct ct_node {
    double x, y, z;        /* mine-grid metres */
    double nx, ny, nz;     /* oriented unit normal */
    double reliability;    /* 0..1: how well the neighbourhood fits a plane */
    int32_t degree;        /* polyline pieces meeting here */
    int32_t has_pinned_neighbour;
} ct_node;

/* The intersection nodes and their reliability, count/capacity as above. */
CT_API int ct_model_nodes(const ct_model *model, ct_node *nodes, size_t capacity, size_t *count);

typedef struct ct_pin_suggestion {
    int64_t polyline_id;
    int32_t segment;
    double nx, ny, nz;      /* the estimate now: confirm it, or pin its opposite */
    double settled_length;  /* metres of polylines whose orientation the pin decides */
    double score;           /* higher first */
} ct_pin_suggestion;

/* Where one pin would settle the most, best first; count/capacity as above. */
CT_API int ct_model_suggested_pins(const ct_model *model, ct_pin_suggestion *suggestions, size_t capacity,
                                   size_t *count);

/* A copy of the current surface (outward triangles, shared vertices); the
 * caller frees it with ct_mesh_free. CT_EINVAL if never updated. */
CT_API int ct_model_mesh(const ct_model *model, ct_mesh **out);

/* The implicit function of the last successful update at `count` points, vertex
 * i at (xyz + i * stride), three doubles (stride 0 means 3), into values[0 .. count):
 * metres, < 0 inside the body, > 0 outside, 0 on the surface the mesh follows.
 * Coordinates must be finite. CT_EINVAL if never updated, or if the last update
 * failed after its solve (cancelled while meshing): update again. Added after the
 * first release. */
CT_API int ct_model_values(const ct_model *model, const double *xyz, size_t count, size_t stride, double *values);

/* ------------------------------------------------------------------------
 * Meshes.
 * ------------------------------------------------------------------------ */

/* NULL is ignored. */
CT_API void ct_mesh_free(ct_mesh *mesh);
CT_API int ct_mesh_counts(const ct_mesh *mesh, size_t *vertices, size_t *triangles);
/* Absolute mine-grid coordinates, three doubles a vertex; capacity in vertices. */
CT_API int ct_mesh_vertices(const ct_mesh *mesh, double *xyz, size_t capacity);
/* Three 0-based vertex indices a triangle, counter-clockwise seen from outside; capacity in triangles. */
CT_API int ct_mesh_triangles(const ct_mesh *mesh, uint32_t *indices, size_t capacity);
/* The extension chooses the format: .ply .obj .stl .dxf .dtm (Surpac). Written atomically. */
CT_API int ct_mesh_save(const ct_mesh *mesh, const char *path);
CT_API int ct_mesh_load(const char *path, ct_mesh **out);

/* ------------------------------------------------------------------------
 * Sketches: 2D polylines in image pixels (x right, y down), vectorized from
 * a photographed logging sketch or given directly, then georeferenced into
 * a model's mine grid.
 * ------------------------------------------------------------------------ */

typedef struct ct_sketch ct_sketch;

/* Pixel formats of ct_vectorize (stable values). */
#define CT_PIXELS_GRAY8 1
#define CT_PIXELS_BGR8 2
#define CT_PIXELS_RGB8 3
#define CT_PIXELS_BGRA8 4

/* Which part of the photo holds the drawing (ct_vectorize_options.crop). */
#define CT_CROP_WHOLE 0
#define CT_CROP_RECTANGLE 1 /* crop_x, crop_y, crop_width, crop_height in pixels */
#define CT_CROP_CORNERS 2   /* corners: the drawing's top-left, top-right, bottom-right,
                             * bottom-left in the photo (x, y pairs); rectified first */

typedef struct ct_vectorize_options {
    uint32_t struct_size;
    int32_t crop;
    int32_t crop_x, crop_y, crop_width, crop_height;
    double corners[8];
} ct_vectorize_options;

#define CT_VECTORIZE_OPTIONS_INIT \
    { sizeof(ct_vectorize_options), CT_CROP_WHOLE, 0, 0, 0, 0, { 0, 0, 0, 0, 0, 0, 0, 0 } }

CT_API int ct_vectorize_options_init(ct_vectorize_options *options);

/* Vectorizes an image held by the caller: `height` rows of `width` pixels,
 * rows `stride` bytes apart, in `format` (CT_PIXELS_*). options may be NULL.
 * Lettering, specks and smudges are not returned as lines. */
CT_API int ct_vectorize(const uint8_t *pixels, int32_t width, int32_t height, size_t stride, int32_t format,
                        const ct_vectorize_options *options, ct_sketch **out);
/* The same from an image file (PNG, JPEG, BMP); its size is checked before decoding. */
CT_API int ct_vectorize_file(const char *path, const ct_vectorize_options *options, ct_sketch **out);

/* An empty sketch, for lines that come from elsewhere. */
CT_API int ct_sketch_create(ct_sketch **out);
/* NULL is ignored. */
CT_API void ct_sketch_free(ct_sketch *sketch);
/* Adds line `id` (unique in the sketch): count vertices of two doubles (x, y)
 * each, vertex i at xy + i * stride (stride in doubles; 0 means 2). */
CT_API int ct_sketch_add_line(ct_sketch *sketch, int64_t id, const double *xy, size_t count, size_t stride);
CT_API int ct_sketch_line_count(const ct_sketch *sketch, size_t *count);
/* Line `index` (0-based, < ct_sketch_line_count): its id, and its vertices
 * as x, y pairs into xy[0 .. 2 * capacity); *count as for the model's buffers. */
CT_API int ct_sketch_line(const ct_sketch *sketch, size_t index, int64_t *id, double *xy, size_t capacity,
                          size_t *count);
/* Boxes of the lettering found by ct_vectorize, four corners (x, y pairs,
 * eight doubles) each; count/capacity (in boxes) as above. */
CT_API int ct_sketch_text_regions(const ct_sketch *sketch, double *corners, size_t capacity, size_t *count);

typedef struct ct_georef_report {
    uint32_t struct_size;
    int32_t polylines_added;
    int32_t polylines_replaced; /* of an earlier version of the same sketch id */
    int32_t redundancy;         /* control points beyond the minimum of the fit */
    double rms;                 /* metres, in-plane residual of the control points */
} ct_georef_report;

#define CT_GEOREF_REPORT_INIT { sizeof(ct_georef_report), 0, 0, 0, 0.0 }

/* Georeferences the sketch's lines with `description` (the SKETCH.json
 * format of docs/GEOREF.md, as text) and adds them to the model. Lines of an
 * earlier version of the same sketch id are replaced, with their pins.
 * report may be NULL. Nothing is added on failure. */
CT_API int ct_model_add_sketch(ct_model *model, const ct_sketch *sketch, const char *description,
                               ct_georef_report *report);

/* One control point after the fit of a sketch's placement (ct_georef_residuals). */
typedef struct ct_georef_residual {
    int32_t index;    /* the point's 0-based position in the description's control_points;
                         -1: the surveyed reference point of a scale placement */
    double in_plane;  /* metres between where the fit maps the point's pixel and the surveyed
                         point, in the sketch's plane (0 for a scale's reference) */
    double off_plane; /* metres, signed: the surveyed point's distance from the sketch's plane */
} ct_georef_residual;

/* Fits the placement of a sketch `description` (SKETCH.json text, as for
 * ct_model_add_sketch) without lines or a model, and reports each control
 * point's residual in the description's order; the rms of their in_plane
 * values is ct_georef_report.rms. A scale placement reports its surveyed
 * reference point (index -1), or nothing when its reference is in sketch
 * metres. count/capacity (in residuals) as for the model's buffers:
 * residuals may be NULL with capacity 0 to ask for the count, which is the
 * number of control points. Errors as ct_model_add_sketch's placement:
 * CT_EPARSE for the text, CT_EINVAL or CT_EDEGENERATE for the points. */
CT_API int ct_georef_residuals(const char *description, ct_georef_residual *residuals, size_t capacity,
                               size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* CONTOUR_H */
