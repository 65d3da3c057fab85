#include "stats/collect.h"

#include <memory>

#include "vk/null_device.h"

namespace noisegen::stats {
namespace {

// One shader of the request, compiled once and measured on every family.
struct Item {
  std::string name;
  Form form;
  StatsShader shader;
  SpirvModule spirv;
};

std::vector<Form> formsOf(const StatsRequest& request) {
  if (!request.forms.empty()) return request.forms;
  std::vector<Form> out;
  for (const FormInfo& form : forms()) out.push_back(form.value);
  return out;
}

std::vector<std::string> familiesOf(const StatsRequest& request) {
  if (!request.families.empty()) return request.families;
  return {kDefaultFamilies.begin(), kDefaultFamilies.end()};
}

Result<Item> compileItem(std::string name, Form form, StatsShader shader,
                         const CompileOptions& compile) {
  auto spirv = compileCompute(shader.glsl, shader.sourceName, compile);
  if (!spirv) return spirv.error();
  return Item{std::move(name), form, std::move(shader), std::move(*spirv)};
}

Result<std::vector<Item>> compileItems(const StatsRequest& request) {
  std::vector<Item> items;
  for (const Variant& variant : request.variants) {
    for (Form form : formsOf(request)) {
      auto shader = variantShader(variant, form, request.tableLayout);
      if (!shader) return shader.error();
      auto item = compileItem(canonicalName(variant), form, std::move(*shader), request.compile);
      if (!item) return item.error();
      items.push_back(std::move(*item));
    }
  }
  if (request.custom) {
    const bench::CustomFunction& function = *request.custom;
    for (Form form : formsOf(request)) {
      auto shader = customShader(function, form);
      if (!shader) return shader.error();
      auto item =
          compileItem("custom:" + function.entry, form, std::move(*shader), request.compile);
      if (!item) {
        return runtimeError("--custom " + function.sourceName + ": expected float " +
                            function.entry + "(" + bench::customPositionType(function.dim) +
                            " p); " + item.error().message);
      }
      items.push_back(std::move(*item));
    }
  }
  return items;
}

Result<StatsRow> measure(const vk::Context& context, const vk::GpuFamily& family, const Item& item,
                         bool keepDisassembly) {
  auto executables = vk::capturePipelineStatistics(context, item.spirv, item.shader.layout, true);
  if (!executables) return executables.error();
  const vk::PipelineExecutable& executable = executables->front();
  StatsRow row;
  row.name = item.name;
  row.family = std::string(family.name);
  row.architecture = std::string(family.architecture);
  row.form = item.form;
  row.mainName = item.shader.mainName;
  row.samplesPerInvocation = item.shader.samplesPerInvocation;
  row.loopPasses = item.shader.loopPasses;
  row.subgroupSize = executable.subgroupSize;
  row.figures = executable.statistics;
  const vk::ExecutableRepresentation* assembly = executable.representation("Assembly");
  if (assembly == nullptr) {
    return runtimeError("device '" + context.info().name +
                        "' gave no \"Assembly\" representation of " + item.name);
  }
  row.isa = countIsa(assembly->data);
  if (keepDisassembly) row.disassembly = assembly->data;
  return row;
}

}  // namespace

double StatsRow::figure(std::string_view wanted) const {
  for (const vk::ExecutableStatistic& entry : figures) {
    if (entry.name == wanted) return entry.value;
  }
  return 0.0;
}

double StatsRow::perSample(std::string_view wanted) const {
  return figure(wanted) / double(samplesPerInvocation);
}

IsaTally StatsRow::executedPerSample() const {
  return isa.executed(loopPasses) * (1.0 / double(samplesPerInvocation));
}

Result<StatsReport> collectStatistics(const StatsRequest& request) {
  const std::vector<std::string> families = familiesOf(request);
  for (const std::string& name : families) {
    if (vk::findNullDeviceFamily(name) == nullptr) {
      return usageError("--family '" + name + "': unknown GPU family (allowed: " +
                        vk::joinedNullDeviceFamilyNames() + ")");
    }
  }
  auto items = compileItems(request);
  if (!items) return items.error();

  StatsReport report;
  report.noisegenVersion = NOISEGEN_VERSION;
  report.optimize = request.compile.optimize;
  const int total = static_cast<int>(families.size() * items->size());
  for (const std::string& name : families) {
    const vk::GpuFamily& family = *vk::findNullDeviceFamily(name);
    auto context = vk::createNullDeviceContext(family.name);
    if (!context) return context.error();
    report.driverName = (*context)->info().driverName;
    report.driverInfo = (*context)->info().driverInfo;
    for (const Item& item : *items) {
      if (request.progress) {
        request.progress(static_cast<int>(report.rows.size()), total,
                         std::string(family.name) + " " + item.name);
      }
      auto row = measure(**context, family, item, request.keepDisassembly);
      if (!row) return row.error();
      report.rows.push_back(std::move(*row));
    }
  }
  return report;
}

}  // namespace noisegen::stats
