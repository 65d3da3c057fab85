#include "vk/context.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <dlfcn.h>
#include <link.h>

#include "vk/check.h"

namespace noisegen::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHelp =
    "no Vulkan device found; install Mesa's software driver lavapipe "
    "(apt-get install mesa-vulkan-drivers) or a GPU driver";

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string typeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

bool layerAvailable(const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& layer) {
    return std::strcmp(layer.layerName, name) == 0;
  });
}

bool validationRequested(const ContextOptions& options) {
  const char* env = std::getenv("NOISEGEN_VALIDATION");
  return options.validation || (env != nullptr && std::strcmp(env, "1") == 0);
}

Result<InstanceHandle> createInstance(bool validation) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "noisegen";
  app.pEngineName = "noisegen";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  const char* layers[] = {kValidationLayer};
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  if (validation) {
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = layers;
    info.enabledExtensionCount = 1;
    info.ppEnabledExtensionNames = extensions;
  }
  VkInstance instance = VK_NULL_HANDLE;
  const VkResult result = vkCreateInstance(&info, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER) return runtimeError(kNoDeviceHelp);
  if (result != VK_SUCCESS) return callError("vkCreateInstance", result, "noisegen instance");
  return InstanceHandle(instance);
}

// The Vulkan loader unloads a driver with the last instance that uses it.
// lavapipe (Mesa 22.3.6) keeps a block it allocates while enumerating its
// device referenced only from its own globals, so once the library is gone
// LeakSanitizer reports it (128 bytes per process), and a later instance in
// the same process would load and relocate the driver and LLVM again. So
// the drivers the loader has loaded (libvulkan_*.so) stay loaded until exit.
void keepDriversLoaded() {
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* names) {
        const char* name = info->dlpi_name;
        if (name != nullptr && std::strstr(name, "/libvulkan_") != nullptr)
          static_cast<std::vector<std::string>*>(names)->push_back(name);
        return 0;
      },
      &drivers);
  for (const std::string& driver : drivers) {
    if (void* handle = dlopen(driver.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE)) {
      dlclose(handle);  // the library stays: RTLD_NODELETE
    }
  }
}

Result<std::vector<VkPhysicalDevice>> physicalDevices(VkInstance instance) {
  std::uint32_t count = 0;
  NG_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr), "physical devices");
  keepDriversLoaded();
  std::vector<VkPhysicalDevice> devices(count);
  NG_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "physical devices");
  devices.resize(count);
  if (devices.empty()) return runtimeError(kNoDeviceHelp);
  return devices;
}

DeviceInfo describe(VkPhysicalDevice device, int index) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  properties.pNext = &driver;
  vkGetPhysicalDeviceProperties2(device, &properties);
  DeviceInfo info;
  info.index = index;
  info.name = properties.properties.deviceName;
  info.driverName = driver.driverName;
  info.driverInfo = driver.driverInfo;
  info.type = typeName(properties.properties.deviceType);
  info.apiVersion = properties.properties.apiVersion;
  info.isLavapipe = driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE ||
                    lower(info.name).find("llvmpipe") != std::string::npos;
  info.isNullHardware =
      driver.driverID == VK_DRIVER_ID_MESA_RADV && info.name.rfind("Null hardware", 0) == 0;
  return info;
}

std::string deviceList(const std::vector<DeviceInfo>& infos) {
  std::string out;
  for (const DeviceInfo& info : infos) {
    if (!out.empty()) out += ", ";
    out += std::to_string(info.index) + " '" + info.name + "'";
  }
  return out;
}

Result<int> chooseDevice(const std::vector<DeviceInfo>& infos, const std::string& choice) {
  if (choice.empty()) {
    for (const DeviceInfo& info : infos) {
      if (info.isLavapipe) return info.index;
    }
    return 0;
  }
  const bool isIndex = std::all_of(choice.begin(), choice.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
  if (isIndex) {
    const long index = choice.size() > 6 ? -1 : std::strtol(choice.c_str(), nullptr, 10);
    if (index < 0 || index >= static_cast<long>(infos.size())) {
      return usageError(field("device") + " " + choice + ": index must be 0 to " +
                        std::to_string(infos.size() - 1) + " (devices: " + deviceList(infos) + ")");
    }
    return static_cast<int>(index);
  }
  for (const DeviceInfo& info : infos) {
    if (lower(info.name).find(lower(choice)) != std::string::npos) return info.index;
  }
  return usageError(field("device") + " '" + choice +
                    "': no device name contains it (devices: " + deviceList(infos) + ")");
}

Result<std::uint32_t> computeQueueFamily(VkPhysicalDevice device, bool& hasTimestamps) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (std::uint32_t i = 0; i < count; ++i) {
    if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
      hasTimestamps = families[i].timestampValidBits > 0;
      return i;
    }
  }
  return runtimeError("the Vulkan device has no compute queue");
}

bool deviceHasExtension(VkPhysicalDevice device, const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS)
    return false;
  std::vector<VkExtensionProperties> extensions(count);
  if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()) !=
      VK_SUCCESS)
    return false;
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

// Whether the device reports compiler statistics of its pipelines: the
// extension and its one feature, pipelineExecutableInfo.
bool reportsPipelineStatistics(VkPhysicalDevice device) {
  if (!deviceHasExtension(device, VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME))
    return false;
  VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR executable{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &executable;
  vkGetPhysicalDeviceFeatures2(device, &features);
  return executable.pipelineExecutableInfo == VK_TRUE;
}

}  // namespace

// Counts (and prints) what the validation layer reports.
struct Context::Validation {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  int messages = 0;

  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                 VkDebugUtilsMessageTypeFlagsEXT,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                 void* user) {
    auto* self = static_cast<Validation*>(user);
    ++self->messages;
    std::fprintf(stderr, "noisegen: vulkan validation: %s\n", data->pMessage);
    return VK_FALSE;
  }

  ~Validation() {
    if (messenger == VK_NULL_HANDLE) return;
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(instance, messenger, nullptr);
  }
};

Context::~Context() {
  // Before the members go: no queue may still use what they own. The result
  // is not checked: a destructor has no one to tell, and the device goes
  // anyway. RADV's null hardware runs nothing and its vkDeviceWaitIdle is a
  // null call (it crashed in Mesa 22.3.6), so it is not waited on.
  if (device_.get() != VK_NULL_HANDLE && !info_.isNullHardware) vkDeviceWaitIdle(device_.get());
}

namespace {
std::atomic<DeviceHungHandler> deviceHungHandler{nullptr};
}  // namespace

void setDeviceHungHandler(DeviceHungHandler handler) { deviceHungHandler.store(handler); }

Status Context::waitForFence(VkFence fence, std::string_view what) const {
  const std::uint64_t timeoutNs =
      fenceTimeoutMs_ >= UINT64_MAX / 1000000 ? UINT64_MAX : fenceTimeoutMs_ * 1000000;
  VkResult result = vkWaitForFences(device(), 1, &fence, VK_TRUE, timeoutNs);
  if (result == VK_TIMEOUT) {
    if (const DeviceHungHandler handler = deviceHungHandler.load()) {
      handler("the device did not finish " + std::string(what) + " within " +
              std::to_string(fenceTimeoutMs_) + " ms (NOISEGEN_FENCE_TIMEOUT_MS)");
    }
    result = vkWaitForFences(device(), 1, &fence, VK_TRUE, UINT64_MAX);
  }
  NG_VK_CHECK(result, what);
  return okStatus();
}

int Context::validationMessages() const { return validation_ ? validation_->messages : 0; }

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> context(new Context());
  context->fenceTimeoutMs_ = options.fenceTimeoutMs;
  if (const char* text = std::getenv("NOISEGEN_FENCE_TIMEOUT_MS")) {
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    if (end != text && *end == '\0') context->fenceTimeoutMs_ = value;
  }
  const bool validation = validationRequested(options);
  if (validation && !layerAvailable(kValidationLayer)) {
    return runtimeError(std::string("validation requested but ") + kValidationLayer +
                        " is not installed (apt-get install vulkan-validationlayers)");
  }
  auto instance = createInstance(validation);
  if (!instance) return instance.error();
  context->instance_ = std::move(*instance);
  const VkInstance vkInstance = context->instance_.get();

  if (validation) {
    context->validation_ = std::make_unique<Validation>();
    context->validation_->instance = vkInstance;
    VkDebugUtilsMessengerCreateInfoEXT info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = &Validation::callback;
    info.pUserData = context->validation_.get();
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(vkInstance, "vkCreateDebugUtilsMessengerEXT"));
    if (create == nullptr) return runtimeError("vkCreateDebugUtilsMessengerEXT is not available");
    NG_VK_CHECK(create(vkInstance, &info, nullptr, &context->validation_->messenger),
                "validation messenger");
  }

  auto devices = physicalDevices(vkInstance);
  if (!devices) return devices.error();
  std::vector<DeviceInfo> infos;
  for (std::size_t i = 0; i < devices->size(); ++i)
    infos.push_back(describe((*devices)[i], int(i)));
  auto chosen = chooseDevice(infos, options.device);
  if (!chosen) return chosen.error();
  context->physical_ = (*devices)[static_cast<std::size_t>(*chosen)];
  context->info_ = infos[static_cast<std::size_t>(*chosen)];

  bool hasTimestamps = false;
  auto family = computeQueueFamily(context->physical_, hasTimestamps);
  if (!family) return family.error();
  context->queueFamily_ = *family;
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(context->physical_, &properties);
  context->limits_ = properties.limits;
  context->timestampPeriodNs_ = hasTimestamps ? double(properties.limits.timestampPeriod) : 0.0;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = context->queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR executable{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR};
  const char* statisticsExtension = VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME;
  if (options.pipelineStatistics) {
    if (!reportsPipelineStatistics(context->physical_)) {
      return runtimeError("device '" + context->info_.name +
                          "' does not report pipeline statistics (" + statisticsExtension + ")");
    }
    executable.pipelineExecutableInfo = VK_TRUE;
    deviceInfo.pNext = &executable;
    deviceInfo.enabledExtensionCount = 1;
    deviceInfo.ppEnabledExtensionNames = &statisticsExtension;
    context->pipelineStatistics_ = true;
  }
  // shaderInt64 where the device has it: render shaders store pairs of
  // floats as 64-bit integers on lavapipe (templates/main/output.glsl).
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(context->physical_, &supported);
  VkPhysicalDeviceFeatures enabled{};
  enabled.shaderInt64 = supported.shaderInt64;
  deviceInfo.pEnabledFeatures = &enabled;
  context->shaderInt64_ = supported.shaderInt64 == VK_TRUE;
  VkDevice device = VK_NULL_HANDLE;
  NG_VK_CHECK(vkCreateDevice(context->physical_, &deviceInfo, nullptr, &device),
              "device '" + context->info_.name + "'");
  context->device_ = LogicalDeviceHandle(device);
  vkGetDeviceQueue(device, context->queueFamily_, 0, &context->queue_);
  return context;
}

Result<std::uint32_t> Context::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                          VkMemoryPropertyFlags preferred) const {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory);
  for (const VkMemoryPropertyFlags wanted : {required | preferred, required}) {
    for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
      if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted)
        return i;
    }
  }
  return runtimeError("no Vulkan memory type is host-visible for this buffer");
}

Result<std::vector<DeviceInfo>> listDevices() {
  auto instance = createInstance(false);
  if (!instance) return instance.error();
  auto devices = physicalDevices(instance->get());
  if (!devices) return devices.error();
  std::vector<DeviceInfo> infos;
  for (std::size_t i = 0; i < devices->size(); ++i)
    infos.push_back(describe((*devices)[i], int(i)));
  return infos;
}

}  // namespace noisegen::vk
