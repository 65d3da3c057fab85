#include "variant/registry_tables.h"

#include <cstdio>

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

std::string familyGradientsText(const FamilyInfo& family) {
  if (family.gradients.empty()) return "none (values)";
  std::string out;
  for (const FamilyGradient& g : family.gradients) {
    out += (out.empty() ? "" : ", ") + std::string(info(g.gradient).name);
    if (g.minDim != family.minDim || g.maxDim != family.maxDim) {
      out += " (" + std::to_string(g.minDim) + "D-" + std::to_string(g.maxDim) + "D)";
    }
  }
  return out;
}

std::string familySplitsText(const FamilyInfo& family) {
  std::string out;
  for (const FamilySplit& s : family.splits) {
    out += (out.empty() ? "" : ", ") + std::string(info(s.split).name);
  }
  return out;
}

// r^2 and scale per dimension of a simplex gradient set, "-" where it does
// not apply.
std::string kernelText(const FamilyGradient& g) {
  std::string out;
  for (int dim = g.minDim; dim <= g.maxDim; ++dim) {
    const auto index = static_cast<std::size_t>(dim - 1);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%dD: %g, %g", out.empty() ? "" : "; ", dim,
                  g.radiusSquared[index], g.scale[index]);
    out += buffer;
  }
  return out;
}

}  // namespace

std::string registryMarkdown() {
  std::string out =
      "| family | what | dims | gradients | fades | splits | slices | tiles (--period) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const FamilyInfo& f : families()) {
    out += "| " + code(f.name) + " | " + std::string(f.description) + " | " +
           std::to_string(f.minDim) + "-" + std::to_string(f.maxDim) + " | " +
           familyGradientsText(f) + " | " + yesNo(f.fades) + " | " + familySplitsText(f) + " | " +
           yesNo(f.slices) + " | " + yesNo(f.periodic) + " |\n";
  }
  for (const FamilyInfo& f : families()) {
    if (f.value != Family::simplex) continue;
    out += "\n| simplex gradient set | what | r^2, scale |\n|---|---|---|\n";
    for (const FamilyGradient& g : f.gradients) {
      out += "| " + code(info(g.gradient).name) + " | " + std::string(g.description) + " | " +
             kernelText(g) + " |\n";
    }
  }
  std::string pointHashes;
  for (const HashInfo& h : hashes()) {
    if (cellularTakes(h)) pointHashes += (pointHashes.empty() ? "" : ", ") + std::string(h.name);
  }
  out += "\n| cellular point set | what | dims | hashes |\n|---|---|---|---|\n";
  for (const FamilyGradient& g : info(Family::cellular).gradients) {
    out += "| " + code(info(g.gradient).name) + " | " + std::string(g.description) + " | " +
           std::to_string(g.minDim) + "-" + std::to_string(g.maxDim) + " | " +
           (g.onlyHash ? std::string(info(*g.onlyHash).name) : pointHashes) + " |\n";
  }
  out += "\n| cellular feature | what |\n|---|---|\n";
  for (const FeatureInfo& f : features()) {
    out += "| " + code(f.name) + " | " + std::string(f.description) + " |\n";
  }
  out += "\n| cellular metric | what |\n|---|---|\n";
  for (const MetricInfo& m : metrics()) {
    out += "| " + code(m.name) + " | " + std::string(m.description) + " |\n";
  }
  out += "\n| gradient | what | reads the sphere table | slices |\n|---|---|---|---|\n";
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
  out += "\n| preset | family | gradient | hash | fade | what |\n|---|---|---|---|---|---|\n";
  for (const Preset& p : presets()) {
    const FamilyInfo& family = info(p.family);
    out += "| " + code(p.name) + " | " + std::string(family.name) + " | " +
           (family.gradients.empty() ? "-" : std::string(info(p.gradient).name)) + " | " +
           std::string(info(p.hash).name) + " | " +
           (family.fades ? std::string(info(p.fade).name) : "-") + " | " +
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
  out += "| `--jitter` (cellular) | " + kJitterRange.text() + " |\n";
  out += "| `--period` | 1 to the hash's period (" + std::to_string(kMaxPcgPeriod) +
         " for a hash without one) |\n";
  return out;
}

}  // namespace noisegen
