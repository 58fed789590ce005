// Compile step 6: the synchronization2 barriers. Each resource's state is
// followed through the passes in order; a barrier is placed exactly where a
// hazard (write-after-write, write-after-read, read-after-write not yet made
// visible) or a layout change occurs, and all barriers a pass needs are
// batched in front of it. Read-after-read needs none.
#include "xilight/graph/plan.hpp"

#include <map>

namespace xilight::graph {
namespace {

constexpr VkAccessFlags2 write_access_bits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

// What has happened to a resource so far.
struct Track {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 write_stages = 0;  // the last write (or layout transition)
    VkAccessFlags2 write_access = 0;
    VkPipelineStageFlags2 read_stages = 0;   // reads since that write
    VkPipelineStageFlags2 visible_stages = 0;  // to whom the last write is already visible
    VkAccessFlags2 visible_access = 0;
};

// The uses one pass makes of one resource, merged.
struct Access {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
};

struct Sink {
    BarrierBatch* batch = nullptr;  // null: only follow the state
};

void apply(const ResourceDecl& res, std::uint32_t index, Track& t, const Access& a, Sink sink) {
    const bool layout_change = res.is_image && t.layout != a.layout;
    auto emit = [&](VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access) {
        if (!sink.batch) return;
        const ResourceState src{src_stages ? src_stages : VK_PIPELINE_STAGE_2_NONE, src_access, t.layout};
        const ResourceState dst{a.stages, a.access, res.is_image ? a.layout : VK_IMAGE_LAYOUT_UNDEFINED};
        if (res.is_image) sink.batch->images.push_back({index, src, dst});
        else sink.batch->buffers.push_back({index, src, dst});
    };
    if (a.writes || layout_change) {
        const VkPipelineStageFlags2 src_stages = t.write_stages | t.read_stages;
        if (layout_change || src_stages != 0) emit(src_stages, t.write_access);
        t.layout = res.is_image ? a.layout : t.layout;
        if (a.writes) {
            t = {t.layout, a.stages, a.access & write_access_bits, 0, 0, 0};
        } else {
            // The layout transition counts as a write made visible to this read.
            t = {t.layout, a.stages, 0, a.stages, a.stages, a.access};
        }
        return;
    }
    const bool visible = (a.stages & ~t.visible_stages) == 0 && (a.access & ~t.visible_access) == 0;
    if (t.write_stages != 0 && !visible) {
        emit(t.write_stages, t.write_access);
        t.visible_stages |= a.stages;
        t.visible_access |= a.access;
    }
    t.read_stages |= a.stages;
}

std::map<std::uint32_t, Access> merged_accesses(const PassDecl& pass) {
    std::map<std::uint32_t, Access> merged;
    for (const Use& use : pass.uses) {
        const UsageInfo& info = usage_info(use.usage);
        Access& a = merged[use.resource];
        a.stages |= info.stages;
        a.access |= info.access;
        a.layout = info.layout;
        a.writes = a.writes || info.writes;
    }
    return merged;
}

bool wants_final(const ResourceDecl& res) {
    return res.exported || (res.imported && (res.final.layout != VK_IMAGE_LAYOUT_UNDEFINED ||
                                             res.final.stages != VK_PIPELINE_STAGE_2_NONE));
}

Access final_access(const ResourceDecl& res) {
    return {res.final.stages, res.final.access, res.final.layout, (res.final.access & write_access_bits) != 0};
}

// Follows every resource through the frame; with `batches` set, records the
// barriers (one batch per scheduled pass, plus the final one).
std::vector<Track> run(const Graph& graph, const CompiledPlan& plan, std::vector<Track> tracks,
                       std::vector<BarrierBatch>* batches, BarrierBatch* final_batch) {
    const auto& decls = graph.resources();
    for (std::size_t position = 0; position < plan.passes.size(); ++position) {
        Sink sink{batches ? &(*batches)[position] : nullptr};
        for (const auto& [r, access] : merged_accesses(graph.passes()[plan.passes[position].pass])) {
            apply(decls[r], r, tracks[r], access, sink);
        }
    }
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (plan.resources[r].used && wants_final(decls[r])) {
            apply(decls[r], r, tracks[r], final_access(decls[r]), Sink{final_batch});
        }
    }
    return tracks;
}

Track imported_start(const ResourceState& initial) {
    Track t;
    t.layout = initial.layout;
    if (initial.access & write_access_bits) {
        t.write_stages = initial.stages;
        t.write_access = initial.access & write_access_bits;
    } else {
        t.read_stages = initial.stages;
    }
    return t;
}

}  // namespace

void plan_barriers(const Graph& graph, CompiledPlan& plan) {
    const auto& decls = graph.resources();
    // First follow the frame once to learn the state each resource ends in.
    std::vector<Track> start(decls.size());
    for (std::uint32_t r = 0; r < decls.size(); ++r)
        if (decls[r].imported) start[r] = imported_start(decls[r].initial);
    const std::vector<Track> end = run(graph, plan, start, nullptr, nullptr);

    // A transient's contents are discarded at its first use (UNDEFINED layout),
    // but the memory's previous user must be done with it: the previous
    // occupant of its block, or for the first occupant the last one of the
    // previous execution of this same graph.
    for (const MemoryBlock& block : plan.blocks) {
        for (std::size_t i = 0; i < block.resources.size(); ++i) {
            const std::uint32_t previous = block.resources[(i + block.resources.size() - 1) % block.resources.size()];
            Track t;
            t.write_stages = end[previous].write_stages | end[previous].read_stages;
            t.write_access = end[previous].write_access;
            start[block.resources[i]] = t;
        }
    }
    std::vector<BarrierBatch> batches(plan.passes.size());
    plan.final_barriers = {};
    run(graph, plan, start, &batches, &plan.final_barriers);
    for (std::size_t i = 0; i < plan.passes.size(); ++i) plan.passes[i].before = std::move(batches[i]);
}

}  // namespace xilight::graph
