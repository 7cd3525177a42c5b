#pragma once
// Mouse orbit around the scene camera's target: drag to turn, scroll to move closer or away.
#include "engine/scene/scene.h"

namespace texel {

class OrbitCamera {
  public:
    explicit OrbitCamera(const Camera& start);
    void drag(double dxPixels, double dyPixels); // left button held
    void zoom(double scrollSteps);
    Camera camera() const;

  private:
    Camera base_;
    float yaw_ = 0, pitch_ = 0, distance_ = 1; // radians, radians, world units
    bool moved_ = false;                       // dragged or zoomed since made
};

} // namespace texel
