#include "variant/registry_tables.h"

#include "variant/registry.h"
#include "variant/shaping.h"

namespace noisegen {
namespace {

std::string yesNo(bool value) { return value ? "yes" : "no"; }

std::string sliceText(const HashInfo& hash) {
  if (hash.sliceMaxDim == 0) return "no";
  return "1D-" + std::to_string(hash.sliceMaxDim) + "D";
}

std::string rangeText(const HashInfo& hash) {
  return hash.range == (std::uint64_t{1} << 32) ? "2^32" : std::to_string(hash.range);
}

std::string needText(SplitNeed need) {
  switch (need) {
    case SplitNeed::permutation:
      return "a hash with permutation tables (" + hashesThatMeet(need) + ")";
    case SplitNeed::period:
      return "a periodic hash (" + hashesThatMeet(need) + ")";
    case SplitNeed::nesting:
      return "a nested hash (" + hashesThatMeet(need) + ")";
    case SplitNeed::nothing:
      break;
  }
  return "nothing";
}

std::string readsText(const SplitInfo& split) {
  std::string out;
  for (int dim = split.minDim; dim <= split.maxDim; ++dim) {
    if (!out.empty()) out += " / ";
    out += std::to_string(split.textureReads(dim, TableLayout::gems));
    if (split.readsTableLayout) {
      out += " (plain " + std::to_string(split.textureReads(dim, TableLayout::plain)) + ")";
    }
  }
  return out;
}

std::string code(std::string_view name) { return "`" + std::string(name) + "`"; }

}  // namespace

std::string registryMarkdown() {
  std::string out = "| gradient | what | reads the sphere table | slices |\n|---|---|---|---|\n";
  for (const GradientInfo& g : gradients()) {
    out += "| " + code(g.name) + " | " + std::string(g.description) + " | " + yesNo(g.readsTables) +
           " | " + yesNo(g.slices) + " |\n";
  }
  out +=
      "\n| hash | what | range M | period | nested | slice property | table index |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const HashInfo& h : hashes()) {
    out += "| " + code(h.name) + " | " + std::string(h.description) + " | " + rangeText(h) + " | " +
           (h.period > 0 ? std::to_string(h.period) : "none") + " | " + yesNo(h.nested) + " | " +
           sliceText(h) + " | " + (h.lowBitIndex ? "low bits" : "leading digits") + " |\n";
  }
  out += "\n| fade | what |\n|---|---|\n";
  for (const FadeInfo& f : fades()) {
    out += "| " + code(f.name) + " | " + std::string(f.description) + " |\n";
  }
  out +=
      "\n| split | what | dims | needs | exact | texture reads per evaluation |\n"
      "|---|---|---|---|---|---|\n";
  for (const SplitInfo& s : splits()) {
    out += "| " + code(s.name) + " | " + std::string(s.description) + " | " +
           std::to_string(s.minDim) + "-" + std::to_string(s.maxDim) + " | " + needText(s.need) +
           " | " + yesNo(s.exact) + " | " + readsText(s) + " |\n";
  }
  out += "\n| preset | gradient | hash | fade | what |\n|---|---|---|---|---|\n";
  for (const Preset& p : presets()) {
    out += "| " + code(p.name) + " | " + std::string(info(p.gradient).name) + " | " +
           std::string(info(p.hash).name) + " | " + std::string(info(p.fade).name) + " | " +
           std::string(p.description) + " |\n";
  }
  out += "\n| shaping option | allowed |\n|---|---|\n";
  out += "| `--fractal` | " + joinedNames(fractals()) + " |\n";
  out += "| `--octaves` | " + kOctaveRange.text() + " |\n";
  out += "| `--lacunarity` | " + kLacunarityRange.text() + " |\n";
  out += "| `--gain` | " + kGainRange.text() + " |\n";
  out += "| `--pattern` | " + joinedNames(patterns()) + " |\n";
  out += "| `--pattern-frequency` | " + kPatternFrequencyRange.text() + " |\n";
  out += "| `--pattern-strength` | " + kPatternStrengthRange.text() + " |\n";
  out += "| `--period` | 1 to the hash's period (" + std::to_string(kMaxPcgPeriod) +
         " for a hash without one) |\n";
  return out;
}

}  // namespace noisegen
