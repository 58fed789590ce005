#version 450
// The 3D counterpart of add_coords.comp: volume[p] += (x, y, z, 1), so the
// result depends on what the volume held before.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(binding = 0, rgba32f) uniform image3D volume;

void main() {
    const ivec3 p = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(p, imageSize(volume)))) return;
    imageStore(volume, p, imageLoad(volume, p) + vec4(p, 1.0));
}
