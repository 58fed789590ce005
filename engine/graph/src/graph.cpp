#include "xilight/graph/graph.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace xilight::graph {

AttachmentOps AttachmentOps::clear_color(float r, float g, float b, float a) {
    AttachmentOps ops;
    ops.clear.color = {{r, g, b, a}};
    return ops;
}

AttachmentOps AttachmentOps::clear_depth(float depth) {
    AttachmentOps ops;
    ops.clear.depthStencil = {depth, 0};
    return ops;
}

AttachmentOps AttachmentOps::keep() {
    AttachmentOps ops;
    ops.load = VK_ATTACHMENT_LOAD_OP_LOAD;
    return ops;
}

bool Use::reads_previous() const {
    const UsageInfo& info = usage_info(usage);
    if (!info.writes) return true;
    if (info.attachment) return ops.load == VK_ATTACHMENT_LOAD_OP_LOAD;
    return usage == Usage::storage_read_write_compute;
}

// Builder ------------------------------------------------------------------

// Records a use; a writing use makes the next version and returns its handle.
template <typename Handle>
Handle PassBuilder::use(Handle handle, bool is_image, Usage usage, AttachmentOps ops) {
    Use use{.is_image = is_image, .resource = handle.index, .version = handle.version, .usage = usage, .ops = ops};
    if (usage_info(usage).writes && handle.index < graph_.resources_.size()) {
        use.produces = graph_.resources_[handle.index].versions++;
        handle.version = use.produces;
    }
    pass_.uses.push_back(use);
    return handle;
}

ImageHandle PassBuilder::use_image(ImageHandle image, Usage usage, AttachmentOps ops) {
    return use(image, true, usage, ops);
}

BufferHandle PassBuilder::use_buffer(BufferHandle buffer, Usage usage) { return use(buffer, false, usage, {}); }

ImageHandle PassBuilder::color_attachment(ImageHandle image, AttachmentOps ops) {
    return use_image(image, Usage::color_attachment, ops);
}

ImageHandle PassBuilder::depth_attachment(ImageHandle image, AttachmentOps ops) {
    return use_image(image, Usage::depth_attachment, ops);
}

void PassBuilder::depth_read(ImageHandle image) {
    AttachmentOps ops = AttachmentOps::keep();
    ops.store = VK_ATTACHMENT_STORE_OP_NONE;  // read-only: nothing to store
    use_image(image, Usage::depth_read, ops);
}

void PassBuilder::read(ImageHandle image, Usage usage) { use_image(image, usage, {}); }

ImageHandle PassBuilder::write(ImageHandle image, Usage usage) { return use_image(image, usage, {}); }

void PassBuilder::read(BufferHandle buffer, Usage usage) { use_buffer(buffer, usage); }

BufferHandle PassBuilder::write(BufferHandle buffer, Usage usage) { return use_buffer(buffer, usage); }

void PassBuilder::set_side_effects() { pass_.side_effects = true; }

// Graph --------------------------------------------------------------------

std::uint32_t Graph::add_resource(ResourceDecl decl) {
    resources_.push_back(std::move(decl));
    return static_cast<std::uint32_t>(resources_.size() - 1);
}

ImageHandle Graph::create_image(const ImageDesc& desc) {
    ResourceDecl decl;
    decl.image = desc;
    return {add_resource(std::move(decl)), 0};
}

BufferHandle Graph::create_buffer(const BufferDesc& desc) {
    ResourceDecl decl;
    decl.is_image = false;
    decl.buffer = desc;
    return {add_resource(std::move(decl)), 0};
}

ImageHandle Graph::import_image(const ImportedImage& image) {
    ResourceDecl decl;
    decl.image = image.desc;
    decl.imported = true;
    decl.external_image = image.image;
    decl.external_view = image.view;
    decl.initial = image.initial;
    decl.final = image.final;
    return {add_resource(std::move(decl)), 0};
}

BufferHandle Graph::import_buffer(const ImportedBuffer& buffer) {
    ResourceDecl decl;
    decl.is_image = false;
    decl.buffer = buffer.desc;
    decl.imported = true;
    decl.external_buffer = buffer.buffer;
    decl.initial = buffer.initial;
    decl.final = buffer.final;
    return {add_resource(std::move(decl)), 0};
}

void Graph::export_image(ImageHandle image, Usage usage) {
    if (image.index >= resources_.size()) throw std::out_of_range("export_image: no such image");
    resources_[image.index].exported = true;
    resources_[image.index].export_usage = usage;
    resources_[image.index].final = state_after(usage);
}

void Graph::export_buffer(BufferHandle buffer, Usage usage) {
    if (buffer.index >= resources_.size()) throw std::out_of_range("export_buffer: no such buffer");
    resources_[buffer.index].exported = true;
    resources_[buffer.index].export_usage = usage;
    resources_[buffer.index].final = state_after(usage);
}

void Graph::add_pass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                     RecordFn record) {
    passes_.push_back({.name = std::move(name), .kind = kind, .record = std::move(record)});
    PassBuilder builder(*this, passes_.back());
    setup(builder);
}

std::string Graph::signature() const {
    std::ostringstream out;
    for (const ResourceDecl& r : resources_) {
        out << (r.is_image ? 'I' : 'B') << r.name() << ':' << r.image.format << ':' << r.image.extent.width
            << 'x' << r.image.extent.height << ':' << r.image.mip_levels << ':' << r.image.array_layers << ':'
            << r.image.samples << ':' << r.buffer.size << ':' << r.imported << r.exported << ':'
            << r.initial.layout << ':' << r.initial.stages << ':' << r.initial.access << ':' << r.final.layout << ':'
            << r.final.stages << ':' << r.final.access << ';';  // states decide the first and last barriers
    }
    for (const PassDecl& p : passes_) {
        out << 'P' << p.name << ':' << static_cast<int>(p.kind) << ':' << p.side_effects;
        for (const Use& u : p.uses) {
            out << '[' << u.is_image << u.resource << '.' << u.version << '>' << u.produces << ':'
                << static_cast<int>(u.usage) << ':' << u.ops.load << u.ops.store << ']';
        }
        out << ';';
    }
    return out.str();
}

// PassContext --------------------------------------------------------------

VkImage PassContext::image(ImageHandle handle) const { return images->at(handle.index); }
VkImageView PassContext::view(ImageHandle handle) const { return views->at(handle.index); }
VkBuffer PassContext::buffer(BufferHandle handle) const { return buffers->at(handle.index); }

}  // namespace xilight::graph
