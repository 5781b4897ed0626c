#pragma once
// What a plugin library exports. A plugin is a shared library with one C entry point,
// starling_plugin_descriptor(), returning this descriptor; `starling` loads it with dlopen,
// checks the ABI stamp against its own and calls register_components with the registry.
//
// In a plugin's source:
//   void my_register(starling::Registry& registry) { registry.add(AlgorithmEntry{...}); }
//   STARLING_PLUGIN("my-plugin", my_register)
// (starling_add_plugin() in CMake writes this line for you from its REGISTER argument.)

#include "starling/core/registry.hpp"
#include "starling/version_config.hpp"

#include <cstdint>

namespace starling {

struct PluginDescriptor {
    std::uint32_t abi;              // STARLING_PLUGIN_ABI of the framework it was built against
    const char* framework_version;  // STARLING_VERSION it was built against
    const char* build_tag;          // compiler and standard library it was built with
    const char* name;
    void (*register_components)(Registry&);
};

}  // namespace starling

// The compiler/standard-library part of the stamp: a plugin built with another C++ ABI cannot
// share std::string, std::function or Eigen types with the executable.
#define STARLING_PLUGIN_BUILD_TAG                                                     \
    "gcc-abi-" STARLING_STRINGIFY(__GXX_ABI_VERSION) "-cxx11abi-" STARLING_STRINGIFY( \
        _GLIBCXX_USE_CXX11_ABI)
#define STARLING_STRINGIFY_INNER(x) #x
#define STARLING_STRINGIFY(x) STARLING_STRINGIFY_INNER(x)

#define STARLING_PLUGIN(plugin_name, register_function)                                    \
    extern "C" __attribute__((visibility("default"))) const ::starling::PluginDescriptor*  \
    starling_plugin_descriptor() {                                                         \
        static const ::starling::PluginDescriptor descriptor{                              \
            STARLING_PLUGIN_ABI, STARLING_VERSION, STARLING_PLUGIN_BUILD_TAG, plugin_name, \
            &register_function};                                                           \
        return &descriptor;                                                                \
    }
