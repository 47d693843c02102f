// SPDX-License-Identifier: MIT
// rota/rota.hpp: everything in rota except the opt-in headers: io.hpp, interop/*.hpp and batch.hpp
// (whose x86-64-v3 path brings in <immintrin.h>, ~80k lines: 5x the compile time of the rest).
//
// Conventions, the same in every header: column vectors (v' = M v), column-major storage
// (m.col[c], m(r, c)), right-handed coordinates with the camera looking down -z, active rotations,
// radians, quaternions stored and aggregate-initialised as {x, y, z, w} with the Hamilton product
// (q1 * q2 applies q2 first). See README.md, "Conventions".
#pragma once

#include "affine.hpp"
#include "arcball.hpp"
#include "axis_angle.hpp"
#include "camera.hpp"
#include "config.hpp"
#include "deform.hpp"
#include "dual_quat.hpp"
#include "euler.hpp"
#include "interpolate.hpp"
#include "mat.hpp"
#include "polar.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "scalar.hpp"
#include "vec.hpp"
#include "version.hpp"
