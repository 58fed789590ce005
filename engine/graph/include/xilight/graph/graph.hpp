// Declaring a frame: resources, and passes that use them. A Graph is plain
// data; compile() turns it into a plan and ExecutableGraph runs it on Vulkan.
#pragma once

#include "xilight/graph/resources.hpp"
#include "xilight/graph/usage.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace xilight::graph {

enum class PassKind { graphics, compute, transfer };

// Load and store operations of an attachment, declared with its use.
struct AttachmentOps {
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE;
    VkClearValue clear{};

    static AttachmentOps clear_color(float r, float g, float b, float a);
    static AttachmentOps clear_depth(float depth);
    static AttachmentOps keep();  // load the previous contents
};

class PassContext;
using RecordFn = std::function<void(const PassContext&)>;

// One declared use of a resource by a pass.
struct Use {
    bool is_image = true;
    std::uint32_t resource = invalid_index;
    std::uint32_t version = 0;  // the version read (for writes: the one overwritten)
    std::uint32_t produces = invalid_index;  // writes: the version this use makes
    Usage usage = Usage::sampled_fragment;
    AttachmentOps ops;  // attachments only
    bool reads_previous() const;  // does the use depend on the old contents?
};

struct PassDecl {
    std::string name;
    PassKind kind = PassKind::graphics;
    std::vector<Use> uses;
    bool side_effects = false;  // never culled (e.g. writes a host-visible buffer it does not declare)
    RecordFn record;
};

struct ResourceDecl {
    bool is_image = true;
    ImageDesc image;
    BufferDesc buffer;
    bool imported = false;
    VkImage external_image = VK_NULL_HANDLE;
    VkImageView external_view = VK_NULL_HANDLE;
    VkBuffer external_buffer = VK_NULL_HANDLE;
    ResourceState initial;  // imported only
    ResourceState final;    // imported: as given; exported: state_after(export usage)
    bool exported = false;
    Usage export_usage = Usage::transfer_src;  // exported only: who reads it after the graph
    std::uint32_t versions = 1;  // versions made so far (version 0 is the initial contents)

    const std::string& name() const { return is_image ? image.name : buffer.name; }
};

class Graph;

// Handed to a pass's setup function; every use goes through it.
class PassBuilder {
public:
    // Attachments of a graphics pass.
    ImageHandle color_attachment(ImageHandle image, AttachmentOps ops = {});
    ImageHandle depth_attachment(ImageHandle image, AttachmentOps ops = AttachmentOps::clear_depth(1.0f));
    void depth_read(ImageHandle image);  // depth test against it without writing

    // Any other use. A use whose usage writes returns the new version.
    void read(ImageHandle image, Usage usage);
    ImageHandle write(ImageHandle image, Usage usage);
    void read(BufferHandle buffer, Usage usage);
    BufferHandle write(BufferHandle buffer, Usage usage);

    void set_side_effects();  // keep the pass even if nothing reads its results

private:
    friend class Graph;
    PassBuilder(Graph& graph, PassDecl& pass) : graph_(graph), pass_(pass) {}
    template <typename Handle>
    Handle use(Handle handle, bool is_image, Usage usage, AttachmentOps ops);
    ImageHandle use_image(ImageHandle image, Usage usage, AttachmentOps ops);
    BufferHandle use_buffer(BufferHandle buffer, Usage usage);
    Graph& graph_;
    PassDecl& pass_;
};

class Graph {
public:
    ImageHandle create_image(const ImageDesc& desc);
    BufferHandle create_buffer(const BufferDesc& desc);
    ImageHandle import_image(const ImportedImage& image);
    BufferHandle import_buffer(const ImportedBuffer& buffer);

    // Keep a resource alive after execution and leave it ready for `usage`
    // (e.g. transfer_src for a readback, sampled_fragment for the next frame).
    void export_image(ImageHandle image, Usage usage);
    void export_buffer(BufferHandle buffer, Usage usage);

    // setup declares the pass's uses; record is called when the compiled
    // graph is recorded into a command buffer.
    void add_pass(std::string name, PassKind kind, const std::function<void(PassBuilder&)>& setup,
                  RecordFn record);

    const std::vector<ResourceDecl>& resources() const { return resources_; }
    const std::vector<PassDecl>& passes() const { return passes_; }

    // Everything that decides the compiled plan (descriptions, passes, uses),
    // but not the callbacks or imported handles: when it changes, recompile.
    std::string signature() const;

private:
    friend class PassBuilder;
    std::uint32_t add_resource(ResourceDecl decl);
    std::vector<ResourceDecl> resources_;
    std::vector<PassDecl> passes_;
};

// What a pass's record callback can see.
class PassContext {
public:
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    const PassDecl* pass = nullptr;
    VkExtent2D render_extent{0, 0};  // graphics passes: the attachments' extent

    VkImage image(ImageHandle handle) const;
    VkImageView view(ImageHandle handle) const;
    VkBuffer buffer(BufferHandle handle) const;

    // Filled by the executor: physical handles indexed like Graph::resources().
    const std::vector<VkImage>* images = nullptr;
    const std::vector<VkImageView>* views = nullptr;
    const std::vector<VkBuffer>* buffers = nullptr;
};

}  // namespace xilight::graph
