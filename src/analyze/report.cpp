#include "analyze/report.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace noisegen::analyze {
namespace {

using nlohmann::ordered_json;

ordered_json optional(const std::optional<double>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

ordered_json periodJson(const PeriodEstimate& p) {
  return {{"period", optional(p.period)}, {"correlation", p.correlation}, {"max_lag", p.maxLag}};
}

ordered_json spectrumJson(const SpectrumSummary& s) {
  ordered_json peaks = ordered_json::array();
  for (const LatticePeak& peak : s.latticePeaks) {
    peaks.push_back({{"harmonic", peak.harmonic},
                     {"frequency", peak.frequency},
                     {"ratio", optional(peak.ratio)}});
  }
  ordered_json radial = ordered_json::array();
  for (const RadialBin& bin : s.radial) radial.push_back({bin.frequency, bin.power, bin.energy});
  return {{"total_power", s.totalPower},
          {"peak_frequency", optional(s.peakFrequency)},
          {"median_frequency", optional(s.medianFrequency)},
          {"octave_low", optional(s.octaveLow)},
          {"octave_fraction", optional(s.octaveFraction)},
          {"cutoff", s.cutoff},
          {"fraction_above_cutoff", optional(s.fractionAboveCutoff)},
          {"anisotropy", optional(s.anisotropy)},
          {"lattice_peaks", peaks},
          {"radial", radial}};
}

ordered_json valuesJson(const ValueStatistics& v) {
  return {{"count", v.count},
          {"mean", v.mean},
          {"variance", v.variance},
          {"min", v.min},
          {"max", v.max},
          {"near_extremes", v.nearExtremes},
          {"outside_unit", v.outsideUnit},
          {"histogram",
           {{"low", v.histogramRange.low},
            {"high", v.histogramRange.high},
            {"below", v.below},
            {"above", v.above},
            {"counts", v.histogram}}}};
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string shown(const std::optional<double>& value, const char* pattern = "%.4g") {
  return value ? format(pattern, *value) : std::string("-");
}

}  // namespace

std::string analysisJson(const Analysis& a) {
  ordered_json repetition{
      {"period_x", periodJson(a.periodX)},
      {"period_y", a.periodY ? periodJson(*a.periodY) : ordered_json(nullptr)},
      {"other_seed", a.otherSeed},
      {"seed_correlation",
       a.seedCorrelation.defined ? ordered_json(a.seedCorrelation.value) : ordered_json(nullptr)}};
  ordered_json out{
      {"variant", a.variant},
      {"device", a.device},
      {"sample",
       {{"width", a.sample.width},
        {"height", a.sample.height},
        {"slices", a.sample.slices},
        {"scale", a.sample.scale},
        {"origin", {a.sample.origin.x, a.sample.origin.y, a.sample.origin.z, a.sample.origin.w}},
        {"max_period", a.sample.maxPeriod}}},
      {"spectrum", spectrumJson(a.spectrum)},
      {"values", valuesJson(a.values)},
      {"lattice_lines",
       {{"rows", optional(a.latticeLines.rows)},
        {"columns", optional(a.latticeLines.columns)},
        {"crease_rows", optional(a.latticeLines.creaseRows)},
        {"crease_columns", optional(a.latticeLines.creaseColumns)}}},
      {"repetition", repetition}};
  return out.dump(2) + "\n";
}

std::string analysisTable(const Analysis& a) {
  const SpectrumSummary& s = a.spectrum;
  std::string out = "variant                 " + a.variant + "\n";
  out += "sample                  " + std::to_string(a.sample.width) + "x" +
         std::to_string(a.sample.height) + " x " + std::to_string(a.sample.slices) + " slices, " +
         format("%g", a.sample.scale) + " lattice units per pixel, " + a.device + "\n";
  out += "peak / median frequency " + shown(s.peakFrequency) + " / " + shown(s.medianFrequency) +
         " cycles per lattice unit\n";
  out += "energy above " + format("%-10g", s.cutoff) + " " + shown(s.fractionAboveCutoff) + "\n";
  out += "best octave             " + shown(s.octaveFraction) +
         " of the energy from f = " + shown(s.octaveLow) + "\n";
  out += "anisotropy (axes/diag)  " + shown(s.anisotropy) + "\n";
  std::string peaks;
  for (const LatticePeak& peak : s.latticePeaks) {
    peaks += (peaks.empty() ? "" : ", ") + std::string("f=") + std::to_string(peak.harmonic) +
             ": " + shown(peak.ratio);
  }
  out += "lattice peaks           " + (peaks.empty() ? std::string("-") : peaks) + "\n";
  out += "lattice rows / columns  " + shown(a.latticeLines.rows) + " / " +
         shown(a.latticeLines.columns) + "\n";
  out += "creases rows / columns  " + shown(a.latticeLines.creaseRows) + " / " +
         shown(a.latticeLines.creaseColumns) + "\n";
  out += "mean / variance         " + format("%.4g", a.values.mean) + " / " +
         format("%.4g", a.values.variance) + "\n";
  out += "range                   " + format("%.4g", a.values.min) + " to " +
         format("%.4g", a.values.max) + "\n";
  out += "near extremes           " + format("%.4g", a.values.nearExtremes) +
         " (outer tenth of the range); |v| > 1: " + format("%.4g", a.values.outsideUnit) + "\n";
  const auto period = [](const PeriodEstimate& p) {
    return p.period ? format("%g", *p.period)
                    : "none up to " + format("%g", p.maxLag) + " (best correlation " +
                          format("%.3f", p.correlation) + ")";
  };
  out += "period x                " + period(a.periodX) + "\n";
  if (a.periodY) out += "period y                " + period(*a.periodY) + "\n";
  out += "seed correlation        " +
         (a.seedCorrelation.defined ? format("%.4f", a.seedCorrelation.value) : std::string("-")) +
         " (seed +1: " + std::to_string(a.otherSeed) + ")\n";
  return out;
}

}  // namespace noisegen::analyze
