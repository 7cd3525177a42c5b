// Silhouettes on curved surfaces (parallax_silhouette = "exact", issue 10): the ray marched
// through the relief's shell around the built-in sphere, cylinder side or torus in the
// surface's own parameterisation, not in the tangent plane. On a curved surface a ray's
// height above the base is not linear in its tangent-plane distance: it goes down, then up
// again, and it may leave the shell without meeting the field — the pixel then shows what is
// behind, the relief's outline.
// Included by parallax.frag.glsl after fieldF(), Hit and the METHOD constants.
//   sphere (radius 1):   height = |p| - 1, u = atan2(x, z) / 2 pi + 1/2, v = acos(y / |p|) / pi
//   cylinder side (radius 1, y in [-1, 1]): height = |p.xz| - 1, u as the sphere's,
//                        v = (1 - y) / 2; beyond |y| > 1 a point is outside the shell
//   torus (R = 0.7, r = 0.3): q = (|p.xz| - R, y), height = |q| - r, u as the sphere's,
//                        v = atan2(-q.y, q.x) / 2 pi (in [0, 1))
// (the inverse of engine/mesh/shapes.h's maps). The surface F(s) lies between the inner surface
// (height bottom = height_scale * height_bias) and the outer one (top = height_scale * (1 +
// height_bias)): a ray that reaches the inner surface has met the field before it, one that
// misses it crosses the shell from entry to exit and has met the field only if a sample between
// is under it. On the sphere and cylinder both surfaces are quadrics of the base's axis, so
// the span is closed-form (and independent of where on the ray the fragment lies); on the torus
// it is searched for (torusSpan).
#ifndef TEXEL_CURVED_SHELL_GLSL
#define TEXEL_CURVED_SHELL_GLSL

const float kShellPi = 3.14159265358979;

// (u, v, height above the base) of an object-space point.
vec3 shellCoordinates(int shell, vec3 p) {
    float u = atan(p.x, p.z) / (2.0 * kShellPi) + 0.5;
    if (shell == TEXEL_SURFACE_SPHERE) {
        float r = length(p);
        return vec3(u, acos(clamp(p.y / max(r, 1e-20), -1.0, 1.0)) / kShellPi, r - 1.0);
    }
    float rho = length(p.xz);
    if (shell == TEXEL_SURFACE_TORUS) { // about the tube's centre circle: (rho - R, y)
        vec2 q = vec2(rho - 0.7, p.y);
        float theta = atan(-q.y, q.x) / (2.0 * kShellPi);
        return vec3(u, theta < 0.0 ? theta + 1.0 : theta, length(q) - 0.3);
    }
    return vec3(u, 0.5 - 0.5 * p.y, abs(p.y) > 1.0 ? 1e30 : rho - 1.0);
}

// The torus's height above its base without the parameters (no trigonometry).
float torusHeight(vec3 p) {
    return length(vec2(length(p.xz) - 0.7, p.y)) - 0.3;
}

// The torus is not a quadric: its span from the entry just before the fragment's point (the
// relief's top is on the mesh) to where the ray first reaches the inner surface or leaves the
// outer one, found by steps of 1/50 (a tube 0.3 thick, so a step cannot cross the inner one
// unseen but at a graze) and 12 halvings. False when the ray neither reaches the inner nor
// leaves the outer within 2.6, the torus's size.
bool torusSpan(vec3 o, vec3 d, float top, float bottom, out float t0, out float t1,
               out bool inner) {
    const float kStep = 0.02;
    // The entry into the outer surface: the mesh is inscribed (up to ~0.003 inside), so it is
    // just behind the fragment's point; 10 halvings of the step before it.
    t0 = -kStep;
    if (torusHeight(o + t0 * d) > top) {
        float lo = t0, hi = 0.0;
        for (int i = 0; i < 10; ++i) {
            float mid = 0.5 * (lo + hi);
            if (torusHeight(o + mid * d) > top)
                lo = mid;
            else
                hi = mid;
        }
        t0 = lo;
    }
    t1 = 0.0;
    inner = false;
    float t = 0.0;
    bool found = false;
    for (int i = 1; i <= 130 && !found; ++i) {
        t = kStep * float(i);
        float z = torusHeight(o + t * d);
        inner = z <= bottom;
        found = inner || z > top;
    }
    if (!found) return false;
    float lo = t - kStep, hi = t; // the event is in (lo, hi]
    for (int i = 0; i < 12; ++i) {
        float mid = 0.5 * (lo + hi), z = torusHeight(o + mid * d);
        if (inner ? z <= bottom : z > top)
            hi = mid;
        else
            lo = mid;
    }
    t1 = hi;
    return true;
}

// The ray o + t d's span [t0, t1] in the shell: from its entry into the outer surface to its
// entry into the inner one, or to its exit from the outer one when it misses the inner one.
// False when it misses the outer surface; `inner` says whether t1 is on the inner one.
bool shellSpan(int shell, vec3 o, vec3 d, float top, float bottom, out float t0, out float t1,
               out bool inner) {
    if (shell == TEXEL_SURFACE_TORUS) return torusSpan(o, d, top, bottom, t0, t1, inner);
    // |q + t e|^2 = R^2 with q, e the point and direction (sphere) or their xz (cylinder).
    vec3 q = shell == TEXEL_SURFACE_SPHERE ? o : vec3(o.x, 0.0, o.z);
    vec3 e = shell == TEXEL_SURFACE_SPHERE ? d : vec3(d.x, 0.0, d.z);
    float a = dot(e, e), b = dot(q, e), c = dot(q, q);
    float outer = 1.0 + top, r = max(1.0 + bottom, 0.0);
    float disc = b * b - a * (c - outer * outer);
    inner = false;
    if (a < 1e-12 || disc < 0.0) return false;
    t0 = (-b - sqrt(disc)) / a;
    t1 = (-b + sqrt(disc)) / a;
    float discInner = b * b - a * (c - r * r);
    if (discInner > 0.0) {
        t1 = max(t0, (-b - sqrt(discInner)) / a);
        // The cylinder's inner surface counts inside its side's slab only.
        inner = shell == TEXEL_SURFACE_SPHERE || abs(o.y + t1 * d.y) <= 1.0;
    }
    return true;
}

struct ShellHit {
    vec3 p;  // object space, on the relief
    vec2 uv; // the surface's parameters there
    vec2 s;  // the field's coordinate, uv_transform * uv
    float z; // height above the base surface (object units)
};

// Height above the field at t (> 0 above), and the hit's data there.
float shellGap(int shell, vec3 o, vec3 d, float t, mat2 T, vec2 dsdx, vec2 dsdy, out ShellHit h) {
    h.p = o + t * d;
    vec3 c = shellCoordinates(shell, h.p);
    h.uv = c.xy;
    h.s = T * c.xy;
    h.z = c.z;
    return c.z - fieldF(h.s, dsdx, dsdy);
}

// The first point where the ray from the fragment's point o along d (unit) meets the relief,
// by the method's search in `layers` equal steps of t over the shell's span and its refinement
// (steep: the first sample under the field; pom: the secant of the last two samples; relief:
// REFINE halvings). False when the ray leaves the shell without meeting it: the silhouette.
bool shellMarch(int shell, vec3 o, vec3 d, mat2 T, int layers, vec2 dsdx, vec2 dsdy,
                out ShellHit hit) {
    float top = draw.technique.x * (1.0 + draw.technique.y);
    float bottom = draw.technique.x * draw.technique.y;
    float t0, t1;
    bool inner;
    if (!shellSpan(shell, o, d, top, bottom, t0, t1, inner)) return false;
    float dt = (t1 - t0) / float(layers);
    float tAbove = t0, t = t0;
    float gAbove = shellGap(shell, o, d, t0, T, dsdx, dsdy, hit), g = gAbove;
    for (int i = 1; i <= layers && g > 0.0; ++i) {
        tAbove = t;
        gAbove = g;
        t = t0 + dt * float(i);
        g = shellGap(shell, o, d, t, T, dsdx, dsdy, hit);
    }
    // Through the shell and out: nothing of the relief on this ray. On the inner surface the ray
    // is at or under the field (F >= bottom) whatever rounding says (a carved floor is there).
    if (g > 0.0 && !inner) return false;
    g = min(g, 0.0);
    if (METHOD == METHOD_STEEP || t == tAbove) return true;
    if (METHOD == METHOD_POM) {
        float w = gAbove / (gAbove - g); // gAbove > 0 >= g
        shellGap(shell, o, d, mix(tAbove, t, w), T, dsdx, dsdy, hit);
        return true;
    }
    for (int i = 0; i < REFINE; ++i) {
        float mid = 0.5 * (tAbove + t);
        ShellHit m;
        if (shellGap(shell, o, d, mid, T, dsdx, dsdy, m) <= 0.0)
            t = mid;
        else
            tAbove = mid;
    }
    shellGap(shell, o, d, 0.5 * (tAbove + t), T, dsdx, dsdy, hit);
    return true;
}

#endif
