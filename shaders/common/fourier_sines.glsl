// Gardner's (1985) Fourier synthesis: a texture as a sum of sinusoids,
//   t(q) = t_0 + sum_i a_i sin(2 pi f_i . q + phi_i),
// with the material's frequency vectors, amplitudes and phases (sines_*; engine/scene/
// solid_texture.h), read from the Mapping uniform (material.glsl). A function of the solid
// frame's point q, so it is a solid texture at the object-space point and a 2D one at
// (u, v, 0) (solid_space = "uv"); its gradient is exact: sum_i 2 pi a_i cos(.) f_i.
// CPU twin: engine/reference/fourier_sines.h.
#ifndef TEXEL_FOURIER_SINES_GLSL
#define TEXEL_FOURIER_SINES_GLSL

float sineAmplitude(int i) { return mapping.sinesAmplitude[i / 4][i % 4]; }

// vec4(t, dt/dq) at solid-frame point q.
vec4 sinesTexture(vec3 q) {
    const float twoPi = 6.28318530718;
    vec4 t = vec4(mapping.solidMarble.z, 0.0, 0.0, 0.0);
    for (int i = 0; i < mapping.solidInts.z; ++i) {
        vec4 w = mapping.sinesWave[i];
        float a = sineAmplitude(i), x = twoPi * dot(w.xyz, q) + w.w;
        t += vec4(a * sin(x), (twoPi * a * cos(x)) * w.xyz);
    }
    return t;
}

#endif
