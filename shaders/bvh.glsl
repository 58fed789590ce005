// Segment queries against the probe cells' BVHs (engine/gi/cell_bvhs.hpp;
// engine/gi/bvh.hpp's PackedBvh says the layout, and Bvh::blocked is the C++
// twin of segment_blocked). The traversal follows each node's miss link
// instead of keeping a stack: a per-invocation array indexed at run time
// costs lavapipe hundreds of times more.
#include "bindings.glsl"
struct BvhNode {
    vec3 lo;
    uint miss;  // the node to go to when this one is missed or done; its tree's end at the end
    vec3 hi;
    uint first;  // leaf: first triangle
    uint count;  // leaf: triangles; 0 for inner nodes
};
layout(set = 0, binding = BINDING_BVH_NODES, std430) readonly buffer BvhNodes {
    BvhNode bvh_nodes[];  // depth first: an inner node's left child follows it
};
layout(set = 0, binding = BINDING_BVH_TRIANGLES, std430) readonly buffer BvhTriangles {
    vec4 bvh_triangles[];  // per triangle: a, b - a, c - a
};
layout(set = 0, binding = BINDING_BVH_TREES, std430) readonly buffer BvhTrees {
    uvec2 bvh_trees[];  // per probe cell (x fastest), then the whole scene: first node, one past the last
};

// Whether segment from + t (to - from), 0 < t < 1, meets the box [lo, hi].
bool bvh_box_crossed(vec3 lo, vec3 hi, vec3 from, vec3 inverse) {
    vec3 t0 = (lo - from) * inverse, t1 = (hi - from) * inverse;
    vec3 near = min(t0, t1), far = max(t0, t1);
    float enter = max(max(near.x, near.y), max(near.z, 0.0));
    float leave = min(min(far.x, far.y), min(far.z, 1.0));
    return enter <= leave;
}

// Whether any triangle of tree `tree`, either side, lies strictly between
// `from` and `to`. A cell's tree answers for segments within its cell.
bool segment_blocked(uint tree, vec3 from, vec3 to) {
    vec3 direction = to - from;
    // A zero component would divide by zero; a tiny one gives the same slabs.
    vec3 safe = mix(direction, vec3(1e-30), equal(direction, vec3(0.0)));
    vec3 inverse = 1.0 / safe;
    uint node = bvh_trees[tree].x, end = bvh_trees[tree].y;
    while (node < end) {
        BvhNode n = bvh_nodes[node];
        if (!bvh_box_crossed(n.lo, n.hi, from, inverse)) {
            node = n.miss;
            continue;
        }
        if (n.count == 0u) {
            node += 1u;  // the left child
            continue;
        }
        for (uint i = n.first; i < n.first + n.count; ++i) {
            // Möller-Trumbore.
            vec3 a = bvh_triangles[3u * i].xyz, e1 = bvh_triangles[3u * i + 1u].xyz, e2 = bvh_triangles[3u * i + 2u].xyz;
            vec3 p = cross(direction, e2);
            float det = dot(e1, p);
            if (det == 0.0) continue;
            float inv = 1.0 / det;
            vec3 s = from - a;
            float u = dot(s, p) * inv;
            if (u < 0.0 || u > 1.0) continue;
            vec3 q = cross(s, e1);
            float v = dot(direction, q) * inv;
            if (v < 0.0 || u + v > 1.0) continue;
            float t = dot(e2, q) * inv;
            if (t > 0.0 && t < 1.0) return true;
        }
        node = n.miss;
    }
    return false;
}

// The tree of the whole scene, for segments that cross cells.
uint bvh_scene_tree() { return uint(bvh_trees.length()) - 1u; }
