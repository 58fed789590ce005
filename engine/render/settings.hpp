// What to render and how: the technique and its parameters.
#pragma once

#include "render/camera_pose.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace xilight::render {

enum class Technique {
    phong,  // constant ambient, no shadows (thesis Fig. 4.2)
    hard,   // plus a binary shadow-map test (Fig. 4.3)
    seed,   // the thesis's hemisphere-sampled shadow factor (eq. 3.15, 3.16)
    soft,   // the light's visibility from each point: filtered maps from points over an area light
    pcf,    // baseline: hard's test averaged over a block of texels
    pcss,   // baseline: percentage-closer soft shadows (Fernando 2005)
};

// A technique's name, as --technique spells it, and what it does, for --help.
struct TechniqueName {
    Technique technique;
    const char* name;
    const char* help;
};
// Every technique, in the enum's order: the one list of their names.
std::span<const TechniqueName> technique_names();
std::string_view technique_name(Technique technique);
std::optional<Technique> parse_technique(std::string_view name);

// Where the light that reaches a point after bouncing comes from.
enum class Indirect {
    probes,    // computed from the scene: a grid of irradiance probes, relit every update (docs/method.md)
    constant,  // the thesis's constant ambient irradiance
    none,      // direct light only
};

struct IndirectName {
    Indirect indirect;
    const char* name;
    const char* help;
};
// Every kind of indirect light, in the enum's order: the one list of their names.
std::span<const IndirectName> indirect_names();
std::string_view indirect_name(Indirect indirect);
std::optional<Indirect> parse_indirect(std::string_view name);

// The probe grid and its updates (Indirect::probes).
struct ProbeSettings {
    std::optional<std::uint32_t> budget;  // probes in all; default: 512
    std::optional<float> spacing;         // scene units between probes, instead of a budget
    std::uint32_t rays = 128;             // fixed directions per probe, 16-1024
    float tolerance = 0.02f;              // converged when the estimated error left in any probe texel is below this, relatively
    // Updates (one bounce each) a still frame may run before it stops;
    // default: from the scene's reflectances, enough for the tolerance.
    std::optional<std::uint32_t> max_updates;
    // The viewer's mode: one update per frame, the probes kept from frame to
    // frame, so that the light converges over frames.
    bool progressive = false;
    friend bool operator==(const ProbeSettings&, const ProbeSettings&) = default;
};

struct RenderSettings {
    Technique technique = Technique::soft;
    std::uint32_t samples = 36;          // N, points on the hemisphere
    std::optional<float> radius;         // r in scene units; default: 5% of the scene's largest extent
    std::uint32_t shadow_map = 2048;     // texels per side of each shadow map
    // soft: points over each area light that shadow maps look from (1-64); each
    // map has shadow_map / ceil(sqrt(light_samples)) texels per side (a cube's
    // faces half that).
    std::uint32_t light_samples = 16;
    std::uint32_t pcf_size = 3;          // pcf: texels across the block, odd, 1-15
    glm::uvec2 size{800, 800};           // image width and height
    std::optional<glm::vec3> ambient;    // constant ambient irradiance; default: from the scene
    Indirect indirect = Indirect::probes;
    glm::vec3 sky{0.0f};                 // radiance rays that leave the scene see (the indirect light's sky)
    ProbeSettings probes;
    // The debug views drawn into the image, by name (frame/debug_views.hpp:
    // "probes"); a view that needs probes is left out of frames without them.
    std::vector<std::string> show;
    // Samples per pixel of the camera's passes (1, 2, 4 or 8; the device must
    // support it for colour and depth). The resolve averages the linear
    // radiance (rgba32f) before any encoding; 1: no multisampling, no resolve.
    std::uint32_t msaa = 4;
    std::optional<CameraPose> camera;    // default: the scene's camera
    // Moves the scene's first light (lights[0]) here; an area light's emitter
    // moves with it, its centroid landing on this point. Default: where the scene puts it.
    std::optional<glm::vec3> light_position;
    // The radius of every point and spot light (Light::radius); default: the scene's.
    std::optional<float> light_radius;
    float aspect() const { return static_cast<float>(size.x) / static_cast<float>(size.y); }
    friend bool operator==(const RenderSettings&, const RenderSettings&) = default;
};

}  // namespace xilight::render
