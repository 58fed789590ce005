// The ambient-occlusion view's pass (--show ao): its bindings in set 0 after
// the frame's uniforms and its sample count, read by shaders/ao_view.frag and
// by engine/render/frame/ao_view.cpp, which declares the pass.
#ifndef XILIGHT_AO_VIEW_GLSL
#define XILIGHT_AO_VIEW_GLSL
#define BINDING_AO_DEPTH 1  // the camera's depth, sampled (its first sample when multisampled)
#define AO_SAMPLES 32       // points in each pixel's hemisphere
#endif
