// The eye as the trace pass sees it: one std430 block, filled on the CPU by engine/eye
// (eye::packEyeBlock) and read by glsl/trace.comp. Frames and signs are SPEC §2's: eye space has
// the lens centre O at the origin, looks down −Z, +X = the patient's right, +Y = up.
#ifndef EYESIM_SHARED_EYE_LAYOUT_H
#define EYESIM_SHARED_EYE_LAYOUT_H

#include "common.h"

#define ES_BINDING_EYE 8

#define ES_MAX_ZERNIKE 28      // ANSI j = 0..27 (up to 6th order)
#define ES_MAX_LCA_BANDS 8     // wavelength bands for longitudinal chromatic aberration

// Pupil samplers.
#define ES_SAMPLER_STRATIFIED 0u // area-uniform stratified disk, Cranley–Patterson rotated per frame (default)
#define ES_SAMPLER_PAPER 1u      // the paper's pattern: m diameters × n points + the centre (n·m + 1 rays)

ES_BEGIN_NAMESPACE

struct EyeBlock {
    vec4 focus;       // 16 bytes: F = A·I − R in eye space, diopters, column-major mat2 (F00, F10, F01, F11)
    vec4 lens;        // 32 bytes: spectacle lens power matrix in eye space (same order); zero when none worn
    vec4 pupil;       // 48 bytes: x = pupil radius (m), y = lens vertex distance (m, lens plane z = −y),
                      //           z = Stiles–Crawford ρ (1/mm², 0 = off), w = Zernike pupil radius (m)
    vec4 retina;      // 64 bytes: x, y = chief-ray slope step per pixel along image x (right) and image y (down):
                      //           x > 0, y < 0 (image up = eye +Y); z, w = chief-ray slope of the top-left
                      //           pixel's centre (es_chiefSlope in eye_rays.h)
    uvec4 sampling;   // 80 bytes: x = ES_SAMPLER_*, y = pupil samples per frame, z = rings n, w = diameters m
    uvec4 frame;      // 96 bytes: x = frame index, y = seed, z = Zernike term count, w = LCA band count
    vec4 lcaBands[ES_MAX_LCA_BANDS];   // x = chromatic refractive error (D, Rx sign: F_band = F − x·I),
                                       // yzw = the band's linear-RGB weight (weights of all bands sum to 1 per channel)
    vec4 zernike[ES_MAX_ZERNIKE / 4];  // ANSI Z80.28 coefficients c_j in µm, j = 4k + component
};

ES_END_NAMESPACE

#ifdef __cplusplus
static_assert(sizeof(eyesim::gpu::EyeBlock) == 96 + 16 * ES_MAX_LCA_BANDS + 16 * (ES_MAX_ZERNIKE / 4));
#endif

#endif
