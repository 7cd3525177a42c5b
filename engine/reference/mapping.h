#pragma once
// CPU reference of texel's texture-coordinate mappings (docs/mapping.md; GPU:
// shaders/common/mapping.glsl), written from the documented formulas, in double precision.
//
// The lecture's parametrizations, in the projection frame (x, y, z) with z the axis:
//   cylinder  C(u, v) = (cos 2pi u, sin 2pi u, v)                         0 <= u, v <= 1
//   sphere    S(u, v) = (cos 2pi u cos 2pi v, sin 2pi u cos 2pi v, sin 2pi v)
// Exact inverses ("exact"):
//   cylinder  u = atan2(y, x) / 2pi mod 1,  v = z                 (all points off the axis)
//   sphere    u = atan2(y, x) / 2pi mod 1,  v = asin(z) / 2pi     v in [-1/4, 1/4]
//     S covers the sphere twice for v in [0, 1] (latitude 2pi v runs pole to pole and back),
//     so it has an inverse only on a half period; [-1/4, 1/4] is the one through the equator.
//     As a texture coordinate texel uses v_tex = 1/2 - 2v = polar angle / pi, so the whole
//     image spans pole to pole with its top row at +axis.
// The lecture's "反求参数" formulas ("lecture"), exactly as on the slide:
//   cylinder  (u, v) = (y, z) if x = 0;  (x, z) if y = 0;  ((sqrt(x^2+y^2) - |y|) / x, z) else
//     On the unit cylinder this is u = x / (1 + |y|) (multiply by (1 + |y|)/(1 + |y|), using
//     x^2 = 1 - y^2): each half circle y > 0, y < 0 projected stereographically from its
//     opposite pole (0, -+1) onto the x axis, u in [-1, 1]. It is even in y, so the two halves
//     fold onto the same u: not an inverse of C (which is 1-to-1 in u). The x = 0 case gives
//     u = y = +-1 where the formula's limit is 0: a jump on that line.
//   sphere    (u, v) = (0, 0) if (x, y) = (0, 0);  (1 - sqrt(1 - r^2)) / r^2 * (x, y) else,
//     r^2 = x^2 + y^2. On the unit sphere sqrt(1 - r^2) = |z| and this is (x, y) / (1 + |z|):
//     for z >= 0 the stereographic projection from the south pole onto the equator plane
//     (upper hemisphere -> unit disc), the lower hemisphere mirrored onto the same disc.
//     Defined for r <= 1; continuous, with (0, 0) the limit at both poles. Again not an
//     inverse of S: S's u is an angle, this u is a Cartesian disc coordinate in [-1, 1].
// texel applies the lecture formulas to the point's radial projection onto the unit cylinder
// / sphere about the frame's origin, the identity on the unit surfaces the slide assumes.
#include <glm/glm.hpp>

namespace texel::ref {

using dvec2 = glm::dvec2;
using dvec3 = glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

// Forward parametrizations (the slide's).
dvec3 cylinderPoint(double u, double v);
dvec3 spherePoint(double u, double v);

// Exact inverses; sphere v in [-1/4, 1/4].
dvec2 cylinderInverseExact(dvec3 p);
dvec2 sphereInverseExact(dvec3 p);

// The slide's formulas exactly as written (p on the unit cylinder / sphere).
dvec2 cylinderInverseLecture(dvec3 p);
dvec2 sphereInverseLecture(dvec3 p);

// Their closed forms as documented above, and the stereographic maps' own inverses
// (upper half circle / upper hemisphere from [-1, 1] / the unit disc).
dvec2 cylinderLectureClosedForm(dvec3 p);            // (x / (1 + |y|), z)
dvec2 sphereLectureClosedForm(dvec3 p);              // (x, y) / (1 + |z|)
dvec3 upperHalfCircleFromStereo(double s, double z); // (2s, 1 - s^2) / (1 + s^2), z
dvec3 upperHemisphereFromStereo(dvec2 st);           // (2s, 2t, 1 - s^2 - t^2) / (1 + s^2 + t^2)

// The projection frame (docs/mapping.md): A = normalize(axis); up reference +Y, or -Z (A
// towards +Y) / +Z (A towards -Y) when |A.y| > 0.999; R = normalize(up x A), U = A x R.
// q = ((p - centre) . R, (p - centre) . U, (p - centre) . A) / scale.
struct Frame {
    dvec3 r, u, a, centre;
    double scale = 1;
    dvec3 point(dvec3 objectPosition) const;
    dvec3 direction(dvec3 objectDirection) const; // rotation only
};
Frame makeFrame(dvec3 axis, dvec3 centre, double scale);

enum class MapMode { UV, Planar, Cylindrical, Spherical, Cube, Triplanar };

// Texture coordinate (image convention, v = 0 top row) of a frame point q, for every mode but
// UV and Triplanar. `lecture` selects the slide's inverses (cylindrical, spherical only).
dvec2 textureCoordinate(MapMode mode, bool lecture, dvec3 q);

// Triplanar: three planar projections along x, y, z of the frame, each oriented like the cube
// face on the normal's side, with weights |n_i|^k / sum.
struct TriplanarSample {
    dvec2 uv[3];
    double weight[3];
};
TriplanarSample triplanar(dvec3 q, dvec3 normalInFrame, double sharpness);

// Cube face selection: the axis (0, 1, 2) of q's largest |component| (ties: x, then y).
int cubeMajorAxis(dvec3 q);

} // namespace texel::ref
