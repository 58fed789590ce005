// What the viewer's keys do, as one table that the keyboard, the script's
// `key NAME` events and docs/viewer.md share, and how the settings actions
// change the settings.
#pragma once

#include "render/settings.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <span>
#include <string_view>

namespace xilight::view {

enum class Action {
    fly_forward, fly_back, fly_left, fly_right, fly_up, fly_down, reset_camera,
    light_left, light_right, light_away, light_near, light_up, light_down, reset_light,
    next_technique, technique_phong, technique_hard, technique_seed, technique_soft,
    fewer_samples, more_samples, smaller_radius, larger_radius, smaller_shadow_map, larger_shadow_map,
    less_ambient, more_ambient,
    play_animation, screenshot, toggle_panel, quit,
};

struct KeyBinding {
    std::string_view name;  // as a script names it: "W", "LEFT_BRACKET", "ESCAPE"
    int glfw_key;
    Action action;
    std::string_view what;  // for the panel and the docs
};

std::span<const KeyBinding> key_bindings();
std::optional<Action> action_for_key(std::string_view name);
std::optional<Action> action_for_glfw_key(int glfw_key);

// The settings after a settings action (the others leave them as they are).
// `radius` and `ambient` are the values the renderer resolved the current
// settings to, since their defaults come from the scene. N stays in 1..4096,
// the shadow map in 16..max_shadow_map.
render::RenderSettings adjusted(render::RenderSettings settings, Action action, float radius, glm::vec3 ambient,
                                std::uint32_t max_shadow_map);

// The light's step and direction for a light action, in units of the
// scene's size (zero for other actions).
glm::vec3 light_step(Action action);

}  // namespace xilight::view
