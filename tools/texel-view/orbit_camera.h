#pragma once
// Mouse orbit around the scene camera's target: drag to turn, scroll to move closer or away,
// pan to move the target (and the camera with it) across the view.
#include "engine/scene/scene.h"

namespace texel {

class OrbitCamera {
  public:
    explicit OrbitCamera(const Camera& start);
    // Left button held, in a window `widthPixels` wide: a drag across the window's width turns
    // the camera 360 degrees about the target (yaw), and a vertical drag tilts it (pitch) at the
    // same angle a pixel, so the same fraction of the window turns the same angle at any size.
    void drag(double dxPixels, double dyPixels, double widthPixels);
    void zoom(double scrollSteps);
    // Right- or shift-drag: the target and the camera move in the view plane so that a point at
    // the target's depth follows the cursor, in a window `heightPixels` tall: a pixel is
    // 2 d tan(fov / 2) / height world units (d the camera's distance to the target).
    void pan(double dxPixels, double dyPixels, double heightPixels);
    Camera camera() const;

  private:
    Camera base_;
    float yaw_ = 0, pitch_ = 0, distance_ = 1; // radians, radians, world units
    glm::vec3 offset_{0};                      // the target's pan from the scene camera's
    bool moved_ = false;                       // dragged or zoomed since made
};

} // namespace texel
