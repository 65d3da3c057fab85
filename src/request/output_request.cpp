#include "request/output_request.h"

#include <cmath>
#include <string>

#include "io/image_writer.h"
#include "request/numbers.h"
#include "util/error_text.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

struct Formats {
  bool exr = false, png = false, npy = false, ktx2 = false;
};

Formats formatsOf(const std::vector<std::string>& outputs) {
  Formats out;
  for (const std::string& path : outputs) {
    switch (io::formatFromPath(path).value_or(io::ImageFormat::npy)) {
      case io::ImageFormat::exr:
        out.exr = true;
        break;
      case io::ImageFormat::png:
        out.png = true;
        break;
      case io::ImageFormat::npy:
        out.npy = true;
        break;
      case io::ImageFormat::ktx2:
        out.ktx2 = true;
        break;
    }
  }
  return out;
}

Error notForOutputs(std::string_view name, const std::string& applies) {
  return usageError(field(name) + ": applies to " + applies + ", and no " + field("output") +
                    " is one");
}

Result<std::pair<double, double>> parseRange(const std::string& text) {
  const auto bad = [&] {
    return usageError(field("range") + " " + quoteToken(text) +
                      ": expected auto or MIN,MAX with MIN < MAX");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) return bad();
  auto low = parseNumber(text.substr(0, comma), "range");
  auto high = parseNumber(text.substr(comma + 1), "range");
  if (!low || !high || !(*high > *low)) return bad();
  return std::pair{*low, *high};
}

Result<std::pair<int, int>> parseAtlas(const std::string& text, int depth) {
  const std::size_t x = text.find('x');
  auto columns = parseInteger(text.substr(0, x), "atlas", 1, kMaxRenderSide);
  auto rows = x == std::string::npos ? Result<std::int64_t>(usageError(""))
                                     : parseInteger(text.substr(x + 1), "atlas", 1, kMaxRenderSide);
  if (!columns || !rows) {
    return usageError(field("atlas") + " " + quoteToken(text) +
                      ": expected CxR, columns and rows of slices, each 1 to " +
                      std::to_string(kMaxRenderSide));
  }
  if (*columns * *rows < depth) {
    return usageError(field("atlas") + " " + text + ": " + std::to_string(*columns * *rows) +
                      " tiles cannot hold " + std::to_string(depth) + " slices");
  }
  return std::pair{static_cast<int>(*columns), static_cast<int>(*rows)};
}

Status readNormalMap(const Fields& fields, const Variant& variant, const Plane& plane,
                     OutputOptions& out) {
  if (!fields.given("normal-map")) {
    if (fields.given("normal-convention")) {
      return usageError(field("normal-convention") + ": needs " + field("normal-map"));
    }
    return okStatus();
  }
  const std::string text = fields.text("normal-map");
  auto strength = parseNumber(text, "normal-map");
  if (!strength || !(*strength > 0.0) || *strength > 1000.0) {
    return usageError(field("normal-map") + " " + quoteToken(text) +
                      ": must be greater than 0 and at most 1000");
  }
  if (variant.dim < 2) {
    return usageError(field("normal-map") + ": a 1D variant has no surface (give " + field("dim") +
                      " 2 to 4)");
  }
  if (variant.shaping.pattern != Pattern::none) {
    return usageError(field("normal-map") + ": " + field("pattern") +
                      " gives a colour, which has no height");
  }
  if (plane.depth > 1) {
    return usageError(field("normal-map") + ": a volume has no surface; give " + field("size") +
                      " WxH");
  }
  out.normalStrength = *strength;
  const std::string convention = fields.text("normal-convention");
  if (convention == "opengl") {
    out.normalConvention = NormalConvention::opengl;
  } else if (convention == "directx") {
    out.normalConvention = NormalConvention::directx;
  } else {
    return usageError(field("normal-convention") + " " + quoteToken(convention) +
                      ": must be opengl or directx");
  }
  return okStatus();
}

// --range applies only where integer codes hold the values themselves.
Status checkRange(const Fields& fields, const Variant& variant, const Formats& formats,
                  const OutputOptions& out) {
  const bool integerKtx2 = formats.ktx2 && out.bitDepth != 0;
  if (!formats.png && !integerKtx2) {
    return notForOutputs("range",
                         "integer outputs (.png, or .ktx2 with " + field("bit-depth") + ")");
  }
  if (rendersColour(variant)) {
    return usageError(field("range") + ": " + field("pattern") +
                      " gives a colour in [0, 1], which integer outputs write as sRGB");
  }
  if (out.normalStrength > 0) {
    return usageError(field("range") +
                      ": a normal map's components lie in [-1, 1] and are "
                      "written as n * 0.5 + 0.5");
  }
  if (formats.png && variant.shaping.derivatives) {
    return usageError(field("range") + ": the PNG of a " + field("derivatives") +
                      " render is the lit preview of the surface, in [0, 1]");
  }
  (void)fields;
  return okStatus();
}

}  // namespace

std::string_view normalConventionName(NormalConvention convention) {
  return convention == NormalConvention::opengl ? "opengl" : "directx";
}

bool rendersColour(const Variant& variant) { return variant.shaping.pattern != Pattern::none; }

Result<OutputOptions> outputOptionsFromFields(const Fields& fields, const Variant& variant,
                                              const Plane& plane,
                                              const std::vector<std::string>& outputs) {
  OutputOptions out;
  const Formats formats = formatsOf(outputs);
  if (fields.given("exr-compression")) {
    auto compression = findNamed(io::exrCompressions(), fields.text("exr-compression"),
                                 "exr-compression", "EXR compression");
    if (!compression) return compression.error();
    if (!formats.exr) return notForOutputs("exr-compression", "EXR outputs (.exr)");
    out.compression = (*compression)->value;
  }
  if (fields.given("half")) {
    if (!formats.exr && !formats.ktx2) {
      return notForOutputs("half", "EXR (half channels) and KTX2 (R16_SFLOAT) outputs");
    }
    out.half = true;
  }
  if (fields.given("bit-depth")) {
    const std::string text = fields.text("bit-depth");
    if (text != "8" && text != "16") {
      return usageError(field("bit-depth") + " " + quoteToken(text) + ": must be 8 or 16");
    }
    if (!formats.png && !formats.ktx2) {
      return notForOutputs("bit-depth", "PNG and KTX2 outputs");
    }
    out.bitDepth = text == "8" ? 8 : 16;
    if (formats.ktx2 && out.half) {
      return usageError(field("half") + "/" + field("bit-depth") +
                        ": both choose the KTX2 texel format (R16_SFLOAT or UNORM); give one");
    }
    if (formats.ktx2 && rendersColour(variant) && out.bitDepth == 16) {
      return usageError(field("bit-depth") + " 16: KTX2 colour is 8-bit sRGB " +
                        "(R8G8B8A8_SRGB) or float; give 8, or leave " + field("bit-depth") +
                        " out");
    }
  }
  NG_TRY(readNormalMap(fields, variant, plane, out));
  if (fields.given("range")) {
    NG_TRY(checkRange(fields, variant, formats, out));
    if (fields.text("range") == "auto") {
      out.rangeAuto = true;
    } else {
      auto range = parseRange(fields.text("range"));
      if (!range) return range.error();
      out.range = *range;
    }
  }
  if (fields.given("atlas")) {
    if (plane.depth <= 1) {
      return usageError(field("atlas") + ": lays out a volume's slices, and " + field("size") +
                        " asks for one plane (give WxHxD)");
    }
    if (!formats.exr && !formats.png) return notForOutputs("atlas", "volumes as EXR or PNG");
    auto atlas = parseAtlas(fields.text("atlas"), plane.depth);
    if (!atlas) return atlas.error();
    out.atlasColumns = atlas->first;
    out.atlasRows = atlas->second;
  }
  const int channels = outputChannels(variant.shaping, variant.dim);
  if (formats.ktx2 && out.normalStrength == 0 && channels > 4) {
    return usageError(field("derivatives") + ": a 4D variant's value and gradient are " +
                      std::to_string(channels) + " channels, and a KTX2 texel holds at most 4");
  }
  return out;
}

}  // namespace noisegen
