/*
 * model_from_sections.c - the C ABI from C: build an orebody model from
 * cross-sections of a lens at mine-grid coordinates, pin one normal, update,
 * and save the surface.
 *
 *   model_from_sections OUT.ply
 */
#include "contour.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define VERTICES 48

/* A closed section of the ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1 around
 * (E, N, RL), by the plane of constant coordinate `axis` at `offset`. */
static void section(double *xyz, int axis, double offset)
{
    const double centre[3] = {520000.0, 6700000.0, 1000.0};
    const double semi[3] = {40.0, 20.0, 12.0};
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double shrink = sqrt(1.0 - (offset / semi[axis]) * (offset / semi[axis]));
    int i;
    for (i = 0; i < VERTICES; ++i) {
        const double angle = 6.283185307179586 * i / VERTICES;
        double *p = xyz + 3 * i;
        p[axis] = centre[axis] + offset;
        p[u] = centre[u] + semi[u] * shrink * cos(angle);
        p[v] = centre[v] + semi[v] * shrink * sin(angle);
    }
}

static int progress(void *user, const char *stage, double fraction)
{
    (void)user;
    fprintf(stderr, "\r%-8s %3.0f%%", stage, 100.0 * fraction);
    return 1; /* go on */
}

static int fail(const char *what)
{
    fprintf(stderr, "model_from_sections: %s: %s (%s)\n", what, ct_last_error(), ct_status_name(ct_last_error_code()));
    return 1;
}

int main(int argc, char **argv)
{
    ct_model_options options = CT_MODEL_OPTIONS_INIT;
    ct_model_stats stats = CT_MODEL_STATS_INIT;
    ct_model *model = NULL;
    ct_mesh *mesh = NULL;
    double xyz[3 * VERTICES];
    const double offsets[3][2] = {{-15.0, 15.0}, {-6.0, 6.0}, {-4.0, 4.0}};
    size_t vertices = 0, triangles = 0;
    int64_t id = 1;
    int axis, k, status = 1;

    if (argc != 2) {
        fprintf(stderr, "usage: model_from_sections OUT.ply\n");
        return 2;
    }
    options.cell_fraction = 1.0 / 60.0;
    if (ct_model_create(&options, &model) != CT_OK) return fail("create");
    for (axis = 0; axis < 3; ++axis)
        for (k = 0; k < 2; ++k) {
            section(xyz, axis, offsets[axis][k]);
            if (ct_model_add_polyline(model, id++, xyz, VERTICES, 0, 1) != CT_OK) {
                fail("add polyline");
                goto done;
            }
        }
    /* The geologist knows the ore is inside: pin the first segment outward. */
    section(xyz, 0, offsets[0][0]);
    if (ct_model_pin(model, 1, 0, 0.0, xyz[4] - 6700000.0, xyz[5] - 1000.0) != CT_OK) {
        fail("pin");
        goto done;
    }
    if (ct_model_update(model, progress, NULL) != CT_OK) {
        fail("update");
        goto done;
    }
    fputc('\n', stderr);
    if (ct_model_stats_get(model, &stats) != CT_OK || ct_model_mesh(model, &mesh) != CT_OK ||
        ct_mesh_counts(mesh, &vertices, &triangles) != CT_OK) {
        fail("read the model");
        goto done;
    }
    if (ct_mesh_save(mesh, argv[1]) != CT_OK) {
        fail("save");
        goto done;
    }
    printf("%d polylines, %d nodes, %d pinned: %zu vertices, %zu triangles in %s\n", stats.polylines, stats.nodes,
           stats.pinned_segments, vertices, triangles, argv[1]);
    status = 0;
done:
    ct_mesh_free(mesh);
    ct_model_free(model);
    return status;
}
