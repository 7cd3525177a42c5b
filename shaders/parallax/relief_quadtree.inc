// Relief mapping's search accelerated by a max-mip quadtree (ACCEL = 1, relief_accel =
// "quadtree"): Drobot 2009, "Quadtree Displacement Mapping with Height Blending" (GPU Pro), on
// the chain passes/parallax/height_max.h builds once per asset: level 0 holds each cell's four
// corner heights (cells between the height image's texel centres, offset half a texel; a
// built-in function's 1/256 of the tile), level L a node of 2^L cells a side, and
// max(r, g, b, a) bounds h over a node. From the slab's top, at the level whose nodes are about
// as wide as the ray's path through the slab, per step:
//   the ray above the node's bound until it leaves the node: skip to the node's edge, one
//     level up if the next node has another parent (Drobot's ascent: the next node is likely
//     as empty; a shared parent is not, the search came down from it);
//   otherwise: down to the bound's plane if above it, then one level down;
//   at level 0: the ray against the cell's bilinear patch, exactly (a quadratic in the
//     descent); its first root in the cell is the hit, else on to the next cell.
// The bound is exact for the bilinear surface, so no ridge is skipped, however thin: every
// cell the ray passes under its bound is intersected. The surface is level 0's (relief's linear
// search reads the footprint's trilinear mip instead; the two agree where the view is
// magnified, as in the conformance tests).
// Shaped for llvmpipe, which runs both sides of every branch under a mask: one texelFetch per
// step and no filtered lookup in the loop (a textureGrad or a binary search inside it is paid
// on every step).
// Expects Hit, HEIGHT and draw.technique from parallax.frag.glsl.
layout(set = 0, binding = 8) uniform sampler2D heightMax; // RGBA32F, the max chain
layout(constant_id = 17) const int QUADTREE_STEPS = 128;

// The first root in [0, tMax] of a t^2 + b t + c (c > 0: starting above), or -1.
float firstRoot(float a, float b, float c, float tMax) {
    if (c <= 0.0) return 0.0;
    float disc = b * b - 4.0 * a * c;
    // Numerically stable roots (Press et al., Numerical Recipes 5.6).
    float q = -0.5 * (b + (b < 0.0 ? -1.0 : 1.0) * sqrt(max(disc, 0.0)));
    float r1 = abs(a) > 1e-12 ? q / a : -1.0;
    float r2 = q != 0.0 ? c / q : -1.0;
    float lo = min(r1, r2), hi = max(r1, r2);
    float t = lo >= 0.0 ? lo : hi;
    return disc >= 0.0 && t >= 0.0 && t <= tMax ? t : -1.0;
}

Hit quadtreeSearch(vec2 s0, vec2 k) {
    float scale = draw.technique.x, bias = draw.technique.y;
    float top = scale * (1.0 + bias), bottom = scale * bias;
    ivec2 size0 = textureSize(heightMax, 0);
    vec2 n0 = vec2(size0);
    int maxLevel = textureQueryLevels(heightMax) - 1;
    // Level-0 cell coordinates p = s n0 - offset, from the tile s0 lies in (small numbers: the
    // field repeats); the ray p(z) = pTop + dir (top - z), dir the cells per unit of descent.
    float offset = HEIGHT == TEXEL_HEIGHT_IMAGE ? 0.5 : 0.0;
    vec2 pTop = (s0 - floor(s0) + k * top) * n0 - offset;
    vec2 dir = -k * n0;
    dir = mix(dir, vec2(1e-20), lessThan(abs(dir), vec2(1e-20))); // no division by zero
    // A hair past an edge, so the next step starts in the next node: 1/256 of a cell.
    float nudge = (1.0 / 256.0) / max(abs(dir.x), abs(dir.y));
    float z = top;
    // Start at the level whose nodes are about as wide as the ray's path through the slab: a
    // coarser node could only be skipped whole where the ray leaves it, which it does not.
    float span = max(abs(dir.x), abs(dir.y)) * (top - bottom);
    int level = clamp(int(ceil(log2(max(span, 1.0)))), 0, maxLevel);
    bool found = false;
    for (int i = 0; i < QUADTREE_STEPS && !found; ++i) {
        vec2 p = pTop + dir * (top - z);
        ivec2 sizeL = max(size0 >> level, ivec2(1)); // Vulkan's mip sizes
        vec2 perCell = vec2(sizeL) / n0;             // level-L nodes per level-0 cell
        vec2 node = floor(p * perCell);
        ivec2 texel = ivec2(node - vec2(sizeL) * floor(node / vec2(sizeL))); // repeat
        vec4 h = texelFetch(heightMax, texel, level);
        float bound = scale * (max(max(h.r, h.g), max(h.b, h.a)) + bias);
        // The descent to the node's edge the ray leaves by.
        vec2 edge = (node + step(0.0, dir)) / perCell;
        vec2 t = max((edge - p) / dir, vec2(0.0));
        float zExit = z - min(t.x, t.y);
        // Past the edge: one level up when the next node has another parent (the parent
        // shared with this node holds the ray under its bound: we came down from it).
        vec2 next = floor((pTop + dir * (top - (zExit - nudge))) * perCell);
        int up = any(notEqual(floor(next * 0.5), floor(node * 0.5))) ? 1 : 0;
        if (z > bound && zExit > bound) { // over the whole node
            z = zExit - nudge;
            level = min(level + up, maxLevel);
            continue;
        }
        float zIn = min(z, bound); // down to the bound's plane
        if (level > 0) {
            z = zIn;
            --level;
            continue;
        }
        // The cell's patch F = scale (h00 + (h10 - h00) u + (h01 - h00) v + d u v + bias) along
        // u = u0 + dir.x t, v = v0 + dir.y t, z = zIn - t: z - F as a quadratic in t.
        vec2 uv0 = p + dir * (z - zIn) - node;
        float d = h.a - h.g - h.b + h.r;
        vec2 grad = vec2(h.g - h.r, h.b - h.r) + d * uv0.yx; // dh/du, dh/dv at uv0
        float c = zIn - scale * (h.r + dot(vec2(h.g - h.r, h.b - h.r), uv0) +
                                 d * uv0.x * uv0.y + bias);
        float tHit = firstRoot(-scale * d * dir.x * dir.y, -1.0 - scale * dot(grad, dir), c,
                               zIn - max(zExit, bottom));
        found = tHit >= 0.0;
        z = found ? zIn - tHit : zExit - nudge;
        level = found ? 0 : min(up, maxLevel);
    }
    return Hit(s0 + k * z, z); // out of steps: where the ray got to
}
