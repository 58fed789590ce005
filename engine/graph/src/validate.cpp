// Compile step 1: find every mistake in the declarations, each reported with
// the pass and the resource it concerns.
#include "dependencies.hpp"
#include "xilight/graph/plan.hpp"

#include <map>
#include <set>
#include <utility>

namespace xilight::graph {
namespace {

using detail::describe;

void check_names(const Graph& graph, std::vector<std::string>& problems) {
    std::set<std::string> passes;
    for (const PassDecl& p : graph.passes()) {
        if (p.name.empty()) problems.push_back("a pass has an empty name");
        else if (!passes.insert(p.name).second) problems.push_back("two passes are named '" + p.name + "'");
    }
    std::set<std::string> resources;
    for (const ResourceDecl& r : graph.resources()) {
        if (r.name().empty()) problems.push_back("a resource has an empty name");
        else if (!resources.insert(r.name()).second) problems.push_back("two resources are named '" + r.name() + "'");
    }
}

void check_descriptions(const Graph& graph, std::vector<std::string>& problems) {
    for (std::uint32_t r = 0; r < graph.resources().size(); ++r) {
        const ResourceDecl& res = graph.resources()[r];
        const std::string what = describe(graph, r);
        if (!res.is_image) {
            if (res.buffer.size == 0) problems.push_back(what + " has size 0");
            continue;
        }
        if (res.image.format == VK_FORMAT_UNDEFINED) problems.push_back(what + " has no format");
        if (res.image.extent.width == 0 || res.image.extent.height == 0) problems.push_back(what + " has an empty extent");
        if (res.image.mip_levels == 0 || res.image.array_layers == 0) problems.push_back(what + " has 0 mip levels or layers");
    }
}

// Which pass kinds may declare a usage.
bool allowed_in(PassKind kind, Usage usage) {
    switch (usage) {
    case Usage::transfer_src:
    case Usage::transfer_dst: return true;
    case Usage::sampled_compute:
    case Usage::storage_read_compute:
    case Usage::storage_write_compute:
    case Usage::storage_read_write_compute: return kind == PassKind::compute;
    case Usage::host_read:
    case Usage::present: return false;
    default: return kind == PassKind::graphics;
    }
}

constexpr const char* kind_name(PassKind kind) {
    switch (kind) {
    case PassKind::graphics: return "graphics";
    case PassKind::compute: return "compute";
    case PassKind::transfer: return "transfer";
    }
    return "?";
}

void check_use(const Graph& graph, const PassDecl& pass, const Use& use, std::vector<std::string>& problems) {
    const std::string where = "pass '" + pass.name + "': ";
    if (use.resource >= graph.resources().size()) {
        problems.push_back(where + "uses a handle to no resource (index " + std::to_string(use.resource) + ")");
        return;
    }
    const ResourceDecl& res = graph.resources()[use.resource];
    const std::string what = describe(graph, use.resource);
    const UsageInfo& info = usage_info(use.usage);
    if (use.is_image != res.is_image) {
        problems.push_back(where + "uses " + what + " through a handle of the wrong type");
        return;
    }
    if (use.version >= res.versions) {
        problems.push_back(where + "uses version " + std::to_string(use.version) + " of " + what +
                           ", which no pass makes");
    }
    if (use.usage == Usage::host_read || use.usage == Usage::present) {
        problems.push_back(where + std::string(info.name) + " of " + what + " is only valid as an export");
        return;
    }
    if ((res.is_image ? info.image_usage : info.buffer_usage) == 0) {
        problems.push_back(where + std::string(info.name) + " is not a usage for " +
                           (res.is_image ? "images" : "buffers") + " (" + what + ")");
        return;
    }
    if (!allowed_in(pass.kind, use.usage)) {
        problems.push_back(where + std::string(info.name) + " of " + what + " is not allowed in a " +
                           kind_name(pass.kind) + " pass");
    }
    if (res.is_image) {
        const bool depth_usage = use.usage == Usage::depth_attachment || use.usage == Usage::depth_read;
        const bool colour_only = use.usage == Usage::color_attachment || use.usage == Usage::storage_read_compute ||
                                 use.usage == Usage::storage_write_compute ||
                                 use.usage == Usage::storage_read_write_compute ||
                                 use.usage == Usage::storage_read_fragment;
        if (depth_usage && !is_depth_format(res.image.format)) {
            problems.push_back(where + std::string(info.name) + " of " + what + " needs a depth format");
        }
        if (colour_only && is_depth_format(res.image.format)) {
            problems.push_back(where + std::string(info.name) + " of " + what + " cannot use a depth format");
        }
    }
    if (use.version == 0 && !res.imported && use.reads_previous()) {
        problems.push_back(where + "reads " + what + ", which is never written before it nor imported");
    }
}

void check_pass(const Graph& graph, const PassDecl& pass, std::vector<std::string>& problems) {
    const std::string where = "pass '" + pass.name + "': ";
    std::map<std::uint32_t, VkImageLayout> layouts;
    std::set<std::uint32_t> written;
    std::optional<VkExtent2D> extent;
    bool has_attachment = false;
    for (const Use& use : pass.uses) {
        check_use(graph, pass, use, problems);
        if (use.resource >= graph.resources().size()) continue;
        const ResourceDecl& res = graph.resources()[use.resource];
        const UsageInfo& info = usage_info(use.usage);
        if (use.produces != invalid_index && !written.insert(use.resource).second) {
            problems.push_back(where + "writes " + describe(graph, use.resource) + " twice");
        }
        if (!res.is_image) continue;
        auto [it, fresh] = layouts.emplace(use.resource, info.layout);
        if (!fresh && it->second != info.layout) {
            problems.push_back(where + "uses " + describe(graph, use.resource) +
                               " in two ways that need different image layouts");
        }
        if (info.attachment) {
            has_attachment = true;
            if (extent && (extent->width != res.image.extent.width || extent->height != res.image.extent.height)) {
                problems.push_back(where + "attachment " + describe(graph, use.resource) +
                                   " has a different extent from the pass's other attachments");
            }
            extent = res.image.extent;
        }
    }
    if (pass.kind == PassKind::graphics && !has_attachment) {
        problems.push_back(where + "a graphics pass needs at least one attachment");
    }
}

// A version may be used until some pass writes over it; a pass declared after
// that must use the new handle.
void check_stale_handles(const Graph& graph, std::vector<std::string>& problems) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> overwritten_by;
    const auto& passes = graph.passes();
    for (std::uint32_t p = 0; p < passes.size(); ++p) {
        for (const Use& use : passes[p].uses) {
            auto it = overwritten_by.find({use.resource, use.version});
            if (it == overwritten_by.end()) continue;
            problems.push_back("pass '" + passes[p].name + "': uses a stale handle to " +
                               describe(graph, use.resource) + " (version " + std::to_string(use.version) +
                               ", already overwritten by pass '" + passes[it->second].name +
                               "'); use the handle that write returned");
        }
        for (const Use& use : passes[p].uses) {
            if (use.produces != invalid_index) overwritten_by.emplace(std::pair{use.resource, use.version}, p);
        }
    }
}

void check_cycles(const Graph& graph, std::vector<std::string>& problems) {
    const auto& passes = graph.passes();
    const auto edges = detail::dependency_edges(graph);
    std::vector<std::uint32_t> waiting(passes.size(), 0);
    for (const detail::Edge& e : edges) ++waiting[e.to];
    std::vector<std::uint32_t> ready;
    for (std::uint32_t p = 0; p < passes.size(); ++p)
        if (waiting[p] == 0) ready.push_back(p);
    std::vector<bool> done(passes.size(), false);
    while (!ready.empty()) {
        const std::uint32_t p = ready.back();
        ready.pop_back();
        done[p] = true;
        for (const detail::Edge& e : edges)
            if (e.from == p && --waiting[e.to] == 0) ready.push_back(e.to);
    }
    std::string cycle;
    std::set<std::string> through;
    for (const detail::Edge& e : edges) {
        if (!done[e.from] && !done[e.to]) through.insert(describe(graph, e.resource));
    }
    for (std::uint32_t p = 0; p < passes.size(); ++p)
        if (!done[p]) cycle += (cycle.empty() ? "'" : ", '") + passes[p].name + "'";
    if (cycle.empty()) return;
    std::string via;
    for (const std::string& r : through) via += (via.empty() ? "" : ", ") + r;
    problems.push_back("passes " + cycle + " depend on each other in a cycle (through " + via + ")");
}

}  // namespace

std::vector<std::string> validate(const Graph& graph) {
    std::vector<std::string> problems;
    check_names(graph, problems);
    check_descriptions(graph, problems);
    for (const PassDecl& pass : graph.passes()) check_pass(graph, pass, problems);
    check_stale_handles(graph, problems);
    if (problems.empty()) check_cycles(graph, problems);  // edges are only meaningful for valid uses
    return problems;
}

}  // namespace xilight::graph
