/* The C ABI end to end, in C11: a held-out motion clip filmed by the ring8 rig (mattes
 * written by tests/ffi.rs), run through the bundled models, joints checked against the
 * truth; then every kind of bad input. Exit status 0 when every check holds.
 *
 * usage: test_api DIR BOUND_MM
 *   DIR holds rig.json, frames.txt ("frames cameras"), frameF_camK.u8 (raw 8-bit mattes,
 *   the camera's width x height), frameF_joints.txt (78 numbers, world metres), and
 *   bad-model/ (a folder whose pvhpose-x2.onnx is damaged).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pvhpose.h"

static int failures = 0;

#define CHECK(cond, ...)                                      \
    do {                                                      \
        if (!(cond)) {                                        \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                     \
            fprintf(stderr, "\n");                            \
            failures++;                                       \
        }                                                     \
    } while (0)

static const char *last_error(void) {
    static char buf[1024];
    size_t n = 0;
    if (pvh_last_error(buf, sizeof buf, &n) != PVH_STATUS_OK) return "(no message)";
    return buf;
}

/* A status that must be `want`, with a non-empty message. */
static void expect_status(pvh_status got, pvh_status want, const char *what) {
    CHECK(got == want, "%s: got %s, expected %s (%s)", what, pvh_status_str(got), pvh_status_str(want),
          last_error());
    if (got != PVH_STATUS_OK) CHECK(strlen(last_error()) > 0, "%s: empty error message", what);
}

static unsigned char *read_file(const char *path, size_t *len) {
    FILE *f = fopen(path, "rb");
    unsigned char *buf;
    long n;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = (unsigned char *)malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    if (len) *len = (size_t)n;
    return buf;
}

int main(int argc, char **argv) {
    char path[4096];
    int frames = 0, cams = 0, f, k, i;
    double bound, err_sum = 0.0;
    pvh_rig *rig = NULL;
    pvh_engine *engine = NULL;
    pvh_engine_options *opts = NULL;
    unsigned char **mattes;
    pvh_matte *views;
    size_t people = 0, count = 0;
    pvh_person person;
    uint64_t track = 0;
    FILE *ff;

    if (argc != 3) {
        fprintf(stderr, "usage: %s DIR BOUND_MM\n", argv[0]);
        return 2;
    }
    bound = atof(argv[2]);

    /* Version: the header's macros and the library agree. */
    snprintf(path, sizeof path, "%d.%d.%d", PVH_VERSION_MAJOR, PVH_VERSION_MINOR, PVH_VERSION_PATCH);
    CHECK(strcmp(path, pvh_version()) == 0, "header says %s, library %s", path, pvh_version());

    snprintf(path, sizeof path, "%s/frames.txt", argv[1]);
    ff = fopen(path, "r");
    CHECK(ff != NULL, "cannot open %s", path);
    if (!ff) return 1;
    CHECK(fscanf(ff, "%d %d", &frames, &cams) == 2, "frames.txt");
    fclose(ff);

    snprintf(path, sizeof path, "%s/rig.json", argv[1]);
    expect_status(pvh_rig_from_file(path, PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &rig), PVH_STATUS_OK, "rig");
    if (!rig) return 1;
    expect_status(pvh_rig_camera_count(rig, &count), PVH_STATUS_OK, "camera count");
    CHECK((int)count == cams, "rig has %zu cameras, frames.txt says %d", count, cams);

    /* The defaults (NULL options) and a settings handle holding them make the same engine. */
    expect_status(pvh_engine_options_new(&opts), PVH_STATUS_OK, "defaults");
    if (!opts) return 1;
    expect_status(pvh_engine_new(rig, NULL, &engine), PVH_STATUS_OK, "engine with NULL options");
    pvh_engine_free(engine);
    engine = NULL;
    expect_status(pvh_engine_new(rig, opts, &engine), PVH_STATUS_OK, "engine");
    if (!engine) return 1;

    mattes = (unsigned char **)calloc((size_t)cams, sizeof *mattes);
    views = (pvh_matte *)calloc((size_t)cams, sizeof *views);
    for (f = 0; f < frames; f++) {
        float truth[78];
        double e = 0.0;
        for (k = 0; k < cams; k++) {
            uint32_t w = 0, h = 0;
            size_t len = 0;
            pvh_rig_camera_size(rig, (size_t)k, &w, &h);
            snprintf(path, sizeof path, "%s/frame%d_cam%d.u8", argv[1], f, k);
            free(mattes[k]);
            mattes[k] = read_file(path, &len);
            CHECK(mattes[k] && len == (size_t)w * h, "%s: %zu bytes, expected %u x %u", path, len, w, h);
            views[k].data = mattes[k];
            views[k].width = w;
            views[k].height = h;
            views[k].stride_bytes = w;
            views[k].format = PVH_PIXEL_U8;
        }
        snprintf(path, sizeof path, "%s/frame%d_joints.txt", argv[1], f);
        ff = fopen(path, "r");
        for (i = 0; i < 78 && ff; i++) CHECK(fscanf(ff, "%f", &truth[i]) == 1, "%s", path);
        if (ff) fclose(ff);

        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people), PVH_STATUS_OK,
                      "process");
        CHECK(people == 1, "frame %d: %zu people, expected 1", f, people);
        if (people < 1) continue;
        expect_status(pvh_engine_person(engine, 0, &person), PVH_STATUS_OK, "person");
        if (f == 0) track = person.track_id;
        CHECK(person.track_id == track, "track id changed");
        CHECK(person.smoothed, "smoothing is on");
        CHECK(person.volume_res == 64 && person.volume != NULL, "volume %u", person.volume_res);
        /* The views back a good estimate: its limbs lie inside the silhouettes. */
        CHECK(person.quality > 0.5f && person.quality <= 1.0f, "quality %f", (double)person.quality);
        CHECK(person.joint_quality[0] >= 0.0f && person.joint_quality[0] <= 1.0f, "pelvis quality %f",
              (double)person.joint_quality[0]);
        for (i = 0; i < 26; i++) {
            double dx = person.joints[3 * i] - truth[3 * i], dy = person.joints[3 * i + 1] - truth[3 * i + 1],
                   dz = person.joints[3 * i + 2] - truth[3 * i + 2];
            e += sqrt(dx * dx + dy * dy + dz * dz);
        }
        err_sum += e / 26.0 * 1000.0;
    }
    printf("C: %d frames, mean per-joint error %.1f mm (bound %.0f mm)\n", frames, err_sum / frames, bound);
    CHECK(frames > 0 && err_sum / frames < bound, "MPJPE %.1f mm above the bound %.0f mm", err_sum / frames,
          bound);
    {
        const char *name = NULL;
        expect_status(pvh_joint_name(0, &name), PVH_STATUS_OK, "joint name");
        CHECK(name && strcmp(name, "pelvis") == 0, "joint 0 is %s", name ? name : "NULL");
        expect_status(pvh_joint_name(26, &name), PVH_STATUS_OUT_OF_RANGE, "joint 26");
    }

    /* ---- Bad input: each is a status, never a crash, and the engine carries on. ---- */
    expect_status(pvh_engine_process(NULL, views, (size_t)cams, NULL, 0, &people), PVH_STATUS_NULL_ARGUMENT,
                  "NULL engine");
    expect_status(pvh_engine_process(engine, NULL, (size_t)cams, NULL, 0, &people), PVH_STATUS_NULL_ARGUMENT,
                  "NULL mattes");
    expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, NULL), PVH_STATUS_NULL_ARGUMENT,
                  "NULL count");
    expect_status(pvh_engine_process(engine, views, (size_t)cams - 1, NULL, 0, &people), PVH_STATUS_MATTE_COUNT,
                  "too few mattes");
    expect_status(pvh_engine_person(engine, 0, &person), PVH_STATUS_OUT_OF_RANGE,
                  "results are cleared after a failed frame");
    {
        pvh_matte saved = views[1];
        const void *data = views[1].data;
        views[1].width -= 1;
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people),
                      PVH_STATUS_INVALID_MATTE, "wrong width");
        views[1] = saved;
        views[1].stride_bytes = views[1].width - 1;
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people),
                      PVH_STATUS_INVALID_MATTE, "stride below the width");
        views[1] = saved;
        views[1].format = PVH_PIXEL_F32;
        views[1].stride_bytes = views[1].width * 3; /* not a multiple of 4 for f32 */
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people),
                      PVH_STATUS_INVALID_MATTE, "f32 stride");
        views[1] = saved;
        memcpy(&views[1].format, &(uint32_t){7}, sizeof(uint32_t));
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people),
                      PVH_STATUS_INVALID_ARGUMENT, "unknown pixel format");
        views[1] = saved;
        /* NULL data: camera 1 is absent this frame and abstains; the others still find the person. */
        views[1].data = NULL;
        views[1].width = 0;
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people), PVH_STATUS_OK,
                      "camera 1 absent");
        CHECK(people == 1, "%zu people with camera 1 absent, expected 1", people);
        views[1] = saved;
        /* Every camera absent: nobody, not an error. */
        {
            pvh_matte *none = (pvh_matte *)calloc((size_t)cams, sizeof *none);
            people = 99;
            expect_status(pvh_engine_process(engine, none, (size_t)cams, NULL, 0, &people), PVH_STATUS_OK,
                          "every camera absent");
            CHECK(people == 0, "%zu people with every camera absent, expected 0", people);
            free(none);
        }
        (void)data;
    }
    {
        double far_box[3] = {40.0, 0.0, 1.0};
        expect_status(pvh_engine_process(engine, views, (size_t)cams, far_box, 1, &people),
                      PVH_STATUS_INVALID_ARGUMENT, "box outside the capture volume");
        expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 1, &people),
                      PVH_STATUS_NULL_ARGUMENT, "NULL boxes with a count");
        /* More boxes than max_people (4), and a count whose 3 x would wrap: both refused. */
        {
            double five[15] = {0};
            expect_status(pvh_engine_process(engine, views, (size_t)cams, five, 5, &people),
                          PVH_STATUS_INVALID_ARGUMENT, "5 boxes, max people 4");
            expect_status(pvh_engine_process(engine, views, (size_t)cams, five, (size_t)6148914691236517206ULL,
                                             &people),
                          PVH_STATUS_INVALID_ARGUMENT, "a box count whose 3 x wraps");
        }
    }
    expect_status(pvh_engine_process(engine, views, (size_t)cams, NULL, 0, &people), PVH_STATUS_OK,
                  "a good frame after the bad ones");
    CHECK(people == 1, "%zu people after bad frames", people);

    /* The volume as a mesh file: a binary PLY with vertices and faces. */
    {
        char mesh[4096], line[256];
        long vertices = 0, faces = 0;
        FILE *mf;
        snprintf(mesh, sizeof mesh, "%s/person0.ply", argv[1]);
        expect_status(pvh_engine_write_mesh(engine, 0, 0.5f, mesh), PVH_STATUS_OK, "write mesh");
        mf = fopen(mesh, "rb");
        CHECK(mf != NULL, "no mesh file %s", mesh);
        while (mf && fgets(line, sizeof line, mf) && strcmp(line, "end_header\n") != 0) {
            sscanf(line, "element vertex %ld", &vertices);
            sscanf(line, "element face %ld", &faces);
        }
        if (mf) fclose(mf);
        CHECK(vertices > 1000 && faces > 2000, "mesh of %ld vertices, %ld faces", vertices, faces);
        printf("C: mesh %s: %ld vertices, %ld faces\n", mesh, vertices, faces);
        expect_status(pvh_engine_write_mesh(engine, 1, 0.5f, mesh), PVH_STATUS_OUT_OF_RANGE, "mesh of person 1");
        expect_status(pvh_engine_write_mesh(engine, 0, 1.5f, mesh), PVH_STATUS_INVALID_ARGUMENT, "iso 1.5");
        expect_status(pvh_engine_write_mesh(engine, 0, 0.5f, NULL), PVH_STATUS_NULL_ARGUMENT, "NULL mesh path");
        expect_status(pvh_engine_write_mesh(NULL, 0, 0.5f, mesh), PVH_STATUS_NULL_ARGUMENT, "mesh of NULL");
        expect_status(pvh_engine_write_mesh(engine, 0, 0.5f, "/nonexistent-dir/x.ply"), PVH_STATUS_IO,
                      "mesh into a missing folder");
    }

    /* Options and models that do not fit. */
    {
        pvh_engine *bad = NULL;
        pvh_engine_options *o = NULL;
        expect_status(pvh_engine_options_new(&o), PVH_STATUS_OK, "options");
        expect_status(pvh_engine_options_set_scale(o, 3), PVH_STATUS_OK, "set scale 3");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "scale 3");
        CHECK(bad == NULL, "no engine on failure");
        expect_status(pvh_engine_options_set_scale(o, 2), PVH_STATUS_OK, "set scale 2");
        expect_status(pvh_engine_options_set_backend(o, 9), PVH_STATUS_INVALID_ARGUMENT, "unknown backend");
        expect_status(pvh_engine_options_set_max_people(o, 0), PVH_STATUS_OK, "set max people 0");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "max people 0");
        expect_status(pvh_engine_options_set_max_people(o, 4), PVH_STATUS_OK, "set max people 4");
        expect_status(pvh_engine_options_set_min_support(o, 1.5), PVH_STATUS_OK, "set min support 1.5");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "min support 1.5");
        expect_status(pvh_engine_options_set_min_support(o, 0.75), PVH_STATUS_OK, "set min support 0.75");
        expect_status(pvh_engine_options_set_full_search_every(o, 0), PVH_STATUS_OK, "set full search every 0");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "full search every 0");
        expect_status(pvh_engine_options_set_full_search_every(o, 10), PVH_STATUS_OK, "set full search every 10");
        expect_status(pvh_engine_options_set_tolerate(o, 9), PVH_STATUS_OK, "set tolerate 9");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "tolerate 9");
        expect_status(pvh_engine_options_set_tolerate(o, 1), PVH_STATUS_OK, "set tolerate 1");
        expect_status(pvh_engine_options_set_upright_turns(o, 0), PVH_STATUS_OK, "set upright turns 0");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "upright turns 0");
        expect_status(pvh_engine_options_set_upright_turns(o, 2), PVH_STATUS_OK, "set upright turns 2");
        /* A volume floor above any person's hull: the search finds nobody. */
        expect_status(pvh_engine_options_set_max_volume(o, 20.0), PVH_STATUS_OK, "set max volume 20");
        expect_status(pvh_engine_options_set_min_volume(o, 10.0), PVH_STATUS_OK, "set min volume 10");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_OK, "engine with min volume 10");
        if (bad) {
            expect_status(pvh_engine_process(bad, views, (size_t)cams, NULL, 0, &people), PVH_STATUS_OK,
                          "process with min volume 10");
            CHECK(people == 0, "%zu people above a 10 m^3 floor", people);
            pvh_engine_free(bad);
            bad = NULL;
        }
        expect_status(pvh_engine_options_set_min_volume(o, 0.008), PVH_STATUS_OK, "set min volume 0.008");
        expect_status(pvh_engine_options_set_max_volume(o, 0.001), PVH_STATUS_OK, "set max volume 0.001");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_ARGUMENT, "max volume below the floor");
        expect_status(pvh_engine_options_set_max_volume(o, 1.0), PVH_STATUS_OK, "set max volume 1");
        snprintf(path, sizeof path, "%s/bad-model", argv[1]);
        expect_status(pvh_engine_options_set_model_dir(o, path), PVH_STATUS_OK, "set model dir");
        expect_status(pvh_engine_options_set_smoothing(o, false), PVH_STATUS_OK, "smoothing off");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_INVALID_MODEL, "damaged model");
        expect_status(pvh_engine_options_set_model_dir(o, "/nonexistent/pvhpose-models"), PVH_STATUS_OK,
                      "set missing model dir");
        expect_status(pvh_engine_new(rig, o, &bad), PVH_STATUS_IO, "missing model folder");
        expect_status(pvh_engine_options_set_scale(NULL, 2), PVH_STATUS_NULL_ARGUMENT, "NULL options");
        expect_status(pvh_engine_options_new(NULL), PVH_STATUS_NULL_ARGUMENT, "options into NULL");
        pvh_engine_options_free(o);
        pvh_engine_options_free(NULL);
        expect_status(pvh_engine_new(NULL, opts, &bad), PVH_STATUS_NULL_ARGUMENT, "NULL rig");
        expect_status(pvh_engine_new(rig, opts, NULL), PVH_STATUS_NULL_ARGUMENT, "NULL out");
    }

    /* Calibrations that are unusable. */
    {
        pvh_rig *bad = NULL;
        pvh_camera_params cam;
        memset(&cam, 0, sizeof cam);
        cam.name = "c0";
        cam.width = 640;
        cam.height = 480;
        cam.fx = NAN;
        cam.fy = 500;
        cam.cx = 320;
        cam.cy = 240;
        cam.rotation[0] = cam.rotation[4] = cam.rotation[8] = 1.0;
        cam.translation[2] = 3.0;
        expect_status(pvh_rig_new(&cam, 1, PVH_AXIS_POS_Z, &bad), PVH_STATUS_INVALID_CAMERA, "NaN focal length");
        CHECK(bad == NULL, "no rig on failure");
        cam.fx = 500;
        cam.rotation[0] = 2.0;
        expect_status(pvh_rig_new(&cam, 1, PVH_AXIS_POS_Z, &bad), PVH_STATUS_INVALID_CAMERA, "bad rotation");
        expect_status(pvh_rig_new(NULL, 1, PVH_AXIS_POS_Z, &bad), PVH_STATUS_NULL_ARGUMENT, "NULL cameras");
        expect_status(pvh_rig_new(&cam, 0, PVH_AXIS_POS_Z, &bad), PVH_STATUS_INVALID_ARGUMENT, "no cameras");
        snprintf(path, sizeof path, "%s/nan-calibration.cal", argv[1]);
        expect_status(pvh_rig_from_file(path, PVH_UNIT_M, PVH_AXIS_INFER, &bad), PVH_STATUS_CALIBRATION,
                      "calibration file with NaN");
        expect_status(pvh_rig_from_file("/nonexistent.json", PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &bad),
                      PVH_STATUS_IO, "missing calibration");
        expect_status(pvh_rig_from_file(NULL, PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &bad), PVH_STATUS_NULL_ARGUMENT,
                      "NULL path");
        expect_status(pvh_rig_from_file(path, 99, PVH_AXIS_INFER, &bad), PVH_STATUS_INVALID_ARGUMENT,
                      "unknown unit");
    }
    {
        char small[8];
        size_t full = 0;
        pvh_rig_new(NULL, 1, PVH_AXIS_POS_Z, &rig); /* fails: rig is left as it was */
        expect_status(pvh_last_error(small, sizeof small, &full), PVH_STATUS_OK, "truncated message");
        CHECK(strlen(small) == sizeof small - 1 && full > sizeof small, "truncation: %zu", full);
        expect_status(pvh_last_error(NULL, 8, NULL), PVH_STATUS_NULL_ARGUMENT, "NULL buffer");
    }
    CHECK(strcmp(pvh_status_str(PVH_STATUS_PANIC), "PVH_STATUS_PANIC") == 0, "status names");
    CHECK(strcmp(pvh_status_str(12345), "PVH_STATUS_UNKNOWN") == 0, "unknown status name");

    /* Freeing: NULL is a no-op; the API's rule against double frees is to NULL the pointer. */
    pvh_engine_free(engine);
    engine = NULL;
    pvh_engine_free(engine);
    pvh_engine_options_free(opts);
    pvh_rig_free(rig);
    rig = NULL;
    pvh_rig_free(rig);
    for (k = 0; k < cams; k++) free(mattes[k]);
    free(mattes);
    free(views);
    if (failures) fprintf(stderr, "%d checks failed\n", failures);
    else printf("C: all checks passed\n");
    return failures ? 1 : 0;
}
