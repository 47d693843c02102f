// SPDX-License-Identifier: MIT
// tests/reference/reference.hpp: rota_ref, an independent high-precision reference implementation
// of the mathematics rota implements, for the verification harness to compare rota against. It
// includes and calls nothing from rota; every formula is written from the textbook or paper cited
// next to it. Everything is templated on the precision R (long double or __float128; rota_ref::hp
// is the best available, see precision.hpp). README.md in this folder has the overview.
#pragma once

#include "camera.hpp"
#include "deform.hpp"
#include "linalg.hpp"
#include "precision.hpp"
#include "rotations.hpp"
#include "svd.hpp"
