// How far the probes' updates have come: gi_status_block.glsl's members as
// the buffer block `status` (C++: engine/render/gi_status.hpp).
#include "bindings.glsl"
#define GI_STATUS_BEGIN layout(set = 0, binding = BINDING_GI_STATUS, std430) buffer Status {
#define GI_STATUS_END } status;
#include "gi_status_block.glsl"
