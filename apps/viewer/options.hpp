// SPDX-License-Identifier: MIT
// rota-viewer's command line: the options, their parsing (a bad one throws usage_failure: one line,
// exit status 2) and the usage text.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene.hpp"

namespace rota_viewer {

struct options {
    std::string mesh_path, screenshot, shape = "bar";
    view_mode mode = view_mode::view;
    std::optional<camera_pose> camera;
    std::optional<rota::deform_axis> up;  // --up; guessed from the mesh when absent
    bool orbit = false, text = true;
    double tilt_deg = 0;
    deformers deform{};
    std::optional<std::pair<double, double>> bounds;  // absolute, along the axis
    int width = 960, height = 640;
};

extern const char* const usage_text;
extern const char* const help_text;  // the keys, shown in the window (H)

// The options of `args` (argv without the program name). --help prints the usage and exits.
options parse_options(const std::vector<std::string>& args);

}  // namespace rota_viewer
