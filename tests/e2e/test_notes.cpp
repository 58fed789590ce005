// The renderer's notes (Renderer::notes): what it left out or did not use,
// said in the settings' own names, on the device with validation on.
#include "cornell_box_device.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace xilight::render {
namespace {

class Notes : public CornellBoxDevice {
protected:
    void TearDown() override {
        if (context_) EXPECT_EQ(context_->validation_messages(), 0u) << "the validation layers reported messages";
    }
    static std::vector<std::string> notes_of(Indirect indirect) {
        RenderSettings s;
        s.technique = Technique::phong;
        s.indirect = indirect;
        s.size = {32, 32};
        s.msaa = 1;
        s.ambient = glm::vec3(0.1f);
        return Renderer(*context_, *scene_, s).notes();
    }
    static bool mentions_ambient(const std::vector<std::string>& notes) {
        return std::any_of(notes.begin(), notes.end(),
                           [](const std::string& n) { return n.find("ambient is the constant") != std::string::npos; });
    }
};

TEST_F(Notes, AnAmbientThatTheIndirectLightDoesNotUseIsNoted) {
    const std::vector<std::string> none = notes_of(Indirect::none);
    EXPECT_TRUE(mentions_ambient(none));
    for (const std::string& note : none) {
        EXPECT_EQ(note.find("--"), std::string::npos) << "a note in the command line's terms: " << note;
    }
    EXPECT_FALSE(mentions_ambient(notes_of(Indirect::constant)));
}

}  // namespace
}  // namespace xilight::render
