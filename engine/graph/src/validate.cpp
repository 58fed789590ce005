// Compile step 1: find every mistake in the declarations, each reported with
// the pass and the resource it concerns.
#include "dependencies.hpp"
#include "subresources.hpp"
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <bit>
#include <optional>
#include <string_view>
#include <tuple>
#include <functional>
#include <map>
#include <utility>

namespace xilight::graph {
namespace {

using detail::describe;

constexpr VkPipelineStageFlags2 transfer_stages =
    VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT |
    VK_PIPELINE_STAGE_2_RESOLVE_BIT | VK_PIPELINE_STAGE_2_CLEAR_BIT;
constexpr VkPipelineStageFlags2 graphics_stages =
    VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT |
    VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 compute_stages =
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | transfer_stages;

// Which pipeline stages a pass of a kind runs: a use must stay within them.
// Graphics passes record inside vkCmdBeginRendering, where no copy may run.
VkPipelineStageFlags2 stages_of(PassKind kind) {
    switch (kind) {
    case PassKind::graphics: return graphics_stages;
    case PassKind::compute: return compute_stages;
    case PassKind::transfer: return transfer_stages;
    }
    return 0;
}

constexpr const char* kind_name(PassKind kind) {
    switch (kind) {
    case PassKind::graphics: return "graphics";
    case PassKind::compute: return "compute";
    case PassKind::transfer: return "transfer";
    }
    return "?";
}

std::string lifetime_name(Lifetime lifetime) {
    switch (lifetime) {
    case Lifetime::transient: return "a transient";
    case Lifetime::persistent: return "a persistent";
    case Lifetime::history: return "a history";
    case Lifetime::imported: return "an imported";
    }
    return "?";
}

// Names seen so far, to find the second use of one. Open addressing over
// views into the graph's own strings: no allocation per name, linear in the
// names.
class SeenNames {
public:
    explicit SeenNames(std::size_t count) : table_(std::bit_ceil(2 * count + 1)), mask_(table_.size() - 1) {}
    // True when `name` (not empty) was seen before; remembers it otherwise.
    bool seen(std::string_view name) {
        std::size_t h = std::hash<std::string_view>{}(name) & mask_;
        while (!table_[h].empty() && table_[h] != name) h = (h + 1) & mask_;
        if (!table_[h].empty()) return true;
        table_[h] = name;
        return false;
    }

private:
    std::vector<std::string_view> table_;
    std::size_t mask_;
};

void check_pass_names(const Graph& graph, std::vector<std::string>& problems) {
    SeenNames names(graph.passes().size());
    for (const PassDecl& p : graph.passes()) {
        if (p.name.empty()) problems.push_back("a pass has an empty name");
        else if (names.seen(p.name)) problems.push_back("two passes are named '" + p.name + "'");
    }
}

// Where each version of each resource is made and overwritten, filled while
// the passes are checked so that the declarations are walked once:
// resource r's versions are at first[r] .. first[r + 1] - 1, and `none` is
// where uses of no resource or of a version nobody makes go (check_use
// reports them).
struct VersionTable {
    struct Slot {
        std::size_t slot;
        bool produces;
    };
    std::vector<std::size_t> first{0};
    std::vector<Slot> slots;  // per use, in declaration order: the version it reads or overwrites
    std::vector<std::uint32_t> made_by;
    std::size_t none = 0;
    void add(const Graph& graph, std::uint32_t pass, const Use& use);
};

// `what` makes the resource's description, only when there is a problem to report.
template <typename What>
void check_image(const What& what, const ImageDesc& d, std::vector<std::string>& problems) {
    if (d.format == VK_FORMAT_UNDEFINED) problems.push_back(what() + " has no format");
    if (d.extent.width == 0 || d.extent.height == 0 || d.depth == 0) {
        problems.push_back(what() + " has an empty extent");
        return;
    }
    if (d.mip_levels == 0 || d.array_layers == 0) problems.push_back(what() + " has 0 mip levels or layers");
    const std::uint32_t largest = std::max({d.extent.width, d.extent.height, d.type == ImageType::image_3d ? d.depth : 1u});
    const std::uint32_t max_mips = static_cast<std::uint32_t>(std::bit_width(largest));
    if (d.mip_levels > max_mips) {
        problems.push_back(what() + " has " + std::to_string(d.mip_levels) + " mip levels; its extent allows at most " +
                           std::to_string(max_mips));
    }
    switch (d.type) {
    case ImageType::image_2d:
    case ImageType::image_2d_array:
        if (d.depth != 1) problems.push_back(what() + " is 2D but has a depth of " + std::to_string(d.depth));
        break;
    case ImageType::cube:
        if (d.array_layers % 6 != 0) problems.push_back(what() + " is a cube map but its layers are not a multiple of 6");
        if (d.extent.width != d.extent.height) problems.push_back(what() + " is a cube map but its extent is not square");
        if (d.depth != 1) problems.push_back(what() + " is a cube map but has a depth of " + std::to_string(d.depth));
        break;
    case ImageType::image_3d:
        if (d.array_layers != 1) problems.push_back(what() + " is 3D and cannot have array layers");
        break;
    }
    if (d.samples != VK_SAMPLE_COUNT_1_BIT && (d.mip_levels != 1 || d.type == ImageType::cube || d.type == ImageType::image_3d)) {
        problems.push_back(what() + " is multisampled, so it must be 2D with one mip level");
    }
}

// Names and descriptions of the resources, in one walk over them, which
// also lays out `versions`.
void check_descriptions(const Graph& graph, std::vector<std::string>& problems, VersionTable& versions) {
    SeenNames names(graph.resources().size());
    for (std::uint32_t r = 0; r < graph.resources().size(); ++r) {
        const ResourceDecl& res = graph.resources()[r];
        versions.first.push_back(versions.first.back() + res.versions);
        if (res.name().empty()) problems.push_back("a resource has an empty name");
        else if (names.seen(res.name())) problems.push_back("two resources are named '" + res.name() + "'");
        auto what = [&] { return describe(graph, r); };
        if (res.exported && res.lifetime != Lifetime::transient) {
            problems.push_back(what() + " is " + lifetime_name(res.lifetime) +
                               " resource; only transients are exported (the others outlive the graph already)");
        }
        if (!res.is_image) {
            if (res.buffer.size == 0) problems.push_back(what() + " has size 0");
            if (res.buffer.host == HostAccess::write && res.lifetime != Lifetime::transient &&
                res.lifetime != Lifetime::imported) {
                problems.push_back(what() + " is host_write, so it must be a transient (one copy per frame in flight)");
            }
            continue;
        }
        check_image(what, res.image, problems);
    }
}

bool valid_range(const ImageDesc& desc, const Subresources& r) {
    const std::uint32_t layers = layer_count(desc);
    if (r.base_mip >= desc.mip_levels || r.base_layer >= layers) return false;
    if (r.mip_count != all_remaining && (r.mip_count == 0 || r.mip_count > desc.mip_levels - r.base_mip)) return false;
    if (r.layer_count != all_remaining && (r.layer_count == 0 || r.layer_count > layers - r.base_layer)) return false;
    return true;
}

// Problems of a use that depend only on the use and its resource.
void check_use(const Graph& graph, const PassDecl& pass, const Use& use, std::vector<std::string>& problems) {
    // Messages are made only for problems: most uses have none.
    auto where = [&] { return "pass '" + pass.name + "': "; };
    if (use.graph != graph.id()) {
        problems.push_back(where() + "uses a handle from another graph (" + (use.is_image ? "image" : "buffer") +
                           " #" + std::to_string(use.resource) + "; " +
                           (use.graph == 0 ? "a default-constructed handle" : "that graph's handles mean other resources") +
                           ")");
        return;
    }
    if (use.resource >= graph.resources().size()) {
        problems.push_back(where() + "uses a handle to no resource (index " + std::to_string(use.resource) + ")");
        return;
    }
    const ResourceDecl& res = graph.resources()[use.resource];
    auto what = [&] { return describe(graph, use.resource); };
    const UsageInfo& info = use.info();
    auto usage = [&] { return std::string(info.name); };
    if (use.is_image != res.is_image) {
        problems.push_back(where() + "uses " + what() + " through a handle of the wrong type");
        return;
    }
    if (use.version >= res.versions) {
        problems.push_back(where() + "uses version " + std::to_string(use.version) + " of " + what() +
                           ", which no pass makes");
    }
    if (use.usage == Usage::host_read || use.usage == Usage::present) {
        problems.push_back(where() + usage() + " of " + what() + " is only valid as an export");
        return;
    }
    if (use.usage == Usage::custom && info.stages == VK_PIPELINE_STAGE_2_NONE) {
        problems.push_back(where() + "the custom usage '" + usage() + "' of " + what() + " names no pipeline stage");
        return;
    }
    if ((res.is_image ? info.image_usage : info.buffer_usage) == 0) {
        problems.push_back(where() + usage() + " is not a usage for " + (res.is_image ? "images" : "buffers") + " (" +
                           what() + ")" +
                           (use.usage == Usage::custom ? ": give its UsageInfo the Vulkan usage flag it needs" : ""));
        return;
    }
    if ((info.stages & ~stages_of(pass.kind)) != 0) {
        problems.push_back(where() + usage() + " of " + what() + " is not allowed in a " + kind_name(pass.kind) + " pass");
    }
    if (res.lifetime == Lifetime::history && info.writes) {
        problems.push_back(where() + "writes " + what() + ", which is read-only: write its persistent resource instead");
    }
    if (use.binding != invalid_index &&
        descriptor_type(info, res.is_image, use.sampler != VK_NULL_HANDLE) == VK_DESCRIPTOR_TYPE_MAX_ENUM) {
        problems.push_back(where() + usage() + " of " + what() + " is not bound through a descriptor, so it takes no binding");
    }
    if (use.version == 0 && use.reads_previous() && !res.has_initial_contents()) {
        problems.push_back(res.lifetime == Lifetime::persistent
                               ? where() + "reads version 0 of " + what() +
                                     ", which is undefined because the resource has a history: read its history, or "
                                     "write it first"
                               : where() + "reads " + what() + ", which is never written before it nor imported");
    }
    if (!res.is_image) return;
    if (!valid_range(res.image, use.range)) {
        problems.push_back(where() + "uses mip levels or layers of " + what() + " that it does not have");
        return;
    }
    const bool depth_usage = use.usage == Usage::depth_attachment || use.usage == Usage::depth_read;
    const bool colour_only = use.usage == Usage::color_attachment || use.usage == Usage::resolve_attachment ||
                             (info.image_usage & VK_IMAGE_USAGE_STORAGE_BIT) != 0;
    if (depth_usage && !is_depth_format(res.image.format)) problems.push_back(where() + usage() + " of " + what() + " needs a depth format");
    if (colour_only && is_depth_format(res.image.format)) {
        problems.push_back(where() + usage() + " of " + what() + " cannot use a depth format");
    }
    if (info.attachment) {
        if (res.image.type == ImageType::image_3d) {
            problems.push_back(where() + what() + " is 3D and cannot be an attachment (render into a 2D array)");
        }
        if (resolve(res.image, use.range).levelCount != 1) {
            problems.push_back(where() + "attachment " + what() + " must name one mip level");
        }
    }
    if ((info.image_usage & VK_IMAGE_USAGE_STORAGE_BIT) && res.image.samples != VK_SAMPLE_COUNT_1_BIT) {
        problems.push_back(where() + usage() + " of " + what() + ": multisampled images are not storage images here");
    }
}

// Attachments of one graphics pass: same extent and layer count, matching
// sample counts, and resolves of this pass's multisampled colour attachments.
void check_attachments(const Graph& graph, const PassDecl& pass, std::vector<std::string>& problems) {
    const std::string where = "pass '" + pass.name + "': ";
    std::optional<std::pair<VkExtent2D, std::uint32_t>> size;
    std::optional<VkSampleCountFlagBits> samples;
    bool has_attachment = false;
    for (const Use& use : pass.uses) {
        if (!use.info().attachment || !detail::names_a_resource(graph, use)) continue;
        const ResourceDecl& res = graph.resources()[use.resource];
        has_attachment = true;
        const VkImageSubresourceRange range = resolve(res.image, use.range);
        const VkExtent2D extent = detail::mip_extent(res.image, range.baseMipLevel);
        if (size && (size->first.width != extent.width || size->first.height != extent.height ||
                     size->second != range.layerCount)) {
            problems.push_back(where + "attachment " + describe(graph, use.resource) +
                               " has a different extent or layer count from the pass's other attachments");
        }
        size = {extent, range.layerCount};
        if (use.usage == Usage::resolve_attachment) {
            const auto source = std::find_if(pass.uses.begin(), pass.uses.end(), [&](const Use& u) {
                return u.usage == Usage::color_attachment && u.resource == use.resolve_source;
            });
            if (source == pass.uses.end() || !detail::names_a_resource(graph, *source)) {
                problems.push_back(where + "resolves into " + describe(graph, use.resource) +
                                   " from an image that is not a colour attachment of the pass");
                continue;
            }
            const ImageDesc& from = graph.resources()[source->resource].image;
            if (from.samples == VK_SAMPLE_COUNT_1_BIT || res.image.samples != VK_SAMPLE_COUNT_1_BIT ||
                from.format != res.image.format) {
                problems.push_back(where + "resolves " + describe(graph, source->resource) + " into " +
                                   describe(graph, use.resource) +
                                   ": the source must be multisampled, the target not, and their formats equal");
            }
            continue;
        }
        if (samples && *samples != res.image.samples) {
            problems.push_back(where + "attachment " + describe(graph, use.resource) +
                               " has a different sample count from the pass's other attachments");
        }
        samples = res.image.samples;
    }
    if (pass.kind == PassKind::graphics && !has_attachment) {
        problems.push_back(where + "a graphics pass needs at least one attachment");
    }
}

// Within one pass: a subresource used in two ways needs one layout, is
// written at most once, and a binding number names one use. The cells the
// pass touches go into one vector, sorted once: no node container per pass.
struct CellUse {
    std::uint32_t resource, cell, order;  // order: declaration order among equal cells, without a stable sort
    VkImageLayout layout;
    bool writes;
    friend bool operator<(const CellUse& a, const CellUse& b) {
        return std::tie(a.resource, a.cell, a.order) < std::tie(b.resource, b.cell, b.order);
    }
};

void check_pass(const Graph& graph, std::uint32_t index, std::vector<std::string>& problems,
                std::vector<CellUse>& cells, VersionTable& versions) {
    const PassDecl& pass = graph.passes()[index];
    auto where = [&] { return "pass '" + pass.name + "': "; };
    cells.clear();
    std::vector<std::uint32_t> bindings;
    for (const Use& use : pass.uses) {
        check_use(graph, pass, use, problems);
        versions.add(graph, index, use);
        if (use.binding != invalid_index) {
            if (std::find(bindings.begin(), bindings.end(), use.binding) != bindings.end()) {
                problems.push_back(where() + "binding " + std::to_string(use.binding) + " is declared twice");
            }
            bindings.push_back(use.binding);
        }
        if (use.graph != graph.id() || !detail::names_a_resource(graph, use)) continue;
        const ResourceDecl& res = graph.resources()[use.resource];
        if (res.is_image && !valid_range(res.image, use.range)) continue;
        const VkImageLayout layout = res.is_image ? use.info().layout : VK_IMAGE_LAYOUT_UNDEFINED;
        detail::for_each_cell(res, use.range, [&](std::uint32_t cell) {
            cells.push_back({use.resource, cell, static_cast<std::uint32_t>(cells.size()), layout,
                             use.produces != invalid_index});
        });
    }
    std::sort(cells.begin(), cells.end());
    std::vector<std::uint32_t> double_writes, layout_conflicts;
    for (std::size_t i = 0; i < cells.size();) {
        std::size_t end = i + 1;
        while (end < cells.size() && cells[end].resource == cells[i].resource && cells[end].cell == cells[i].cell) ++end;
        std::uint32_t writes = 0;
        bool conflict = false;
        for (std::size_t k = i; k < end; ++k) {
            writes += cells[k].writes ? 1 : 0;
            conflict = conflict || cells[k].layout != cells[i].layout;
        }
        if (writes > 1) double_writes.push_back(cells[i].resource);
        if (conflict) layout_conflicts.push_back(cells[i].resource);
        i = end;
    }
    // One message per resource, in resource order (the cells are sorted).
    for (auto* list : {&double_writes, &layout_conflicts}) list->erase(std::unique(list->begin(), list->end()), list->end());
    for (std::uint32_t r : double_writes) problems.push_back(where() + "writes " + describe(graph, r) + " twice");
    for (std::uint32_t r : layout_conflicts) {
        problems.push_back(where() + "uses " + describe(graph, r) + " in two ways that need different image layouts");
    }
    check_attachments(graph, pass, problems);
}

void VersionTable::add(const Graph& graph, std::uint32_t pass, const Use& use) {
    if (made_by.empty()) {  // the first use: the resources are laid out
        none = first.back();
        made_by.assign(none + 1, invalid_index);
    }
    const bool known = use.graph == graph.id() && detail::names_a_resource(graph, use);
    const bool produces = known && use.produces != invalid_index;
    slots.push_back({known && use.version < graph.resources()[use.resource].versions ? first[use.resource] + use.version
                                                                                     : none,
                     produces});
    if (produces && made_by[first[use.resource] + use.produces] == invalid_index) {
        made_by[first[use.resource] + use.produces] = pass;
    }
}

// A version may be used until some pass writes over it, and only after the
// pass that makes it: so declaration order is always a valid execution order.
// Reads the table check_pass filled, and goes back to a use only for the
// message of a problem: linear in the uses.
void check_versions_in_order(const Graph& graph, const VersionTable& versions, std::vector<std::string>& problems) {
    const auto& passes = graph.passes();
    const auto& slots = versions.slots;
    const auto& made_by = versions.made_by;
    std::vector<std::uint32_t> overwritten_by(versions.none + 1, invalid_index);
    std::size_t u = 0;
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        const std::size_t pass_first = u, pass_end = u + passes[p].uses.size();
        for (; u < pass_end; ++u) {
            const std::size_t s = slots[u].slot;
            if (s == versions.none) continue;
            if (made_by[s] != invalid_index && made_by[s] > p) {
                const Use& use = passes[p].uses[u - pass_first];
                problems.push_back("pass '" + passes[p].name + "': uses version " + std::to_string(use.version) +
                                   " of " + describe(graph, use.resource) + " before pass '" +
                                   passes[made_by[s]].name + "', declared after it, makes it");
            }
            if (overwritten_by[s] == invalid_index) continue;
            const Use& use = passes[p].uses[u - pass_first];
            problems.push_back("pass '" + passes[p].name + "': uses a stale handle to " +
                               describe(graph, use.resource) + " (version " + std::to_string(use.version) +
                               ", already overwritten by pass '" + passes[overwritten_by[s]].name +
                               "'); use the handle that write returned");
        }
        for (std::size_t k = pass_first; k < pass_end; ++k) {
            if (slots[k].produces && slots[k].slot != versions.none && overwritten_by[slots[k].slot] == invalid_index) {
                overwritten_by[slots[k].slot] = p;
            }
        }
    }
}

// A conditional pass may be off for an execution; a transient's version that
// it makes then holds nothing, so no other pass may use it. A persistent or
// imported resource keeps what it held, which is what switching a pass off is for.
void check_conditional_outputs(const Graph& graph, std::vector<std::string>& problems) {
    const auto& passes = graph.passes();
    const auto& resources = graph.resources();
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> made_by;  // (resource, version) -> pass
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        if (!passes[p].conditional) continue;
        for (const Use& use : passes[p].uses) {
            if (use.produces == invalid_index || use.resource >= resources.size()) continue;
            if (resources[use.resource].lifetime == Lifetime::transient) made_by[{use.resource, use.produces}] = p;
        }
    }
    if (made_by.empty()) return;
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            const auto made = made_by.find({use.resource, use.version});
            if (made == made_by.end() || made->second == p) continue;
            const std::string& maker = passes[made->second].name;
            problems.push_back("pass '" + passes[p].name + "': uses " + describe(graph, use.resource) +
                               " as the conditional pass '" + maker + "' makes it, which holds nothing when '" +
                               maker + "' is off: make it persistent, or the pass unconditional");
        }
    }
}

}  // namespace

std::vector<std::string> validate(const Graph& graph) {
    std::vector<std::string> problems;
    check_pass_names(graph, problems);
    VersionTable versions;
    check_descriptions(graph, problems, versions);
    std::vector<CellUse> cells;  // reused from pass to pass
    for (std::uint32_t p = 0; p < graph.passes().size(); ++p) check_pass(graph, p, problems, cells, versions);
    check_versions_in_order(graph, versions, problems);
    check_conditional_outputs(graph, problems);
    return problems;
}

}  // namespace xilight::graph
