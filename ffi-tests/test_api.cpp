// The C ABI from C++17: RAII owners for the handles, the clip run end to end with f32
// mattes in padded rows (a stride wider than the image), and a few bad inputs.
//
// usage: test_api_cpp DIR BOUND_MM   (DIR as for test_api.c)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "pvhpose.h"

namespace {

int failures = 0;

void check(bool ok, const std::string &what) {
    if (!ok) {
        char buf[512];
        pvh_last_error(buf, sizeof buf, nullptr);
        std::cerr << "FAIL: " << what << " (last error: " << buf << ")\n";
        ++failures;
    }
}

struct RigFree {
    void operator()(pvh_rig *r) const { pvh_rig_free(r); }
};
struct EngineFree {
    void operator()(pvh_engine *e) const { pvh_engine_free(e); }
};
struct OptionsFree {
    void operator()(pvh_engine_options *o) const { pvh_engine_options_free(o); }
};
using Rig = std::unique_ptr<pvh_rig, RigFree>;
using Options = std::unique_ptr<pvh_engine_options, OptionsFree>;
using Engine = std::unique_ptr<pvh_engine, EngineFree>;

std::vector<unsigned char> read_bytes(const std::string &path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " DIR BOUND_MM\n";
        return 2;
    }
    const std::string dir = argv[1];
    const double bound = std::atof(argv[2]);
    int frames = 0, cams = 0;
    {
        std::ifstream f(dir + "/frames.txt");
        f >> frames >> cams;
    }
    pvh_rig *raw_rig = nullptr;
    check(pvh_rig_from_file((dir + "/rig.json").c_str(), PVH_UNIT_DEFAULT, PVH_AXIS_INFER, &raw_rig) ==
              PVH_STATUS_OK,
          "rig");
    Rig rig(raw_rig);
    if (!rig) return 1;

    pvh_engine_options *raw_opts = nullptr;
    check(pvh_engine_options_new(&raw_opts) == PVH_STATUS_OK, "options");
    Options opts(raw_opts);
    check(pvh_engine_options_set_scale(opts.get(), 1) == PVH_STATUS_OK, "scale 1");
    pvh_engine *raw_engine = nullptr;
    check(pvh_engine_new(rig.get(), opts.get(), &raw_engine) == PVH_STATUS_OK, "engine");
    Engine engine(raw_engine);
    if (!engine) return 1;

    // f32 mattes with 16 floats of padding per row.
    std::vector<std::vector<float>> mattes(static_cast<size_t>(cams));
    std::vector<pvh_matte> views(static_cast<size_t>(cams));
    double err = 0.0;
    for (int f = 0; f < frames; ++f) {
        for (int k = 0; k < cams; ++k) {
            uint32_t w = 0, h = 0;
            pvh_rig_camera_size(rig.get(), static_cast<size_t>(k), &w, &h);
            const size_t stride = w + 16;
            auto bytes = read_bytes(dir + "/frame" + std::to_string(f) + "_cam" + std::to_string(k) + ".u8");
            check(bytes.size() == static_cast<size_t>(w) * h, "matte size");
            auto &m = mattes[static_cast<size_t>(k)];
            m.assign(stride * h, 0.0f);
            for (uint32_t y = 0; y < h && bytes.size() == static_cast<size_t>(w) * h; ++y)
                for (uint32_t x = 0; x < w; ++x) m[y * stride + x] = bytes[y * w + x] / 255.0f;
            views[static_cast<size_t>(k)] = pvh_matte{m.data(), w, h, stride * sizeof(float), PVH_PIXEL_F32};
        }
        std::vector<float> truth(78);
        std::ifstream tf(dir + "/frame" + std::to_string(f) + "_joints.txt");
        for (auto &v : truth) tf >> v;

        size_t people = 0;
        check(pvh_engine_process(engine.get(), views.data(), views.size(), nullptr, 0, &people) == PVH_STATUS_OK,
              "process");
        check(people == 1, "one person");
        if (people != 1) continue;
        pvh_person p{};
        check(pvh_engine_person(engine.get(), 0, &p) == PVH_STATUS_OK, "person");
        check(p.volume_res == 32, "x1 volume");
        double e = 0.0;
        for (int j = 0; j < 26; ++j) {
            const double dx = p.joints[3 * j] - truth[3 * j], dy = p.joints[3 * j + 1] - truth[3 * j + 1],
                         dz = p.joints[3 * j + 2] - truth[3 * j + 2];
            e += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        err += e / 26.0 * 1000.0;
    }
    std::printf("C++: %d frames, mean per-joint error %.1f mm (bound %.0f mm)\n", frames, err / frames, bound);
    check(frames > 0 && err / frames < bound, "MPJPE within the bound");

    // Bad input from C++: an enum value out of range, a NULL person, an index past the end.
    views[0].format = static_cast<pvh_pixel_format>(42);
    size_t people = 0;
    check(pvh_engine_process(engine.get(), views.data(), views.size(), nullptr, 0, &people) ==
              PVH_STATUS_INVALID_ARGUMENT,
          "unknown pixel format");
    check(pvh_engine_person(engine.get(), 0, nullptr) == PVH_STATUS_NULL_ARGUMENT, "NULL person");
    pvh_person p{};
    check(pvh_engine_person(engine.get(), 5, &p) == PVH_STATUS_OUT_OF_RANGE, "index past the end");
    check(std::string(pvh_status_str(PVH_STATUS_OK)) == "PVH_STATUS_OK", "status name");

    if (failures == 0) std::printf("C++: all checks passed\n");
    return failures ? 1 : 0;
}
