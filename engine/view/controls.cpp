#include "view/controls.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>

namespace xilight::view {
namespace {

constexpr std::array bindings{
    KeyBinding{"W", GLFW_KEY_W, Action::fly_forward, "fly forward"},
    KeyBinding{"S", GLFW_KEY_S, Action::fly_back, "fly back"},
    KeyBinding{"A", GLFW_KEY_A, Action::fly_left, "fly left"},
    KeyBinding{"D", GLFW_KEY_D, Action::fly_right, "fly right"},
    KeyBinding{"E", GLFW_KEY_E, Action::fly_up, "fly up"},
    KeyBinding{"Q", GLFW_KEY_Q, Action::fly_down, "fly down"},
    KeyBinding{"R", GLFW_KEY_R, Action::reset_camera, "reset to the scene's camera"},
    KeyBinding{"J", GLFW_KEY_J, Action::light_left, "move the light along -x"},
    KeyBinding{"L", GLFW_KEY_L, Action::light_right, "move the light along +x"},
    KeyBinding{"I", GLFW_KEY_I, Action::light_away, "move the light along -z"},
    KeyBinding{"K", GLFW_KEY_K, Action::light_near, "move the light along +z"},
    KeyBinding{"O", GLFW_KEY_O, Action::light_up, "move the light up (+y)"},
    KeyBinding{"U", GLFW_KEY_U, Action::light_down, "move the light down (-y)"},
    KeyBinding{"BACKSPACE", GLFW_KEY_BACKSPACE, Action::reset_light, "put the light back"},
    KeyBinding{"T", GLFW_KEY_T, Action::next_technique, "next technique (phong, hard, seed, soft)"},
    KeyBinding{"1", GLFW_KEY_1, Action::technique_phong, "technique phong"},
    KeyBinding{"2", GLFW_KEY_2, Action::technique_hard, "technique hard"},
    KeyBinding{"3", GLFW_KEY_3, Action::technique_seed, "technique seed"},
    KeyBinding{"4", GLFW_KEY_4, Action::technique_soft, "technique soft"},
    KeyBinding{"LEFT_BRACKET", GLFW_KEY_LEFT_BRACKET, Action::fewer_samples, "N / 2"},
    KeyBinding{"RIGHT_BRACKET", GLFW_KEY_RIGHT_BRACKET, Action::more_samples, "N * 2"},
    KeyBinding{"MINUS", GLFW_KEY_MINUS, Action::smaller_radius, "r * 0.8"},
    KeyBinding{"EQUAL", GLFW_KEY_EQUAL, Action::larger_radius, "r * 1.25"},
    KeyBinding{"COMMA", GLFW_KEY_COMMA, Action::smaller_shadow_map, "shadow map / 2"},
    KeyBinding{"PERIOD", GLFW_KEY_PERIOD, Action::larger_shadow_map, "shadow map * 2"},
    KeyBinding{"9", GLFW_KEY_9, Action::less_ambient, "ambient * 0.8"},
    KeyBinding{"0", GLFW_KEY_0, Action::more_ambient, "ambient * 1.25"},
    KeyBinding{"SPACE", GLFW_KEY_SPACE, Action::play_animation, "play or pause the animation"},
    KeyBinding{"P", GLFW_KEY_P, Action::screenshot, "screenshot and its render command line"},
    KeyBinding{"H", GLFW_KEY_H, Action::toggle_panel, "show or hide the panel"},
    KeyBinding{"ESCAPE", GLFW_KEY_ESCAPE, Action::quit, "quit"},
};

}  // namespace

std::span<const KeyBinding> key_bindings() { return bindings; }

std::optional<Action> action_for_key(std::string_view name) {
    for (const KeyBinding& b : bindings)
        if (b.name == name) return b.action;
    return std::nullopt;
}

std::optional<Action> action_for_glfw_key(int glfw_key) {
    for (const KeyBinding& b : bindings)
        if (b.glfw_key == glfw_key) return b.action;
    return std::nullopt;
}

render::RenderSettings adjusted(render::RenderSettings s, Action action, float radius, glm::vec3 ambient,
                                std::uint32_t max_shadow_map) {
    using render::Technique;
    switch (action) {
    case Action::next_technique:
        s.technique = s.technique == Technique::phong ? Technique::hard
                      : s.technique == Technique::hard ? Technique::seed
                      : s.technique == Technique::seed ? Technique::soft
                                                       : Technique::phong;
        break;
    case Action::technique_phong: s.technique = Technique::phong; break;
    case Action::technique_hard: s.technique = Technique::hard; break;
    case Action::technique_seed: s.technique = Technique::seed; break;
    case Action::technique_soft: s.technique = Technique::soft; break;
    case Action::fewer_samples: s.samples = std::max(s.samples / 2, 1u); break;
    case Action::more_samples: s.samples = std::min(s.samples * 2, 4096u); break;
    case Action::smaller_radius: s.radius = radius * 0.8f; break;
    case Action::larger_radius: s.radius = radius * 1.25f; break;
    case Action::smaller_shadow_map: s.shadow_map = std::max(s.shadow_map / 2, 16u); break;
    case Action::larger_shadow_map: s.shadow_map = std::min(s.shadow_map * 2, max_shadow_map); break;
    case Action::less_ambient: s.ambient = ambient * 0.8f; break;
    case Action::more_ambient: s.ambient = ambient * 1.25f; break;
    default: break;
    }
    return s;
}

glm::vec3 light_step(Action action) {
    constexpr float step = 0.05f;
    switch (action) {
    case Action::light_left: return {-step, 0.0f, 0.0f};
    case Action::light_right: return {step, 0.0f, 0.0f};
    case Action::light_away: return {0.0f, 0.0f, -step};
    case Action::light_near: return {0.0f, 0.0f, step};
    case Action::light_up: return {0.0f, step, 0.0f};
    case Action::light_down: return {0.0f, -step, 0.0f};
    default: return glm::vec3(0.0f);
    }
}

}  // namespace xilight::view
