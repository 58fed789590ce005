// Compile step 6: the synchronization2 barriers. The state of every
// subresource (mip level and layer; a buffer is one) is followed through the
// passes in order; a barrier is placed exactly where a hazard (write after
// write, write after read, read after a write not yet visible) or a layout
// change occurs, and all barriers a pass needs are batched in front of it,
// neighbouring subresources with the same transition merged into one range.
// Read after read needs none. Persistent and tracked resources start from a
// state known only when recording: their first barrier takes its source from
// the tracked state, and the plan records the state they end in.
#include "subresources.hpp"
#include "xilight/graph/plan.hpp"

#include <algorithm>
#include <map>
#include <tuple>

namespace xilight::graph {
namespace {

constexpr VkAccessFlags2 write_access_bits =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
    VK_ACCESS_2_MEMORY_WRITE_BIT;

// What has happened to one subresource so far.
struct Track {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 write_stages = 0;    // the last write (or layout transition)
    VkAccessFlags2 write_access = 0;
    VkPipelineStageFlags2 read_stages = 0;     // reads since that write
    VkPipelineStageFlags2 visible_stages = 0;  // to whom the last write is already visible
    VkAccessFlags2 visible_access = 0;
    bool from_tracked = false;  // nothing known yet: the state comes from the tracked state
    bool touched = false;       // some pass (or the final barrier) used it
};

// The uses one pass makes of one subresource, merged.
struct Access {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    bool writes = false;
};

// One subresource's barrier, before neighbouring ones are merged.
struct Request {
    ResourceState src, dst;
    bool tracked = false;
    friend bool operator==(const Request&, const Request&) = default;
};

using Requests = std::map<std::uint32_t, std::map<std::uint32_t, Request>>;  // resource -> cell -> barrier

void apply(const ResourceDecl& res, Track& t, const Access& a, std::map<std::uint32_t, Request>* out,
           std::uint32_t cell) {
    const bool layout_change = res.is_image && t.layout != a.layout;
    const ResourceState dst{a.stages, a.access, res.is_image ? a.layout : VK_IMAGE_LAYOUT_UNDEFINED};
    auto emit = [&](VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access, bool tracked) {
        if (out) (*out)[cell] = {{src_stages ? src_stages : VK_PIPELINE_STAGE_2_NONE, src_access, t.layout}, dst, tracked};
    };
    t.touched = true;
    if (t.from_tracked || a.writes || layout_change) {
        const VkPipelineStageFlags2 src_stages = t.write_stages | t.read_stages;
        if (t.from_tracked || layout_change || src_stages != 0) emit(src_stages, t.write_access, t.from_tracked);
        t.from_tracked = false;
        t.layout = dst.layout;
        if (a.writes) {
            t = {t.layout, a.stages, a.access & write_access_bits, 0, 0, 0, false, true};
        } else {
            // The barrier counts as a write made visible to this read.
            t = {t.layout, a.stages, 0, a.stages, a.stages, a.access, false, true};
        }
        return;
    }
    const bool visible = (a.stages & ~t.visible_stages) == 0 && (a.access & ~t.visible_access) == 0;
    if (t.write_stages != 0 && !visible) {
        emit(t.write_stages, t.write_access, false);
        t.visible_stages |= a.stages;
        t.visible_access |= a.access;
    }
    t.read_stages |= a.stages;
}

std::map<std::pair<std::uint32_t, std::uint32_t>, Access> merged_accesses(const Graph& graph, const PassDecl& pass) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, Access> merged;
    for (const Use& use : pass.uses) {
        const UsageInfo& info = use.info();
        for (const std::uint32_t cell : detail::cells_of(graph.resources()[use.resource], use.range)) {
            Access& a = merged[{use.resource, cell}];
            a.stages |= info.stages;
            a.access |= info.access;
            a.layout = info.layout;
            a.writes = a.writes || info.writes;
        }
    }
    return merged;
}

bool wants_final(const ResourceDecl& res) {
    return res.exported || (res.imported() && (res.final.layout != VK_IMAGE_LAYOUT_UNDEFINED ||
                                               res.final.stages != VK_PIPELINE_STAGE_2_NONE));
}

Access final_access(const ResourceDecl& res) {
    return {res.final.stages, res.final.access, res.final.layout, (res.final.access & write_access_bits) != 0};
}

// Neighbouring cells with the same barrier become one range: runs of layers
// within a level first, then equal runs in consecutive levels.
void merge_into(const Graph& graph, const Requests& requests, BarrierBatch& batch) {
    for (const auto& [r, cells] : requests) {
        const ResourceDecl& res = graph.resources()[r];
        if (!res.is_image) {
            const Request& q = cells.begin()->second;
            batch.buffers.push_back({r, q.src, q.dst, q.tracked});
            continue;
        }
        const std::uint32_t layers = layer_count(res.image);
        std::vector<ImageBarrier> open;  // ranges that may still grow by a level
        std::vector<ImageBarrier> done;
        auto same = [](const ImageBarrier& b, const Request& q) {
            return b.src == q.src && b.dst == q.dst && b.src_tracked == q.tracked;
        };
        for (std::uint32_t level = 0; level < res.image.mip_levels; ++level) {
            std::vector<ImageBarrier> runs;
            for (std::uint32_t layer = 0; layer < layers; ++layer) {
                const auto it = cells.find(level * layers + layer);
                if (it == cells.end()) continue;
                const Request& q = it->second;
                if (!runs.empty() && same(runs.back(), q) &&
                    runs.back().range.baseArrayLayer + runs.back().range.layerCount == layer) {
                    ++runs.back().range.layerCount;
                    continue;
                }
                runs.push_back({r, {aspect_of(res.image.format), level, 1, layer, 1}, q.src, q.dst, q.tracked});
            }
            std::vector<ImageBarrier> still_open;
            for (ImageBarrier& run : runs) {
                auto grow = std::find_if(open.begin(), open.end(), [&](const ImageBarrier& b) {
                    return b.range.baseArrayLayer == run.range.baseArrayLayer &&
                           b.range.layerCount == run.range.layerCount && b.src == run.src && b.dst == run.dst &&
                           b.src_tracked == run.src_tracked;
                });
                if (grow != open.end()) {
                    ++grow->range.levelCount;
                    still_open.push_back(*grow);
                    open.erase(grow);
                } else {
                    still_open.push_back(run);
                }
            }
            done.insert(done.end(), open.begin(), open.end());
            open = std::move(still_open);
        }
        done.insert(done.end(), open.begin(), open.end());
        std::sort(done.begin(), done.end(), [](const ImageBarrier& a, const ImageBarrier& b) {
            return std::tie(a.range.baseMipLevel, a.range.baseArrayLayer) < std::tie(b.range.baseMipLevel, b.range.baseArrayLayer);
        });
        batch.images.insert(batch.images.end(), done.begin(), done.end());
    }
}

using Tracks = std::vector<std::vector<Track>>;  // resource -> cell

// Follows every resource through the frame; with `batches` set, records the
// barriers (one batch per scheduled pass, plus the final one).
Tracks run(const Graph& graph, const CompiledPlan& plan, Tracks tracks, std::vector<BarrierBatch>* batches,
           BarrierBatch* final_batch) {
    const auto& decls = graph.resources();
    for (std::size_t position = 0; position < plan.passes.size(); ++position) {
        Requests requests;
        for (const auto& [key, access] : merged_accesses(graph, graph.passes()[plan.passes[position].pass])) {
            apply(decls[key.first], tracks[key.first][key.second], access,
                  batches ? &requests[key.first] : nullptr, key.second);
        }
        std::erase_if(requests, [](const auto& entry) { return entry.second.empty(); });
        if (batches) merge_into(graph, requests, (*batches)[position]);
    }
    Requests finals;
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (!plan.resources[r].used || !wants_final(decls[r])) continue;
        for (std::uint32_t cell = 0; cell < tracks[r].size(); ++cell) {
            apply(decls[r], tracks[r][cell], final_access(decls[r]), final_batch ? &finals[r] : nullptr, cell);
        }
    }
    std::erase_if(finals, [](const auto& entry) { return entry.second.empty(); });
    if (final_batch) merge_into(graph, finals, *final_batch);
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

// The state a subresource is left in, as the next user's source state.
ResourceState left_in(const Track& t) {
    if (!t.touched) return {};
    return {t.write_stages | t.read_stages, t.write_access, t.layout};
}

}  // namespace

void plan_barriers(const Graph& graph, CompiledPlan& plan) {
    const auto& decls = graph.resources();
    Tracks start(decls.size());
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        Track t;
        if (decls[r].tracked_across_executions()) t.from_tracked = true;
        else if (decls[r].imported()) t = imported_start(decls[r].initial);
        start[r].assign(detail::cell_count(decls[r]), t);
    }
    // First follow the frame once to learn the state each resource ends in.
    const Tracks end = run(graph, plan, start, nullptr, nullptr);

    // A transient's contents are discarded at its first use (UNDEFINED layout),
    // but the memory's previous user must be done with it: the previous
    // occupant of its block, or for the first occupant the last one of the
    // previous execution of this same graph.
    for (const MemoryBlock& block : plan.blocks) {
        for (std::size_t i = 0; i < block.resources.size(); ++i) {
            const std::uint32_t previous = block.resources[(i + block.resources.size() - 1) % block.resources.size()];
            if (decls[previous].tracked_across_executions()) continue;  // alone in its block, tracked
            Track t;
            for (const Track& cell : end[previous]) {
                t.write_stages |= cell.write_stages | cell.read_stages;
                t.write_access |= cell.write_access;
            }
            for (Track& cell : start[block.resources[i]]) cell = t;
        }
    }
    std::vector<BarrierBatch> batches(plan.passes.size());
    plan.final_barriers = {};
    const Tracks final_tracks = run(graph, plan, start, &batches, &plan.final_barriers);
    for (std::size_t i = 0; i < plan.passes.size(); ++i) plan.passes[i].before = std::move(batches[i]);
    for (std::uint32_t r = 0; r < decls.size(); ++r) {
        if (!decls[r].tracked_across_executions()) continue;
        plan.resources[r].end_states.clear();
        for (const Track& t : final_tracks[r]) plan.resources[r].end_states.push_back(left_in(t));
    }
}

}  // namespace xilight::graph
