/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
// nff_support.h - what the NFF and BVH tests share: the caller's arrays for the
// reader, and the SPD files (FXRT_SPD_DIR, default ../shared/spd).
#ifndef FXRT_NFF_SUPPORT_H
#define FXRT_NFF_SUPPORT_H

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fxrt_nff.h"

namespace {

// The caller's arrays, each of the given capacity.
struct Storage {
    std::vector<fxrt_material> materials;
    std::vector<fxrt_sphere> spheres;
    std::vector<fxrt_polygon> polygons;
    std::vector<fx_vec3> vertices;
    std::vector<fxrt_patch> patches;
    std::vector<fxrt_cone> cones;
    std::vector<fxrt_light> lights;
    std::vector<fxrt_plane_fit> polygon_fits, patch_fits;
    std::vector<fxrt_cone_fit> cone_fits;
    fxrt_nff_arrays arrays{};
    explicit Storage(const fxrt_nff_counts &c)
        : materials(c.materials + 1), spheres(c.spheres + 1), polygons(c.polygons + 1),
          vertices(c.vertices + 1), patches(c.patches + 1), cones(c.cones + 1), lights(c.lights + 1),
          polygon_fits(c.polygons + 1), patch_fits(c.patches + 1), cone_fits(c.cones + 1)
    {
        arrays = {materials.data(), spheres.data(), polygons.data(), vertices.data(), patches.data(),
                  cones.data(), lights.data(), polygon_fits.data(), patch_fits.data(), cone_fits.data(), c};
    }
    explicit Storage(uint32_t n) : Storage(fxrt_nff_counts{n, n, n, n, n, n, n}) {}
};

// The whole file, and in *ok whether it could be read.
inline std::string read_file(const std::string &path, bool *ok = nullptr)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    if (ok) *ok = bool(f);
    return s.str();
}

inline std::string spd_dir()
{
    const char *d = std::getenv("FXRT_SPD_DIR");
    return d ? d : "../shared/spd";
}

} // namespace

#endif
