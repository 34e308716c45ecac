// The renderer's GPU interface, declared once for C++ (engine/render/renderer.cpp) and GLSL
// (glsl/trace.comp, gbuffer.*, colour.frag, shading.glsl, glare_*.comp): every binding point, image and texture
// unit, uniform location, trace mode, work-group size and limit that both sides must agree on.
// The scene's own bindings are in scene_layout.h (storage 0–7, texture units 0, 4–12), the eye's
// in eye_layout.h (storage 8), the colour pass's block in colour.h (uniform 9) and the ray
// caster's in ray_layout.h (texture unit 13, image unit 0); docs/design.md ("The GPU interface")
// lists them all.
#ifndef EYESIM_SHARED_PASS_LAYOUT_H
#define EYESIM_SHARED_PASS_LAYOUT_H

#include "colour.h"
#include "common.h"
#include "eye_layout.h"
#include "scene_layout.h"

// ---------------------------------------------------------------------------------------------
// Buffers and units

// Uniform buffer: the exact sRGB decode of every 8-bit code (std140 vec4[64]), shading.glsl.
#define ES_BINDING_SRGB_TABLE 10
// Shader storage buffer: one uint, the rays trace.comp has cast (eye, shadow and secondary rays)
// since the renderer cleared it; added to only while ES_TRACE_LOC_COUNT_RAYS is 1 (bench).
#define ES_BINDING_RAY_COUNTER 12

// Texture units (the scene's array is ES_TEXTURE_UNIT_SCENE = 0, its texel views 4 and 5).
#define ES_TEXTURE_UNIT_COLOUR_SOURCE 1 // colour.frag: the accumulation image it displays
#define ES_TEXTURE_UNIT_SCENE_UNORM 2   // the scene's texture array viewed as plain RGBA8 (exact decode)

// Image units of trace.comp.
#define ES_IMAGE_UNIT_ACCUMULATION 0 // rgba32f (Σ w·L, Σ w), read-write
#define ES_IMAGE_UNIT_GBUFFER_IDS 1  // rg32ui (triangle + 1, material), read-only

// ---------------------------------------------------------------------------------------------
// trace.comp

// Modes (uniform at ES_TRACE_LOC_MODE).
#define ES_TRACE_LENS 0u    // every pixel × pupil samples [range): the patient's view
#define ES_TRACE_PINHOLE 1u // the chief ray through O only: the sharp reference view

// Work groups are ES_TRACE_GROUP_SIZE² pixels; a dispatch covers a run of groups in row-major
// order over the image (ES_TRACE_LOC_GROUP_RANGE), so a frame can be cut into slices of any size.
#define ES_TRACE_GROUP_SIZE 8

// Uniform locations.
#define ES_TRACE_LOC_GROUP_FIRST 0  // uint: index of this dispatch's first work group
#define ES_TRACE_LOC_IMAGE_SIZE 1   // ivec2: the retina grid, pixels
#define ES_TRACE_LOC_SAMPLE_RANGE 2 // uvec2: pupil samples [x, y) of this frame
#define ES_TRACE_LOC_MAX_DEPTH 3    // uint: Whitted bounces after the primary hit
#define ES_TRACE_LOC_MODE 4         // uint: ES_TRACE_*
#define ES_TRACE_LOC_EYE_TO_WORLD 5 // mat4: the eye's pose
#define ES_TRACE_LOC_COUNT_RAYS 9   // uint: 1 = add each invocation's ray count to ES_BINDING_RAY_COUNTER (the mat4 takes 5–8)

// Whitted ray tree: pending rays of one pixel sample are visited depth first; every level adds at
// most one net entry (pop one, push reflection + refraction), so depth D needs D + 1 entries.
#define ES_WHITTED_STACK 16
#define ES_MAX_WHITTED_DEPTH 12
#if ES_MAX_WHITTED_DEPTH + 1 > ES_WHITTED_STACK
#error "ES_MAX_WHITTED_DEPTH needs ES_MAX_WHITTED_DEPTH + 1 entries of the Whitted stack"
#endif

// ---------------------------------------------------------------------------------------------
// glare_pack.comp, glare_fft.comp, glare_multiply.comp, glare_composite.comp (GlarePass): the
// image's illuminance per pixel convolved with the glare spread function through 2-D FFTs on a
// zero-padded grid of powers of two, then added to the image.

// Image units, all rgba32f.
#define ES_IMAGE_UNIT_GLARE_ACCUMULATION 2 // a view's accumulation image (Σ w·L, Σ w), read-only
#define ES_IMAGE_UNIT_GLARE_FROM 3         // an FFT step's input; the veil, for the composite
#define ES_IMAGE_UNIT_GLARE_TO 4           // a step's output (the multiply works on it in place)
#define ES_IMAGE_UNIT_GLARE_KERNEL 5       // the kernel's spectrum (real: .x), read-only

// Storage buffer: twiddle factors exp(−2πi·m/N) for m < N/2 (vec2), N the longer FFT side.
#define ES_BINDING_GLARE_TWIDDLES 11

// Work groups are ES_GLARE_GROUP_SIZE² invocations (2-D dispatches).
#define ES_GLARE_GROUP_SIZE 8

// Uniform locations; each glare shader declares the ones it reads.
#define ES_GLARE_LOC_IMAGE_SIZE 0      // ivec2: the retina grid, pixels
#define ES_GLARE_LOC_FFT_SIZE 1        // ivec2: the padded FFT grid
#define ES_GLARE_LOC_RETINA 2          // vec4: EyeBlock.retina
#define ES_GLARE_LOC_SPAN 3            // uint: butterfly span p = 2^stage of one FFT step
#define ES_GLARE_LOC_AXIS 4            // uint: 0 = along rows (x), 1 = along columns (y)
#define ES_GLARE_LOC_DIRECTION 5       // float: −1 forward transform, +1 inverse
#define ES_GLARE_LOC_TWIDDLE_STRIDE 6  // uint: twiddle-table entries per step of k (N / 2p)
#define ES_GLARE_LOC_CORE_WEIGHT 7     // float: light left in the traced image, 1 − scattered fraction
#define ES_GLARE_LOC_INVERSE_SCALE 8   // float: 1 / (FFT width × height), the inverse transform's scale

// ---------------------------------------------------------------------------------------------
// gbuffer.vert / gbuffer.frag

#define ES_GBUFFER_LOC_WORLD_TO_CLIP 0 // mat4
#define ES_GBUFFER_LOC_EYE_ORIGIN 1    // vec3: O in world space

// ---------------------------------------------------------------------------------------------
// Checks: storage bindings are distinct, uniform-buffer bindings are distinct.
#if ES_BINDING_SRGB_TABLE == ES_BINDING_COLOUR
#error "the sRGB table and the colour block share a uniform-buffer binding"
#endif
#if ES_BINDING_EYE <= ES_BINDING_SCENE_GLOBALS
#error "the eye block's storage binding overlaps the scene's (0–7)"
#endif
#if ES_BINDING_RAY_COUNTER <= ES_BINDING_EYE || ES_BINDING_RAY_COUNTER == ES_BINDING_GLARE_TWIDDLES
#error "the ray counter's storage binding overlaps the scene's, the eye's or the glare pass's"
#endif
#if ES_BINDING_GLARE_TWIDDLES == ES_BINDING_EYE || ES_BINDING_GLARE_TWIDDLES <= ES_BINDING_SCENE_GLOBALS
#error "the glare twiddle table's storage binding overlaps the scene's or the eye's"
#endif
#if ES_IMAGE_UNIT_GLARE_ACCUMULATION <= ES_IMAGE_UNIT_GBUFFER_IDS || ES_IMAGE_UNIT_GLARE_FROM == ES_IMAGE_UNIT_GLARE_TO || \
    ES_IMAGE_UNIT_GLARE_KERNEL == ES_IMAGE_UNIT_GLARE_TO || ES_IMAGE_UNIT_GLARE_ACCUMULATION == ES_IMAGE_UNIT_GLARE_FROM
#error "two image units of the trace or glare passes coincide"
#endif
#if ES_TEXTURE_UNIT_COLOUR_SOURCE == ES_TEXTURE_UNIT_SCENE || ES_TEXTURE_UNIT_SCENE_UNORM == ES_TEXTURE_UNIT_SCENE || \
    ES_TEXTURE_UNIT_SCENE_UNORM == ES_TEXTURE_UNIT_BVH_NODES || ES_TEXTURE_UNIT_SCENE_UNORM == ES_TEXTURE_UNIT_TRI_VERTS || \
    ES_TEXTURE_UNIT_COLOUR_SOURCE == ES_TEXTURE_UNIT_SCENE_UNORM
#error "two samplers share a texture unit"
#endif
#if ES_TEXTURE_UNIT_COLOUR_SOURCE >= ES_TEXTURE_UNIT_BVH_NODES || ES_TEXTURE_UNIT_SCENE_UNORM >= ES_TEXTURE_UNIT_BVH_NODES || \
    ES_TEXTURE_UNIT_TRI_NORMALS <= ES_TEXTURE_UNIT_BVH_WIDE_NODES
#error "the scene's texel views (units 4-12) overlap a pass's sampler"
#endif

#endif
