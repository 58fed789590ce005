// Compile step 4b: every image the graph makes must support, in its format,
// what its uses do with it. Without this a storage write to an sRGB image
// was caught only by the validation layers.
#include "dependencies.hpp"
#include "xilight/graph/debug.hpp"
#include "xilight/graph/plan.hpp"

#include <utility>

namespace xilight::graph {
namespace {

constexpr std::pair<VkImageUsageFlags, VkFormatFeatureFlags2> needs[] = {
    {VK_IMAGE_USAGE_SAMPLED_BIT, VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT},
    {VK_IMAGE_USAGE_STORAGE_BIT, VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT},
    {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT},
    {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT},
    {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT},
    {VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT},
};

const char* usage_word(VkImageUsageFlags usage) {
    switch (usage) {
    case VK_IMAGE_USAGE_SAMPLED_BIT: return "sampled";
    case VK_IMAGE_USAGE_STORAGE_BIT: return "a storage image";
    case VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT: return "a colour attachment";
    case VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT: return "a depth attachment";
    case VK_IMAGE_USAGE_TRANSFER_SRC_BIT: return "a transfer source";
    default: return "a transfer destination";
    }
}

// "storage_write_compute in pass 'combine'" for the uses that need `usage`,
// and the description's extra usage when it asks for it.
std::string who_needs(const Graph& graph, std::uint32_t resource, VkImageUsageFlags usage) {
    std::string who;
    for (const PassDecl& pass : graph.passes()) {
        for (const Use& use : pass.uses) {
            if (use.resource != resource || !use.is_image || (use.info().image_usage & usage) == 0) continue;
            who += (who.empty() ? "" : ", ") + std::string(use.info().name) + " in pass '" + pass.name + "'";
        }
    }
    if (graph.resources()[resource].image.extra_usage & usage) who += (who.empty() ? "" : ", ") + std::string("ImageDesc::extra_usage");
    // Otherwise the graph asked for it (a persistent image's first clear).
    return who.empty() ? "the graph itself" : who;
}

}  // namespace

std::vector<std::string> check_formats(const Graph& graph, const std::vector<ResourcePlan>& resources,
                                       const FormatOracle& formats) {
    std::vector<std::string> problems;
    if (!formats) return problems;
    const auto& decls = graph.resources();
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        const ResourceDecl& res = decls[r];
        if (!res.is_image || res.imported() || !resources[r].used || res.image.format == VK_FORMAT_UNDEFINED) continue;
        const VkFormatFeatureFlags2 features = formats(res.image.format);
        for (const auto& [usage, feature] : needs) {
            if ((resources[r].image_usage & usage) == 0 || (features & feature) != 0) continue;
            problems.push_back(detail::describe(graph, r) + " (" + format_name(res.image.format) +
                               "): the device cannot use this format as " + usage_word(usage) + " (" +
                               who_needs(graph, r, usage) + ")");
        }
    }
    return problems;
}

}  // namespace xilight::graph
