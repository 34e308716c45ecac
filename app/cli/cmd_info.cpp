// `eyesim info [--backend B] [--json]`: which GL backend eyesim gets here, the driver, and the
// limits that bound scene and image size.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "gl/context.h"

namespace eyesim::cli {
namespace {

void registerInfo(CLI::App& app) {
    struct Options {
        std::string backend = "auto";
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("info", "Show the GL backend, driver and the limits that bound scene and image size");
    cmd->add_option("--backend", options->backend, "auto|egl-device|egl-surfaceless|osmesa")->capture_default_str();
    cmd->add_flag("--json", options->json, "Print one JSON object");
    cmd->callback([options] {
        const gl::Backend requested = gl::parseBackend(options->backend);
        std::string note;
        auto context = gl::createHeadlessContext(requested, &note);
        const gl::ContextInfo info = gl::queryContextInfo(*context);
        if (options->json) {
            nlohmann::json j = {
                {"backend", info.backend},
                {"backend_note", note},
                {"gl_vendor", info.vendor},
                {"gl_renderer", info.renderer},
                {"gl_version", info.version},
                {"glsl_version", info.glslVersion},
                {"max_shader_storage_block_bytes", info.maxShaderStorageBlockSize},
                {"max_texture_size", info.maxTextureSize},
                {"max_array_texture_layers", info.maxArrayTextureLayers},
                {"max_compute_work_group_invocations", info.maxComputeWorkGroupInvocations},
                {"max_compute_work_group_count",
                 {info.maxComputeWorkGroupCount[0], info.maxComputeWorkGroupCount[1], info.maxComputeWorkGroupCount[2]}},
                {"max_compute_shared_memory_bytes", info.maxComputeSharedMemorySize},
                {"max_viewport_dims", {info.maxViewportDims[0], info.maxViewportDims[1]}},
            };
            std::printf("%s\n", j.dump(2).c_str());
            return;
        }
        std::printf("backend           %s%s%s\n", info.backend.c_str(), note.empty() ? "" : "  — ", note.c_str());
        std::printf("GL vendor         %s\n", info.vendor.c_str());
        std::printf("GL renderer       %s\n", info.renderer.c_str());
        std::printf("GL version        %s (GLSL %s)\n", info.version.c_str(), info.glslVersion.c_str());
        std::printf("max SSBO size     %lld bytes (%.0f MiB): bounds each per-attribute scene buffer\n",
                    info.maxShaderStorageBlockSize, static_cast<double>(info.maxShaderStorageBlockSize) / (1024.0 * 1024.0));
        std::printf("max texture size  %d px, %d array layers: bounds image width/height and textures\n",
                    info.maxTextureSize, info.maxArrayTextureLayers);
        std::printf("max viewport      %d × %d px\n", info.maxViewportDims[0], info.maxViewportDims[1]);
        std::printf("compute           %d invocations/group, groups %d × %d × %d, %d bytes shared\n",
                    info.maxComputeWorkGroupInvocations, info.maxComputeWorkGroupCount[0],
                    info.maxComputeWorkGroupCount[1], info.maxComputeWorkGroupCount[2],
                    info.maxComputeSharedMemorySize);
    });
}

} // namespace
EYESIM_COMMAND(90, registerInfo);
} // namespace eyesim::cli
