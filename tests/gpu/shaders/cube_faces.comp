#version 450
// Samples a cube map at the centre of each face, in the order of the cube's
// layers (+X, -X, +Y, -Y, +Z, -Z): values[face] = texture(cube, direction).
layout(local_size_x = 1) in;
layout(binding = 0) uniform samplerCube cube;
layout(binding = 1) writeonly buffer Values { vec4 values[6]; };

const vec3 directions[6] = vec3[](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0), vec3(0, 0, 1),
                                  vec3(0, 0, -1));

void main() {
    for (int face = 0; face < 6; ++face) values[face] = textureLod(cube, directions[face], 0.0);
}
