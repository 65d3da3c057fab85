#include "cli/list_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "stats/collect.h"
#include "variant/registry.h"
#include "variant/registry_tables.h"
#include "variant/shaping.h"
#include "vk/context.h"
#include "vk/null_device.h"

namespace noisegen::cli {
namespace {

struct ListOptions {
  std::string what = "all";
};

void printPresets() {
  std::printf("presets:\n");
  for (const Preset& preset : presets()) {
    const FamilyInfo& family = info(preset.family);
    const std::string gradient =
        family.gradients.empty() ? "-" : std::string(info(preset.gradient).name);
    const std::string fade = family.fades ? std::string(info(preset.fade).name) : "-";
    std::printf("  %-10s family=%-8s gradient=%-7s hash=%-7s fade=%-8s %s\n",
                std::string(preset.name).c_str(), std::string(family.name).c_str(),
                gradient.c_str(), std::string(info(preset.hash).name).c_str(), fade.c_str(),
                std::string(preset.description).c_str());
  }
}

std::string sliceText(const HashInfo& hash) {
  if (hash.sliceMaxDim == 0) return "no";
  if (hash.sliceMaxDim == 4) return "1D-4D";
  return "1D-" + std::to_string(hash.sliceMaxDim) + "D";
}

void printAxes() {
  std::printf("families:\n");
  for (const FamilyInfo& family : families()) {
    std::printf("  %-10s %s (dims %d-%d)\n", std::string(family.name).c_str(),
                std::string(family.description).c_str(), family.minDim, family.maxDim);
  }
  std::printf("gradients:\n");
  for (const GradientInfo& gradient : gradients()) {
    std::printf("  %-10s %s\n", std::string(gradient.name).c_str(),
                std::string(gradient.description).c_str());
  }
  std::printf("hashes:          slice property    factorization  period\n");
  for (const HashInfo& hash : hashes()) {
    const std::string period = hash.period > 0 ? std::to_string(hash.period) : "none";
    std::printf("  %-10s     %-17s %-14s %-6s %s\n", std::string(hash.name).c_str(),
                sliceText(hash).c_str(), hash.nested ? "yes (3D, 4D)" : "no", period.c_str(),
                std::string(hash.description).c_str());
  }
  std::printf("fades:\n");
  for (const FadeInfo& fade : fades()) {
    std::printf("  %-10s %s\n", std::string(fade.name).c_str(),
                std::string(fade.description).c_str());
  }
  std::printf("splits:\n");
  for (const SplitInfo& split : splits()) {
    std::printf("  %-10s %s (dims %d-%d)\n", std::string(split.name).c_str(),
                std::string(split.description).c_str(), split.minDim, split.maxDim);
  }
  std::printf("cellular noise (--family cellular; its gradient is the point set):\n");
  for (const FeatureInfo& feature : features()) {
    std::printf("  --feature %-9s %s\n", std::string(feature.name).c_str(),
                std::string(feature.description).c_str());
  }
  for (const MetricInfo& metric : metrics()) {
    std::printf("  --metric %-10s %s\n", std::string(metric.name).c_str(),
                std::string(metric.description).c_str());
  }
  std::printf("  --jitter %-10s how far points move from their cells' centres (default 1)\n",
              kJitterRange.text().c_str());
  std::printf("shaping (docs/shaping.md; split compute):\n");
  std::printf("  %-10s %s (--octaves %s, --lacunarity %s, --gain %s)\n", "fractal",
              joinedNames(fractals()).c_str(), kOctaveRange.text().c_str(),
              kLacunarityRange.text().c_str(), kGainRange.text().c_str());
  std::printf("  %-10s %s (--pattern-frequency %s, --pattern-strength %s)\n", "pattern",
              joinedNames(patterns()).c_str(), kPatternFrequencyRange.text().c_str(),
              kPatternStrengthRange.text().c_str());
  std::printf("  %-10s --period P: repeats every P cells, P up to the hash's period (else %d)\n",
              "period", kMaxPcgPeriod);
  std::printf("  %-10s --derivatives: value and analytic gradient\n", "derivs");
}

void printVariants() {
  const auto variants = allVariants();
  std::printf("variants (%zu supported; a seed suffix -s<N> selects a seed):\n", variants.size());
  for (const Variant& variant : variants) std::printf("  %s\n", canonicalName(variant).c_str());
}

int printDevices() {
  auto devices = vk::listDevices();
  if (!devices) return reportError(devices.error());
  std::printf("devices:\n");
  for (const vk::DeviceInfo& device : *devices) {
    std::printf("  %d  %s (%s; %s, %s)%s\n", device.index, device.name.c_str(), device.type.c_str(),
                device.driverName.c_str(), device.driverInfo.c_str(),
                device.isLavapipe ? "  [default]" : "");
  }
  return 0;
}

// The AMD families `noisegen stats --family` compiles for (vk/null_device.h).
void printFamilies() {
  std::printf("GPU families for `noisegen stats --family` (RADV's null hardware, Mesa 22.3.6):\n");
  for (const vk::GpuFamily& family : vk::nullDeviceFamilies()) {
    bool isDefault = false;
    for (std::string_view name : stats::kDefaultFamilies) isDefault |= name == family.name;
    std::printf("  %-11s %-7s %-8s %s%s\n", std::string(family.name).c_str(),
                std::string(family.architecture).c_str(), std::string(family.gfx).c_str(),
                std::string(family.example).c_str(), isDefault ? "  [default]" : "");
  }
}

struct Topic {
  std::string_view name;
  std::string_view description;
};

constexpr Topic kTopics[] = {
    {"all", "presets, axes and devices (the default)"},
    {"presets", "the presets and their axes"},
    {"axes", "gradients, hashes (slice property, factorization, period), fades, splits, shaping"},
    {"hashes", "the same as axes"},
    {"variants", "every supported variant's canonical name"},
    {"devices", "the Vulkan devices (the default is marked)"},
    {"families", "the AMD GPU families `noisegen stats` compiles for (RADV's null hardware)"},
    {"markdown", "the registry's tables in Markdown (docs/variants.md, \"Axes at a glance\")"},
};

int runList(const ListOptions& options) {
  const std::string& what = options.what;
  if (what == "presets" || what == "all") printPresets();
  if (what == "axes" || what == "hashes" || what == "all") printAxes();
  if (what == "variants") printVariants();
  if (what == "families") printFamilies();
  if (what == "markdown") std::fputs(registryMarkdown().c_str(), stdout);
  if (what == "devices" || what == "all") return printDevices();
  return 0;
}

}  // namespace

void registerList(CLI::App& app, Action& action) {
  auto options = std::make_shared<ListOptions>();
  CLI::App* command = app.add_subcommand("list", "List presets, axes, variants and Vulkan devices");
  std::string help = "What to list:";
  std::vector<std::string> names;
  for (const Topic& topic : kTopics) {
    help += "\n  " + std::string(topic.name) + ": " + std::string(topic.description);
    names.emplace_back(topic.name);
  }
  command->add_option("what", options->what, help)
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  command->callback([options, &action] { action = [options] { return runList(*options); }; });
}

}  // namespace noisegen::cli
