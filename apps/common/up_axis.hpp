// SPDX-License-Identifier: MIT
// Which axis of a mesh file points up, and the rotation that stands it up in the tools' z-up world.
// `--up x|y|z` says it; without it the tools guess from the bounding box (guess_up) and say so.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>

#include <rota/core/quat.hpp>
#include <rota/core/scalar.hpp>
#include <rota/core/vec.hpp>
#include <rota/deform/global.hpp>
#include <rota/rotation/matrix.hpp>

namespace rota_apps {

struct up_guess {
    rota::deform_axis axis = rota::deform_axis::z;
    std::string reason;  // why, for the message that reports the guess
};

inline const char* axis_name(rota::deform_axis a) {
    return a == rota::deform_axis::x ? "x" : (a == rota::deform_axis::y ? "y" : "z");
}

// The guess from the extents of the bounding box and the file's format, in this order:
//  1. flat: the smallest extent is under half the middle one (a terrain, a plate, a relief): the
//     smallest axis is up (the mesh lies on the floor);
//  2. long in y or z: the largest extent is over 1.5 times the middle one and it is y or z (a
//     figure, a column, Barr's bar): that axis is up (it stands). x is a horizontal axis in both the
//     y-up and the z-up habits, so a mesh long in x lies (a car, a table, a dragon) and goes to 3;
//  3. otherwise the format's habit: z for STL (CAD and 3-D printing are z-up), y for the others
//     (OBJ, PLY, OFF and OM exports are mostly y-up, as glTF).
// It is a guess: a y-up car facing +z would stand on its bumper. --up overrides it.
inline up_guess guess_up(const rota::vec3d& extent, const std::string& ext) {
    std::array<std::size_t, 3> order{0, 1, 2};  // axes by increasing extent
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return extent[a] < extent[b]; });
    const double small = extent[order[0]], middle = extent[order[1]], large = extent[order[2]];
    if (small < 0.5 * middle) return {static_cast<rota::deform_axis>(order[0]), "flat: its thinnest axis is up"};
    if (large > 1.5 * middle && order[2] != 0)
        return {static_cast<rota::deform_axis>(order[2]), "long: its longest axis is up"};
    if (ext == ".stl") return {rota::deform_axis::z, "no clear shape: STL files are mostly z-up"};
    return {rota::deform_axis::y,
            "no clear shape: " + (ext.empty() ? std::string("mesh") : ext.substr(1)) + " files are mostly y-up"};
}

// The rotation that takes the mesh's `up` axis to +z: none for z; for y the usual y-up to z-up
// turn (+90 degrees about x: y to z, and a y-up model's front, +z, to -y, which the tools' default
// cameras look at); for x, -90 degrees about y (x to z).
inline rota::quatd to_z_up(rota::deform_axis up) {
    if (up == rota::deform_axis::y) return rota::rotation_x(rota::half_pi<double>);
    if (up == rota::deform_axis::x) return rota::rotation_y(-rota::half_pi<double>);
    return rota::quatd{};
}

}  // namespace rota_apps
