#version 450
// numbers[i] = i
layout(local_size_x = 64) in;
layout(binding = 0) writeonly buffer Numbers { float numbers[]; };

void main() { numbers[gl_GlobalInvocationID.x] = float(gl_GlobalInvocationID.x); }
