// The panel through Dear ImGui 1.86's backends. Its Vulkan backend draws inside a render pass (1.86 has no
// dynamic rendering): one pass that loads the picture, which every frame leaves ready to be sampled, and
// leaves it so again for the swapchain's copy.
#include "view_panel.hpp"

#include "texgraph/error.hpp"
#include "texgraph/tone_map.hpp"
#include "texgraph/view_analysis.hpp"
#include "texgraph/view_frame.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <array>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

namespace texview {
namespace {

void checkResult(VkResult result) {
    if (result != VK_SUCCESS)
        throw texgraph::Error("texgraph-view --window: the panel's Vulkan call failed (" +
                              vk::to_string(static_cast<vk::Result>(result)) + ")");
}

constexpr const char* kKeys = "drag: orbit   right/middle drag: pan   scroll: zoom\n"
                              "d / D: debug view   s: pbr or classic   t / T: tone curve\n"
                              "= / -: exposure by half a stop   c: the file's cameras   r: reset\n"
                              "[ / ]: turn the environment   v: material variant\n"
                              "Space: play or pause   Tab: this panel\n"
                              "F12: screenshot   Escape or q: close";

// A combo over names, -1 allowed as `none` (shown first) where given.
bool namedCombo(const char* label, int* value, const std::vector<std::string>& names, const char* none) {
    const auto current = *value >= 0 && *value < static_cast<int>(names.size())
                             ? names[static_cast<std::size_t>(*value)].c_str()
                             : (none ? none : "");
    bool changed = false;
    if (ImGui::BeginCombo(label, current)) {
        if (none && ImGui::Selectable(none, *value < 0)) *value = -1, changed = true;
        for (int i = 0; i < static_cast<int>(names.size()); ++i)
            if (ImGui::Selectable(names[static_cast<std::size_t>(i)].c_str(), *value == i))
                *value = i, changed = true;
        ImGui::EndCombo();
    }
    return changed;
}

} // namespace

ViewPanel::ViewPanel(GLFWwindow* window, const texgraph::Context& context,
                     const texgraph::RenderTarget& picture)
    : context_(&context) {
    const vk::DescriptorPoolSize fonts{.type = vk::DescriptorType::eCombinedImageSampler,
                                       .descriptorCount = 4};
    pool_ = vk::raii::DescriptorPool(
        context.device(),
        vk::DescriptorPoolCreateInfo{.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                     .maxSets = 4,
                                     .poolSizeCount = 1,
                                     .pPoolSizes = &fonts});
    const vk::AttachmentDescription color{.format = picture.colorFormat(),
                                          .samples = vk::SampleCountFlagBits::e1,
                                          .loadOp = vk::AttachmentLoadOp::eLoad,
                                          .storeOp = vk::AttachmentStoreOp::eStore,
                                          .stencilLoadOp = vk::AttachmentLoadOp::eDontCare,
                                          .stencilStoreOp = vk::AttachmentStoreOp::eDontCare,
                                          .initialLayout = vk::ImageLayout::eShaderReadOnlyOptimal,
                                          .finalLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::AttachmentReference reference{.attachment = 0,
                                            .layout = vk::ImageLayout::eColorAttachmentOptimal};
    const vk::SubpassDescription subpass{.pipelineBindPoint = vk::PipelineBindPoint::eGraphics,
                                         .colorAttachmentCount = 1,
                                         .pColorAttachments = &reference};
    using Stage = vk::PipelineStageFlagBits;
    using Access = vk::AccessFlagBits;
    const std::array dependencies{
        vk::SubpassDependency{.srcSubpass = VK_SUBPASS_EXTERNAL,
                              .dstSubpass = 0,
                              .srcStageMask = Stage::eColorAttachmentOutput | Stage::eFragmentShader,
                              .dstStageMask = Stage::eColorAttachmentOutput,
                              .srcAccessMask = Access::eColorAttachmentWrite,
                              .dstAccessMask = Access::eColorAttachmentRead | Access::eColorAttachmentWrite},
        vk::SubpassDependency{.srcSubpass = 0,
                              .dstSubpass = VK_SUBPASS_EXTERNAL,
                              .srcStageMask = Stage::eColorAttachmentOutput,
                              .dstStageMask = Stage::eTransfer | Stage::eFragmentShader,
                              .srcAccessMask = Access::eColorAttachmentWrite,
                              .dstAccessMask = Access::eTransferRead | Access::eShaderRead}};
    renderPass_ = vk::raii::RenderPass(context.device(),
                                       vk::RenderPassCreateInfo{.attachmentCount = 1,
                                                                .pAttachments = &color,
                                                                .subpassCount = 1,
                                                                .pSubpasses = &subpass,
                                                                .dependencyCount = dependencies.size(),
                                                                .pDependencies = dependencies.data()});
    for (const texgraph::ViewDebug view : texgraph::kViewDebugViews)
        views_.emplace_back(texgraph::viewDebugName(view));
    for (const texgraph::ToneMapperInfo& curve : texgraph::toneMappers())
        curves_.emplace_back(curve.title);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini written next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window, true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = *context.instance();
    info.PhysicalDevice = *context.physicalDevice();
    info.Device = *context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = *context.queue();
    info.DescriptorPool = *pool_;
    info.MinImageCount = 2;
    info.ImageCount = 2;
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkResult;
    ImGui_ImplVulkan_Init(&info, *renderPass_);
    context.submitAndWait(
        [](const vk::raii::CommandBuffer& cmd) { ImGui_ImplVulkan_CreateFontsTexture(*cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

ViewPanel::~ViewPanel() {
    context_->device().waitIdle();
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ViewPanel::describe(const texgraph::ViewScene& scene) {
    title_ = scene.path.filename().string() + ": " + std::to_string(scene.primitives.size()) +
             " primitives, " + std::to_string(scene.materials.size()) + " materials, " +
             std::to_string(scene.images.size()) + " images";
    explained_ =
        texgraph::explainViewAnalysis(scene, texgraph::analyseViewScene(scene, texgraph::ViewShading::Pbr));
    tree_.assign(scene.nodes.size(), {});
    roots_.clear();
    unplaced_.clear();
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        const texgraph::ViewNode& node = scene.nodes[n];
        tree_[n].label = (node.name.empty() ? "node" : node.name) + " (node " + std::to_string(n) + ")" +
                         (node.camera >= 0 ? ", camera " + std::to_string(node.camera) : "");
        if (node.parent >= 0 && node.parent < static_cast<int>(scene.nodes.size()))
            tree_[static_cast<std::size_t>(node.parent)].children.push_back(static_cast<int>(n));
        else
            roots_.push_back(static_cast<int>(n));
    }
    for (const texgraph::ViewPrimitive& primitive : scene.primitives) {
        const texgraph::ViewMaterial& material = scene.materialOf(primitive);
        std::string line =
            "primitive: material " +
            (primitive.material < 0 ? std::string("(glTF's default)")
                                    : std::to_string(primitive.material) + " \"" + material.name + "\"") +
            ", " + std::string(texgraph::alphaModeName(material.alphaMode)) +
            (material.unlit ? ", unlit" : "") + (material.ior ? ", ior" : "");
        for (const std::string& missing : material.notImplemented)
            line += "\n  " + missing;
        if (primitive.node >= 0 && primitive.node < static_cast<int>(tree_.size()))
            tree_[static_cast<std::size_t>(primitive.node)].primitives.push_back(line);
        else
            unplaced_.push_back(line);
    }
    cameras_.clear();
    for (std::size_t c = 0; c < scene.cameras.size(); ++c)
        cameras_.push_back(std::to_string(c) + " " + scene.cameras[c].name);
    variants_ = scene.materialVariants;
}

void ViewPanel::buildTree(int index) const {
    const TreeNode& node = tree_[static_cast<std::size_t>(index)];
    const bool leaf = node.children.empty() && node.primitives.empty();
    ImGui::PushID(index);
    if (ImGui::TreeNodeEx(node.label.c_str(), leaf ? ImGuiTreeNodeFlags_Leaf : 0)) {
        for (const std::string& primitive : node.primitives)
            ImGui::BulletText("%s", primitive.c_str());
        for (const int child : node.children)
            buildTree(child);
        ImGui::TreePop();
    }
    ImGui::PopID();
}

bool ViewPanel::ownsPointer(double x, double y) const {
    const bool over = x >= left_ && x < right_ && y >= top_ && y < bottom_;
    return over || ImGui::IsAnyItemActive();
}

bool ViewPanel::build(const PanelControls& controls, const PanelStatus& status) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    bool changed = false;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    // 330 x 340 at most: what does not fit scrolls (the window's corner stays the picture's).
    ImGui::SetNextWindowSize(ImVec2(330, std::min(340.0f, ImGui::GetIO().DisplaySize.y - 16.0f)),
                             ImGuiCond_FirstUseEver);
    ImGui::Begin("texgraph-view");
    ImGui::TextWrapped("%s", title_.c_str());
    ImGui::Text("frame %.1f ms", status.frameMilliseconds);
    if (!status.message.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", status.message.c_str());
    ImGui::Separator();
    changed |= namedCombo("debug view", controls.debug, views_, nullptr);
    int shading = *controls.classic ? 1 : 0;
    changed |= ImGui::RadioButton("pbr", &shading, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("classic", &shading, 1);
    *controls.classic = shading == 1;
    changed |= namedCombo("tone curve", controls.toneMapper, curves_, nullptr);
    changed |= ImGui::SliderFloat("exposure", controls.exposureStops, -8.0f, 8.0f, "%+.1f stops");
    changed |= namedCombo("camera", controls.camera, cameras_, "orbit");
    if (!variants_.empty())
        changed |= namedCombo("variant", controls.variant, variants_, "the file's materials");
    if (*controls.animated) changed |= ImGui::Checkbox("play the animations", controls.playing);
    ImGui::TextWrapped("environment: %s", status.environment.c_str());
    changed |= ImGui::SliderFloat("turn", controls.environmentYaw, -180.0f, 180.0f, "%+.0f degrees");
    changed |= ImGui::SliderFloat("intensity", controls.environmentStops, -8.0f, 8.0f, "%+.1f stops");
    if (ImGui::CollapsingHeader("scene tree")) {
        ImGui::BeginChild("tree", ImVec2(0, 220), true, ImGuiWindowFlags_HorizontalScrollbar);
        for (const int root : roots_)
            buildTree(root);
        for (const std::string& primitive : unplaced_)
            ImGui::BulletText("%s", primitive.c_str());
        ImGui::EndChild();
    }
    if (ImGui::CollapsingHeader("scene (--explain)")) {
        ImGui::BeginChild("explained", ImVec2(0, 220), true, ImGuiWindowFlags_HorizontalScrollbar);
        ImGui::TextUnformatted(explained_.c_str());
        ImGui::EndChild();
    }
    if (ImGui::CollapsingHeader("keys")) ImGui::TextUnformatted(kKeys);
    const ImVec2 position = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    left_ = position.x, top_ = position.y, right_ = position.x + size.x, bottom_ = position.y + size.y;
    ImGui::End();
    ImGui::Render();
    return changed;
}

void ViewPanel::record(const vk::raii::CommandBuffer& cmd, const texgraph::RenderTarget& picture) {
    const vk::ImageView view = *picture.sampledView();
    const vk::Extent2D extent{picture.desc().width, picture.desc().height};
    if (framebufferView_ != view || !*framebuffer_) {
        framebuffer_ =
            vk::raii::Framebuffer(context_->device(), vk::FramebufferCreateInfo{.renderPass = *renderPass_,
                                                                                .attachmentCount = 1,
                                                                                .pAttachments = &view,
                                                                                .width = extent.width,
                                                                                .height = extent.height,
                                                                                .layers = 1});
        framebufferView_ = view;
    }
    cmd.beginRenderPass(vk::RenderPassBeginInfo{.renderPass = *renderPass_,
                                                .framebuffer = *framebuffer_,
                                                .renderArea = {.offset = {0, 0}, .extent = extent}},
                        vk::SubpassContents::eInline);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), *cmd);
    cmd.endRenderPass();
}

} // namespace texview
