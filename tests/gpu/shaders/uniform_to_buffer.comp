#version 450
// Copies a uniform the host wrote into a storage buffer, tagged by index:
// values[i] = frame.value + (0, 0, 0, i).
layout(local_size_x = 64) in;
layout(binding = 0) uniform Frame { vec4 value; } frame;
layout(binding = 1) writeonly buffer Values { vec4 values[]; };

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= values.length()) return;
    values[i] = frame.value + vec4(0.0, 0.0, 0.0, float(i));
}
