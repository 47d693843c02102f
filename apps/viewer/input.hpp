// SPDX-License-Identifier: MIT
// rota-viewer's input: mouse and keys change the scene (docs/viewer.md lists them). The functions take
// GLFW's button, key and modifier codes but need no window, so they run without a display too.
#pragma once

#include <GLFW/glfw3.h>

#include "scene.hpp"

namespace rota_viewer {

void press(scene& s, int button, int mods, const vec2d& p);
void move(scene& s, const vec2d& p, bool ctrl);
void release(scene& s);
void scroll(scene& s, double dy, bool ctrl);
void key(scene& s, int k, int mods);

// Routes the window's mouse, wheel and key events to the functions above, for the scene that is the
// window's user pointer (Esc and Q close the window).
void install_callbacks(GLFWwindow* window);

}  // namespace rota_viewer
