// A render's output files: for each -o, what its samples become (the raw
// channels, the PNG's preview, a normal map), its encoding (EXR
// compression and half floats, integer codes and their range, sRGB for
// colour) and what it records about itself (variant, range, layout, normal
// convention), as docs/cli.md states; and the writers themselves, a
// volume's atlas included.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/image_writer.h"
#include "request/render_request.h"
#include "util/result.h"

namespace noisegen {

// What an output stores of each sample.
enum class OutputKind {
  raw,      // every channel (EXR, NPY, KTX2; PNG of plain noise and fractals)
  preview,  // the PNG preview of a shaped sample (run/preview.h): a colour or a lit bump
  normal,   // a tangent-space normal map, RGB = n * 0.5 + 0.5
};

struct OutputFile {
  std::string path;
  OutputKind kind = OutputKind::raw;
  io::ImageDesc desc;    // the volume or plane, with encoding and attributes
  int atlasColumns = 0;  // EXR and PNG of a volume
  int atlasRows = 0;
  // The integer range comes from the rendered minimum and maximum.
  bool rangeAuto = false;
  bool integerCodes = false;  // PNG, KTX2 with a bit depth
};

// The files of `request`, in -o order; ranges still unknown for rangeAuto.
std::vector<OutputFile> describeOutputs(const RenderRequest& request);

// The samples an output of `kind` gets from a band of rendered samples.
std::vector<float> outputSamples(const RenderRequest& request, OutputKind kind,
                                 std::span<const float> samples);

// Sets the range of an auto-ranged output (and records it in its attributes).
void setRange(OutputFile& file, double low, double high);

// The writer of a file: an atlas for a volume as EXR or PNG.
Result<std::unique_ptr<io::ImageWriter>> openOutput(const OutputFile& file);

}  // namespace noisegen
