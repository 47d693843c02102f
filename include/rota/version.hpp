// SPDX-License-Identifier: MIT
// rota/version.hpp: the library version, defined once here (CMake reads it too).
#pragma once

#define ROTA_VERSION_MAJOR 0
#define ROTA_VERSION_MINOR 1
#define ROTA_VERSION_PATCH 0

namespace rota {

/// A library version, major.minor.patch.
struct version_info {
    /// \name Version numbers
    ///@{

    /// The major, minor and patch numbers.
    int major, minor, patch;
    ///@}
};

/// The version of the headers this translation unit was compiled against.
inline constexpr version_info version{ROTA_VERSION_MAJOR, ROTA_VERSION_MINOR, ROTA_VERSION_PATCH};

}  // namespace rota
