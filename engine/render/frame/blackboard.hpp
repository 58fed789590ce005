// What the frame's features hand each other while they declare their passes:
// one value per type, as Filament's Blackboard and skaarj1989's
// FrameGraphBlackboard keep them. A feature puts the handles it made and gets
// those it needs; the types say what is exchanged, so no string names a pass
// or a resource. A feature that draws over an earlier one's image puts the
// new handle in its place (the probe view over the shaded image).
#pragma once

#include <any>
#include <concepts>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeindex>
#include <unordered_map>

namespace xilight::render {

// An entry names itself for error messages: `static constexpr const char* blackboard_name`.
template <typename T>
concept BlackboardEntry = std::copy_constructible<T> && requires {
    { T::blackboard_name } -> std::convertible_to<const char*>;
};

class FrameBlackboard {
public:
    // Puts `value`, in place of an earlier entry of its type.
    template <BlackboardEntry T>
    void put(T value) {
        entries_.insert_or_assign(std::type_index(typeid(T)), std::any(std::move(value)));
    }

    // The entry of type T, or null where no feature put one.
    template <BlackboardEntry T>
    const T* find() const {
        const auto it = entries_.find(std::type_index(typeid(T)));
        return it == entries_.end() ? nullptr : std::any_cast<T>(&it->second);
    }

    // The entry of type T; `reader` (the feature that needs it) is named when none was put.
    template <BlackboardEntry T>
    const T& get(std::string_view reader) const {
        if (const T* entry = find<T>()) return *entry;
        throw std::logic_error(std::string(reader) + " needs the frame's " + T::blackboard_name +
                               ", which no feature before it put on the blackboard");
    }

private:
    std::unordered_map<std::type_index, std::any> entries_;
};

}  // namespace xilight::render
