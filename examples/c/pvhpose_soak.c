/* pvhpose soak and fault run through the C ABI: replays a rendered clip (one person, then
 * two) for many frames with faults injected on a schedule, and reports resident memory
 * every 10,000 frames, frames per second, every status returned, and how many frames the
 * engine needs to find the people again after each fault.
 *
 *   target/release/pvhpose clip --out /tmp/clip            # 60 + 60 frames, ring8
 *   cc -std=c11 -O2 examples/c/pvhpose_soak.c -Iinclude -Ltarget/release -lpvhpose -lm -o soak
 *   LD_LIBRARY_PATH=target/release ./soak /tmp/clip 100000 1 > soak.md   # x1 volumes
 *
 * The schedule repeats every 2,400 frames, in segments of 150 (the fault applies to a
 * different camera every 10 frames where it names one):
 *   normal | a camera absent (NULL data) | a camera lit all over | a camera dark all over
 *   | a camera's matte NaN (F32) | nobody (every matte empty: the person left)
 *   | normal | two people | a camera absent and another lit | half the cameras absent
 *   | normal | two people, one camera NaN | every camera absent | box centres given
 *   | a matte of the wrong size (an error, then the next frame) | normal
 * Expected: one person found in every frame of a one-person segment that leaves at least
 * the views the robust hull needs, two in the two-person segments, none when nobody or
 * no camera is there; the error only where the matte is wrong; never PVH_STATUS_PANIC.
 * "Recovery" counts the frames after a segment's first frame until the expected number of
 * people is found (0: the very first frame).
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "pvhpose.h"

#define SEGMENT 150
#define SEGMENTS 16
#define MAX_CAMS 64

enum fault { NORMAL, ABSENT, LIT, DARK, NAN_MATTE, NOBODY, TWO, ABSENT_LIT, HALF_ABSENT,
             TWO_NAN, ALL_ABSENT, BOXES, WRONG_SIZE };
static const enum fault SCHEDULE[SEGMENTS] = {
    NORMAL, ABSENT, LIT, DARK, NAN_MATTE, NOBODY, NORMAL, TWO,
    ABSENT_LIT, HALF_ABSENT, NORMAL, TWO_NAN, ALL_ABSENT, BOXES, WRONG_SIZE, NORMAL};
static const char *NAMES[] = {"normal", "a camera absent", "a camera lit", "a camera dark",
                              "a camera NaN", "nobody", "two people", "absent + lit",
                              "half the cameras absent", "two people, a camera NaN",
                              "every camera absent", "box centres given", "a wrong-size matte"};

static void die(pvh_status s, const char *what) {
    char msg[1024];
    pvh_last_error(msg, sizeof msg, NULL);
    fprintf(stderr, "%s: %s: %s\n", what, pvh_status_str(s), msg);
    exit(1);
}

static long rss_kib(void) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
    fclose(f);
    return resident * 4; /* 4 KiB pages */
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* People this frame should have, for a fault and the cameras it leaves. */
static size_t expected(enum fault f) {
    switch (f) {
    case NOBODY:
    case ALL_ABSENT:
        return 0;
    case TWO:
    case TWO_NAN:
        return 2;
    default:
        return 1;
    }
}

int main(int argc, char **argv) {
    char path[4096];
    int clip = 0, cams_file = 0, two_from = -1;
    long total, i;
    size_t cams = 0, k, people = 0;
    uint32_t w = 0, h = 0, scale;
    pvh_rig *rig = NULL;
    pvh_engine *engine = NULL;
    unsigned char *frames_u8; /* clip x cams x w x h */
    unsigned char *lit, *dark, *small;
    float *nan_f32;
    pvh_matte mattes[MAX_CAMS];
    long statuses[64] = {0};
    long wrong_frames[SEGMENTS] = {0}, frames_in[SEGMENTS] = {0};
    long worst_recovery[SEGMENTS], recovery_pending[SEGMENTS];
    long people_found[SEGMENTS] = {0};
    double t0, t_block;
    long rss_first = 0, rss_min = 0, rss_max = 0;
    FILE *in;

    if (argc < 3) {
        fprintf(stderr, "usage: %s CLIP_DIR FRAMES [SCALE]\n", argv[0]);
        return 2;
    }
    total = atol(argv[2]);
    scale = argc > 3 ? (uint32_t)atoi(argv[3]) : 2;
    snprintf(path, sizeof path, "%s/frames.txt", argv[1]);
    in = fopen(path, "r");
    if (!in || fscanf(in, "%d %d %d", &clip, &cams_file, &two_from) < 2) {
        fprintf(stderr, "cannot read %s\n", path);
        return 1;
    }
    fclose(in);
    if (two_from <= 0 || two_from >= clip) {
        fprintf(stderr, "%s: the clip needs frames with two people (pvhpose clip --two)\n", path);
        return 1;
    }
    snprintf(path, sizeof path, "%s/rig.json", argv[1]);
    if (pvh_rig_from_file(path, PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &rig) != PVH_STATUS_OK)
        die(PVH_STATUS_IO, "rig");
    pvh_rig_camera_count(rig, &cams);
    if (cams > MAX_CAMS || (int)cams != cams_file) {
        fprintf(stderr, "rig has %zu cameras, frames.txt says %d\n", cams, cams_file);
        return 1;
    }
    pvh_rig_camera_size(rig, 0, &w, &h);
    for (k = 1; k < cams; k++) {
        uint32_t wk, hk;
        pvh_rig_camera_size(rig, k, &wk, &hk);
        if (wk != w || hk != h) {
            fprintf(stderr, "cameras of different sizes are not supported here\n");
            return 1;
        }
    }
    {
        pvh_engine_options *opts = NULL;
        pvh_status s = pvh_engine_options_new(&opts);
        if (s == PVH_STATUS_OK) s = pvh_engine_options_set_scale(opts, scale);
        if (s != PVH_STATUS_OK) die(s, "options");
        s = pvh_engine_new(rig, opts, &engine);
        pvh_engine_options_free(opts);
        if (s != PVH_STATUS_OK) die(s, "engine");
    }
    frames_u8 = malloc((size_t)clip * cams * w * h);
    lit = malloc((size_t)w * h);
    dark = calloc((size_t)w * h, 1);
    small = calloc((size_t)w * h, 1);
    nan_f32 = malloc((size_t)w * h * sizeof(float));
    memset(lit, 255, (size_t)w * h);
    for (k = 0; k < (size_t)w * h; k++) nan_f32[k] = NAN;
    for (i = 0; i < clip; i++) {
        for (k = 0; k < cams; k++) {
            snprintf(path, sizeof path, "%s/frame%ld_cam%zu.u8", argv[1], i, k);
            in = fopen(path, "rb");
            if (!in || fread(frames_u8 + ((size_t)i * cams + k) * w * h, 1, (size_t)w * h, in) !=
                           (size_t)w * h) {
                fprintf(stderr, "cannot read %s\n", path);
                return 1;
            }
            fclose(in);
        }
    }
    for (k = 0; k < SEGMENTS; k++) worst_recovery[k] = -1, recovery_pending[k] = -1;

    printf("# pvhpose soak: %ld frames, %zu cameras of %ux%u, x%u, clip of %d frames (two "
           "people from %d), pvhpose %s\n\n",
           total, cams, w, h, scale, clip, two_from, pvh_version());
    printf("| frames | RSS (MiB) | fps over the last 10,000 |\n|---|---|---|\n");
    rss_first = rss_min = rss_max = rss_kib();
    t0 = t_block = now();
    for (i = 0; i < total; i++) {
        long seg_index = (i / SEGMENT) % SEGMENTS;
        enum fault f = SCHEDULE[seg_index];
        long in_seg = i % SEGMENT;
        size_t victim = (size_t)((i / 10) % (long)cams), other = (victim + cams / 2) % cams;
        long clip_frame;
        double boxes[3];
        size_t box_count = 0;
        pvh_status s;
        /* The clip plays forwards and backwards; two-person segments use its second part. */
        if (f == TWO || f == TWO_NAN)
            clip_frame = two_from + (i % (2 * (clip - two_from)) < clip - two_from
                                         ? i % (clip - two_from)
                                         : clip - two_from - 1 - i % (clip - two_from));
        else
            clip_frame = i % (2 * two_from) < two_from ? i % two_from
                                                       : two_from - 1 - i % two_from;
        for (k = 0; k < cams; k++) {
            mattes[k].data = frames_u8 + ((size_t)clip_frame * cams + k) * w * h;
            mattes[k].width = w;
            mattes[k].height = h;
            mattes[k].stride_bytes = w;
            mattes[k].format = PVH_PIXEL_U8;
        }
        switch (f) {
        case ABSENT: mattes[victim].data = NULL; break;
        case LIT: mattes[victim].data = lit; break;
        case DARK: mattes[victim].data = dark; break;
        case NAN_MATTE:
        case TWO_NAN:
            mattes[victim].data = nan_f32;
            mattes[victim].format = PVH_PIXEL_F32;
            mattes[victim].stride_bytes = (size_t)w * sizeof(float);
            break;
        case NOBODY:
            for (k = 0; k < cams; k++) mattes[k].data = small;
            break;
        case ABSENT_LIT:
            mattes[victim].data = NULL;
            mattes[other].data = lit;
            break;
        case HALF_ABSENT:
            for (k = 0; k < cams; k += 2) mattes[(k + (size_t)(i / 10)) % cams].data = NULL;
            break;
        case ALL_ABSENT:
            for (k = 0; k < cams; k++) mattes[k].data = NULL;
            break;
        case BOXES: {
            /* The true pelvis of this frame, read once per frame from the clip's joints. */
            FILE *jf;
            snprintf(path, sizeof path, "%s/frame%ld_joints.txt", argv[1], clip_frame);
            jf = fopen(path, "r");
            if (jf && fscanf(jf, "%lf %lf %lf", &boxes[0], &boxes[1], &boxes[2]) == 3) box_count = 1;
            if (jf) fclose(jf);
            break;
        }
        case WRONG_SIZE:
            if (in_seg % 50 == 0) mattes[victim].width = w - 1, mattes[victim].stride_bytes = w;
            break;
        default: break;
        }
        people = 0;
        s = pvh_engine_process(engine, mattes, cams, box_count ? boxes : NULL, box_count, &people);
        if ((unsigned)s < 64) statuses[s]++;
        if (s == PVH_STATUS_PANIC) die(s, "process");
        frames_in[seg_index]++;
        if (in_seg == 0) recovery_pending[seg_index] = 0;
        if (s == PVH_STATUS_OK) {
            size_t want = expected(f);
            /* Half the cameras absent leaves 4 of 8: enough for the robust hull. */
            people_found[seg_index] += (long)people;
            if (people != want) {
                wrong_frames[seg_index]++;
                if (recovery_pending[seg_index] >= 0) recovery_pending[seg_index]++;
            } else if (recovery_pending[seg_index] >= 0) {
                if (recovery_pending[seg_index] > worst_recovery[seg_index])
                    worst_recovery[seg_index] = recovery_pending[seg_index];
                recovery_pending[seg_index] = -1;
            }
        } else if (f != WRONG_SIZE) {
            char msg[1024];
            pvh_last_error(msg, sizeof msg, NULL);
            fprintf(stderr, "frame %ld (%s): %s: %s\n", i, NAMES[f], pvh_status_str(s), msg);
        }
        if (in_seg == SEGMENT - 1 && recovery_pending[seg_index] >= 0) {
            /* Never found within the segment: counted as the whole segment. */
            worst_recovery[seg_index] = SEGMENT;
            recovery_pending[seg_index] = -1;
        }
        if ((i + 1) % 10000 == 0) {
            long r = rss_kib();
            double t = now();
            if (r < rss_min) rss_min = r;
            if (r > rss_max) rss_max = r;
            printf("| %ld | %.1f | %.1f |\n", i + 1, r / 1024.0, 10000.0 / (t - t_block));
            fflush(stdout);
            t_block = t;
        }
    }
    printf("\n%ld frames in %.0f s: %.1f fps. RSS %.1f MiB after the first frame... "
           "%.1f to %.1f MiB at the 10,000-frame marks.\n\n",
           total, now() - t0, total / (now() - t0), rss_first / 1024.0, rss_min / 1024.0,
           rss_max / 1024.0);
    printf("| statuses | frames |\n|---|---|\n");
    for (k = 0; k < 64; k++)
        if (statuses[k]) printf("| %s | %ld |\n", pvh_status_str((uint32_t)k), statuses[k]);
    printf("\n| segment | frames | people expected | frames with another count | worst recovery "
           "(frames) |\n|---|---|---|---|---|\n");
    for (k = 0; k < SEGMENTS; k++) {
        enum fault f = SCHEDULE[k];
        if (f == WRONG_SIZE) {
            printf("| %zu: %s | %ld | 1 (an error every 50th frame) | %ld | %ld |\n", k, NAMES[f],
                   frames_in[k], wrong_frames[k], worst_recovery[k]);
        } else {
            printf("| %zu: %s | %ld | %zu | %ld | %ld |\n", k, NAMES[f], frames_in[k], expected(f),
                   wrong_frames[k], worst_recovery[k]);
        }
    }
    free(frames_u8);
    free(lit);
    free(dark);
    free(small);
    free(nan_f32);
    pvh_engine_free(engine);
    pvh_rig_free(rig);
    return 0;
}
