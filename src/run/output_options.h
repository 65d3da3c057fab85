// How a render's samples become files (docs/cli.md "Encodings"): EXR
// compression and half floats, PNG and KTX2 integer codes and their range,
// normal maps, and a volume's atlas. Read once by request/output_request.h,
// applied by run/output_files.h.
#pragma once

#include <optional>
#include <string_view>

#include "io/image_writer.h"

namespace noisegen {

enum class NormalConvention {
  opengl,   // +Y: green points up the image (Blender, Godot, Unity, Substance "OpenGL")
  directx,  // -Y: green points down the image (Unreal, 3ds Max, Substance "DirectX")
};

std::string_view normalConventionName(NormalConvention convention);

struct OutputOptions {
  io::ExrCompression compression = io::ExrCompression::none;
  bool half = false;
  // 8 or 16 for PNG and KTX2 outputs; 0 when not given (PNG 8, KTX2 float).
  int bitDepth = 0;
  // Integer codes: MIN,MAX given, or auto (the rendered minimum and maximum);
  // neither: -1,1 (0,1 for turbulence and ridged).
  std::optional<std::pair<double, double>> range;
  bool rangeAuto = false;
  // A normal map of the height strength * value; 0 for none.
  double normalStrength = 0;
  NormalConvention normalConvention = NormalConvention::opengl;
  // A volume as EXR or PNG: columns x rows of slices; 0 for 1 x depth.
  int atlasColumns = 0;
  int atlasRows = 0;
};

}  // namespace noisegen
