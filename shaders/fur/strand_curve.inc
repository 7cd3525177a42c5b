// The strand's curve through the shells (Lengyel et al. 2001's shells, bent by gravity): the base
// point P with object normal n moves, at height h in [0, 1] of the fur, to
//   P(h) = P + fur_length (h n + g h^k d),  d = world down in object space, g = draw.technique.z,
// fur_length = draw.technique.x, k = GRAVITY_EXPONENT; its tangent is dP/dh (Kajiya-Kay's T).
// The shells (fur.vert.glsl) put shell i's vertices on it; the fins (fin.geom.glsl) follow it
// in straight pieces. Needs frame.glsl (with TEXEL_DRAW_TECHNIQUE_VEC4).
#ifndef TEXEL_FUR_STRAND_CURVE_INC
#define TEXEL_FUR_STRAND_CURVE_INC

layout(constant_id = 6) const float GRAVITY_EXPONENT = 2.0; // k >= 1

// World down in object space, unit.
vec3 furDown(mat3 model) {
    return normalize(inverse(model) * vec3(0.0, -1.0, 0.0));
}

// P(h) - P, object units (n unit).
vec3 furOffset(vec3 n, vec3 down, float h) {
    return draw.technique.x * (h * n + draw.technique.z * pow(h, GRAVITY_EXPONENT) * down);
}

// dP/dh / fur_length, object space (not unit); h^(k-1) written out for k = 1 (pow(0, 0) is
// undefined in GLSL).
vec3 furTangent(vec3 n, vec3 down, float h) {
    float k = GRAVITY_EXPONENT;
    return n + draw.technique.z * k * (k == 1.0 ? 1.0 : pow(h, k - 1.0)) * down;
}

#endif
