// The A/B harness behind docs/performance.md's attempt tables: shader variants of
// glsl/raycast.comp (RayCasterSettings::defines) against Embree 3's rtcIntersect1 and coherent
// rtcIntersect16 on the same rays, in one process, interleaved (one warm-up each, then rounds of
// every variant and both Embree modes), medians; plus the agreement of each variant's hits with
// Embree (bench/hit_agreement.h) and a check that the BVH build is the same on every run.
//
//   LP_NUM_THREADS=2 trace_variants ab TRIANGLES SIDE ROUNDS "" "ES_FOO=1" "ES_FOO=1,ES_BAR=2" ...
//       lens rays SIDE² × 17 into the bench scene of TRIANGLES; a variant is a comma list of
//       NAME=VALUE defines ("" = the default shader)
//   trace_variants pinhole TRIANGLES SIDE ROUNDS VARIANTS...   the same with pinhole rays
//   trace_variants determinism TRIANGLES BUILDS                 BVH bytes of repeated builds
//   trace_variants frame TRIANGLES SIDE SAMPLES ROUNDS [VARIANT...]
//       the bench's Whitted frame (depth 2) of SIDE² × SAMPLES eye rays against the default
//       shader's lens rays (SIDE² × 17) into the same scene, interleaved: frame ms, every ray the
//       frame cast, its Mrays/s and that rate ÷ the lens-ray rate (issue 12's shading overhead);
//       with VARIANTs (define lists for trace.comp, as above), one frame of each per round and
//       whether each variant's image equals the first's
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "bench/embree_reference.h"
#include "bench/hit_agreement.h"
#include "bench/ray_caster.h"
#include "bench/ray_sets.h"
#include "bench/trace_benchmark.h"
#include "gl/context.h"
#include "render/gpu_scene.h"
#include "render/gpu_scene_buffers.h"
#include "render/render_programs.h"
#include "render/renderer.h"

namespace {

using namespace eyesim;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

std::uint64_t fnv(const void* data, std::size_t bytes, std::uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

gl::Defines parseDefines(const std::string& text) {
    gl::Defines defines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(start, end - start);
        const std::size_t eq = item.find('=');
        if (!item.empty()) defines.emplace_back(item.substr(0, eq), eq == std::string::npos ? "1" : item.substr(eq + 1));
        start = end + 1;
    }
    return defines;
}

int determinism(std::size_t triangles, int builds) {
    const scene::Scene source = bench::makeBenchScene(triangles, 1);
    std::uint64_t first = 0;
    int differ = 0;
    for (int i = 0; i < builds; ++i) {
        const render::GpuScene s = render::buildGpuScene(source);
        std::uint64_t h = fnv(s.bvh.nodes.data(), s.bvh.nodes.size() * sizeof(gpu::BvhNode));
        h = fnv(s.bvh.triVerts.data(), s.bvh.triVerts.size() * sizeof(gpu::TriVerts), h);
        std::printf("build %d: %zu nodes, hash %016llx, %.0f ms\n", i, s.bvh.nodes.size(), static_cast<unsigned long long>(h),
                    s.bvh.stats.buildMs);
        if (i == 0) first = h;
        else if (h != first) ++differ;
    }
    std::printf("%d of %d builds differ from the first\n", differ, builds - 1);
    return differ == 0 ? 0 : 1;
}

int ab(bool lens, std::size_t triangles, int side, int rounds, const std::vector<std::string>& variants) {
    auto context = gl::createHeadlessContext(gl::Backend::Auto);
    const render::GpuScene scene = render::buildGpuScene(bench::makeBenchScene(triangles, 1));
    const render::GpuSceneBuffers buffers(scene, "bench");
    const bench::EmbreeReference embree(scene.bvh);
    const int threads = bench::defaultBenchThreads();
    const bench::RetinaGrid grid{side, side, 40.0};
    const std::vector<gpu::Ray> rays = lens ? bench::makeLensRays(grid, {}) : bench::makePinholeRays(grid);
    std::vector<bvh::Ray> cpuRays;
    for (const gpu::Ray& r : rays) cpuRays.push_back(bvh::Ray{r.origin, r.direction, r.tMin, r.tMax});
    std::vector<bvh::Hit> e1(rays.size()), e16(rays.size());
    auto timeEmbree = [&](bench::EmbreeMode mode, std::vector<bvh::Hit>& out) {
        const auto start = Clock::now();
        embree.intersect(cpuRays, out, mode, threads);
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    std::vector<std::unique_ptr<bench::RayCaster>> casters;
    for (const std::string& v : variants) {
        bench::RayCasterSettings settings;
        settings.defines = parseDefines(v);
        casters.push_back(std::make_unique<bench::RayCaster>(settings));
        casters.back()->setRays(rays);
    }
    timeEmbree(bench::EmbreeMode::Single, e1);
    timeEmbree(bench::EmbreeMode::Packet16Coherent, e16);
    for (std::size_t k = 0; k < casters.size(); ++k) {
        casters[k]->cast(buffers, bench::RayQuery::Closest);
        std::vector<bvh::Hit> hits;
        for (const gpu::RayHit& h : casters[k]->hits()) hits.push_back(bvh::Hit{h.t, h.triangle, h.u, h.v, h.triangle != ES_INVALID_INDEX});
        const bench::HitComparison c = bench::compareHitSets(scene.bvh, hits, e1, cpuRays);
        std::printf("variant \"%s\": vs rtcIntersect1 %s%s\n", variants[k].c_str(), bench::summarise(c).c_str(),
                    c.withinSpec() ? "" : " OUTSIDE");
        int shown = 0;
        for (const std::string& line : bench::describeDisagreements(c, cpuRays, "GL", "Embree"))
            if (shown++ < 8) std::printf("  %s\n", line.c_str());
    }
    std::vector<std::vector<double>> glRuns(casters.size());
    std::vector<double> e1Runs, e16Runs;
    for (int r = 0; r < rounds; ++r) {
        for (std::size_t k = 0; k < casters.size(); ++k) glRuns[k].push_back(casters[k]->cast(buffers, bench::RayQuery::Closest));
        e1Runs.push_back(timeEmbree(bench::EmbreeMode::Single, e1));
        e16Runs.push_back(timeEmbree(bench::EmbreeMode::Packet16Coherent, e16));
    }
    const double n = static_cast<double>(rays.size()) * 1e-6;
    const double r1 = n / median(e1Runs), r16 = n / median(e16Runs);
    std::printf("%zu %s rays, %zu triangles, %d threads: Embree1 %.3f Mrays/s, Embree16c %.3f\n", rays.size(),
                lens ? "lens" : "pinhole", scene.bvh.triVerts.size(), threads, r1, r16);
    for (std::size_t k = 0; k < casters.size(); ++k) {
        const double g = n / median(glRuns[k]);
        std::printf("  %-50s %.3f Mrays/s  GL/E1 %.3f  GL/E16c %.3f\n", ("\"" + variants[k] + "\"").c_str(), g, g / r1, g / r16);
    }
    return 0;
}

int frame(std::size_t triangles, int side, int samples, int rounds, std::vector<std::string> variants) {
    if (variants.empty()) variants.emplace_back();
    auto context = gl::createHeadlessContext(gl::Backend::Auto);
    const scene::Scene source = bench::makeBenchScene(triangles, 1);
    const render::GpuScene scene = render::buildGpuScene(source);
    const auto buffers = std::make_shared<const render::GpuSceneBuffers>(scene, "bench");
    const bench::RetinaGrid grid{side, side, 40.0};
    bench::RayCaster caster(bench::RayCasterSettings{});
    caster.setRays(bench::makeLensRays(grid, {}));
    const double lensRays = static_cast<double>(side) * side * bench::LensRaySettings{}.samplesPerPixel;
    // The frame's shadow rays, as far as a list can hold them: from the first hit of every lens
    // ray (Embree's), to each of the scene's lights above the surface, offset as the shader does.
    std::vector<gpu::Ray> shadowRays;
    {
        const std::vector<gpu::Ray> eyeRays = bench::eyeToWorld(bench::makeLensRays(grid, {}), source.eye);
        const bench::EmbreeReference embree(scene.bvh);
        for (const gpu::Ray& r : eyeRays) {
            const bvh::Hit h = embree.intersect1(bvh::Ray{r.origin, r.direction, r.tMin, r.tMax});
            if (!h.hit) continue;
            const gpu::TriVerts& t = scene.bvh.triVerts[h.triangle];
            const glm::vec3 p = r.origin + h.t * r.direction;
            glm::vec3 n = glm::normalize(glm::cross(glm::vec3(t.v1) - glm::vec3(t.v0), glm::vec3(t.v2) - glm::vec3(t.v0)));
            if (glm::dot(n, r.direction) > 0.0f) n = -n;
            const float offset = 2e-5f * std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1.0f});
            for (const scene::Light& light : source.lights) {
                const bool directional = light.kind == scene::LightKind::Directional;
                const glm::vec3 toLight = directional ? -glm::normalize(light.direction) : light.position - p;
                const float distance = directional ? 3.0e38f : glm::length(toLight);
                if (glm::dot(n, toLight) <= 0.0f || distance <= 0.0f) continue;
                shadowRays.push_back(gpu::Ray{p + n * offset, 0.0f, glm::normalize(toLight), distance - 2.0f * offset});
            }
        }
    }
    bench::RayCaster shadowCaster(bench::RayCasterSettings{});
    shadowCaster.setRays(shadowRays);
    // One renderer per trace.comp variant, on the same uploaded scene.
    std::vector<std::unique_ptr<render::Renderer>> renderers;
    for (const std::string& v : variants) {
        const auto programs = std::make_shared<const render::RenderPrograms>(parseDefines(v));
        renderers.push_back(std::make_unique<render::Renderer>(
            buffers, programs, source.eye,
            render::RendererSettings{.widthPx = side, .heightPx = side, .maxDepth = 2, .countRays = true}));
        renderers.back()->setEye(bench::frameBenchEye(grid, samples));
    }
    auto timeFrame = [&](render::Renderer& renderer) {
        renderer.reset();
        const auto start = Clock::now();
        renderer.renderFrame();
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    caster.cast(*buffers, bench::RayQuery::Closest);
    for (auto& r : renderers) timeFrame(*r);
    std::vector<std::vector<double>> frameRuns(renderers.size());
    std::vector<double> lensRuns, shadowRuns;
    for (int r = 0; r < rounds; ++r) {
        for (std::size_t v = 0; v < renderers.size(); ++v) frameRuns[v].push_back(timeFrame(*renderers[v]));
        lensRuns.push_back(caster.cast(*buffers, bench::RayQuery::Closest));
        shadowRuns.push_back(shadowCaster.cast(*buffers, bench::RayQuery::Any));
    }
    const double lensRate = lensRays / median(lensRuns) * 1e-6;
    const double shadowRate = static_cast<double>(shadowRays.size()) / median(shadowRuns) * 1e-6;
    std::printf("%zu triangles, %dx%dx%d frames; lens rays %.3f Mrays/s; %zu shadow rays of the lens rays' hits (any hit) "
                "%.3f Mrays/s\n",
                scene.bvh.triVerts.size(), side, side, samples, lensRate, shadowRays.size(), shadowRate);
    const std::vector<float> reference = renderers[0]->readRadiance();
    for (std::size_t v = 0; v < renderers.size(); ++v) {
        render::Renderer& renderer = *renderers[v];
        const double frameS = median(frameRuns[v]);
        const double frameRate = static_cast<double>(renderer.raysCast()) / frameS * 1e-6;
        const std::vector<float> image = renderer.readRadiance();
        double maxRelative = 0.0; // largest |a − b| / max(|a|, |b|) over the channels
        std::size_t differing = 0;
        for (std::size_t i = 0; i < image.size() && image.size() == reference.size(); ++i) {
            if (image[i] == reference[i]) continue;
            ++differing;
            const double scale = std::max(std::abs(static_cast<double>(image[i])), std::abs(static_cast<double>(reference[i])));
            maxRelative = std::max(maxRelative, std::abs(static_cast<double>(image[i]) - reference[i]) / scale);
        }
        char comparison[160] = "";
        if (v > 0 && differing == 0) std::snprintf(comparison, sizeof comparison, ", image identical");
        if (v > 0 && differing > 0)
            std::snprintf(comparison, sizeof comparison, ", image DIFFERS in %zu of %zu channels (at most %.2g relative)",
                          differing, image.size(), maxRelative);
        std::printf("  %-40s frame %.0f ms, %llu rays (%lld eye rays), %.3f Mrays/s, frame / lens %.3f%s\n",
                    ("\"" + variants[v] + "\"").c_str(), frameS * 1e3, static_cast<unsigned long long>(renderer.raysCast()),
                    static_cast<long long>(renderer.raysPerFrame()), frameRate, frameRate / lensRate, comparison);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const std::string mode = argc > 1 ? argv[1] : "";
        if (mode == "determinism" && argc == 4) return determinism(std::strtoull(argv[2], nullptr, 10), std::atoi(argv[3]));
        if ((mode == "ab" || mode == "pinhole") && argc >= 6) {
            std::vector<std::string> variants(argv + 5, argv + argc);
            return ab(mode == "ab", std::strtoull(argv[2], nullptr, 10), std::atoi(argv[3]), std::atoi(argv[4]), variants);
        }
        if (mode == "frame" && argc >= 6)
            return frame(std::strtoull(argv[2], nullptr, 10), std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]),
                         std::vector<std::string>(argv + 6, argv + argc));
        std::fprintf(stderr, "usage: trace_variants ab|pinhole TRIANGLES SIDE ROUNDS VARIANT... | determinism TRIANGLES BUILDS"
                             " | frame TRIANGLES SIDE SAMPLES ROUNDS [VARIANT...]\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "trace_variants: %s\n", e.what());
        return 1;
    }
}
