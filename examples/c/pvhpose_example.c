/* pvhpose from C: load a calibration, create an engine with the bundled models, feed
 * frames of mattes, print the joints. Copy this file to start your integration.
 *
 * Build (from the repository root; the build writes target/release/pvhpose.pc):
 *   cargo build --release -p pvhpose
 *   cc -std=c11 -O2 examples/c/pvhpose_example.c $(PKG_CONFIG_PATH=target/release pkg-config --cflags --libs pvhpose) -lm -o pvhpose_example
 * (or by hand: -Iinclude -Ltarget/release -lpvhpose -lm), then run it:
 *   LD_LIBRARY_PATH=target/release ./pvhpose_example RIG_FILE MATTE_DIR FRAMES
 * It prints a few joints per person and frame and writes the last frame's volume as
 * MATTE_DIR/person0.ply (a mesh any 3-D viewer opens).
 * where MATTE_DIR holds frameF_camK.u8: raw 8-bit foreground mattes, one byte per pixel,
 * each camera's full width x height, cameras in the order of the calibration file
 * (`cargo test -p pvhpose-tests --test ffi` writes such a folder for a rendered clip).
 */
#include <stdio.h>
#include <stdlib.h>

#include "pvhpose.h"

/* Print what went wrong and stop: every pvhpose call returns a status. */
static void check(pvh_status s, const char *what) {
    if (s != PVH_STATUS_OK) {
        char msg[1024];
        pvh_last_error(msg, sizeof msg, NULL);
        fprintf(stderr, "%s: %s: %s\n", what, pvh_status_str(s), msg);
        exit(1);
    }
}

int main(int argc, char **argv) {
    pvh_rig *rig = NULL;
    pvh_engine *engine = NULL;
    pvh_engine_options *opts = NULL;
    size_t cams = 0, k, people = 0, p;
    int f, frames, j;
    unsigned char **buffers;
    pvh_matte *mattes;

    if (argc != 4) {
        fprintf(stderr, "usage: %s RIG_FILE MATTE_DIR FRAMES\n", argv[0]);
        return 2;
    }
    frames = atoi(argv[3]);
    printf("pvhpose %s\n", pvh_version());

    /* 1. The rig: any calibration format pvhpose reads (Panoptic, TotalCapture, pvhpose JSON).
     *    TotalCapture files need their unit, e.g. PVH_UNIT_CM. */
    check(pvh_rig_from_file(argv[1], PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &rig), "calibration");
    check(pvh_rig_camera_count(rig, &cams), "camera count");

    /* 2. The engine: the defaults are x2 volumes, the fastest backend for this CPU, the
     *    bundled models, smoothing on (NULL options gives the same). Change a setting with
     *    its setter, e.g. the volume's scale: */
    check(pvh_engine_options_new(&opts), "options");
    check(pvh_engine_options_set_scale(opts, 2), "scale");
    check(pvh_engine_new(rig, opts, &engine), "engine");
    pvh_engine_options_free(opts); /* the engine keeps its own copy */

    /* 3. One matte buffer per camera, reused every frame (your segmentation writes them). */
    buffers = calloc(cams, sizeof *buffers);
    mattes = calloc(cams, sizeof *mattes);
    for (k = 0; k < cams; k++) {
        uint32_t w, h;
        check(pvh_rig_camera_size(rig, k, &w, &h), "camera size");
        buffers[k] = malloc((size_t)w * h);
        mattes[k].data = buffers[k];
        mattes[k].width = w;
        mattes[k].height = h;
        mattes[k].stride_bytes = w; /* bytes from one row to the next */
        mattes[k].format = PVH_PIXEL_U8;
    }

    for (f = 0; f < frames; f++) {
        for (k = 0; k < cams; k++) {
            char path[4096];
            FILE *in;
            snprintf(path, sizeof path, "%s/frame%d_cam%zu.u8", argv[2], f, k);
            in = fopen(path, "rb");
            if (!in || fread(buffers[k], 1, (size_t)mattes[k].width * mattes[k].height, in) !=
                           (size_t)mattes[k].width * mattes[k].height) {
                fprintf(stderr, "cannot read %s\n", path);
                return 1;
            }
            fclose(in);
        }
        /* 4. Process: no boxes given, so the engine finds the people itself. */
        check(pvh_engine_process(engine, mattes, cams, NULL, 0, &people), "process");
        for (p = 0; p < people; p++) {
            pvh_person person;
            check(pvh_engine_person(engine, p, &person), "person");
            printf("frame %d person %llu:", f, (unsigned long long)person.track_id);
            for (j = 0; j < 26; j += 5) { /* a few joints; all 26 are in person.joints */
                const char *name;
                check(pvh_joint_name((uint32_t)j, &name), "joint name");
                printf(" %s (%.2f %.2f %.2f)", name, person.joints[3 * j], person.joints[3 * j + 1],
                       person.joints[3 * j + 2]);
            }
            printf("\n");
        }
    }
    /* 5. The last frame's first person as a mesh: marching cubes at occupancy 0.5, PLY. */
    if (people > 0) {
        char path[4096];
        snprintf(path, sizeof path, "%s/person0.ply", argv[2]);
        check(pvh_engine_write_mesh(engine, 0, 0.5f, path), "mesh");
        printf("wrote %s\n", path);
    }

    /* 6. Free everything (free(NULL)-style: freeing NULL is allowed). */
    for (k = 0; k < cams; k++) free(buffers[k]);
    free(buffers);
    free(mattes);
    pvh_engine_free(engine);
    pvh_rig_free(rig);
    return 0;
}
