// Texture-coordinate mappings of the lecture ("常用的纹理映射方法"), computed per fragment from
// the object-space position. Formulas, domains and the frame are in docs/mapping.md; the CPU
// mirror the tests compare against is engine/reference/mapping.h.
//
// Every projection works on q = the position in the projection frame (x = R, y = U, z = A, the
// axis; centre and scale applied) and yields lecture parameters (s, t) with t "up"; the
// texture coordinate is (s, 1 - t) because an image's row 0 (v = 0) is its top.
#ifndef TEXEL_MAPPING_GLSL
#define TEXEL_MAPPING_GLSL

#define TEXEL_MAP_UV 0
#define TEXEL_MAP_PLANAR 1
#define TEXEL_MAP_CYLINDRICAL 2
#define TEXEL_MAP_SPHERICAL 3
#define TEXEL_MAP_CUBE 4
#define TEXEL_MAP_TRIPLANAR 5
#define TEXEL_INVERSE_EXACT 0
#define TEXEL_INVERSE_LECTURE 1
#define TEXEL_SEAM_FIXED 0
#define TEXEL_SEAM_NAIVE 1

const float TEXEL_PI = 3.14159265358979;

// A texture coordinate with its screen-space derivatives (d/dx, d/dy of the pixel position).
struct MappedUV {
    vec2 uv, dx, dy;
};

MappedUV implicitGradients(vec2 uv) { return MappedUV(uv, dFdx(uv), dFdy(uv)); }

// u = atan2(y, x) / 2pi in [0, 1): the exact inverse of x = cos 2pi u, y = sin 2pi u.
float azimuth(vec3 q) {
    float u = atan(q.y, q.x) / (2.0 * TEXEL_PI);
    return u < 0.0 ? u + 1.0 : u;
}

// d(azimuth) for a step dq, from the gradient of atan2 itself: (x dy - y dx) / (x^2 + y^2) / 2pi.
// Continuous across the u = 1 -> 0 jump, which is what the seam fix needs. At the pole it grows
// without bound (u really does sweep all values there): a footprint wider than one period
// filters like one period, so |du| is capped at 1.
float azimuthStep(vec3 q, vec3 dq) {
    float r2 = max(dot(q.xy, q.xy), 1e-12);
    float du = (q.x * dq.y - q.y * dq.x) / (r2 * 2.0 * TEXEL_PI);
    return clamp(du, -1.0, 1.0);
}

// Exact cylindrical: (s, t) = (atan2(y, x) / 2pi, z).
MappedUV mapCylindricalExact(vec3 q, int seam) {
    vec2 uv = vec2(azimuth(q), 1.0 - q.z);
    if (seam == TEXEL_SEAM_NAIVE) return implicitGradients(uv);
    vec3 qx = dFdx(q), qy = dFdy(q);
    return MappedUV(uv, vec2(azimuthStep(q, qx), -qx.z), vec2(azimuthStep(q, qy), -qy.z));
}

// Exact spherical: s = atan2(y, x) / 2pi, texture v = polar angle from +A over pi (the true
// inverse of the lecture's x = cos2pi u cos2pi v, y = sin2pi u cos2pi v, z = sin2pi v on
// v in [-1/4, 1/4], rescaled so pole to pole covers [0, 1]; docs/mapping.md).
MappedUV mapSphericalExact(vec3 q, int seam) {
    vec2 uv = vec2(azimuth(q), atan(length(q.xy), q.z) / TEXEL_PI);
    if (seam == TEXEL_SEAM_NAIVE) return implicitGradients(uv);
    // v is continuous (a kink at the poles at worst), so its implicit derivatives are right.
    vec2 vd = vec2(dFdx(uv.y), dFdy(uv.y));
    return MappedUV(uv, vec2(azimuthStep(q, dFdx(q)), vd.x), vec2(azimuthStep(q, dFdy(q)), vd.y));
}

// The slide's cylinder inverse, exactly as written, on the point's radial projection onto the
// unit cylinder: (u, v) = (y, z) if x = 0; (x, z) if y = 0; ((sqrt(x^2+y^2) - |y|) / x, z).
// On the unit circle that is x / (1 + |y|): each half circle projected stereographically from
// its opposite pole, s in [-1, 1]. Continuous, so implicit derivatives are right.
MappedUV mapCylindricalLecture(vec3 q) {
    vec2 c = q.xy / max(length(q.xy), 1e-20);
    float s;
    if (c.x == 0.0) s = c.y;
    else if (c.y == 0.0) s = c.x;
    else s = (sqrt(c.x * c.x + c.y * c.y) - abs(c.y)) / c.x;
    return implicitGradients(vec2(s, 1.0 - q.z));
}

// The slide's sphere inverse on the point's radial projection onto the unit sphere:
// (u, v) = (0, 0) at (x, y) = (0, 0), else (1 - sqrt(1 - (x^2+y^2))) / (x^2+y^2) * (x, y)
// = (x, y) / (1 + |z|): a stereographic projection of each hemisphere onto the unit disc.
// Evaluated as 1 / (1 + sqrt(1 - r2)), the same number without the cancellation of
// 1 - sqrt(1 - r2) near the poles.
MappedUV mapSphericalLecture(vec3 q) {
    vec3 p = q / max(length(q), 1e-20);
    float r2 = dot(p.xy, p.xy);
    vec2 st = r2 == 0.0 ? vec2(0.0) : p.xy / (1.0 + sqrt(max(1.0 - r2, 0.0)));
    return implicitGradients(vec2(st.x, 1.0 - st.y));
}

// Orthographic projection along A onto the square [-1, 1]^2 of the (R, U) plane.
MappedUV mapPlanar(vec3 q) { return implicitGradients(vec2(0.5 + 0.5 * q.x, 0.5 - 0.5 * q.y)); }

// Face `axis` (0 x, 1 y, 2 z) with outward sign `sgn`: the right and up directions of the face
// seen from outside (side faces have up = +z = A; top/bottom have up = +y / -y, right = +x).
void cubeFace(int axis, float sgn, out vec3 right, out vec3 up) {
    vec3 n = vec3(0.0);
    n[axis] = sgn;
    if (axis == 2) {
        right = vec3(1.0, 0.0, 0.0);
        up = vec3(0.0, sgn, 0.0);
    } else {
        up = vec3(0.0, 0.0, 1.0);
        right = cross(up, n);
    }
}

int majorAxis(vec3 a) {
    vec3 m = abs(a);
    return (m.x >= m.y && m.x >= m.z) ? 0 : (m.y >= m.z ? 1 : 2);
}

// Cube: the face of q's major axis (as a cube map picks it), central projection through the
// centre onto that face, each face the whole [0,1]^2 seen upright from outside.
MappedUV mapCube(vec3 q, int seam) {
    int axis = majorAxis(q);
    float m = q[axis];
    vec3 right, up;
    cubeFace(axis, sign(m), right, up);
    float a = abs(m);
    vec2 uv = vec2(0.5 + 0.5 * dot(q, right) / a, 0.5 - 0.5 * dot(q, up) / a);
    if (seam == TEXEL_SEAM_NAIVE) return implicitGradients(uv);
    // Derivatives of this face's projection, also where a neighbour pixel picked another face.
    vec3 qd[2] = vec3[2](dFdx(q), dFdy(q));
    vec2 g[2];
    for (int i = 0; i < 2; ++i) {
        float da = sign(m) * qd[i][axis];
        g[i] = vec2(0.5 * (dot(qd[i], right) * a - dot(q, right) * da) / (a * a),
                    -0.5 * (dot(qd[i], up) * a - dot(q, up) * da) / (a * a));
    }
    return MappedUV(uv, g[0], g[1]);
}

// One of triplanar's three planar projections: along `axis`, oriented like that cube face on
// the normal's side (so no projection shows mirrored).
MappedUV mapTriplanarAxis(vec3 q, vec3 nq, int axis) {
    vec3 right, up;
    cubeFace(axis, nq[axis] < 0.0 ? -1.0 : 1.0, right, up);
    return implicitGradients(vec2(0.5 + 0.5 * dot(q, right), 0.5 - 0.5 * dot(q, up)));
}

// Triplanar blend weights |n_i|^k normalized to sum 1.
vec3 triplanarWeights(vec3 nq, float k) {
    vec3 w = pow(abs(normalize(nq)), vec3(k));
    return w / max(w.x + w.y + w.z, 1e-20);
}

#endif
