// The peer's parallax.frag lighting with texel's world-space vectors (frame.glsl's light and
// camera, the including shader's worldPosition): ambient 0.2, Lambert, a grey Blinn lobe of
// exponent 32. For the ablation shaders' "the peer's lighting" cases.
vec3 peerLighting(vec3 color, vec3 n) {
    vec3 l = normalize(-frame.lightVector[0].xyz);
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 h = normalize(l + v);
    return 0.2 * color + max(dot(l, n), 0.0) * color + vec3(0.15) * pow(max(dot(n, h), 0.0), 32.0);
}
