#include "run/output_files.h"

#include <cmath>

#include "io/atlas_writer.h"
#include "io/ktx2_format.h"
#include "request/output_request.h"
#include "run/preview.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

std::string number(double value) { return messageNumber(value); }

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ",") + name;
  return out;
}

// The default range of integer codes: what the values of the kind span.
std::pair<double, double> defaultRange(const RenderRequest& request, OutputKind kind) {
  const Shaping& s = request.variant.shaping;
  if (kind == OutputKind::normal || rendersColour(request.variant)) return {0.0, 1.0};
  if (kind == OutputKind::preview) return {-1.0, 1.0};  // the lit bump
  if (s.fractal == Fractal::turbulence || s.fractal == Fractal::ridged) return {0.0, 1.0};
  // Cellular distances (F1, F2, F2 - F1) are non-negative, about 1 at most.
  const Variant& v = request.variant;
  if (v.family == Family::cellular && v.cellular.feature != Feature::cell) return {0.0, 1.0};
  return {-1.0, 1.0};
}

std::string layoutText(const RenderRequest& request, const OutputFile& file) {
  const Plane& plane = request.plane;
  const std::string slice = std::to_string(plane.width) + "x" + std::to_string(plane.height);
  const std::string steps = "slice k at z = origin.z + k * scale";
  if (plane.depth <= 1) return "plane " + slice + ", row 0 at the origin, +y down the image";
  const std::string volume = "volume " + slice + "x" + std::to_string(plane.depth) + ", ";
  if (io::formatFromPath(file.path) == io::ImageFormat::ktx2) {
    return volume + "a 3D texture, " + steps;
  }
  if (io::formatFromPath(file.path) == io::ImageFormat::npy) {
    return volume + "shape (depth, height, width[, channels]), " + steps;
  }
  const int columns = file.atlasColumns > 0 ? file.atlasColumns : 1;
  const int rows = file.atlasRows > 0 ? file.atlasRows : plane.depth;
  return volume + "an atlas of " + std::to_string(columns) + " columns x " + std::to_string(rows) +
         " rows of slices, slice k at column k % " + std::to_string(columns) + ", row k / " +
         std::to_string(columns) + " (left to right, top to bottom; unused tiles 0), " + steps;
}

}  // namespace

std::vector<OutputFile> describeOutputs(const RenderRequest& request) {
  const Variant& variant = request.variant;
  const OutputOptions& options = request.output;
  std::vector<OutputFile> out;
  for (const std::string& path : request.outputs) {
    OutputFile file;
    file.path = path;
    const io::ImageFormat format = io::formatFromPath(path).value_or(io::ImageFormat::npy);
    const bool png = format == io::ImageFormat::png;
    if (options.normalStrength > 0) {
      file.kind = OutputKind::normal;
    } else if (png && variant.shaping.derivatives) {
      file.kind = OutputKind::preview;  // the lit bump; a colour is written as it is
    }
    io::ImageDesc& desc = file.desc;
    desc.width = request.plane.width;
    desc.height = request.plane.height;
    desc.depth = request.plane.depth;
    if (file.kind == OutputKind::normal) {
      desc.channels = {"R", "G", "B"};
    } else if (file.kind == OutputKind::preview) {
      desc.channels = {"Y"};
    } else {
      desc.channels = channelNames(variant.shaping, variant.dim);
    }
    io::Encoding& e = desc.encoding;
    if (format == io::ImageFormat::exr) {
      e.compression = options.compression;
      e.half = options.half;
    }
    if (format == io::ImageFormat::ktx2) e.half = options.half;
    file.integerCodes = png || (format == io::ImageFormat::ktx2 && options.bitDepth != 0);
    if (file.integerCodes) {
      e.bitDepth = png && options.bitDepth == 0 ? 8 : options.bitDepth;
      auto [low, high] = options.range.value_or(defaultRange(request, file.kind));
      e.rangeMin = low;
      e.rangeMax = high;
      file.rangeAuto = options.rangeAuto;
      // A colour is written as sRGB: PNG at any depth, KTX2 as R8G8B8A8_SRGB.
      e.srgb = rendersColour(variant) && (png || e.bitDepth == 8);
    }
    if (request.plane.depth > 1 &&
        (format == io::ImageFormat::exr || format == io::ImageFormat::png)) {
      file.atlasColumns = options.atlasColumns > 0 ? options.atlasColumns : 1;
      file.atlasRows = options.atlasRows > 0 ? options.atlasRows : request.plane.depth;
    }
    auto& a = desc.attributes;
    a.emplace_back("noisegen.variant", canonicalName(variant));
    a.emplace_back("noisegen.channels", joined(desc.channels));
    const glm::dvec4 o = request.plane.origin;
    a.emplace_back("noisegen.plane", "origin " + number(o.x) + "," + number(o.y) + "," +
                                         number(o.z) + "," + number(o.w) + " scale " +
                                         number(request.plane.scale) + " lattice units per pixel");
    a.emplace_back("noisegen.layout", layoutText(request, file));
    if (file.kind == OutputKind::normal) {
      const bool gl = options.normalConvention == NormalConvention::opengl;
      a.emplace_back(
          "noisegen.normal",
          std::string("tangent space, ") +
              (gl ? "opengl (+Y: green up the image)" : "directx (-Y: green down the image)") +
              ", RGB = n * 0.5 + 0.5, height = " + number(options.normalStrength) +
              " * value (lattice units)");
    }
    if (rendersColour(variant) && file.kind != OutputKind::normal) {
      a.emplace_back("noisegen.colour", e.srgb ? "sRGB" : "linear, Rec. 709 primaries");
    }
    if (file.integerCodes && !file.rangeAuto) {
      a.emplace_back("noisegen.range", number(e.rangeMin) + "," + number(e.rangeMax));
    }
    out.push_back(std::move(file));
  }
  return out;
}

void setRange(OutputFile& file, double low, double high) {
  if (!(high > low)) high = low + 1.0;  // a constant image: any range holds it
  file.desc.encoding.rangeMin = low;
  file.desc.encoding.rangeMax = high;
  file.desc.attributes.emplace_back("noisegen.range", number(low) + "," + number(high) + " (auto)");
}

std::vector<float> outputSamples(const RenderRequest& request, OutputKind kind,
                                 std::span<const float> samples) {
  const Variant& variant = request.variant;
  if (kind == OutputKind::preview) return previewPixels(variant, samples);
  if (kind == OutputKind::raw) return {samples.begin(), samples.end()};
  // Normal map of the height h = strength * v: n = normalize(-dh/dx, +-dh/dy, 1).
  // Rows run down the image with +y, so OpenGL's +Y (up the image) is -y.
  const auto channels = static_cast<std::size_t>(outputChannels(variant.shaping, variant.dim));
  const double strength = request.output.normalStrength;
  const double ySign = request.output.normalConvention == NormalConvention::opengl ? 1.0 : -1.0;
  const std::size_t pixels = samples.size() / channels;
  std::vector<float> out(pixels * 3);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* sample = samples.data() + i * channels;
    const double nx = -strength * sample[1];
    const double ny = ySign * strength * sample[2];
    const double length = std::sqrt(nx * nx + ny * ny + 1.0);
    out[3 * i] = static_cast<float>(0.5 * nx / length + 0.5);
    out[3 * i + 1] = static_cast<float>(0.5 * ny / length + 0.5);
    out[3 * i + 2] = static_cast<float>(0.5 / length + 0.5);
  }
  return out;
}

Result<std::unique_ptr<io::ImageWriter>> openOutput(const OutputFile& file) {
  if (file.atlasColumns > 0) {
    return io::openAtlasWriter(file.path, file.desc, file.atlasColumns, file.atlasRows);
  }
  return io::openImageWriter(file.path, file.desc);
}

}  // namespace noisegen
