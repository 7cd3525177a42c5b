#include "engine/scene/builtin_scenes.h"

#include <array>
#include <utility>

namespace texel {

namespace {

// Placement follows engine/mesh/shapes.h: every shape fits in [-1, 1]^3 around the origin
// and the plane lies in XZ facing +Y.

// A small lit room: checker floor, uv-grid sphere, striped torus and cube, sun plus a warm
// point light. Exercises every texture kind and both light types.
constexpr std::string_view defaultScene = R"(name = "default"
technique = "forward"

[camera]
position = [0.0, 2.2, 6.0]
target = [0.0, 0.6, 0.0]
fov = 45

[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.6]
color = [1.0, 0.96, 0.9]
intensity = 1.0

[[light]]
type = "point"
position = [2.5, 3.0, 2.0]
color = [1.0, 0.7, 0.4]
intensity = 0.6

[[mesh]]
shape = "plane"
scale = [5.0, 1.0, 5.0]
[mesh.material]
texture = "checker"
uv_scale = [5.0, 5.0]
specular = 0.05

[[mesh]]
shape = "sphere"
translate = [-1.4, 0.7, 0.0]
scale = [0.7, 0.7, 0.7]
[mesh.material]
texture = "uv-grid"
specular = 0.5
shininess = 64

[[mesh]]
shape = "torus"
translate = [1.4, 0.7, 0.0]
rotate = [60.0, 0.0, 0.0]
scale = [0.7, 0.7, 0.7]
[mesh.material]
texture = "stripes"
color = [0.9, 0.5, 0.3]

[[mesh]]
shape = "cube"
translate = [0.0, 0.5, -1.8]
rotate = [0.0, 30.0, 0.0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "stripes"
color = [0.4, 0.7, 1.0]
uv_scale = [2.0, 2.0]

[output]
width = 1280
height = 720
)";

// The 2x2 plane stood up to face the camera, filling the middle 80% of the view, flat-lit so
// its texels reach the image unchanged: the conformance tests' reference target.
constexpr std::string_view quadScene = R"(name = "quad"

[camera]
position = [0.0, 0.0, 3.0]
target = [0.0, 0.0, 0.0]
fov = 45

[[mesh]]
shape = "plane"
rotate = [90.0, 0.0, 0.0]
[mesh.material]
texture = "checker"
ambient = 1.0
specular = 0.0

[output]
width = 512
height = 512
background = [0.0, 0.0, 0.0]
)";

// A white sphere on a dark background under one light: shading without texture detail.
constexpr std::string_view sphereScene = R"(name = "sphere"

[camera]
position = [0.0, 0.0, 3.5]
target = [0.0, 0.0, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-1.0, -1.0, -1.0]

[[mesh]]
shape = "sphere"
[mesh.material]
texture = "white"

[output]
width = 512
height = 512
background = [0.02, 0.02, 0.03]
)";

// The lecture's cylindrical mapping (docs/mapping.md): the same uv-grid cylinder with the
// exact inverse (left: u = atan2 / 2pi, the image wraps once, upright) and the slide's
// "反求参数" formula (right: u = x / (1 + |y|), stereographic, folded: both halves of the
// circle show the same [-1, 1] range, mirrored about the axis plane facing the viewer).
// The projection centre and scale map the side's height 2 onto v in [0, 1].
constexpr std::string_view mappingCylinderScene = R"(name = "mapping-cylinder"

[camera]
position = [0.0, 1.6, 5.2]
target = [0.0, 0.0, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-0.3, -0.5, -1.0]

[[mesh]]
shape = "cylinder"
translate = [-1.25, 0.0, 0.0]
rotate = [0.0, 30.0, 0.0]
[mesh.material]
texture = "uv-grid"
mapping = "cylindrical"
inverse = "exact"
projection_center = [0.0, -1.0, 0.0]
projection_scale = 2.0
ambient = 0.35
specular = 0.1

[[mesh]]
shape = "cylinder"
translate = [1.25, 0.0, 0.0]
rotate = [0.0, 30.0, 0.0]
[mesh.material]
texture = "uv-grid"
mapping = "cylindrical"
inverse = "lecture"
projection_center = [0.0, -1.0, 0.0]
projection_scale = 2.0
ambient = 0.35
specular = 0.1

[output]
width = 512
height = 288
background = [0.02, 0.02, 0.03]
)";

// The lecture's spherical mapping: exact inverse (left: longitude and polar angle, the
// whole image from pole to pole) against the slide's formula (right: (x, y) / (1 + |z|), the
// stereographic projection of each hemisphere onto the unit disc, seen here from above the
// pole so the disc shows; z is the projection axis +Y).
constexpr std::string_view mappingSphereScene = R"(name = "mapping-sphere"

[camera]
position = [0.0, 3.0, 4.2]
target = [0.0, 0.0, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-0.3, -1.0, -0.6]

[[mesh]]
shape = "sphere"
translate = [-1.2, 0.0, 0.0]
[mesh.material]
texture = "uv-grid"
mapping = "spherical"
inverse = "exact"
ambient = 0.35
specular = 0.2

[[mesh]]
shape = "sphere"
translate = [1.2, 0.0, 0.0]
[mesh.material]
texture = "uv-grid"
mapping = "spherical"
inverse = "lecture"
ambient = 0.35
specular = 0.2

[output]
width = 512
height = 288
background = [0.02, 0.02, 0.03]
)";

// Newell's teapot tessellated from its Bezier patches, textured by a projection mapping
// (spherical here; try --set material.mapping=planar|cylindrical|cube|triplanar; its uv are
// each patch's own (u, v)). Needs no files.
constexpr std::string_view mappingTeapotScene = R"(name = "mapping-teapot"

[camera]
position = [0.0, 1.1, 3.0]
target = [0.0, 0.05, 0.0]
fov = 38

[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.7]

[[light]]
type = "point"
position = [2.0, 2.0, 2.0]
color = [1.0, 0.85, 0.7]
intensity = 2.0

[[mesh]]
shape = "teapot"
rotate = [0.0, -20.0, 0.0]
[mesh.material]
texture = "checker"
mapping = "spherical"
ambient = 0.25
specular = 0.4
shininess = 48

[output]
width = 512
height = 320
background = [0.02, 0.02, 0.03]
)";

// The lecture's antialiasing figure ("纹理反走样"): two long planes receding towards the horizon,
// the checkerboard function texture on the left, the same kind of pattern as an image texture
// (baked uv-grid, 256x256, mipmapped) on the right. Flat-lit (ambient 1, no lights) so the
// display shows the filtered texture itself; `--set material.filter=...` picks the filter.
constexpr std::string_view filterPlaneScene = R"(name = "filter-plane"

[camera]
position = [0.0, 1.0, 0.0]
target = [0.0, -1.0, -10.0]
fov = 45
far = 200

[[mesh]]
shape = "plane"
translate = [-2.02, 0.0, -50.0]
scale = [2.0, 1.0, 50.0]
[mesh.material]
texture = "checker"
uv_scale = [2.0, 50.0]
ambient = 1.0
specular = 0.0

[[mesh]]
shape = "plane"
translate = [2.02, 0.0, -50.0]
scale = [2.0, 1.0, 50.0]
[mesh.material]
texture = "baked:uv-grid"
uv_scale = [1.0, 25.0]
ambient = 1.0
specular = 0.0

[output]
width = 512
height = 256
background = [0.02, 0.02, 0.03]
)";

// Several surface techniques in one frame, with a shadow-casting sun: forward-textured floor and
// sphere, a flat-shaded (facets, lit) cube and a torus showing its facet normals. The objects
// stand apart on the screen, so each one's pixels can be compared with its solo render.
constexpr std::string_view composeScene = R"(name = "compose"
technique = "forward"

[camera]
position = [0.0, 3.0, 6.5]
target = [0.0, 0.4, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-0.5, -1.0, -0.35]
color = [1.0, 0.97, 0.92]
intensity = 1.0
shadow = true

[[light]]
type = "point"
position = [2.0, 3.0, 3.0]
color = [0.6, 0.7, 1.0]
intensity = 0.5

[[mesh]]
shape = "plane"
scale = [4.0, 1.0, 3.0]
[mesh.material]
texture = "checker"
uv_scale = [4.0, 3.0]
specular = 0.05

[[mesh]]
shape = "sphere"
translate = [-1.7, 0.75, 0.2]
scale = [0.7, 0.7, 0.7]
[mesh.material]
texture = "uv-grid"
specular = 0.5
shininess = 64

[[mesh]]
shape = "cube"
translate = [0.0, 0.55, -0.4]
rotate = [0.0, 35.0, 0.0]
scale = [0.55, 0.55, 0.55]
[mesh.material]
technique = "facets"
color = [0.95, 0.55, 0.25]

[[mesh]]
shape = "torus"
translate = [1.75, 0.75, 0.2]
rotate = [70.0, 0.0, 0.0]
scale = [0.65, 0.65, 0.65]
[mesh.material]
technique = "facets"
facets_view = "normals"

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// Bump mapping (the lecture's "几何纹理之法向扰动法"): the three built-in height fields, each on a
// surface whose Pu, Pv are exact: domes on the floor, sine bumps on the sphere, raised boxes on
// the torus; under a low shadow-casting sun, so the relief shows in the shading while the
// outlines and shadows stay smooth (bump mapping does not move the surface).
constexpr std::string_view bumpScene = R"(name = "bump"
technique = "bump"

[camera]
position = [0.0, 2.6, 5.2]
target = [0.0, 0.55, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-0.8, -0.55, -0.35]
color = [1.0, 0.96, 0.9]
intensity = 1.1
shadow = true

[[light]]
type = "point"
position = [2.5, 2.5, 3.0]
color = [0.55, 0.65, 1.0]
intensity = 1.5

[[mesh]]
shape = "plane"
scale = [3.5, 1.0, 2.5]
[mesh.material]
texture = "white"
color = [0.8, 0.75, 0.7]
uv_scale = [7.0, 5.0]
height = "dome"
height_scale = 0.15
specular = 0.1

[[mesh]]
shape = "sphere"
translate = [-1.2, 0.8, 0.1]
scale = [0.8, 0.8, 0.8]
[mesh.material]
texture = "white"
color = [0.85, 0.35, 0.25]
uv_scale = [16.0, 8.0]
height = "sine"
height_scale = 0.04
specular = 0.4
shininess = 48

[[mesh]]
shape = "torus"
translate = [1.3, 0.55, 0.2]
rotate = [60.0, 0.0, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
texture = "white"
color = [0.3, 0.55, 0.85]
uv_scale = [12.0, 4.0]
height = "box"
height_scale = 0.02
specular = 0.3

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// Bump mapping on the sphere's exact parametrization: the three built-in height fields, one
// sphere each, under a low shadow-casting sun, so the lit side shows the relief and the
// terminator and silhouette show that bump mapping does not move the surface.
constexpr std::string_view bumpSphereScene = R"(name = "bump-sphere"
technique = "bump"

[camera]
position = [0.0, 1.2, 5.4]
target = [0.0, 0.0, 0.0]
fov = 38

[[light]]
type = "directional"
direction = [-0.9, -0.35, -0.45]
intensity = 1.2
shadow = true

[[mesh]]
shape = "sphere"
translate = [-2.1, 0.0, 0.0]
scale = [0.9, 0.9, 0.9]
[mesh.material]
texture = "white"
color = [0.85, 0.4, 0.3]
uv_scale = [16.0, 8.0]
height = "sine"
height_scale = 0.03
specular = 0.4
shininess = 48

[[mesh]]
shape = "sphere"
scale = [0.9, 0.9, 0.9]
[mesh.material]
texture = "white"
color = [0.85, 0.8, 0.7]
uv_scale = [12.0, 6.0]
height = "dome"
height_scale = 0.04
specular = 0.4
shininess = 48

[[mesh]]
shape = "sphere"
translate = [2.1, 0.0, 0.0]
scale = [0.9, 0.9, 0.9]
[mesh.material]
texture = "white"
color = [0.3, 0.55, 0.85]
uv_scale = [16.0, 8.0]
height = "box"
height_scale = 0.01
specular = 0.4
shininess = 48

[output]
width = 640
height = 300
background = [0.04, 0.04, 0.06]
)";

// Bump mapping through the teapot's Bezier patches (exact Pu, Pv per patch; each patch's own
// (u, v) tiles the field), hammered with domes, on a bumped floor.
constexpr std::string_view bumpTeapotScene = R"(name = "bump-teapot"
technique = "bump"

[camera]
position = [0.0, 1.3, 3.2]
target = [0.0, 0.1, 0.0]
fov = 38

[[light]]
type = "directional"
direction = [-0.6, -1.0, -0.5]
intensity = 1.1
shadow = true

[[light]]
type = "point"
position = [2.0, 1.5, 2.0]
color = [0.6, 0.7, 1.0]
intensity = 1.5

[[mesh]]
shape = "teapot"
rotate = [0.0, -20.0, 0.0]
[mesh.material]
texture = "white"
color = [0.8, 0.6, 0.35]
uv_scale = [4.0, 4.0]
height = "dome"
height_scale = 0.006
specular = 0.6
shininess = 64

[[mesh]]
shape = "plane"
translate = [0.0, -0.52, 0.0]
scale = [3.0, 1.0, 3.0]
[mesh.material]
texture = "white"
color = [0.6, 0.62, 0.65]
uv_scale = [12.0, 12.0]
height = "sine"
height_scale = 0.01

[output]
width = 512
height = 320
background = [0.04, 0.04, 0.06]
)";

// The lecture's three ways of simulating surface detail ("模拟物体表面细节": 表面细节多边形,
// 纹理映射, 法向扰动法) with one pattern, a dome per tile of 3 x 3 on three upright panels: detail
// polygons (nine dome decals cut out of the left panel), texture mapping (technique "pattern",
// middle) and bump mapping (technique "bump", height "dome", right); plus a projected decal
// (a box projected onto the depth buffer) across the floor and the foot of the middle panel.
// A low sun from the left casts shadows and rakes the bumps.
constexpr std::string_view detailMethodsScene = R"(name = "detail-methods"

[camera]
position = [0.0, 1.6, 4.6]
target = [0.0, 0.55, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [0.8, -0.6, -0.5]
color = [1.0, 0.96, 0.9]
intensity = 1.1
shadow = true

[[light]]
type = "point"
position = [-1.0, 2.5, 3.0]
color = [0.55, 0.65, 1.0]
intensity = 1.2

[[mesh]]
shape = "plane"
scale = [3.5, 1.0, 2.0]
[mesh.material]
texture = "checker"
uv_scale = [7.0, 4.0]
color = [0.75, 0.75, 0.75]
specular = 0.05

[[mesh]]
shape = "plane"
translate = [-1.35, 0.7, 0.0]
rotate = [90.0, 12.0, 0.0]
scale = [0.6, 1.0, 0.6]
[mesh.material]
texture = "white"
color = [0.9, 0.9, 0.9]
specular = 0.2

[[mesh]]
shape = "plane"
translate = [0.0, 0.7, -0.15]
rotate = [90.0, 0.0, 0.0]
scale = [0.6, 1.0, 0.6]
[mesh.material]
technique = "pattern"
pattern = "dome"
uv_scale = [3.0, 3.0]
color = [0.8, 0.2, 0.1]
specular = 0.2

[[mesh]]
shape = "plane"
translate = [1.35, 0.7, 0.0]
rotate = [90.0, -12.0, 0.0]
scale = [0.6, 1.0, 0.6]
[mesh.material]
technique = "bump"
texture = "white"
color = [0.9, 0.9, 0.9]
uv_scale = [3.0, 3.0]
height = "dome"
height_scale = 0.12
specular = 0.2

[[decal]]
mesh = 1
uv = [0.1667, 0.1667]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.5000, 0.1667]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.8333, 0.1667]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.1667, 0.5000]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.5000, 0.5000]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.8333, 0.5000]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.1667, 0.8333]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.5000, 0.8333]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 1
uv = [0.8333, 0.8333]
size = [0.4, 0.4]
pattern = "dome"
color = [0.8, 0.2, 0.1]

[[decal]]
mesh = 0
kind = "projected"
position = [0.0, 0.0, 0.15]
size = [2.2, 1.3]
depth = 0.9
pattern = "dome"
color = [0.15, 0.35, 1.0]

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// Bump mapping and normal mapping of one height field, side by side (issue 9): the same raised
// boxes with smoothstep edges on two planes, left `bump` (the lecture's formula, exact
// derivatives), right `normal` with the normal map derived from the same keys by the compute
// pass (a 256^2 map, then trilinear); on the plane the two are the same normal by construction
// (docs/scene.md, "normal"), so any difference is the map's sampling. A sphere with a derived
// map shows the tangent frame of a curved surface. No files: the castell_wall version with a
// given normal map is docs/scenes/normal-wall.toml.
constexpr std::string_view normalScene = R"(name = "normal"
technique = "normal"

[camera]
position = [0.0, 3.4, 4.6]
target = [0.0, 0.0, 0.2]
fov = 40

[[light]]
type = "directional"
direction = [-0.7, -0.6, -0.4]
color = [1.0, 0.96, 0.9]
intensity = 1.1
shadow = true

[[light]]
type = "point"
position = [2.0, 2.0, 3.0]
color = [0.55, 0.65, 1.0]
intensity = 1.2

[[mesh]]
shape = "plane"
translate = [-1.05, 0.0, 0.0]
scale = [1.0, 1.0, 1.6]
[mesh.material]
technique = "bump"
texture = "white"
color = [0.8, 0.75, 0.7]
uv_scale = [3.0, 5.0]
height = "box"
height_scale = 0.03
specular = 0.2

[[mesh]]
shape = "plane"
translate = [1.05, 0.0, 0.0]
scale = [1.0, 1.0, 1.6]
[mesh.material]
texture = "white"
color = [0.8, 0.75, 0.7]
uv_scale = [3.0, 5.0]
height = "box"
height_scale = 0.03
specular = 0.2

[[mesh]]
shape = "sphere"
translate = [0.0, 0.55, -0.9]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "white"
color = [0.85, 0.35, 0.25]
uv_scale = [12.0, 6.0]
height = "dome"
height_scale = 0.02
specular = 0.4
shininess = 48

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// Displacement by tessellation (the lecture's "GPU Displacement map"): a plane of domes really
// raised, lit from low so the domes cast shadows on each other and their outlines rise above
// the far edge; --set material.displacement_wireframe=true shows the adaptive triangles.
constexpr std::string_view displacementPlaneScene = R"(name = "displacement-plane"
technique = "displacement"

[camera]
position = [0.0, 1.5, 3.4]
target = [0.0, 0.0, -0.2]
fov = 45

[[light]]
type = "directional"
direction = [-0.75, -0.4, -0.5]
color = [1.0, 0.96, 0.9]
intensity = 1.2
shadow = true

[[mesh]]
shape = "plane"
scale = [2.5, 2.5, 2.5]
[mesh.material]
texture = "white"
color = [0.8, 0.75, 0.7]
uv_scale = [6.0, 6.0]
height = "dome"
height_scale = 0.12
specular = 0.15
tess_edge_pixels = 8.0

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// Bump mapping and displacement of the same height field side by side: the shading agrees
// (both use the lecture's normal of the displaced surface), the outline and the shadow only
// move with displacement.
constexpr std::string_view bumpVsDisplacementScene = R"(name = "bump-vs-displacement"

[camera]
position = [0.0, 1.6, 4.6]
target = [0.0, 0.6, 0.0]
fov = 40

[[light]]
type = "directional"
direction = [-0.45, -0.5, -0.75]
color = [1.0, 0.96, 0.9]
intensity = 1.2
shadow = true

[[mesh]]
shape = "plane"
scale = [3.5, 1.0, 2.5]
[mesh.material]
texture = "white"
color = [0.75, 0.75, 0.75]
specular = 0.0

[[mesh]]
shape = "sphere"
translate = [-1.05, 0.95, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
technique = "bump"
texture = "white"
color = [0.85, 0.4, 0.25]
uv_scale = [12.0, 6.0]
height = "sine"
height_scale = 0.12
height_bias = -0.5
specular = 0.3

[[mesh]]
shape = "sphere"
translate = [1.05, 0.95, 0.0]
scale = [0.8, 0.8, 0.8]
[mesh.material]
technique = "displacement"
texture = "white"
color = [0.85, 0.4, 0.25]
uv_scale = [12.0, 6.0]
height = "sine"
height_scale = 0.12
height_bias = -0.5
specular = 0.3

[output]
width = 640
height = 360
background = [0.04, 0.04, 0.06]
)";

// The parallax family side by side (issue 10), left to right parallax, parallax-limited, steep,
// pom, relief: the same raised boxes (box field, carved below the mesh: height_bias = -1) seen
// at a low angle, where the one-lookup methods smear the boxes' walls, steep shows its layers
// and pom and relief show the walls and their occlusion (errors in BENCHMARKS.md, "Parallax").
constexpr std::string_view parallaxCompareScene = R"(name = "parallax-compare"
technique = "relief"

[camera]
position = [0.0, 1.25, 2.7]
target = [0.0, 0.0, -0.1]
fov = 45

[[light]]
type = "directional"
direction = [-0.5, -0.8, -0.45]
color = [1.0, 0.96, 0.9]
intensity = 1.1

[[mesh]]
shape = "plane"
translate = [-2.0, 0.0, 0.0]
scale = [0.45, 1.0, 1.35]
[mesh.material]
technique = "parallax"
texture = "checker"
color = [0.9, 0.85, 0.8]
uv_scale = [1.0, 3.0]
height = "box"
height_scale = 0.12
height_bias = -1.0
specular = 0.2

[[mesh]]
shape = "plane"
translate = [-1.0, 0.0, 0.0]
scale = [0.45, 1.0, 1.35]
[mesh.material]
technique = "parallax-limited"
texture = "checker"
color = [0.9, 0.85, 0.8]
uv_scale = [1.0, 3.0]
height = "box"
height_scale = 0.12
height_bias = -1.0
specular = 0.2

[[mesh]]
shape = "plane"
translate = [0.0, 0.0, 0.0]
scale = [0.45, 1.0, 1.35]
[mesh.material]
technique = "steep"
texture = "checker"
color = [0.9, 0.85, 0.8]
uv_scale = [1.0, 3.0]
height = "box"
height_scale = 0.12
height_bias = -1.0
specular = 0.2

[[mesh]]
shape = "plane"
translate = [1.0, 0.0, 0.0]
scale = [0.45, 1.0, 1.35]
[mesh.material]
technique = "pom"
texture = "checker"
color = [0.9, 0.85, 0.8]
uv_scale = [1.0, 3.0]
height = "box"
height_scale = 0.12
height_bias = -1.0
specular = 0.2

[[mesh]]
shape = "plane"
translate = [2.0, 0.0, 0.0]
scale = [0.45, 1.0, 1.35]
[mesh.material]
technique = "relief"
texture = "checker"
color = [0.9, 0.85, 0.8]
uv_scale = [1.0, 3.0]
height = "box"
height_scale = 0.12
height_bias = -1.0
specular = 0.2

[output]
width = 800
height = 360
background = [0.04, 0.04, 0.06]
)";

constexpr std::array<std::pair<std::string_view, std::string_view>, 16> scenes{{
    {"default", defaultScene},
    {"quad", quadScene},
    {"sphere", sphereScene},
    {"mapping-cylinder", mappingCylinderScene},
    {"mapping-sphere", mappingSphereScene},
    {"mapping-teapot", mappingTeapotScene},
    {"filter-plane", filterPlaneScene},
    {"compose", composeScene},
    {"bump", bumpScene},
    {"bump-sphere", bumpSphereScene},
    {"bump-teapot", bumpTeapotScene},
    {"detail-methods", detailMethodsScene},
    {"normal", normalScene},
    {"displacement-plane", displacementPlaneScene},
    {"bump-vs-displacement", bumpVsDisplacementScene},
    {"parallax-compare", parallaxCompareScene},
}};

} // namespace

std::vector<std::string> builtinSceneNames() {
    std::vector<std::string> names;
    for (const auto& [name, text] : scenes)
        names.emplace_back(name);
    return names;
}

std::string_view builtinSceneText(std::string_view name) {
    for (const auto& [n, text] : scenes)
        if (n == name) return text;
    return {};
}

} // namespace texel
