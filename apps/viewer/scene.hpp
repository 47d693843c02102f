// SPDX-License-Identifier: MIT
// rota-viewer's scene, without any OpenGL: what is shown (the rest mesh, its deformed copy, the
// model's up axis and tilt), the camera and its framing, the window's size, and the state of the
// drag in progress. input.cpp changes it, render.cpp draws it, app.cpp sets it up.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include <rota/rota.hpp>

#include "camera.hpp"
#include "compare.hpp"
#include "mesh.hpp"

namespace rota_viewer {

enum class view_mode { view, compare };
enum class drag_kind { none, rotate, pan, deform };

// --camera: the orbit angles in degrees and, when given, the distance.
struct camera_pose {
    double theta_deg = 35, phi_deg = 68;
    std::optional<double> distance;
};

struct scene {
    view_mode mode = view_mode::view;
    mesh_t rest, mesh;  // the mesh as loaded, and deformed
    box rest_box{};
    deformers deform{};
    camera cam{};
    rota::deform_axis up_axis = rota::deform_axis::z;
    quatd up{};    // the mesh's coordinates to the viewer's z-up world: to_z_up(up_axis)
    quatd tilt{};  // --tilt and K: a turn of the model about (1, 1, 0) through its centre
    std::optional<camera_pose> pose;
    bool text = true, help = false, animate = true, save_requested = false;
    bool dirty = true;  // `mesh` must be recomputed
    int version = 0;    // counts the recomputations (render.cpp uploads a new version)
    int saved = 0;
    double anim_t = 0.5;
    int width = 1, height = 1;  // framebuffer pixels

    // the drag in progress
    drag_kind dragging = drag_kind::none;
    vec2d last_mouse{}, mouse{};
    std::optional<rota::drag_deformer<double>> drag;  // the Gaussian drag being made
    std::optional<rota::local_translate<double>> live;
    std::optional<vec3d> hover;  // the surface point under the cursor while ctrl is held

    [[nodiscard]] double aspect() const { return static_cast<double>(width) / static_cast<double>(height); }
    [[nodiscard]] vec4d viewport() const { return {0, 0, static_cast<double>(width), static_cast<double>(height)}; }
    // World from model: stand the mesh up, then tilt it about its centre.
    [[nodiscard]] mat4d model() const {
        return rota::rotation_about(tilt, rota::rotate(up, rest_box.center())) * rota::to_mat4(up);
    }
    [[nodiscard]] mat4d view() const { return cam.view(); }
    [[nodiscard]] mat4d projection() const { return cam.projection(aspect()); }

    // The distance at which the comparison's four columns (x in [-8.8, 8.8], z in [-3.7, 4] with the
    // labels) fill the view.
    [[nodiscard]] double compare_distance() const {
        const double t = std::tan(cam.fovy / 2);
        return 1.05 * std::max(8.8 / (t * aspect()), 4.1 / t);
    }
    // The distance at which the displayed mesh's bounding sphere fills the view.
    [[nodiscard]] double framing() const {
        return framing_distance(bounding_sphere(mesh, model()).radius, cam.fovy, aspect());
    }

    // Recomputes the displayed mesh from the rest mesh when something changed.
    void update_mesh() {
        if (!dirty) return;
        apply_deformers(deform, rest, mesh, live);
        dirty = false;
        ++version;
    }

    // A new window shape: the projection follows the aspect every frame; the comparison is refitted.
    void resize(int w, int h) {
        if (w == width && h == height) return;
        width = w;
        height = h;
        if (mode == view_mode::compare && !(pose && pose->distance)) cam.orbit.distance = compare_distance();
    }

    // View mode: the target is the centre of the displayed mesh's bounding sphere, and the distance
    // frames the sphere unless --camera gave one. Compare mode: the four columns.
    void reset_camera() {
        update_mesh();
        const camera_pose p = pose.value_or(mode == view_mode::view ? camera_pose{} : camera_pose{0, 82, {}});
        double distance = 0;
        if (mode == view_mode::view) {
            cam.orbit.target = bounding_sphere(mesh, model()).center;
            distance = p.distance.value_or(framing());
        } else {
            cam.orbit.target = {0, 0, 0.2};
            distance = p.distance.value_or(compare_distance());
        }
        cam.set(rota::radians(p.theta_deg), rota::radians(p.phi_deg), distance);
    }

    void cancel_drags() {
        if (dragging == drag_kind::rotate) cam.ball.end();
        if (dragging == drag_kind::deform && live) deform.drags.push_back(*live);
        dragging = drag_kind::none;
        drag.reset();
        live.reset();
    }

    void set_mode(view_mode m) {
        mode = m;
        cancel_drags();
        reset_camera();
    }
};

}  // namespace rota_viewer
