// SPDX-License-Identifier: MIT
// An arcball loop: turns an object with rota::arcball through a scripted mouse drag, the way a
// window's mouse callbacks would, and prints its orientation. Copy the three calls (begin at the
// press, drag at every move, end at the release) into your own event handlers.
//
//   rota_arcball        prints the orientation after each mouse sample, then after the release
#include <iostream>
#include <rota/interact/arcball.hpp>
#include <rota/io.hpp>
#include <rota/rota.hpp>

int main() {
    using namespace rota;
    const vec4d viewport{0, 0, 800, 600};  // x, y, width, height in pixels
    arcball<double> ball;                  // the trackball style of docs/lecture.md; camera-space rotations

    // The mouse: pressed at the centre, dragged 200 pixels right and 100 down, released.
    const vec2d press{400, 300};
    const vec2d moves[] = {{450, 320}, {500, 340}, {550, 370}, {600, 400}};

    std::cout << std::fixed;
    std::cout.precision(4);
    ball.begin(pixel_to_ball(viewport, press));
    for (const vec2d& mouse : moves) {
        const quatd q = ball.drag(pixel_to_ball(viewport, mouse));
        std::cout << "mouse " << mouse << "  orientation " << q << "  (" << degrees(angle(q)) << " deg about "
                  << axis(q) << ")\n";
    }
    ball.end();

    // After the release the orientation is committed; a model matrix turns the object with it.
    const quatd q = ball.current();
    std::cout << "released: " << degrees(angle(q)) << " deg about " << axis(q) << "\n"
              << "model matrix " << to_mat4(q) << "\n"
              << "the object's +z axis now points along " << rotate(q, vec3d{0, 0, 1}) << "\n";
    // A drag to the right turns the front of the object to the right: about +y; down tilts it
    // toward the viewer: about +x. Both show in the axis.
    return axis(q).y > 0 && axis(q).x > 0 ? 0 : 1;
}
