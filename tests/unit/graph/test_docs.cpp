// docs/rendergraph.md against the code: its usage table is the one made here
// from usage_info() and validate(), and every example marked in the consumer
// projects (which the package tests build and run) appears in it verbatim.
// On a mismatch the test prints what the document should say.
#include "frame.hpp"
#include "xilight/graph/debug.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace xilight::graph {
namespace {

std::string read(const std::string& relative) {
    std::ifstream in(std::string(XILIGHT_SOURCE_DIR) + "/" + relative);
    EXPECT_TRUE(in.good()) << "cannot read " << relative;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Markdown table cells: '|' inside a cell is escaped.
std::string cell(std::string text) {
    for (std::size_t i = text.find('|'); i != std::string::npos; i = text.find('|', i + 2)) text.replace(i, 1, "\\|");
    return text;
}

template <typename Flags>
std::string flag_list(Flags flags, std::initializer_list<std::pair<Flags, const char*>> names) {
    std::string text;
    for (const auto& [bit, name] : names)
        if (flags & bit) text += (text.empty() ? "" : "|") + std::string(name);
    return text.empty() ? "—" : text;
}

std::string image_flags(VkImageUsageFlags f) {
    return flag_list<VkImageUsageFlags>(f, {{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, "COLOR_ATTACHMENT"},
                                            {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "DEPTH_STENCIL_ATTACHMENT"},
                                            {VK_IMAGE_USAGE_SAMPLED_BIT, "SAMPLED"},
                                            {VK_IMAGE_USAGE_STORAGE_BIT, "STORAGE"},
                                            {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
                                            {VK_IMAGE_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"}});
}

std::string buffer_flags(VkBufferUsageFlags f) {
    return flag_list<VkBufferUsageFlags>(f, {{VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "UNIFORM_BUFFER"},
                                             {VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "STORAGE_BUFFER"},
                                             {VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "VERTEX_BUFFER"},
                                             {VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "INDEX_BUFFER"},
                                             {VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, "INDIRECT_BUFFER"},
                                             {VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
                                             {VK_BUFFER_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"}});
}

std::string descriptor(const UsageInfo& info) {
    const VkDescriptorType image = descriptor_type(info, true, false);
    const VkDescriptorType buffer = descriptor_type(info, false, false);
    if (image == VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE) return "sampled image (combined with a sampler)";
    if (image == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE) return info.buffer_usage ? "storage image / buffer" : "storage image";
    if (buffer == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) return "uniform buffer";
    return "—";
}

std::string pass_kinds(Usage usage) {
    if (usage == Usage::host_read || usage == Usage::present) return "exports only";
    std::string kinds;
    for (PassKind kind : {PassKind::graphics, PassKind::compute, PassKind::transfer})
        if (testing::usage_allowed(usage, kind)) kinds += (kinds.empty() ? "" : ", ") + std::string(testing::kind_word(kind));
    return kinds == "graphics, compute, transfer" ? "any" : kinds;
}

std::string usage_table() {
    std::string table =
        "| Usage | Stages | Access | Image layout | Writes | Image usage | Buffer usage | Pass kinds | Descriptor |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
    for (int u = 0; u < static_cast<int>(Usage::custom); ++u) {
        const Usage usage = static_cast<Usage>(u);
        const UsageInfo& info = usage_info(usage);
        const bool buffers_only = info.image_usage == 0 && info.buffer_usage != 0;
        const std::string writes = !info.writes ? "no" : info.reads && !info.attachment ? "yes, reads too" : "yes";
        table += "| `" + std::string(info.name) + "` | " + cell(stage_names(info.stages)) + " | " +
                 cell(access_names(info.access)) + " | " + (buffers_only ? "— (buffers only)" : layout_name(info.layout)) +
                 " | " + writes + " | " + cell(image_flags(info.image_usage)) + " | " +
                 cell(buffer_flags(info.buffer_usage)) + " | " + pass_kinds(usage) + " | " + descriptor(info) + " |\n";
    }
    return table;
}

TEST(Docs, TheUsageTableIsGeneratedFromTheCode) {
    const std::string doc = read("docs/rendergraph.md");
    const std::string begin = "<!-- usage table: generated from usage_info() by tests/unit/graph/test_docs.cpp -->\n";
    const std::string end = "<!-- end of the usage table -->";
    const std::size_t from = doc.find(begin), to = doc.find(end);
    ASSERT_NE(from, std::string::npos) << "docs/rendergraph.md has no usage table marker";
    ASSERT_NE(to, std::string::npos);
    // A blank line ends the table before the end marker.
    EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), usage_table() + "\n")
        << "the usage table of docs/rendergraph.md should read:\n" << usage_table();
}

TEST(Docs, TheExamplesAreTheCodeThePackageTestsRun) {
    const std::string doc = read("docs/rendergraph.md");
    const std::vector<std::string> sources = {"tests/consumer/project/main.cpp",
                                              "tests/consumer/device_project/compute_example.cpp",
                                              "tests/consumer/device_project/persistent_example.cpp"};
    int examples = 0;
    for (const std::string& source : sources) {
        const std::string code = read(source);
        const std::string begin = "// --- docs/rendergraph.md: ";
        const std::string end = "// --- end of the example ---\n";
        for (std::size_t at = code.find(begin); at != std::string::npos; at = code.find(begin, at + 1)) {
            const std::size_t body = code.find('\n', at) + 1;
            const std::size_t stop = code.find(end, body);
            ASSERT_NE(stop, std::string::npos) << source << ": an example has no end marker";
            const std::string example = code.substr(body, stop - body);
            ++examples;
            EXPECT_NE(doc.find("```cpp\n" + example + "```\n"), std::string::npos)
                << "docs/rendergraph.md does not show the example of " << source << " as it is:\n" << example;
        }
    }
    EXPECT_EQ(examples, 3);
}

}  // namespace
}  // namespace xilight::graph
