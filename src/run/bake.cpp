#include "run/bake.h"

#include "gen/library_form.h"

#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <nlohmann/json.hpp>

#include "gen/generate.h"
#include "gen/library_form.h"
#include "io/atomic_file.h"
#include "io/exr_file_stream.h"
#include "io/read_file.h"
#include "request/bake_request.h"
#include "variant/registry.h"
#include "vk/context.h"
#include "vk/image.h"

namespace noisegen {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kVariantAttribute = "noisegenVariant";
constexpr const char* kDensityAttribute = "noisegenTexelsPerUnit";
constexpr const char* kLayoutAttribute = "noisegenTableLayout";

Imf::PixelType pixelType(TextureFormat format) {
  return format == TextureFormat::float16 ? Imf::HALF : Imf::FLOAT;
}

int componentBytes(TextureFormat format) { return format == TextureFormat::float16 ? 2 : 4; }

// Slices of the named channels over the bake buffer layout (rows of pitch()
// texels, `channels` components each).
Imf::FrameBuffer frameBuffer(const LookupDesc& desc, char* base) {
  Imf::FrameBuffer frame;
  const std::size_t xStride = std::size_t(desc.bytesPerTexel());
  const std::size_t yStride = xStride * std::size_t(desc.pitch());
  for (std::size_t c = 0; c < desc.named.size(); ++c) {
    frame.insert(desc.named[c].name,
                 Imf::Slice(pixelType(desc.format),
                            base + c * std::size_t(componentBytes(desc.format)), xStride, yStride));
  }
  return frame;
}

// The index of the first word holding a NaN or infinity (float32: one value
// per word; float16: two), or -1. Rendering such a texture gives NaN pixels.
std::size_t firstNonFinite(const LookupData& data) {
  const bool half = data.desc.format == TextureFormat::float16;
  for (std::size_t i = 0; i < data.words.size(); ++i) {
    const std::uint32_t w = data.words[i];
    const bool bad = half ? ((w & 0x7c00u) == 0x7c00u || (w & 0x7c000000u) == 0x7c000000u)
                          : (w & 0x7f800000u) == 0x7f800000u;
    if (bad) return i;
  }
  return std::size_t(-1);
}

}  // namespace

std::filesystem::path sidecarPath(const std::filesystem::path& exr) {
  std::filesystem::path out = exr;
  out.replace_extension(".json");
  return out;
}

std::string bakeSidecar(const Variant& variant, const SplitOptions& options,
                        const std::vector<LookupData>& data) {
  Json out;
  out["noisegen_version"] = NOISEGEN_VERSION;
  out["variant"] = canonicalName(variant);
  out["split"] = std::string(info(variant.split).name);
  out["dim"] = variant.dim;
  out["period"] = info(variant.hash).period;
  // The tables of split table are indexed, not sampled per lattice unit.
  out["texels_per_unit"] =
      variant.split == Split::table ? Json(nullptr) : Json(options.texelsPerUnit);
  out["format"] = std::string(textureFormatName(options.format));
  out["texture_reads_per_evaluation"] = textureReadsPerSample(variant, options.tableLayout);
  // A pre-baked fractal sum (docs/splits.md "Pre-baked octaves"): the
  // octaves the one texture read stands for.
  const Variant contents = bakedContents(variant);
  if (contents.shaping.fractal != Fractal::none) {
    out["prebaked_fractal"] = {{"fractal", std::string(fractalName(contents.shaping.fractal))},
                               {"octaves", contents.shaping.octaves},
                               {"lacunarity", contents.shaping.lacunarity},
                               {"gain", contents.shaping.gain}};
  }
  if (variant.split == Split::table)
    out["table_layout"] = std::string(tableLayoutName(options.tableLayout));
  out["seed_dependent"] = variant.split != Split::factorized;
  out["library_glsl"] = "noisegen emit --spec " + canonicalName(variant) + " --as library";
  GlslOptions shader;
  GlslOptions library;
  library.form = ShaderForm::library;
  Json textures = Json::array();
  for (std::size_t i = 0; i < data.size(); ++i) {
    const LookupDesc& desc = data[i].desc;
    Json texture;
    texture["name"] = desc.name;
    texture["exr_part"] = i;
    texture["width"] = desc.width;
    texture["height"] = desc.height;
    texture["vk_format"] = vk::formatName(desc.vkFormat());
    texture["bytes"] = desc.imageBytes();
    // The library form's binding is where it declares the texture
    // (gen/library_form.h: from 0, after the tables when it reads them).
    int libraryBinding = lookupBinding(library) + int(i);
    for (const LibraryResource& resource : libraryResources(variant, library)) {
      if (resource.name == desc.name) libraryBinding = resource.binding;
    }
    texture["binding"] = {
        {"set", 0}, {"shader", lookupBinding(shader) + int(i)}, {"library", libraryBinding}};
    Json channels = Json::array();
    // Generic importers (engines, DCC tools) read EXR channels R, G, B, A:
    // the named channels in that order are the texture's components, which
    // `oiiotool lut.exr --subimage NAME --ch R=zconst,G=zgrad -o ...` renames
    // (docs/splits.md "Baking for an engine").
    Json rgba = Json::object();
    for (std::size_t c = 0; c < desc.named.size(); ++c) {
      const LookupChannel& channel = desc.named[c];
      const std::string component(1, "RGBA"[c]);
      channels.push_back(
          {{"name", channel.name}, {"component", component}, {"meaning", channel.meaning}});
      rgba[component] = channel.name;
    }
    texture["rgba"] = rgba;
    if (desc.channels > int(desc.named.size())) {
      channels.push_back(
          {{"name", "(padding)"},
           {"meaning", "the format's remaining channel(s), 0, not stored in the EXR"}});
    }
    texture["channels"] = channels;
    const char* filter = desc.linear ? "linear" : "nearest";
    texture["sampler"] = {{"mag_filter", filter},
                          {"min_filter", filter},
                          {"mipmaps", "none: one level, lod 0"},
                          {"address_mode_u", "repeat"},
                          {"address_mode_v", "repeat"},
                          {"normalized_coordinates", true}};
    texture["texel_centers"] =
        desc.linear
            ? "texel (i, j) holds the value at lattice point (i / k, j / k); a point p (reduced "
              "mod the "
              "period P) samples at (p * k + 0.5) / (P * k)"
            : "read with texelFetch at (i & 255, j & 255), lod 0: no filtering, no coordinates";
    textures.push_back(texture);
  }
  out["textures"] = textures;
  return out.dump(2) + "\n";
}

Status writeBake(const std::filesystem::path& exr, const Variant& variant,
                 const SplitOptions& options, const std::vector<LookupData>& data) {
  if (data.empty())
    return usageError("variant " + canonicalName(variant) + " reads no lookup textures");
  // Both files or neither: the EXR and the sidecar that describes it.
  io::OutputTransaction transaction;
  auto sidecar = io::AtomicFile::create(sidecarPath(exr));
  if (!sidecar) return sidecar.error();
  NG_TRY(sidecar->write(bakeSidecar(variant, options, data)));
  auto file = io::AtomicFile::create(exr);
  if (!file) return file.error();
  if (!file->seekable()) {
    return usageError(field("output") + " '" + exr.string() +
                      "': EXR is written with seeks, which a FIFO or terminal cannot take");
  }
  {
    io::ExrFileStream stream(file->stream(), exr.string());
    try {
      std::vector<Imf::Header> headers;
      const LookupDesc& first = data.front().desc;
      for (const LookupData& lookup : data) {
        const LookupDesc& desc = lookup.desc;
        // Fixed attributes only: equal input gives equal bytes.
        Imf::Header header(desc.width, desc.height);
        header.displayWindow() = Imath::Box2i({0, 0}, {first.width - 1, first.height - 1});
        header.compression() = Imf::NO_COMPRESSION;
        header.setName(desc.name);
        header.setType(Imf::SCANLINEIMAGE);
        header.insert(kVariantAttribute, Imf::StringAttribute(canonicalName(variant)));
        header.insert(kDensityAttribute, Imf::IntAttribute(options.texelsPerUnit));
        header.insert(kLayoutAttribute,
                      Imf::StringAttribute(std::string(tableLayoutName(options.tableLayout))));
        for (const LookupChannel& channel : desc.named) {
          header.channels().insert(channel.name, Imf::Channel(pixelType(desc.format)));
        }
        headers.push_back(header);
      }
      Imf::MultiPartOutputFile output(stream, headers.data(), int(headers.size()));
      for (std::size_t i = 0; i < data.size(); ++i) {
        Imf::OutputPart part(output, int(i));
        auto* base = reinterpret_cast<char*>(const_cast<std::uint32_t*>(data[i].words.data()));
        part.setFrameBuffer(frameBuffer(data[i].desc, base));
        part.writePixels(data[i].desc.height);
      }
    } catch (const std::exception& e) {
      return runtimeError("cannot write '" + exr.string() + "': " + e.what());
    }
    if (stream.error() != 0) {
      return runtimeError("cannot write '" + exr.string() + "': " + std::strerror(stream.error()));
    }
  }
  NG_TRY(file->commit());
  NG_TRY(sidecar->commit());
  return transaction.publish();
}

Result<std::vector<LookupDesc>> bakeToFile(const BakeRequest& request) {
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  auto baked = bakeLookups(**context, request.variant, request.split);
  if (!baked) return baked.error();
  NG_TRY(writeBake(request.output, request.variant, request.split, *baked));
  std::vector<LookupDesc> out;
  for (const LookupData& data : *baked) out.push_back(data.desc);
  return out;
}

Result<BakedFile> readBake(const std::filesystem::path& exr, const Variant& variant) {
  const std::string where = field("lookup") + " '" + exr.string() + "'";
  BakedFile out;
  NG_TRY(io::checkInputFile(exr, kMaxLookupFileBytes, "lookup"));
  try {
    Imf::MultiPartInputFile input(exr.c_str());
    if (input.parts() < 1) return usageError(where + ": no parts");
    const Imf::Header& first = input.header(0);
    const auto* variantName = first.findTypedAttribute<Imf::StringAttribute>(kVariantAttribute);
    const auto* density = first.findTypedAttribute<Imf::IntAttribute>(kDensityAttribute);
    if (variantName == nullptr || density == nullptr) {
      return usageError(where + ": not written by noisegen bake (no " + kVariantAttribute +
                        " attribute)");
    }
    out.variant = variantName->value();
    auto baked = parseVariant(out.variant);
    if (!baked) return usageError(where + ": names an unknown variant '" + out.variant + "'");
    if (!(bakedContents(*baked) == bakedContents(variant))) {
      return usageError(where + ": holds the textures of " + out.variant + ", not of " +
                        canonicalName(variant));
    }
    const bool half = first.channels().begin() != first.channels().end() &&
                      first.channels().begin().channel().type == Imf::HALF;
    out.options.texelsPerUnit = density->value();
    out.options.format = half ? TextureFormat::float16 : TextureFormat::float32;
    if (const auto* layout = first.findTypedAttribute<Imf::StringAttribute>(kLayoutAttribute)) {
      const auto found = findNamed(tableLayouts(), layout->value(), "lookup", "table layout");
      if (!found) return usageError(where + ": unknown table layout '" + layout->value() + "'");
      out.options.tableLayout = (*found)->value;
    }
    auto descs = lookupsFor(variant, out.options);
    if (!descs) return usageError(where + ": " + descs.error().message);
    if (std::size_t(input.parts()) != descs->size()) {
      return usageError(where + ": " + std::to_string(input.parts()) + " parts, expected " +
                        std::to_string(descs->size()));
    }
    for (std::size_t i = 0; i < descs->size(); ++i) {
      const LookupDesc& desc = (*descs)[i];
      const Imf::Header& header = input.header(int(i));
      const Imath::Box2i window = header.dataWindow();
      if (header.name() != desc.name || window.min.x != 0 || window.min.y != 0 ||
          window.max.x != desc.width - 1 || window.max.y != desc.height - 1) {
        return usageError(where + ": part " + std::to_string(i) + " is not the " +
                          std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                          " texture '" + desc.name + "'");
      }
      for (const LookupChannel& channel : desc.named) {
        const Imf::Channel* found = header.channels().findChannel(channel.name);
        if (found == nullptr || found->type != pixelType(desc.format)) {
          return usageError(where + ": texture '" + desc.name + "' lacks channel '" + channel.name +
                            "' as " + std::string(textureFormatName(desc.format)));
        }
      }
      LookupData data;
      data.desc = desc;
      data.words.assign(desc.bufferBytes() / 4, 0u);
      Imf::InputPart part(input, int(i));
      part.setFrameBuffer(frameBuffer(desc, reinterpret_cast<char*>(data.words.data())));
      part.readPixels(0, desc.height - 1);
      if (const std::size_t at = firstNonFinite(data); at != std::size_t(-1)) {
        return usageError(where + ": texture '" + desc.name + "' holds a NaN or infinite texel" +
                          " (word " + std::to_string(at) + "); it would render NaN");
      }
      out.lookups.push_back(std::move(data));
    }
  } catch (const std::exception& e) {
    return runtimeError("cannot read '" + exr.string() + "': " + e.what());
  }
  return out;
}

}  // namespace noisegen
