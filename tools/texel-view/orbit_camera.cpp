#include "tools/texel-view/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace texel {

OrbitCamera::OrbitCamera(const Camera& start) : base_(start) {
    const glm::vec3 d = start.position - start.target;
    distance_ = glm::length(d);
    yaw_ = std::atan2(d.x, d.z);
    pitch_ = std::asin(std::clamp(d.y / distance_, -1.0f, 1.0f));
}

void OrbitCamera::drag(double dx, double dy, double width) {
    if (width <= 0 || (dx == 0 && dy == 0)) return;
    moved_ = true;
    const double perPixel = 2.0 * std::numbers::pi / width; // radians
    yaw_ -= float(dx * perPixel);
    // Stop short of the poles so the up vector never lines up with the view direction.
    pitch_ = std::clamp(pitch_ + float(dy * perPixel), -1.5f, 1.5f);
}

void OrbitCamera::zoom(double steps) {
    moved_ = moved_ || steps != 0;
    distance_ =
        std::clamp(distance_ * std::pow(0.9f, float(steps)), base_.near * 2.0f, base_.far * 0.5f);
}

void OrbitCamera::pan(double dx, double dy, double height) {
    if (height <= 0 || (dx == 0 && dy == 0)) return;
    moved_ = true;
    // The view's right and up for this yaw and pitch (the camera looks along -toCamera).
    const glm::vec3 toCamera(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                             std::cos(pitch_) * std::cos(yaw_));
    const glm::vec3 right(std::cos(yaw_), 0, -std::sin(yaw_));
    const glm::vec3 up = glm::cross(toCamera, right);
    const float perPixel =
        2.0f * distance_ * std::tan(glm::radians(base_.fov) * 0.5f) / float(height);
    // The scene follows the cursor: the camera moves the other way (window y grows downwards).
    offset_ += perPixel * (-float(dx) * right + float(dy) * up);
}

Camera OrbitCamera::camera() const {
    // Unmoved, the scene's camera exactly: rebuilt from yaw, pitch and distance its position
    // differs in the last bits (and `up` would be forced to +y), enough to move a few texels
    // of an image texture by one level against texel-render's frame.
    if (!moved_) return base_;
    Camera c = base_;
    c.target = base_.target + offset_;
    c.position =
        c.target + distance_ * glm::vec3(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                                         std::cos(pitch_) * std::cos(yaw_));
    c.up = glm::vec3(0, 1, 0);
    return c;
}

} // namespace texel
