#pragma once
// Leaving out of a view the draws it cannot see: a draw whose mesh bounds lie wholly outside the
// view's clip volume records nothing there. Used by every view a technique adds (a dynamic cube
// map's six faces, passes/envmap/envmap_probe; the planar mirror's reflected view,
// passes/mirror), so each view's techniques record only what it can show.
#include "engine/render/gpu_scene.h"
#include "engine/render/view_camera.h"
#include "passes/frame/view.h"

namespace texel {

// Whether draw d cannot be seen by `camera`: its mesh's object-space box, grown by how far its
// technique may move the surface off the mesh (displacement's height, fur's shells), lies
// wholly beyond one plane of the camera's clip volume (-w <= x, y <= w, 0 <= z <= w: each a
// half-space of world space, so the test holds behind the eye too, and an oblique near plane
// culls what lies behind it).
bool outsideView(const GpuDraw& d, const ViewCamera& camera);

// Adds to view.hidden every draw of `scene` outside view.camera (outsideView) that it does not
// hide already.
void hideDrawsOutsideView(ViewDesc& view, const GpuScene& scene);

} // namespace texel
