// Packs the colour-vision transform and display settings into the colour pass's GPU block
// (glsl/shared/colour.h, binding ES_BINDING_COLOUR).
#pragma once

#include "eye/colour_vision.h"
#include "glsl/shared/colour.h"

namespace eyesim::eye {

// exposure: linear multiplier applied after the CVD transform (finite, > 0; InputError naming
// "exposure" otherwise). toneMap: ES_TONEMAP_ACES instead of a plain clamp. linearOutput: skip the
// sRGB encode and the clamp (EXR output).
gpu::ColourBlock packColourBlock(const CvdTransform& transform, double exposure, bool toneMap,
                                 bool linearOutput = false);

} // namespace eyesim::eye
