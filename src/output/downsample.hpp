#pragma once
// Filtering a supersampled render down to its output size.
#include "image/image.hpp"

namespace rotviz {

/// The largest supersampling factor: a k× render holds k² times the pixels (see docs/cli.md).
constexpr int kMaxSupersample = 4;

/// Box filter of k×k pixels in linear light with premultiplied alpha:
///   α = Σ αᵢ / k²,   c = srgb(Σ αᵢ lin(cᵢ) / Σ αᵢ)   (c = 0 where Σ αᵢ = 0),
/// with lin the sRGB decoding of IEC 61966-2-1 (c / 12.92 for c ≤ 0.04045, else
/// ((c + 0.055) / 1.055)^2.4) and srgb its inverse; each result rounded to the nearest level.
/// Straight alpha in and out, as PNGs hold it. Weighting by αᵢ (averaging premultiplied colour,
/// then un-premultiplying) keeps the colour of transparent pixels from leaking into edges; light,
/// not its encoding, is averaged, so an edge keeps its brightness (the MSAA resolve averages
/// encoded values). A uniform block keeps its exact value.
/// Precondition: 1 ≤ k and k divides in.width and in.height. `out` is resized (its memory is
/// reused when it has the size already; every pixel is written).
void downsample(const Image& in, int k, Image& out);

}  // namespace rotviz
