// SPDX-License-Identifier: MIT
// rota/rota.hpp: every pure-math header of rota, layer by layer (docs/design.md, "Layers"). The
// opt-in headers are not included: batch.hpp (array kernels, with ISA-specific code), io.hpp
// (operator<<, <ostream>) and interop/*.hpp (GLM, Eigen, OpenMesh).
//
// Conventions, the same in every header: column vectors (v' = M v), column-major storage
// (m.col[c], m(r, c)), right-handed coordinates with the camera looking down -z, active rotations,
// radians, quaternions stored and aggregate-initialised as {x, y, z, w} with the Hamilton product
// (q1 * q2 applies q2 first). See README.md, "Conventions".
#pragma once

#include "config.hpp"
#include "version.hpp"
// core: the value types and their algebra
#include "core/mat.hpp"
#include "core/mat2.hpp"
#include "core/quat.hpp"
#include "core/scalar.hpp"
#include "core/vec.hpp"
// rotation: representations and conversions
#include "rotation/axis_angle.hpp"
#include "rotation/euler.hpp"
#include "rotation/euler_continuity.hpp"
#include "rotation/joint_limits.hpp"
#include "rotation/kinematics.hpp"
#include "rotation/matrix.hpp"
#include "rotation/random.hpp"
#include "rotation/rotation2d.hpp"
#include "rotation/so3.hpp"
// transform: affine matrices, polar decomposition, dual quaternions
#include "transform/affine.hpp"
#include "transform/basis.hpp"
#include "transform/dual_quat.hpp"
#include "transform/fit.hpp"
#include "transform/polar.hpp"
// interpolate: two keys, many keys, rigid and affine motion
#include "interpolate/direction.hpp"
#include "interpolate/rigid.hpp"
#include "interpolate/rotation.hpp"
#include "interpolate/spline.hpp"
#include "interpolate/track.hpp"
// view: look-at, projections, picking, the trackball's mappings
#include "view/camera.hpp"
#include "view/frustum.hpp"
#include "view/picking.hpp"
#include "view/projection.hpp"
#include "view/trackball.hpp"
// deform: global and local deformers
#include "deform/deformer.hpp"
#include "deform/global.hpp"
#include "deform/local.hpp"
// interact: controllers that join view and deform
#include "interact/arcball.hpp"
#include "interact/cameras.hpp"
#include "interact/drag.hpp"
