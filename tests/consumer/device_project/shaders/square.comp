#version 450
// squared[i] = numbers[i] * numbers[i]
layout(local_size_x = 64) in;
layout(binding = 0) readonly buffer Numbers { float numbers[]; };
layout(binding = 1) writeonly buffer Squared { float squared[]; };

void main() {
    const uint i = gl_GlobalInvocationID.x;
    squared[i] = numbers[i] * numbers[i];
}
